#!/usr/bin/env python3
"""Runs `gotiga verify` on the generated families (gen_families.py) and prints,
per model size, the states explored, zones stored, wall time and peak memory.
With --tchecker PATH/tck-reach it also runs `tck-reach -a covreach` on the same
models (TChecker format) in the same run and prints the ratios
gotiga/TChecker of time, of stored zones and of peak memory (and flags
models where the two answers differ).

Usage: run_families.py GOTIGA MODEL_DIR [--tchecker TCK_REACH] [--timeout S]
       [--families fischer,traingate,csma]
TChecker is not part of the project: build it yourself, outside the tree.
"""

import argparse
import glob
import os
import re
import signal
import subprocess
import time


def measure(command, timeout):
    """Runs command under /usr/bin/time; returns (stdout, seconds, peak KiB) or None on timeout."""
    start = time.monotonic()
    # A session of its own, so that a timeout kills the tool and not only /usr/bin/time (a tool left
    # running would load the machine for every later measurement).
    p = subprocess.Popen(["/usr/bin/time", "-f", "PEAK_KB=%M"] + command, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None
    seconds = time.monotonic() - start
    m = re.search(r"PEAK_KB=(\d+)", stderr)
    return stdout, seconds, int(m.group(1)) if m else 0


def run_gotiga(gotiga, model, timeout):
    r = measure([gotiga, "verify", model, model[:-4] + ".q"], timeout)
    if r is None:
        return None
    out, seconds, peak = r
    m = re.search(r"states explored: (\d+), zones stored: (\d+)", out)
    verdict = "NOT" if "NOT satisfied" in out else ("sat" if "satisfied" in out else "?")
    search = re.search(r"time: ([0-9.]+) s", out)
    return {"explored": int(m.group(1)) if m else -1, "stored": int(m.group(2)) if m else -1,
            "seconds": seconds, "search": float(search.group(1)) if search else -1, "peak_kb": peak,
            "verdict": verdict}


def run_tchecker(tck, model, timeout):
    tck_file = model[:-4] + ".tck"
    if not os.path.exists(tck_file):
        return None
    with open(model[:-4] + ".labels") as f:
        labels = f.read().strip()
    command = [tck, "-a", "covreach"] + (["-l", labels] if labels else []) + [tck_file]
    r = measure(command, timeout)
    if r is None:
        return None
    out, seconds, peak = r
    stats = dict(re.findall(r"^(\w+) (\S+)$", out, re.M))
    return {"explored": int(stats.get("VISITED_STATES", -1)), "stored": int(stats.get("STORED_STATES", -1)),
            "seconds": seconds, "search": float(stats.get("RUNNING_TIME_SECONDS", -1)), "peak_kb": peak,
            "verdict": stats.get("REACHABLE", "?")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("gotiga")
    parser.add_argument("models")
    parser.add_argument("--tchecker")
    parser.add_argument("--timeout", type=float, default=120)
    parser.add_argument("--families", default="fischer,traingate,csma")
    args = parser.parse_args()

    # time = wall time of the whole process (start-up and parsing included); search = the tool's own
    # figure for the exploration. Ratios are gotiga / TChecker.
    header = "%-13s %9s %9s %8s %8s %7s" % ("model", "explored", "stored", "time[s]", "search", "MB")
    if args.tchecker:
        header += " | %9s %9s %8s %8s %7s | %6s %6s %6s %6s" % (
            "tck-vis", "tck-stor", "time[s]", "search", "MB", "time", "search", "zones", "memory")
    print(header)
    for family in args.families.split(","):
        models = glob.glob(os.path.join(args.models, family + "-*.xml"))
        models.sort(key=lambda p: int(re.search(r"-(\d+)\.xml$", p).group(1)))
        for model in models:
            name = os.path.basename(model)[:-4]
            g = run_gotiga(args.gotiga, model, args.timeout)
            if g is None:
                line = "%-13s %9s %9s %8s %8s %7s" % (name, "timeout", "", "", "", "")
            else:
                line = "%-13s %9d %9d %8.3f %8.3f %7.1f" % (name, g["explored"], g["stored"], g["seconds"],
                                                           g["search"], g["peak_kb"] / 1024)
            if args.tchecker:
                t = run_tchecker(args.tchecker, model, args.timeout)
                if t is None:
                    line += " | %9s" % ("n/a" if not os.path.exists(model[:-4] + ".tck") else "timeout")
                else:
                    line += " | %9d %9d %8.3f %8.3f %7.1f" % (t["explored"], t["stored"], t["seconds"], t["search"],
                                                             t["peak_kb"] / 1024)
                    if g is not None and t["seconds"] > 0 and t["stored"] > 0:
                        line += " | %6.2f %6.2f %6.2f %6.2f" % (
                            g["seconds"] / t["seconds"], g["search"] / max(t["search"], 1e-6),
                            g["stored"] / t["stored"], g["peak_kb"] / max(t["peak_kb"], 1))
                    if g is not None and g["verdict"] != "?" and t["verdict"] != "?":
                        if (g["verdict"] == "sat") != (t["verdict"] == "true"):
                            line += "  ANSWERS DIFFER (gotiga %s, tck %s)" % (g["verdict"], t["verdict"])
            print(line, flush=True)


if __name__ == "__main__":
    main()
