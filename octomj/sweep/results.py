"""What a sweep records: the statuses of its runs, its metric columns and its table
(results.csv and results.json)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from ..io import atomic_write_text, csv_cell as cell, json_safe
from ..outputs import (STATUS_DIVERGED, STATUS_FAILED, STATUS_INTERRUPTED,  # noqa: F401
                       STATUS_OK, STATUS_RUNNING)
from ..tasks import headline_metric

#: the statuses of a finished run (not run again on resume, failed ones unless asked)
DONE = (STATUS_OK, STATUS_DIVERGED, STATUS_FAILED)

#: metrics that depend on the machine, not on the physics
WALL_TIME_KEYS = ("wall_time_s", "realtime_factor", "video_wall_time_s", "hooks_wall_time_s",
                  "plots_wall_time_s")


def default_metric(kind: str) -> str:
    """The metric a sweep plots when none is chosen: the task's headline metric."""
    return headline_metric(kind)


def metric_columns(rows: list[dict]) -> list[str]:
    """Every metric name of the rows, in the order they first appear."""
    metric_keys: list[str] = []
    for row in rows:
        for k in row.get("metrics") or {}:
            if k not in metric_keys:
                metric_keys.append(k)
    return metric_keys


def write_results(out: Path, rows: list[dict], keys: list[str]) -> Path:
    """results.csv (run, the grid keys, status, error, every metric) and results.json."""
    metric_keys = metric_columns(rows)
    header = ["run", *keys, "status", "error", *metric_keys]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in sorted(rows, key=lambda r: r["index"]):
        m = row.get("metrics") or {}
        w.writerow([row["run"], *(cell(row["overrides"].get(k)) for k in keys),
                    row["status"], cell(row.get("error")),
                    *(cell(m.get(k)) for k in metric_keys)])
    atomic_write_text(out / "results.csv", buf.getvalue())
    doc = [{k: row[k] for k in ("run", "index", "overrides", "status", "error", "metrics")}
           for row in sorted(rows, key=lambda r: r["index"])]
    # indent 1, not write_json's 2: the table keeps the layout it always had
    atomic_write_text(out / "results.json",
                      json.dumps(json_safe(doc), indent=1, allow_nan=False) + "\n")
    return out / "results.csv"


__all__ = ["STATUS_OK", "STATUS_DIVERGED", "STATUS_FAILED", "STATUS_RUNNING",
           "STATUS_INTERRUPTED", "DONE", "WALL_TIME_KEYS", "default_metric", "cell",
           "metric_columns", "write_results"]
