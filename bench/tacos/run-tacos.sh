#!/usr/bin/env bash
# Side-by-side whole runs of TACoS (morxa/tacos, built outside this
# repository, see bench/tacos/README.md) and `gotiga synth` on the same MTL
# control problems: TACoS's robot with camera and its railroad crossing,
# scaled by the number of crossings and their distances. Prints per problem
# the verdict, CPU time (user+sys, s) and peak memory (MB) of each tool, and
# the ratios TACoS/gotiga. For problems whose constraints use bounded
# obligations (windows with a positive lower bound), also gotiga's chosen K
# and whether its verdict is exact.
#
#   bench/tacos/run-tacos.sh [gotiga-binary]
#   TACOS_BIN=...          the `tacos` app (default: `tacos` on PATH)
#   TACOS_TIMEOUT=600      seconds per TACoS run (a timeout is reported as such)
#   TACOS_THREADS=single   or `multi` (TACoS's default thread pool)
#   TACOS_RUNS=3           TACoS runs per problem (its time depends on heap layout, see below)
#   ROBOT=1                0 skips the two robot problems
#   RAILROADS="2;3;2 2"    railroad instances: distances per crossing, `;` between instances
#                          (empty: none)
#   WINDOWS="--hold (1,2)|2 2;--reopen [1,2)|2"
#                          railroad instances with timing windows (gen_railroad.py's
#                          --hold/--reopen, then `|` and the distances), `;` between instances
#                          (empty: none; railroad-hold/ and railroad-reopen/ always run)
#
# The script never builds TACoS.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
gotiga="${1:-${GOTIGA_BIN:-$root/build/bin/gotiga}}"
tacos="${TACOS_BIN:-$(command -v tacos || echo tacos)}"
timeout_s="${TACOS_TIMEOUT:-600}"
threads="${TACOS_THREADS:-single}"
railroads="${RAILROADS-1;2;4;8;1 1;2 2;2 4;4 4}"
windows="${WINDOWS---hold [1,2)|2;--reopen [1,2)|2;--hold (1,2)|2 2;--reopen (0,1]|2 2}"

[ -x "$gotiga" ] || { echo "run-tacos.sh: no gotiga binary at $gotiga (pass it as the first argument)" >&2; exit 2; }
[ -x "$tacos" ] || { echo "run-tacos.sh: no TACoS binary at $tacos (set TACOS_BIN; see bench/tacos/README.md)" >&2; exit 2; }
thread_flag=()
[ "$threads" = single ] && thread_flag=(--single-threaded)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run_timed LOG CMD... -> "cpu_seconds peak_MB exit_code"; the command's output goes to LOG.
run_timed() {
  local log=$1 rc=0
  shift
  /usr/bin/time -o "$work/time" -f '%U %S %M' timeout "$timeout_s" "$@" >"$log" 2>&1 || rc=$?
  tail -1 "$work/time" | awk -v rc="$rc" '{ printf "%.2f %.1f %d", $1 + $2, $3 / 1024, rc }'
}

tacos_verdict() {  # log exit-code
  if [ "$2" = 124 ]; then echo "timeout"
  elif [ "$2" = 0 ] && grep -q "Creating controller" "$1"; then echo "controller"
  elif grep -q "not labeled with TOP" "$1"; then echo "none"
  else echo "error($2)"; fi
}

gotiga_verdict() {  # exit-code
  case "$1" in
    0) echo "controller" ;;
    1) echo "none" ;;
    124) echo "timeout" ;;
    *) echo "error($1)" ;;
  esac
}

# ratio A B: A/B as "N×" (B below the timer's resolution counts as 0.01)
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b < 0.01) b = 0.01; r = a / b; printf (r < 10 ? "%.1fx" : "%.0fx"), r }'; }

# TACoS's search order depends on heap addresses (ties between nodes), so its
# run time on one problem varies with, e.g., the length of the file paths: the
# robot takes 0.2 s or 15-22 s. Each problem is therefore run TACOS_RUNS
# times from directories whose paths differ in length; min and max are shown.
runs="${TACOS_RUNS:-3}"

echo "TACoS: $tacos ($threads-threaded, $runs runs per problem, timeout ${timeout_s}s)"
echo "gotiga: $gotiga"
printf "%-20s | %-10s %-15s %-13s | %-10s %7s %6s | %-13s %s\n" \
  "problem" "TACoS" "CPU s (min-max)" "MB (min-max)" "gotiga" "CPU s" "MB" "CPU ratio" "mem ratio"
