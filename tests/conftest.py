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
