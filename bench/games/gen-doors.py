#!/usr/bin/env python3
"""A scaled timed game of our own: a robot walks through N doors in a row.

Each door is an environment process that opens and closes on its own timing
(closed for at most 4 time units, open for 2 to 3); the robot needs at least
1 time unit between doors and may pass door k only while it is open (the
environment wins ties: a door closing at the instant the robot passes stops
it). Queries: reach the end (won), and the same within a deadline too short
for the worst case (lost).

  bench/games/gen-doors.py N OUT.xml   (writes OUT.xml and OUT.q)
"""
import sys


def model(n: int) -> str:
    doors = []
    for i in range(n):
        doors.append(f"""
<template><name>Door{i}</name><declaration>clock x;</declaration>
<location id="d{i}c"><name>Closed</name><label kind="invariant">x&lt;=4</label></location>
<location id="d{i}o"><name>Open</name><label kind="invariant">x&lt;=3</label></location>
<init ref="d{i}c"/>
<transition controllable="false"><source ref="d{i}c"/><target ref="d{i}o"/>
<label kind="guard">x&gt;=1</label><label kind="assignment">x=0, open[{i}]=true</label></transition>
<transition controllable="false"><source ref="d{i}o"/><target ref="d{i}c"/>
<label kind="guard">x&gt;=2</label><label kind="assignment">x=0, open[{i}]=false</label></transition>
</template>""")
    robot_locations = "".join(f'<location id="r{k}"><name>At{k}</name></location>' for k in range(n))
    robot_edges = "".join(
        f"""<transition><source ref="r{k}"/><target ref="{'r' + str(k + 1) if k + 1 < n else 'rdone'}"/>
<label kind="guard">open[{k}] &amp;&amp; y&gt;=1</label><label kind="assignment">y=0</label></transition>"""
        for k in range(n))
    robot = f"""
<template><name>Robot</name><declaration>clock y;</declaration>
{robot_locations}<location id="rdone"><name>Done</name></location>
<init ref="r0"/>
{robot_edges}
</template>"""
    system = "system Robot, " + ", ".join(f"Door{i}" for i in range(n)) + ";"
    return f"""<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_1.dtd'>
<nta><declaration>bool open[{n}];
clock total;</declaration>{''.join(doors)}{robot}
<system>{system}</system></nta>
"""


def queries(n: int) -> str:
    return f"""/*
The robot gets through every door.
Property is satisfied.
*/
control: A<> Robot.Done

/*
Within {n} time units it cannot (a door may stay closed for 4).
Property is NOT satisfied.
*/
control: A<> Robot.Done && total <= {n}
"""


if __name__ == "__main__":
    n, out = int(sys.argv[1]), sys.argv[2]
    with open(out, "w") as f:
        f.write(model(n))
    with open(out[:-4] + ".q" if out.endswith(".xml") else out + ".q", "w") as f:
        f.write(queries(n))
