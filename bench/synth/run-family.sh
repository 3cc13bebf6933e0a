#!/usr/bin/env bash
# Whole `gotiga synth` runs on the scaled carrier-bot family
# (make_family.py N M K: N objects, M locations, K arms). Prints one row per
# size: PTA size, network clocks, symbolic states, seconds per phase
# (unfold / compose / solve), peak memory, verdict. Each run gets
# ${LIMIT:-60} s; the last row that finished is the largest size solved in
# that time.
#
#   bench/synth/run-family.sh [GOTIGA] ["N M K" ...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
gotiga="${1:-$here/../../build/bin/gotiga}"
shift || true
limit="${LIMIT:-60}"
if [ $# -eq 0 ]; then
  set -- "1 2 1" "2 3 1" "3 3 1" "4 4 1" "5 5 1" "6 6 1" "2 3 2" "3 3 2" "4 4 2" "5 5 2" "3 3 3" "4 4 3"
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '%-7s %10s %7s %10s %8s %8s %8s %8s %9s %s\n' "N M K" "PTA loc" "clocks" "states" "unfold" "compose" "solve" "total" "peak MiB" "verdict"
for size in "$@"; do
  read -r n m k <<<"$size"
  dir="$work/$n-$m-$k"
  python3 "$here/make_family.py" "$n" "$m" "$k" "$dir"
  set +e
  timeout "$limit" "$gotiga" synth --program "$dir/program.golog" --platform "$dir/platform.xml" \
    --constraints "$dir/constraints.mtl" --json >"$dir/out.json" 2>"$dir/err.txt"
  code=$?
  set -e
  if [ "$code" -eq 124 ]; then
    printf '%-7s %s\n' "$n $m $k" "not solved within $limit s"
    continue
  fi
  python3 - "$dir/out.json" "$n $m $k" "$code" <<'PY'
import json, sys
path, size, code = sys.argv[1], sys.argv[2], sys.argv[3]
try:
    j = json.load(open(path))
except Exception:
    print(f"{size:<7} failed with exit code {code}")
    sys.exit(0)
s = j["seconds"]
print(f"{size:<7} {j['program']['locations']:>10} {j['network']['clocks']:>7} {j['states']:>10} "
      f"{s['unfold']:>8.3f} {s['compose']:>8.3f} {s['solve']:>8.3f} {s['total']:>8.3f} "
      f"{j['peak_memory_kib'] / 1024:>9.1f} {j['verdict']}")
PY
done
