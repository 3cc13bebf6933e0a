#!/usr/bin/env bash
# Whole-run benchmark of the timed-game solver: the TIGA demo games and the
# production cell scaled by its number of plates, on-the-fly against the naive
# backward fixed point, side by side. Prints time (s), peak memory (MB), the
# symbolic states explored, and the ratio backward/on-the-fly.
#   bench/games/run-games.sh [build-dir]
set -euo pipefail
source "$(dirname "$0")/setup.sh" "$@"

run() {  # model query algorithm -> "seconds MB states verdict"
  local out
  out=$( { /usr/bin/time -f "%e %M" "$gotiga" solve "$1" --query "$2" --algorithm "$3" --json >"$work/out.json"; } 2>&1 | tail -1)
  local states verdict
  states=$(grep -o '"states": [0-9]*' "$work/out.json" | head -1 | grep -o '[0-9]*$')
  verdict=$(grep -o '"status": "[a-z_]*"' "$work/out.json" | head -1 | cut -d'"' -f4)
  echo "$out $states $verdict" | awk '{printf "%.2f %.1f %s %s", $1, $2/1024, $3, $4}'
}

printf "%-34s %-6s | %-28s | %-28s | %s\n" "game" "query" "on-the-fly: s MB states" "backward: s MB states" "time ratio"
bench() {  # label model query
  read -r t1 m1 s1 v1 <<<"$(run "$2" "$3" otf)"
  read -r t2 m2 s2 v2 <<<"$(run "$2" "$3" backward)"
  [ "$v1" = "$v2" ] || echo "VERDICTS DIFFER: $v1 vs $v2" >&2
  ratio=$(awk -v a="$t1" -v b="$t2" 'BEGIN { if (a > 0) printf "%.1fx", b / a; else print "-" }')
  printf "%-34s %-6s | %6s %7s %8s %-5s | %6s %7s %8s %-5s | %s\n" "$1" "$3" "$t1" "$m1" "$s1" "${v1:0:5}" "$t2" "$m2" "$s2" "${v2:0:5}" "$ratio"
}

for q in 4 5 6 7; do bench "prodcell-control-det (5 plates)" "$corpus/prodcell-control-det.xml" "$q"; done
for q in 7 8; do bench "boxescontrol-cav07" "$corpus/boxescontrol-cav07.xml" "$q"; done
cp "$corpus/prodcell-control-det.q" "$work/"
for plates in 1 2 3 4 5 6 7; do
  sed "s/const int PLATES = 05;/const int PLATES = $plates;/" "$corpus/prodcell-control-det.xml" >"$work/prodcell-$plates.xml"
  cp "$corpus/prodcell-control-det.q" "$work/prodcell-$plates.q"
  bench "prodcell, $plates plates" "$work/prodcell-$plates.xml" 5
done
# Our own scaled game (bench/games/gen-doors.py): a robot through N doors
# that open and close on their own; query 1 is won.
for doors in 1 2 3; do  # 4 doors: over 5 minutes on-the-fly (solver limit, see report)
  python3 bench/games/gen-doors.py "$doors" "$work/doors-$doors.xml"
  bench "doors, $doors doors" "$work/doors-$doors.xml" 1
done
