#!/usr/bin/env python3
"""TACoS's railroad crossing benchmark, written for both tools.

    bench/tacos/gen_railroad.py [--hold I] [--reopen I] OUT_DIR D1 [D2 ...]

One crossing per distance D_i (the time the train needs from the previous
crossing, or from the start, to NEAR_i). Two optional timing requirements add
windows to every crossing's specification (I an interval such as "(1,2)",
"[1,2)" or "(0,1]"; integer bounds, a positive lower bound or a strict 0):

  --hold I     the gate stays closed during I after the train enters: no
               start_open_i at a time in I after enter_i
  --reopen I   the gate starts opening again within I after the train left:
               the first start_open_i after leave_i comes at a time in I

Writes into OUT_DIR:

  plant.pbtxt, spec.pbtxt, tacos-args   the problem for TACoS's `tacos` app
                                        (tacos-args: its -c controller actions)
  platform.xml, constraints.mtl         the same problem for `gotiga synth`

The plant and the specification follow TACoS's create_crossing_problem
(test/railroad.cpp at morxa/tacos 49761dc) exactly; README.md explains the
translation of the specification (TACoS: undesired behaviour, action words)
into gotiga's constraints (desired behaviour, states after each step).
"""

import os
import re
import sys


def crossing_names(i):
    s = str(i)
    return {
        "start_close": "start_close_" + s,
        "finish_close": "finish_close_" + s,
        "start_open": "start_open_" + s,
        "finish_open": "finish_open_" + s,
        "get_near": "get_near_" + s,
        "enter": "enter_" + s,
        "leave": "leave_" + s,
        "travel": "travel_" + s,
    }


def gate_transitions(i):
    n = crossing_names(i)
    c = "c_%d" % i
    # (source, action, target, [(clock, op, constant)], [resets])
    return [
        ("OPEN", n["start_close"], "CLOSING", [], [c]),
        ("CLOSING", n["finish_close"], "CLOSED", [(c, "==", 1)], [c]),
        ("CLOSED", n["start_open"], "OPENING", [(c, ">=", 1)], [c]),
        ("OPENING", n["finish_open"], "OPEN", [(c, "==", 1)], [c]),
    ]


def train_transitions(distances):
    out = []
    for i, d in enumerate(distances, start=1):
        n = crossing_names(i)
        far = "FAR" if i == 1 else "FAR_BEHIND_%d" % (i - 1)
        out += [
            (far, n["get_near"], "NEAR_%d" % i, [("t", "==", d)], ["t"]),
            ("NEAR_%d" % i, n["enter"], "IN_%d" % i, [("t", ">=", 0), ("t", "<=", 1)], ["t"]),
            ("IN_%d" % i, n["leave"], "BEHIND_%d" % i, [("t", "==", 1)], ["t"]),
            ("BEHIND_%d" % i, n["travel"], "FAR_BEHIND_%d" % i, [("t", "==", 2)], ["t"]),
        ]
    return out


def train_locations(distances):
    locs = ["FAR"]
    for i in range(1, len(distances) + 1):
        locs += ["NEAR_%d" % i, "IN_%d" % i, "BEHIND_%d" % i, "FAR_BEHIND_%d" % i]
    return locs


# ---------------------------------------------------------------- TACoS side

PROTO_OP = {"<": "LESS", "<=": "LESS_EQUAL", "==": "EQUAL_TO", ">=": "GREATER_EQUAL", ">": "GREATER"}


def proto_automaton(locations, final, initial, clocks, transitions):
    lines = ["automata {"]
    lines += ['  locations: "%s"' % l for l in locations]
    lines += ['  final_locations: "%s"' % l for l in final]
    lines.append('  initial_location: "%s"' % initial)
    alphabet = []
    for t in transitions:
        if t[1] not in alphabet:
            alphabet.append(t[1])
    lines += ['  alphabet: "%s"' % a for a in alphabet]
    lines += ['  clocks: "%s"' % c for c in clocks]
    for src, act, dst, guards, resets in transitions:
        lines.append("  transitions {")
        lines.append('    source: "%s" target: "%s" symbol: "%s"' % (src, dst, act))
        for clock, op, k in guards:
            lines.append('    clock_constraints { clock: "%s" operand: %s comparand: %d }' % (clock, PROTO_OP[op], k))
        lines += ['    clock_resets: "%s"' % r for r in resets]
        lines.append("  }")
    lines.append("}")
    return "\n".join(lines)


def parse_interval(text):
    m = re.fullmatch(r"\s*([\[(])\s*(\d+)\s*,\s*(\d+)\s*([\])])\s*", text)
    if not m:
        sys.exit("gen_railroad.py: interval expected as [a,b], [a,b), (a,b] or (a,b), got '%s'" % text)
    lo, hi = int(m.group(2)), int(m.group(3))
    lo_strict, hi_strict = m.group(1) == "(", m.group(4) == ")"
    if lo > hi or (lo == hi and (lo_strict or hi_strict)):
        sys.exit("gen_railroad.py: empty interval '%s'" % text)
    return (lo, lo_strict, hi, hi_strict)


