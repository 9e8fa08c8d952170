"""Write one ``octomj bench --json`` result into docs/performance.md as its bench table.

    .venv/bin/octomj bench --json > bench.json
    .venv/bin/python tools/bench-docs.py bench.json

The table (octomj.bench.table.markdown_table: every figure with the machine it came from)
replaces what lies between the ``<!-- bench-table:begin -->`` and ``<!-- bench-table:end -->``
markers, so the figures in the docs are the bench's own.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from octomj.bench.table import markdown_table

BEGIN, END = "<!-- bench-table:begin -->", "<!-- bench-table:end -->"


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    result = json.loads(Path(argv[0]).read_text())
    doc = Path(__file__).resolve().parent.parent / "docs" / "performance.md"
    text = doc.read_text()
    if BEGIN not in text or END not in text:
        print(f"{doc}: no {BEGIN} ... {END} markers", file=sys.stderr)
        return 1
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    doc.write_text(f"{head}{BEGIN}\n{markdown_table(result)}{END}{tail}")
    print(f"wrote the bench table into {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
