#!/usr/bin/env bash
# The query kinds beyond plain reachability, each against `control: A<> q` on
# the same model and goal: cooperative (E<> control: A<> q) and Büchi with
# time divergence (control: A[] A<> q, solved with the tick observer).
# Prints time (s), peak memory (MB), symbolic states and the verdict per
# kind, and each kind's time as a multiple of the plain game's.
#   bench/games/run-query-kinds.sh [build-dir]
set -euo pipefail
source "$(dirname "$0")/setup.sh" "$@"

run() {  # model queries number -> "seconds MB states verdict"
  local out
  out=$( { /usr/bin/time -f "%e %M" "$gotiga" solve "$1" "$2" --query "$3" --json >"$work/out.json" || true; } 2>&1 | tail -1)
  local states verdict
  states=$(grep -o '"states": [0-9]*' "$work/out.json" | head -1 | grep -o '[0-9]*$')
  verdict=$(grep -o '"status": "[a-z_]*"' "$work/out.json" | head -1 | cut -d'"' -f4)
  echo "$out $states $verdict" | awk '{printf "%.2f %.1f %s %s", $1, $2/1024, $3, $4}'
}

printf "%-28s | %-26s | %-26s | %-26s | %s\n" "game" "control: A<> q (s MB st)" "E<> control: A<> q" \
  "control: A[] A<> q" "ratios coop, Büchi"
bench() {  # label model goal
  printf 'control: A<> %s\n\nE<> control: A<> %s\n\ncontrol: A[] A<> %s\n' "$3" "$3" "$3" >"$work/kinds.q"
  read -r t1 m1 s1 v1 <<<"$(run "$2" "$work/kinds.q" 1)"
  read -r t2 m2 s2 v2 <<<"$(run "$2" "$work/kinds.q" 2)"
  read -r t3 m3 s3 v3 <<<"$(run "$2" "$work/kinds.q" 3)"
  ratios=$(awk -v a="$t1" -v b="$t2" -v c="$t3" 'BEGIN { if (a > 0) printf "%.1fx, %.1fx", b / a, c / a; else print "-" }')
  printf "%-28s | %5s %6s %6s %-5s | %5s %6s %6s %-5s | %5s %6s %6s %-5s | %s\n" "$1" \
    "$t1" "$m1" "$s1" "${v1:0:5}" "$t2" "$m2" "$s2" "${v2:0:5}" "$t3" "$m3" "$s3" "${v3:0:5}" "$ratios"
}

bench_query_kind_games