def proto_interval(iv):
    lo, lo_strict, hi, hi_strict = iv
    kind = lambda strict: "STRICT" if strict else "WEAK"
    return ("interval { lower { value: %d bound_type: %s } upper { value: %d bound_type: %s } }"
            % (lo, kind(lo_strict), hi, kind(hi_strict)))


def mtl_interval(iv):
    lo, lo_strict, hi, hi_strict = iv
    return "%s%d,%d%s" % ("(" if lo_strict else "[", lo, hi, ")" if hi_strict else "]")


def proto_atom(a):
    return '{ atomic { symbol: "%s" } }' % a


def proto_dual_until(front_action, back_negated_action):
    # front ~U !back  (TACoS's DualUntilFormula, unbounded interval)
    return ("dual_until { front %s back { negation { formula %s } } }"
            % (proto_atom(front_action), proto_atom(back_negated_action)))


def proto_hold(n, iv):
    # F (enter & F_I start_open): the gate starts opening at a time in I after the entry
    return ("finally { formula { conjunction { conjuncts %s conjuncts { finally { formula %s %s } } } } }"
            % (proto_atom(n["enter"]), proto_atom(n["start_open"]), proto_interval(iv)))


def proto_reopen(n, iv):
    # F (leave & !(!start_open U_I start_open)): the first start_open after the
    # train left is not at a time in I (or has not come yet)
    return ("finally { formula { conjunction { conjuncts %s conjuncts { negation { formula { until { "
            "front { negation { formula %s } } back %s %s } } } } } } }"
            % (proto_atom(n["leave"]), proto_atom(n["start_open"]), proto_atom(n["start_open"]), proto_interval(iv)))


def tacos_spec(distances, hold=None, reopen=None):
    disjuncts = []
    for i in range(1, len(distances) + 1):
        n = crossing_names(i)
        disjuncts += [
            proto_dual_until(n["enter"], n["finish_close"]),
            proto_dual_until(n["start_open"], n["leave"]),
            proto_dual_until(n["travel"], n["finish_open"]),
        ]
        if hold:
            disjuncts.append(proto_hold(n, hold))
        if reopen:
            disjuncts.append(proto_reopen(n, reopen))
    return "disjunction {\n" + "\n".join("  disjuncts { %s }" % d for d in disjuncts) + "\n}\n"


# --------------------------------------------------------------- gotiga side

def xml_escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def uppaal_template(name, locations, initial, transitions, clocks, controllable, action_ids):
    ids = {l: "%s_%s" % (name, l) for l in locations}
    out = ["\t<template>", "\t\t<name>%s</name>" % name,
           "\t\t<declaration>clock %s;</declaration>" % ", ".join(clocks)]
    for k, l in enumerate(locations):
        out.append('\t\t<location id="%s" x="%d" y="0"><name x="%d" y="-30">%s</name></location>'
                   % (ids[l], 200 * k, 200 * k - 20, l))
    out.append('\t\t<init ref="%s"/>' % ids[initial])
    for src, act, dst, guards, resets in transitions:
        attr = "" if controllable else ' controllable="false"'
        out.append("\t\t<transition%s>" % attr)
        out.append('\t\t\t<source ref="%s"/>' % ids[src])
        out.append('\t\t\t<target ref="%s"/>' % ids[dst])
        if guards:
            g = " && ".join("%s %s %d" % (c, op, k) for c, op, k in guards)
            out.append('\t\t\t<label kind="guard">%s</label>' % xml_escape(g))
        upd = ["%s = 0" % r for r in resets] + ["last_action = %s" % action_ids[act]]
        out.append('\t\t\t<label kind="assignment">%s</label>' % ", ".join(upd))
        out.append('\t\t\t<label kind="comments">%s</label>' % act)
        out.append("\t\t</transition>")
    out.append("\t</template>")
    return "\n".join(out)