compare() {  # label dir
  local label=$1 dir=$2 tc tm trc gc gm grc tv gv
  local cmin="" cmax="" mmin="" mmax="" verdicts="" k pad copy
  for ((k = 1; k <= runs; k++)); do
    pad=$(printf "%0$((k * 7))d" 0)
    copy="$work/tacos-$k-$pad"
    mkdir -p "$copy"
    cp "$dir/plant.pbtxt" "$dir/spec.pbtxt" "$copy/"
    read -r tc tm trc <<<"$(run_timed "$work/tacos.log" "$tacos" -p "$copy/plant.pbtxt" -s "$copy/spec.pbtxt" \
      $(cat "$dir/tacos-args") "${thread_flag[@]}")"
    tv=$(tacos_verdict "$work/tacos.log" "$trc")
    case " $verdicts " in *" $tv "*) ;; *) verdicts="${verdicts:+$verdicts/}$tv" ;; esac
    cmin=$(awk -v a="$tc" -v b="${cmin:-$tc}" 'BEGIN { print (a < b ? a : b) }')
    cmax=$(awk -v a="$tc" -v b="${cmax:-$tc}" 'BEGIN { print (a > b ? a : b) }')
    mmin=$(awk -v a="$tm" -v b="${mmin:-$tm}" 'BEGIN { print (a < b ? a : b) }')
    mmax=$(awk -v a="$tm" -v b="${mmax:-$tm}" 'BEGIN { print (a > b ? a : b) }')
    [ "$tv" = timeout ] && break  # a second timeout says nothing new
  done
  tv=$verdicts
  read -r gc gm grc <<<"$(run_timed "$work/gotiga.log" "$gotiga" synth --platform "$dir/platform.xml" \
    --constraints "$dir/constraints.mtl")"
  gv=$(gotiga_verdict "$grc")
  local mark="" ks exactness
  [ "$tv" = "$gv" ] || mark="  <-- verdicts differ"
  [ "$tv" = timeout ] && mark="  (TACoS stopped at ${timeout_s}s: ratio is a lower bound)"
  # bounded obligations: the K per constraint (`obligations NAME: K = n, ...`) and exactness
  ks=$(sed -n 's/^obligations .*: K = \([0-9]*\).*/\1/p' "$work/gotiga.log" | sort -un | paste -sd/)
  if [ -n "$ks" ]; then
    exactness=$(sed -n 's/^exactness *\([a-z]*\).*/\1/p' "$work/gotiga.log" | head -1)
    mark="  [K = $ks, ${exactness:-no exactness line}]$mark"
  fi
  printf "%-20s | %-10s %-15s %-13s | %-10s %7s %6s | %-13s %s%s\n" "$label" "$tv" "$cmin-$cmax" "$mmin-$mmax" \
    "$gv" "$gc" "$gm" "$(ratio "$cmin" "$gc")-$(ratio "$cmax" "$gc")" "$(ratio "$mmin" "$gm")-$(ratio "$mmax" "$gm")" "$mark"
  if [[ "$gv" == error* ]]; then sed 's/^/    gotiga: /' "$work/gotiga.log" | head -5; fi
}

if [ "${ROBOT:-1}" != 0 ]; then
  compare "robot-camera" "$here/robot-camera"
  compare "robot, final: robot" "$here/robot-camera-robot-final"
fi
IFS=';' read -r -a instances <<<"$railroads"
for distances in "${instances[@]}"; do
  read -r -a ds <<<"$distances"
  dir="$work/railroad-${distances// /-}"
  python3 "$here/gen_railroad.py" "$dir" "${ds[@]}"
  compare "railroad ${#ds[@]}x (${distances// /,})" "$dir"
done
compare "hold (1,2) 1x (2)" "$here/railroad-hold"
compare "reopen (0,1] 1x (2)" "$here/railroad-reopen"
IFS=';' read -r -a instances <<<"$windows"
for instance in "${instances[@]}"; do
  window=${instance%%|*}
  distances=${instance#*|}
  read -r -a ds <<<"$distances"
  read -r -a window_args <<<"$window"
  dir="$work/window-$(echo "$window $distances" | tr -c 'A-Za-z0-9' '-')"
  python3 "$here/gen_railroad.py" "${window_args[@]}" "$dir" "${ds[@]}"
  compare "${window#--} ${#ds[@]}x (${distances// /,})" "$dir"
done
