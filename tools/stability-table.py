#!/usr/bin/env python3
"""The Stability table of docs/performance.md: divergences before and after, from two
results of ``octomj bench --stability --json``.

    octomj bench --stability --episodes reach=100,fetch=100,swim=20,crawl=10 --json > after.json
    python tools/stability-table.py before.json after.json
"""

import json
import sys


def main(before_path: str, after_path: str) -> None:
    before, after = (json.load(open(p)) for p in (before_path, after_path))
    key = lambda c: (c["task"], c["action_level"], c["policy"])  # noqa: E731
    old = {key(c): c for c in before["cells"]}
    print("| environment | action level | actions | diverged before | diverged now |")
    print("|---|---|---|---|---|")
    for c in after["cells"]:
        b = old.get(key(c))
        was = f"{b['diverged']} of {b['episodes']}" if b else "-"
        print(f"| {c['task']} | {c['action_level']} | {c['policy']} | {was} | "
              f"{c['diverged']} of {c['episodes']} |")
    old_air = {(a["scenario"], a["gravity"]): a for a in before["air"]}
    print()
    print("| scenario in air | gravity | before | now |")
    print("|---|---|---|---|")
    for a in after["air"]:
        b = old_air.get((a["scenario"], a["gravity"]))
        show = lambda r: (f"diverged at {r['sim_time_s']:g} s" if r["diverged"]  # noqa: E731
                          else f"runs to {r['sim_time_s']:g} s")
        print(f"| {a['scenario']} | {'on' if a['gravity'] else 'off'} | "
              f"{show(b) if b else '-'} | {show(a)} |")


if __name__ == "__main__":
    main(*sys.argv[1:3])
