"""Smoke tests of the examples (they are documentation, so they must keep running)."""

import runpy
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run(name, argv, monkeypatch):
    monkeypatch.setattr(sys, "argv", [name, *(argv or [])])
    mod = runpy.run_path(str(EXAMPLES / name), run_name="not_main")
    return mod["main"](argv) if argv is not None else mod["main"]()


def test_quickstart(tmp_path, monkeypatch, capsys):
    assert run("quickstart.py", ["--seed", "1", "--out", str(tmp_path)], monkeypatch) == 0
    out = capsys.readouterr().out
    assert "solved" in out and "independent check: VALID" in out
    # Leaf sets are numbered from 1, as everywhere else; other stages show their kind.
    assert "leaf set 1 " in out and "leaf set 0" not in out and "leaf set None" not in out
    assert (tmp_path / "result.json").exists() and (tmp_path / "playback.html").stat().st_size > 100_000


def test_failure_handling(monkeypatch, capsys):
    assert run("failure_handling.py", None, monkeypatch) == 0
    out = capsys.readouterr().out
    assert "SettingsError: " in out and "unknown planner setting 'waypoint'" in out
    assert "ProblemError:" in out
    assert "status: invalid_start" in out
