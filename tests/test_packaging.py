"""The package as users install it: a wheel carries models/ (robot description, example scenes)."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(out), str(ROOT)], check=True, capture_output=True)
    return next(out.glob("ccdrake-*.whl"))


def test_wheel_contains_models(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "ccdrake/models/panda.urdf" in names
    assert "ccdrake/models/scenes/franka_slot.yaml" in names
    assert "ccdrake/models/scenes/wedge.obj" in names


def test_plan_from_the_wheel_in_a_fresh_venv(wheel, tmp_path):
    """A fresh venv (dependencies from this interpreter's site-packages) with only the wheel
    installed plans a shipped example from a folder that holds no source tree."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    py = venv / "bin" / "python"
    # --system-site-packages reaches the base interpreter only; when the tests run in a venv
    # the dependencies live in its site-packages, so the new venv is pointed at them too (a
    # plain path: their .pth files, the editable ccdrake among them, are not processed).
    where = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    new_site = subprocess.run([str(py), "-c", where], check=True, capture_output=True,
                              text=True).stdout.strip()
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (Path(new_site) / "_deps_of_the_test_env.pth").write_text("\n".join(sorted(ours)) + "\n")
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--force-reinstall",
                    str(wheel)], check=True, capture_output=True)
    code = (
        "import ccdrake, pathlib; "
        "assert 'site-packages' in ccdrake.__file__ and 'venv' in ccdrake.__file__, ccdrake.__file__; "
        "r = ccdrake.plan(ccdrake.load_scene('car_gap')); "
        "print(r.status.value, r.success)"
    )
    env = {"CCDRAKE_CACHE_DIR": str(tmp_path / "cache"), "PATH": "/usr/bin:/bin",
           "HOME": str(tmp_path)}
    if os.environ.get("CCDRAKE_NUMBA_CACHE_DIR"):  # the same kernel sources: no recompilation
        env["CCDRAKE_NUMBA_CACHE_DIR"] = os.environ["CCDRAKE_NUMBA_CACHE_DIR"]
    out = subprocess.run([str(py), "-c", code], cwd=tmp_path, env=env, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[-2:] == ["solved", "True"]
