#!/usr/bin/env bash
# Solve time against controller export + re-check time, per won problem of
# problems.sh (the TIGA demos' control: queries, the examples, bench/tacos).
# Each problem runs twice with --json: once to solve, once with --controller
# (export, re-check against the objective, and for synth the independent
# check of the constraints). Prints a Markdown table; the ratio is
# (export + re-check) / solve, and the target is ratio <= 10 with every
# export done within seconds.
#
#   bench/controller/run-recheck.sh [gotiga-binary]
#   BASELINE=other-gotiga-binary   also run each problem with that binary, just
#                                  before this one (two rows per problem, by build)
#   corpus=DIR   the TIGA demos (default ../shared/uppaal-corpus/tiga next to the repository)
#   RAILROADS="1;2;4;8;1 1;2 2;2 4;4 4"   the generated railroad instances
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
gotiga="${1:-${GOTIGA_BIN:-$root/build/bin/gotiga}}"
[ -x "$gotiga" ] || { echo "run-recheck.sh: no gotiga binary at $gotiga" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=problems.sh
. "$here/problems.sh"

baseline="${BASELINE:-}"
if [ -n "$baseline" ]; then
  [ -x "$baseline" ] || { echo "run-recheck.sh: no baseline binary at $baseline" >&2; exit 2; }
  echo "| problem | build | states | solve s | export s | re-check s | ratio | target |"
  echo "|---|---|---:|---:|---:|---:|---:|---|"
else
  echo "| problem | states | solve s | export s | re-check s | ratio | target |"
  echo "|---|---:|---:|---:|---:|---:|---|"
fi
measure() {  # name solve|synth args...
  if [ -n "$baseline" ]; then
    gotiga="$baseline" build=baseline measure_one "$@"
    build=this measure_one "$@"
  else
    build="" measure_one "$@"
  fi
}
measure_one() {  # name solve|synth args...; $build: the build column (empty: none)
  local name=$1 command=$2 ctl=$work/controller.xml
  shift 2
  "$gotiga" "$command" "$@" --json >"$work/solve.json" 2>/dev/null
  rm -f "$ctl"
  if [ "$command" = solve ]; then
    "$gotiga" solve "$@" --json --controller "$ctl" >"$work/ctl.json" 2>/dev/null
  else
    "$gotiga" synth "$@" --json --controller "$ctl" >"$work/ctl.json" 2>/dev/null
  fi
  python3 - "$name" "$work/solve.json" "$work/ctl.json" "${build:-}" <<'EOF'
import json, sys
name, solved, controlled, build = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
if build:
    name += f" | {build}"
def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError):
        return None
    return j["queries"][0] if "queries" in j else j
s, c = load(solved), load(controlled)
if s is None or c is None:
    print(f"| {name} | | | | | | no result |")
    sys.exit()
won = s.get("status") == "satisfied" or s.get("verdict") == "winning"
if not won:
    sys.exit()  # lost or undecided: no controller to export
solve = s["seconds"]["solve"] if isinstance(s["seconds"], dict) else s["seconds"]
r = c.get("recheck", {})
# A file refused for strict invariants: its closed loop was still re-verified.
strict = r.get("status") == "refused" and "strict_invariants" in r
if r.get("status") != "passed" and not strict:
    reason = (r.get("reason") or r.get("status") or "no recheck").replace("|", "/")[:70]
    print(f"| {name} | {s['states']} | {solve:.3f} | | | | not exported: {reason} |")
    sys.exit()
export = r.get("export_seconds", 0.0)
recheck = r["seconds"] + r.get("constraints", {}).get("seconds", 0.0)
ratio = (export + recheck) / solve if solve > 0 else float("inf")
met = ratio <= 10 and export < 5
target = "met" if met else "MISSED"
if strict:
    target += " (re-checked with strict invariants; file refused)"
print(f"| {name} | {s['states']} | {solve:.3f} | {export:.3f} | {recheck:.3f} | {ratio:.1f} | {target} |")
EOF
}
each_problem measure
