"""Every documented snippet runs as written: the Python blocks of the README and docs/ each in
a fresh interpreter (in a scratch folder holding a copy of ``assets/``), and every command the
README's command-line block names answers ``--help``."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from octomj.cli import main

ROOT = Path(__file__).resolve().parent.parent
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _blocks(path: Path, lang: str) -> list[str]:
    """The fenced blocks of ``lang`` ("" for a bare fence) in a Markdown file."""
    out, current, inside = [], [], None
    for line in path.read_text().splitlines():
        if line.startswith("```"):
            if inside is None:
                inside, current = line[3:].strip(), []
            else:
                if inside == lang:
                    out.append("\n".join(current) + "\n")
                inside = None
        elif inside is not None:
            current.append(line)
    return out


SNIPPETS = [(p, i, code) for p in DOCS for i, code in enumerate(_blocks(p, "python"))]


def test_the_docs_have_snippets():
    assert len(SNIPPETS) >= 5


@pytest.mark.parametrize("path, index, code", SNIPPETS,
                         ids=[f"{p.name}-{i}" for p, i, _ in SNIPPETS])
def test_snippet_runs(tmp_path, path, index, code):
    shutil.copytree(ROOT / "assets", tmp_path / "assets")
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{path.name} block {index}:\n{done.stderr[-2000:]}"


def _readme_commands() -> list[str]:
    block = next(b for b in _blocks(ROOT / "README.md", "") if b.startswith("octomj run"))
    names = set()
    for line in block.splitlines():
        words = line.split()
        if len(words) > 1 and words[0] == "octomj" and not words[1].startswith("-"):
            names.update(w for w in words[1].split("|") if not w.startswith("-"))
    return sorted(names)


@pytest.mark.parametrize("command", _readme_commands())
def test_readme_command_exists(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    assert command in capsys.readouterr().out
