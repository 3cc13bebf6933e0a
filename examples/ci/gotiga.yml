# An example GitHub Actions workflow: every push re-synthesises the robot's
# controllers and fails when a game is lost (gotiga exits 1), when a model
# is broken (exit 2) or a run hits a limit (exit 3). Copy it to
# .github/workflows/ of a project that keeps its models in models/.
#
# It builds gotiga from source on the runner (Debian packages only, see the
# gotiga README); pin GOTIGA_REF to a release you trust.
name: controllers

on:
  push:
  pull_request:

env:
  GOTIGA_REF: main

jobs:
  synthesise:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Tools
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates sudo
      - uses: actions/checkout@v4
      - name: Build gotiga
        run: |
          git clone --depth 1 --branch "$GOTIGA_REF" https://github.com/gotiga/gotiga.git /opt/gotiga
          /opt/gotiga/scripts/setup
          echo "/opt/gotiga/build/bin" >> "$GITHUB_PATH"
      - name: Carrier bot (must have a controller)
        run: |
          mkdir -p out
          gotiga synth --program models/program.golog --platform models/arm.xml \
                       --constraints models/constraints.mtl \
                       -o out/game.xml --dot out/pictures --json > out/summary.json
      - name: Deadline variant (must have a controller)
        run: |
          gotiga synth --program models/program.golog --platform models/arm.xml \
                       --platform models/watchdog.xml --constraints models/deadline.mtl --strategy text
      - name: Keep the games for UPPAAL-TIGA
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: controllers
          path: out/
