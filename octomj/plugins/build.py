"""Compile the octomj MuJoCo engine plugins (``src/*.c``) against the installed mujoco wheel.

``python -m octomj.plugins.build`` builds ``_build/liboctomj_plugins.so`` if it is missing or
if the sources or the mujoco version changed (a hash is kept next to the library).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import mujoco

HERE = Path(__file__).resolve().parent
SRC = HERE / "src"
BUILD_DIR = HERE / "_build"
LIB_NAME = "liboctomj_plugins.so"
CFLAGS = ["-O2", "-shared", "-fPIC", "-std=c11", "-Wall", "-Wextra", "-Wno-unused-parameter"]
# libmujoco by its soname; found through the mujoco package installed beside octomj
# (site-packages/octomj/plugins/_build -> site-packages/mujoco) or, for a source tree, the
# one compiled against; a process that imported mujoco has it loaded already
RPATH_RELATIVE = "-Wl,-rpath,$ORIGIN/../../../mujoco"


class PluginBuildError(RuntimeError):
    """The plugin library could not be compiled; ``str()`` says why in one paragraph."""


def library_path() -> Path:
    return BUILD_DIR / LIB_NAME


def _mujoco_paths() -> tuple[Path, Path]:
    root = Path(os.path.dirname(mujoco.__file__))
    include = root / "include"
    libs = sorted(root.glob("libmujoco.so*"))
    if not (include / "mujoco" / "mujoco.h").exists() or not libs:
        raise PluginBuildError(
            f"cannot build the octomj plugins: the mujoco package at {root} has no "
            "include/mujoco/mujoco.h or libmujoco.so*; reinstall the mujoco wheel."
        )
    exact = root / f"libmujoco.so.{mujoco.__version__}"
    return include, exact if exact.exists() else libs[-1]


def _sources() -> list[Path]:
    return sorted(SRC.glob("*.c"))


def source_hash() -> str:
    h = hashlib.sha256()
    h.update(mujoco.__version__.encode())
    h.update(" ".join(CFLAGS + [RPATH_RELATIVE]).encode())
    for p in sorted(list(SRC.glob("*.c")) + list(SRC.glob("*.h"))):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def _hash_file(build_dir: Path = BUILD_DIR) -> Path:
    return build_dir / (LIB_NAME + ".sha256")


def is_up_to_date() -> bool:
    lib, hf = library_path(), _hash_file()
    return lib.exists() and hf.exists() and hf.read_text().strip() == source_hash()


def build_library(force: bool = False, out_dir: Path | None = None) -> Path:
    """Compile the plugin library when needed and return its path.

    ``out_dir`` (default: ``_build`` next to this file) is where the library and the hash of
    what it was built from go; building a wheel puts them into the wheel's copy of the
    package. An installed wheel carries an up-to-date library, so nothing is compiled."""
    build_dir = BUILD_DIR if out_dir is None else Path(out_dir)
    lib = build_dir / LIB_NAME
    if not force and out_dir is None and is_up_to_date():
        return lib
    cc = os.environ.get("CC", "gcc")
    if shutil.which(cc) is None:
        raise PluginBuildError(
            f"cannot build the octomj plugins: C compiler '{cc}' not found; install gcc "
            "(Debian: apt-get install gcc) or set CC."
        )
    include, libmujoco = _mujoco_paths()
    build_dir.mkdir(parents=True, exist_ok=True)
    digest = source_hash()
    tmp = build_dir / f".{LIB_NAME}.{os.getpid()}.tmp"
    cmd = [
        cc, *CFLAGS, f"-I{include}", f"-I{SRC}",
        *map(str, _sources()),
        "-o", str(tmp),
        str(libmujoco), RPATH_RELATIVE, f"-Wl,-rpath,{libmujoco.parent}", "-lm",
    ]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as exc:
        raise PluginBuildError(f"cannot build the octomj plugins: running {cc} failed: {exc}")
    if proc.returncode != 0:
        tmp.unlink(missing_ok=True)
        errors = [ln for ln in proc.stderr.splitlines() if "error" in ln.lower()]
        detail = " ".join((errors or proc.stderr.strip().splitlines() or ["no output"])[:5])
        raise PluginBuildError(
            f"cannot build the octomj plugins: {cc} exited with status {proc.returncode} "
            f"compiling {SRC} against mujoco {mujoco.__version__} ({include}): {detail}"
        )
    os.replace(tmp, lib)
    tmp_hash = _hash_file(build_dir).with_suffix(f".{os.getpid()}.tmp")
    tmp_hash.write_text(digest + "\n")
    os.replace(tmp_hash, _hash_file(build_dir))
    return lib


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    force = "--force" in argv
    try:
        path = build_library(force=force)
    except PluginBuildError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
