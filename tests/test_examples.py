"""The example scripts run as documented."""

import runpy
import sys
from pathlib import Path

EXAMPLES = Path(__file__).parent.parent / "examples"


def test_custom_controller_example(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", ["custom_controller.py", str(tmp_path / "out")])
    runpy.run_path(str(EXAMPLES / "custom_controller.py"), run_name="__main__")
    assert (tmp_path / "out" / "metrics.json").exists()
    assert "tip at" in capsys.readouterr().out