def gotiga_platform(distances):
    n = len(distances)
    actions = []
    for i in range(1, n + 1):
        actions += [t[1] for t in gate_transitions(i)]
    actions += [t[1] for t in train_transitions(distances)]
    action_ids = {a: a.upper() for a in actions}
    decl = ["// TACoS railroad, distances %s (generated by bench/tacos/gen_railroad.py)." % list(distances),
            "// TACoS words are action words; last_action names the action of the last",
            "// step so that the constraints can talk about actions.",
            "const int NONE = 0;"]
    decl += ["const int %s = %d;" % (action_ids[a], k) for k, a in enumerate(actions, start=1)]
    decl.append("int[0,%d] last_action = NONE;" % len(actions))
    parts = ['<?xml version="1.0" encoding="utf-8"?>',
             "<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' "
             "'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>",
             "<nta>", "\t<declaration>%s</declaration>" % "\n".join(decl)]
    names = []
    for i in range(1, n + 1):
        name = "Gate%d" % i
        names.append(name)
        parts.append(uppaal_template(name, ["OPEN", "CLOSING", "CLOSED", "OPENING"], "OPEN",
                                     gate_transitions(i), ["c_%d" % i], True, action_ids))
    names.append("Train")
    parts.append(uppaal_template("Train", train_locations(distances), "FAR", train_transitions(distances),
                                 ["t"], False, action_ids))
    parts.append("\t<system>system %s;</system>" % ", ".join(names))
    parts.append("</nta>")
    return "\n".join(parts) + "\n"


def gotiga_constraints(distances, hold=None, reopen=None):
    n = len(distances)
    final = "{Train.FAR_BEHIND_%d}" % n
    lines = ["// TACoS railroad, distances %s (generated by bench/tacos/gen_railroad.py)." % list(distances),
             "// TACoS's specification lists the undesired behaviour; these are its negation,",
             "// checked (as TACoS does) only where the plant is in a final location:",
             "// all gate locations are final, the train's final location is FAR_BEHIND_%d." % n,
             "// `O (a & !O b)`: an `a` happened with no `b` before it (see README.md)."]
    if hold:
        lines.append("// hold_i: no start_open_i at a time in %s after enter_i (TACoS: F (enter & F%s start_open))."
                     % (mtl_interval(hold), mtl_interval(hold)))
    if reopen:
        lines.append("// reopen_i: leave_i happened, so its first start_open_i after it came at a time in %s"
                     % mtl_interval(reopen))
        lines.append("// (TACoS: F (leave & !(!start_open U%s start_open)); leave_i occurs once per word)."
                     % mtl_interval(reopen))
    for i in range(1, n + 1):
        a = {k: "{last_action == %s}" % v.upper() for k, v in crossing_names(i).items()}
        lines.append("crossing_%d: G (%s -> (O (%s & !O %s) & O (%s & !O %s) & O (%s & !O %s)))"
                     % (i, final, a["finish_close"], a["enter"], a["leave"], a["start_open"],
                        a["finish_open"], a["travel"]))
        if hold:
            early = "(%s & O%s %s)" % (a["start_open"], mtl_interval(hold), a["enter"])
            lines.append("hold_%d: G (%s -> !(%s | O %s))" % (i, final, early, early))
        if reopen:
            timely = "(%s & (!%s S%s %s))" % (a["start_open"], a["start_open"], mtl_interval(reopen), a["leave"])
            lines.append("reopen_%d: G ((%s & (%s | O %s)) -> (%s | O %s))"
                         % (i, final, a["leave"], a["leave"], timely, timely))
    return "\n".join(lines) + "\n"


def main():
    args = sys.argv[1:]
    hold = reopen = None
    while args and args[0] in ("--hold", "--reopen"):
        if len(args) < 2:
            sys.exit("gen_railroad.py: %s needs an interval" % args[0])
        if args[0] == "--hold":
            hold = parse_interval(args[1])
        else:
            reopen = parse_interval(args[1])
        args = args[2:]
    for iv in (hold, reopen):
        if iv and iv[0] == 0 and not iv[1]:
            sys.exit("gen_railroad.py: the window must exclude 0 (a positive or strict lower bound)")
    if len(args) < 2:
        sys.exit("usage: gen_railroad.py [--hold I] [--reopen I] OUT_DIR D1 [D2 ...]   (distances: positive integers)")
    out = args[0]
    try:
        distances = [int(d) for d in args[1:]]
    except ValueError:
        sys.exit("gen_railroad.py: distances must be integers, got %s" % args[1:])
    if any(d < 0 for d in distances):
        sys.exit("gen_railroad.py: distances must be non-negative")
    os.makedirs(out, exist_ok=True)
    n = len(distances)
    automata = [proto_automaton(["OPEN", "CLOSING", "CLOSED", "OPENING"], ["OPEN", "CLOSING", "CLOSED", "OPENING"],
                                "OPEN", ["c_%d" % i], gate_transitions(i)) for i in range(1, n + 1)]
    automata.append(proto_automaton(train_locations(distances), ["FAR_BEHIND_%d" % n], "FAR", ["t"],
                                    train_transitions(distances)))
    files = {
        "plant.pbtxt": "\n\n".join(automata) + "\n",
        "spec.pbtxt": tacos_spec(distances, hold, reopen),
        "tacos-args": " ".join("-c %s" % t[1] for i in range(1, n + 1) for t in gate_transitions(i)) + "\n",
        "platform.xml": gotiga_platform(distances),
        "constraints.mtl": gotiga_constraints(distances, hold, reopen),
    }
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
