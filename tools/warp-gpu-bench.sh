#!/usr/bin/env bash
# The GPU table of docs/performance.md ("Batched on MuJoCo Warp"), one part per call so that
# each fits a 10-minute command. Run from the repository root:
#
#   bash tools/warp-gpu-bench.sh OUT setup WHEELS   # install mujoco, mujoco-warp, warp-lang
#                                                   # from WHEELS/*.whl (a wheel split with
#                                                   # `split -b 60M` as NAME.whl.part-aa, ...
#                                                   # is joined first) into .gpu-site/
#   bash tools/warp-gpu-bench.sh OUT model N [newton|cg [ITERATIONS]]  # the full model, N worlds
#   bash tools/warp-gpu-bench.sh OUT env TASK N     # a vector environment (needs dm-control
#                                                   # and gymnasium as well)
#   bash tools/warp-gpu-bench.sh OUT train TASK N   # octomj train TASK --backend warp --envs N
#                                                   # (PPO, STEPS steps, default 1M; needs
#                                                   # torch and stable-baselines3 as well)
#   bash tools/warp-gpu-bench.sh OUT table          # OUT/table.md from the parts' JSON
#
# Each part writes OUT/<part>.json (an {"error": ...} object if it failed or ran past LIMIT
# seconds, default 540). Warp's kernel cache lives in .warp-cache/ (ignored by git), so a
# later call on the same machine skips the compilation. DEVICE=cpu rehearses without a GPU.
set -euo pipefail
OUT=${1:?usage: warp-gpu-bench.sh OUT PART [ARGS] (see the header)}
PART=${2:?usage: warp-gpu-bench.sh OUT PART [ARGS] (see the header)}
shift 2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
if [ -z "${PY:-}" ]; then
  if [ -x "$ROOT/.venv/bin/python" ]; then PY="$ROOT/.venv/bin/python"; else PY=python3; fi
fi
LIMIT=${LIMIT:-540}
export WARP_CACHE_PATH=${WARP_CACHE_PATH:-$ROOT/.warp-cache}
export PYTHONPATH="$ROOT/.gpu-site:$ROOT${PYTHONPATH:+:$PYTHONPATH}"
mkdir -p "$OUT" "$WARP_CACHE_PATH"

run() {  # NAME, then the helper's arguments: OUT/NAME.json, or an error object
  local name=$1; shift
  if timeout "$LIMIT" "$PY" "$ROOT/tools/warp_gpu_bench.py" "$@" > "$OUT/$name.json"; then
    cat "$OUT/$name.json"
  else
    local rc=$?
    echo "{\"error\": \"exit $rc (124: past $LIMIT s)\", \"part\": \"$name\"}" | tee "$OUT/$name.json"
  fi
}

case "$PART" in
  setup)
    WHEELS=${1:?setup needs the folder of wheels}
    for first in "$WHEELS"/*.whl.part-aa; do
      [ -e "$first" ] || continue
      whl=${first%.part-aa}
      cat "$whl".part-* > "$whl"
    done
    "$PY" -m pip install --no-index --no-deps --target "$ROOT/.gpu-site" "$WHEELS"/*.whl
    (cd "$ROOT" && "$PY" -c "import octomj.plugins.build as b; b.build_library()") \
      || echo "octomj: plugin library not built (the model bench does not need it)"
    command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,memory.total,driver_version \
      --format=csv,noheader | tee "$OUT/gpu.txt" || true
    ;;
  model)
    N=${1:?model needs N}; SOLVER=${2:-newton}; ITER=${3:-}
    run "model_$(printf %05d "$N")_${SOLVER}${ITER:+_$ITER}" model "$N" --solver "$SOLVER" \
      ${ITER:+--iterations "$ITER"} --steps "${STEPS:-100}" --device "${DEVICE:-cuda:0}"
    ;;
  env)
    TASK=${1:?env needs TASK}; N=${2:?env needs N}
    run "env_${TASK}_$(printf %05d "$N")" env "$TASK" "$N" --steps "${STEPS:-20}" \
      --device "${DEVICE:-cuda:0}"
    ;;
  train)
    TASK=${1:?train needs TASK}; N=${2:?train needs N}
    run "train_${TASK}_$(printf %05d "$N")" train "$TASK" "$N" --steps "${STEPS:-1000000}" \
      --out "$OUT/train_${TASK}_$N" --device "${DEVICE:-cuda:0}"
    ;;
  table)
    "$PY" "$ROOT/tools/warp_gpu_bench.py" table "$OUT"
    ;;
  *)
    echo "warp-gpu-bench.sh: unknown part '$PART' (setup, model, env, train, table)" >&2
    exit 2
    ;;
esac
