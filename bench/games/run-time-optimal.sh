#!/usr/bin/env bash
# The time-optimal query control_t*: A<> q against the plain reachability
# game control: A<> q on the same model and goal: time (s), peak memory (MB),
# symbolic states (summed over the bounded games), the verdict, the optimal
# time found and how many bounded games the search solved, and the
# time-optimal query's time as a multiple of the plain game's.
#   bench/games/run-time-optimal.sh [build-dir]
set -euo pipefail
source "$(dirname "$0")/setup.sh" "$@"

run() {  # model queries number -> "seconds MB states verdict optimal games"
  local out
  out=$( { /usr/bin/time -f "%e %M" "$gotiga" solve "$1" "$2" --query "$3" --json >"$work/out.json" || true; } 2>&1 | tail -1)
  local states verdict optimal games
  states=$(grep -o '"states": [0-9]*' "$work/out.json" | head -1 | grep -o '[0-9]*$')
  verdict=$(grep -o '"status": "[a-z_]*"' "$work/out.json" | head -1 | cut -d'"' -f4)
  optimal=$(grep -o '"optimal_time": {"value": [0-9]*, "attained": [a-z]*' "$work/out.json" |
    sed 's/.*"value": \([0-9]*\), "attained": \([a-z]*\)/\1,\2/' || true)
  games=$(grep -o '"bounded_games": [0-9]*' "$work/out.json" | grep -o '[0-9]*$' || true)
  echo "$out $states $verdict ${optimal:--} ${games:--}" |
    awk '{printf "%.2f %.1f %s %s %s %s", $1, $2/1024, $3, $4, $5, $6}'
}

printf "%-24s | %-25s | %-42s | %s\n" "game" "control: A<> q (s MB st)" \
  "control_t*: A<> q (s MB st, optimum, games)" "ratio"
bench() {  # label model goal
  printf 'control: A<> %s\n\ncontrol_t*: A<> %s\n' "$3" "$3" >"$work/kinds.q"
  read -r t1 m1 s1 v1 _ _ <<<"$(run "$2" "$work/kinds.q" 1)"
  read -r t2 m2 s2 v2 o2 g2 <<<"$(run "$2" "$work/kinds.q" 2)"
  ratio=$(awk -v a="$t1" -v b="$t2" 'BEGIN { if (a > 0) printf "%.1fx", b / a; else print "-" }')
  printf "%-24s | %5s %6s %6s %-5s | %5s %6s %7s %-5s %-10s %3s | %s\n" "$1" \
    "$t1" "$m1" "$s1" "${v1:0:5}" "$t2" "$m2" "$s2" "${v2:0:5}" "$o2" "$g2" "$ratio"
}

bench_query_kind_games
