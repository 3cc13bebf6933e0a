#!/usr/bin/env bash
# Synthesis as K (--obligations, slots per window operator) grows, on the
# carrier bot with bounded-obligation constraints: per K the window
# observer's locations and clocks, the network's edges, the symbolic states
# explored, the verdict, the exactness status and the solve time (best of
# $RUNS runs). Run by hand from the repository root after a Release build:
#   bench/mtl2ta/run-k-sweep.sh [path/to/gotiga]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
gotiga=${1:-$root/build/bin/gotiga}
runs=${RUNS:-3}
ks=${KS:-1 2 3 4 5 6 8}
ex=$root/examples
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|constraint file contents (added to the carrier bot's Equations 10 and 11)
problems=(
  "min-delay|$(cat "$ex/carrier-bot-min-delay/constraints.mtl")"
  "hold-soon|$(cat "$ex/carrier-bot/constraints.mtl")
hold_soon: G (!Holding(o1) -> F[1,8] Holding(o1))"
  "past-window|$(cat "$ex/carrier-bot/constraints.mtl")
drive_after_start: G (occ(s_pick(o1)) -> !O[1,3] occ(s_goto(m1,m2)))"
)

printf '%-12s %3s %8s %6s %8s %8s %-9s %-20s %9s\n' problem K obs_locs clocks net_edges states verdict exactness solve_s
for problem in "${problems[@]}"; do
  name=${problem%%|*}
  printf '%s\n' "${problem#*|}" >"$work/$name.mtl"
  for k in $ks; do
    best=""
    for _ in $(seq "$runs"); do
      timeout 60 "$gotiga" synth --program "$ex/carrier-bot/program.golog" --platform "$ex/carrier-bot/arm.xml" \
        --constraints "$work/$name.mtl" --obligations "$k" --json >"$work/out.json" 2>/dev/null || true
      best=$(python3 - "$work/out.json" "$best" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
window = max(d["observers"], key=lambda o: o["locations"])
t = d["seconds"]["solve"]
if sys.argv[2] and float(sys.argv[2].split()[-1]) < t:
    print(sys.argv[2])
else:
    print(window["locations"], window["clocks"], d["network"]["edges"], d["states"], d["verdict"],
          d["exactness"]["status"], "%.4f" % t)
PY
)
    done
    read -r locs clocks edges states verdict exactness solve <<<"$best"
    printf '%-12s %3s %8s %6s %8s %8s %-9s %-20s %9s\n' "$name" "$k" "$locs" "$clocks" "$edges" "$states" \
      "$verdict" "$exactness" "$solve"
  done
done
