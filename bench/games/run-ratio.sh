#!/usr/bin/env bash
# Solve time against one full forward exploration of the same network, for two
# builds side by side (e.g. main and a branch). Per game: the CPU seconds of
# `gotiga solve` (the sum over the queries solved, from --json cpu_seconds),
# the CPU seconds of `gotiga verify` with `A[] true` (explores every reachable
# symbolic state), and their ratio. CPU seconds, not wall time: the figures
# stay readable on a loaded machine.
#   bench/games/run-ratio.sh BEFORE_GOTIGA AFTER_GOTIGA
# Each solve gets ${LIMIT:-300} s. Games: the TIGA demos, the production cell
# with 1 to 7 plates, the doors game with 2 to 5 doors, and the carrier-bot
# family of bench/synth (its composed game written by `synth -o`). Other sizes:
#   DOORS="2 3 4" SYNTH_SIZES="2 3 1,4 4 2" bench/games/run-ratio.sh ...
set -euo pipefail
before="$(realpath "$1")"
after="$(realpath "$2")"
source "$(dirname "$0")/setup.sh"
limit="${LIMIT:-300}"
echo 'A[] true' >"$work/all.q"

solve_cpu() {  # gotiga model [query] -> "cpu_seconds verdicts" or "> limit"
  local args=(solve "$2" --json)
  [ -n "${3:-}" ] && args+=(--query "$3")
  local code=0
  timeout "$limit" "$1" "${args[@]}" >"$work/solve.json" 2>/dev/null || code=$?
  if [ "$code" -eq 124 ]; then echo "> $limit"; return; fi
  python3 -c '
import json, sys
qs = json.load(open(sys.argv[1]))["queries"]
print("%.3f" % sum(q.get("cpu_seconds", 0) for q in qs), "".join(q["status"][0] for q in qs))' "$work/solve.json"
}

explore_cpu() {  # model -> cpu seconds of one full forward exploration
  "$after" verify "$1" "$work/all.q" --json >"$work/verify.json" 2>/dev/null
  python3 -c '
import json, sys
print("%.4f" % json.load(open(sys.argv[1]))["queries"][0]["statistics"]["cpu_seconds"])' "$work/verify.json"
}

printf "%-26s %9s | %9s %-6s %8s | %9s %-6s %8s\n" game explore before verdict ratio after verdict ratio
row() {  # label model [query]
  local e b bv a av
  e=$(explore_cpu "$2")
  read -r b bv <<<"$(solve_cpu "$before" "$2" "${3:-}")"
  read -r a av <<<"$(solve_cpu "$after" "$2" "${3:-}")"
  ratio() { awk -v s="$1" -v e="$e" 'BEGIN { if (s == ">") print "-"; else printf "%.1fx", s / e }'; }
  [ "$b" = ">" ] && b="> $limit" && bv="-"
  [ "$a" = ">" ] && a="> $limit" && av="-"
  if [ "$bv" != "-" ] && [ "$av" != "-" ] && [ "$bv" != "$av" ]; then echo "VERDICTS DIFFER: $bv vs $av" >&2; fi
  printf "%-26s %9s | %9s %-6s %8s | %9s %-6s %8s\n" "$1" "$e" "$b" "$bv" "$(ratio "${b%% *}")" "$a" "$av" \
    "$(ratio "${a%% *}")"
}

for game in concur05 toy11 toy18 rescue01; do row "$game (all queries)" "$corpus/$game.xml"; done
for q in 4 5 6 7; do row "prodcell-control-det q$q" "$corpus/prodcell-control-det.xml" "$q"; done
for q in 7 8; do row "boxescontrol-cav07 q$q" "$corpus/boxescontrol-cav07.xml" "$q"; done
for plates in 1 2 3 4 5 6 7; do
  sed "s/const int PLATES = 05;/const int PLATES = $plates;/" "$corpus/prodcell-control-det.xml" >"$work/prodcell-$plates.xml"
  cp "$corpus/prodcell-control-det.q" "$work/prodcell-$plates.q"
  row "prodcell, $plates plates q5" "$work/prodcell-$plates.xml" 5
done
for doors in ${DOORS:-2 3 4 5}; do
  python3 bench/games/gen-doors.py "$doors" "$work/doors-$doors.xml"
  for q in 1 2; do row "doors, $doors doors q$q" "$work/doors-$doors.xml" "$q"; done
done
IFS=, read -r -a sizes <<<"${SYNTH_SIZES:-2 3 1,4 4 1,6 6 1,4 4 2,3 3 3}"
for size in "${sizes[@]}"; do
  read -r n m k <<<"$size"
  dir="$work/family-$n-$m-$k"
  python3 bench/synth/make_family.py "$n" "$m" "$k" "$dir"
  "$after" synth --program "$dir/program.golog" --platform "$dir/platform.xml" \
    --constraints "$dir/constraints.mtl" -o "$dir/game.xml" >/dev/null 2>&1 || true
  row "carrier bot $n $m $k" "$dir/game.xml"
done
