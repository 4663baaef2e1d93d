import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
# Compiled numba kernels (ccdrake._jit) are kept beside the tests, not in ~/.cache, and across
# sessions, so a test run does not recompile them. Set here, at import: kernels are decorated
# (and their cache located) when the test modules are collected.
os.environ.setdefault("CCDRAKE_NUMBA_CACHE_DIR", str(Path(__file__).parent / "__pycache__" / "numba"))


@pytest.fixture(scope="session", autouse=True)
def _session_cache_dir(tmp_path_factory):
    """No test writes to the user's ~/.cache: the whole session uses a private cache folder
    (tests that need their own set CCDRAKE_CACHE_DIR themselves, with monkeypatch)."""
    old = os.environ.get("CCDRAKE_CACHE_DIR")
    if old is None:
        os.environ["CCDRAKE_CACHE_DIR"] = str(tmp_path_factory.mktemp("ccdrake-cache"))
    yield
    if old is None:
        os.environ.pop("CCDRAKE_CACHE_DIR", None)


@pytest.fixture(scope="session", autouse=True)
def _compiled_kernels(_session_cache_dir):
    """On a cold kernel cache (a fresh clone's first test run), compile the numba kernels once
    before any test runs (one tool-extraction plan uses them all, about 16 s of CPU), so that no
    test with a time budget pays for the compilation. A no-op once they are cached."""
    import hashlib

    import ccdrake

    folder = Path(os.environ["CCDRAKE_NUMBA_CACHE_DIR"])
    package = Path(ccdrake.__file__).parent
    missing = []
    for src in package.rglob("*.py"):  # a kernel module's folder is named by its source hash
        text = src.read_bytes()
        if b"@njit" not in text:
            continue
        name = ".".join(src.relative_to(package).with_suffix("").parts)
        if not any((folder / f"{name}-{hashlib.sha256(text).hexdigest()[:24]}").glob("*.nbi")):
            missing.append(name)
    if not missing:
        return
    # The Panda (3-D pieces, Frank-Wolfe, validation) and the planar car (in-plane depths).
    ccdrake.plan(ccdrake.load_scene("tool-extraction", seed=0))
    ccdrake.plan(ccdrake.load_scene("car_gap"))
