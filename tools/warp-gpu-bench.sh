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
DEVICE=${DEVICE:-cuda:0}  # DEVICE=cpu checks the script without a GPU
mkdir -p "$OUT"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$OUT/gpu.txt" || true
export DEVICE
for N in ${WORLDS:-1 64 1024 8192}; do
  # deviation against MuJoCo C only for the small batches (C replays one world)
  timeout 900 "$PY" -m octomj bench --backend warp --device "$DEVICE" --worlds "$N" \
    --steps "$STEPS" --json > "$OUT/warp_$N.json" || echo "{\"worlds\": $N, \"error\": $?}" > "$OUT/warp_$N.json"
  cat "$OUT/warp_$N.json"
done
# the vector environments (physics, batched kinematics and the host's array work per control
# step; the crawl's sucker decisions are a host loop over worlds): environment steps/s
for TASK in swim crawl; do
  for N in ${ENV_WORLDS:-64 1024}; do
    DEVICE="$DEVICE" timeout 900 "$PY" - "$TASK" "$N" > "$OUT/env_${TASK}_$N.json" <<'PYEOF' || echo "{\"task\": \"$TASK\", \"worlds\": $N, \"error\": 1}" > "$OUT/env_${TASK}_$N.json"
import contextlib, json, os, sys, time
import numpy as np
task, n = sys.argv[1], int(sys.argv[2])
with contextlib.redirect_stdout(sys.stderr):  # Warp's messages: stdout is the JSON alone
    from octomj.batched import make_vector_env
    env = make_vector_env(task, n, backend="warp", device=os.environ["DEVICE"], seed=0)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = rng.uniform(0, 1, (21, n) + env.single_action_space.shape)
    env.step(acts[0])  # compiles the kernels
    t0 = time.perf_counter()
    for a in acts[1:]:
        env.step(a)
    wall = time.perf_counter() - t0
print(json.dumps({"task": task, "worlds": n, "env_steps_per_second": 20 * n / wall,
                  "control_steps_per_second": 20 / wall}))
PYEOF
    cat "$OUT/env_${TASK}_$N.json"
  done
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
rows += ["", "| environment | worlds | environment steps/s (summed) |", "|---|---:|---:|"]
for f in sorted(out.glob("env_*.json")):
    r = json.loads(f.read_text())
    rate = "failed" if "error" in r else f"{r['env_steps_per_second']:,.0f}"
    rows.append(f"| {r['task']} | {r['worlds']} | {rate} |")
text = f"Device: {dev}\n\n" + "\n".join(rows) + "\n"
(out / "table.md").write_text(text)
print(text)
PYEOF
