#!/usr/bin/env python3
"""Stand-in for a fix in `gotiga synth` (bench/tacos/README.md, "Known issue").

    uncontrollable_observers.py GAME.xml OUT.xml

In a safety game (`control: A[] !violated`) the controller must not be the
one who takes the observers' zero-time bookkeeping edges: otherwise it can
stop in a committed observer location forever (no time passes, every plant
edge waits for obs_turn == 0) and "win" by freezing the world. This marks
every edge of every observer template (`Obs_*`) controllable="false",
except the `obs_step?` receivers, whose controllability must stay that of
the plant step they synchronise with. The environment then performs the
bookkeeping; stalling there can only lose it the play, so the verdict is the
pointwise semantics' one.
"""
import re
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: uncontrollable_observers.py GAME.xml OUT.xml")
    text = open(sys.argv[1]).read()
    parts = text.split("<template>")
    out = [parts[0]]
    for part in parts[1:]:
        name = re.search(r"<name[^>]*>([^<]*)</name>", part)
        if name and name.group(1).startswith("Obs_"):
            def mark(m):
                edge = m.group(0)
                if "obs_step?" in edge or "controllable=" in edge:
                    return edge
                return edge.replace("<transition", '<transition controllable="false"', 1)
            part = re.sub(r"<transition\b.*?</transition>", mark, part, flags=re.S)
        out.append(part)
    with open(sys.argv[2], "w") as f:
        f.write("<template>".join(out))


if __name__ == "__main__":
    main()
