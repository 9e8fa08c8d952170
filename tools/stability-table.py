#!/usr/bin/env python3
"""The Stability table of docs/performance.md: divergences before and after, from two
results of ``octomj bench --stability --json``.

    octomj bench --stability --episodes reach=100,fetch=100,swim=20,crawl=10 --json > after.json
    python tools/stability-table.py before.json after.json
"""

import json
import sys

from octomj.bench.stability import format_stability

if __name__ == "__main__":
    before, after = (json.load(open(p)) for p in sys.argv[1:3])
    print(format_stability(after, before))
