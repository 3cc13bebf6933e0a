#pragma once
// A synthesis problem whose program can never finish with its platform: a
// drive of 5 to 6 time units on a platform whose battery stops time at 4.
// The drive can start (line 19) but never end (`end(goto(m1, m2))`, line 20
// column 5).

namespace gotiga::testing {

inline const char* drive_program = R"(symbol domain Location = { m1, m2 }

bool fluent RAt(Location l) {
initially:
    (m1) = true;
}

action goto(Location s, Location g) {
duration: [5, 6]
precondition:
    RAt(s)
start_effect:
    forall (Location l) RAt(l) = false;
effect:
    RAt(g) = true;
}

procedure main() {
    start(goto(m1, m2));
    end(goto(m1, m2));
}
)";

inline const char* battery = R"(<?xml version="1.0" encoding="utf-8"?>
<nta>
<declaration>bool Hot = false;</declaration>
<template><name>Battery</name><declaration>clock b;</declaration>
<location id="a"><name>full</name><label kind="invariant">b &lt;= 4</label></location>
<init ref="a"/>
</template>
<system>system Battery;</system>
</nta>
)";

}  // namespace gotiga::testing
