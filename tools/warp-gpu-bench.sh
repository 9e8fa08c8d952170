#!/usr/bin/env bash
# The GPU table of docs/performance.md ("Batched on MuJoCo Warp"): the full default model,
# 1, 64, 1024 and 8192 worlds on one CUDA GPU, aggregate physics steps/s and device memory.
# Run from the repository root on a machine with a GPU, after `make setup`:
#   bash tools/warp-gpu-bench.sh [OUT_DIR]
# Writes OUT_DIR/warp_<N>.json (one `octomj bench --backend warp --json` each) and
# OUT_DIR/table.md. The first run compiles Warp's CUDA kernels (minutes; cached after).
set -euo pipefail
OUT=${1:-runs/warp-gpu}
PY=${PY:-.venv/bin/python}
STEPS=${STEPS:-100}
mkdir -p "$OUT"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$OUT/gpu.txt" || true
for N in ${WORLDS:-1 64 1024 8192}; do
  # deviation against MuJoCo C only for the small batches (C replays one world)
  timeout 900 "$PY" -m octomj bench --backend warp --device cuda:0 --worlds "$N" \
    --steps "$STEPS" --json > "$OUT/warp_$N.json" || echo "{\"worlds\": $N, \"error\": $?}" > "$OUT/warp_$N.json"
  cat "$OUT/warp_$N.json"
done
"$PY" - "$OUT" <<'PYEOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
rows = ["| worlds | steps/s (aggregate) | realtime factor (aggregate) | memory (MiB) | max deviation vs C |",
        "|---:|---:|---:|---:|---:|"]
dev = ""
for f in sorted(out.glob("warp_*.json"), key=lambda p: int(p.stem.split("_")[1])):
    r = json.loads(f.read_text())
    if "error" in r:
        rows.append(f"| {r['worlds']} | failed ({r['error']}) | | | |"); continue
    dev = r["device"]
    mem = f"{r['memory_bytes'] / 2**20:.0f}" if r.get("memory_bytes") else "n/a"
    d = r.get("max_state_deviation_vs_cpu")
    dstr = f"{d:.1e}" if d is not None else "n/a"
    rows.append(f"| {r['worlds']} | {r['steps_per_second']:,.0f} | "
                f"{r['realtime_factor_aggregate']:,.1f} | {mem} | {dstr} |")
text = f"Device: {dev}\n\n" + "\n".join(rows) + "\n"
(out / "table.md").write_text(text)
print(text)
PYEOF
