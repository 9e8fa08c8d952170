#!/usr/bin/env bash
# The wheel as a user gets it: build it, install it (not editable) into a fresh virtual
# environment, make its package folder read-only and hide the C compiler, run a short
# scenario from an unrelated folder, then load the model it wrote in a fresh interpreter
# that only calls mujoco.mj_loadPluginLibrary on the path `octomj plugins` prints.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT

echo "octomj: building the wheel"
"$PYTHON" -m pip wheel --quiet --no-deps --wheel-dir "$work/dist" . \
  2> >(grep -v "^WARNING: Location" >&2)
wheel=$(ls "$work"/dist/octomj-*.whl)
"$PYTHON" - "$wheel" <<'PY'
import sys, zipfile
names = set(zipfile.ZipFile(sys.argv[1]).namelist())
for need in ("octomj/plugins/_build/liboctomj_plugins.so", "octomj/scenarios/files/swim.toml"):
    if need not in names:
        sys.exit(f"octomj: the wheel lacks {need}")
PY

echo "octomj: installing it into a fresh virtual environment"
"$PYTHON" -m venv "$work/venv"
quiet_pip() {  # pip, without the warnings about unused package-index folders
  "$@" 2> >(grep -v "^WARNING: Location" >&2)
}
quiet_pip "$work/venv/bin/python" -m pip install --quiet --upgrade pip
quiet_pip "$work/venv/bin/python" -m pip install --quiet "$wheel"
site=$("$work/venv/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
chmod -R a-w "$site/octomj"

echo "octomj: running a scenario from another folder, no compiler, read-only package"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
CC=/nonexistent/cc "$work/venv/bin/octomj" run reach --duration 0.05 --no-video --out run
lib=$("$work/venv/bin/octomj" plugins)
case "$lib" in "$site"/*) ;; *) echo "octomj: plugin library $lib is not the installed one" >&2; exit 1;; esac
"$work/venv/bin/python" -c "
import mujoco
mujoco.mj_loadPluginLibrary('$lib')
m = mujoco.MjModel.from_xml_path('run/model.xml')
d = mujoco.MjData(m)
mujoco.mj_step(m, d)
print('octomj: model.xml loaded in a bare MuJoCo host:', m.nplugin, 'plugins,', m.nv, 'dofs')
"
echo "octomj: install check passed"
