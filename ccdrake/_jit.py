"""numba for ccdrake's kernels: compiled once per machine, and said so when it happens.

Every compiled kernel module imports ``njit`` from here instead of from numba. Importing this
module does two things before any kernel is decorated:

* **A cache that outlives an install.** numba's own cache sits in ``__pycache__`` beside the
  source, so every fresh clone, worktree, wheel install or venv compiles all kernels again
  (16 s of CPU on this project's 2-core VM: the first plan took 24 s instead of 1.7 s).
  `CcdrakeCacheLocator` puts the compiled code of every function defined under the ccdrake
  package in ``$CCDRAKE_NUMBA_CACHE_DIR``, default ``<ccdrake cache>/numba``
  (`ccdrake.cache.cache_root`), in a folder named by the SHA-256 of the module's source. Any
  install whose kernel sources are byte-identical reuses it; a changed source gets a new
  folder, so stale code is never loaded. numba checks its own version, the Python version and
  the CPU (name and features) per entry as always. The user's ``NUMBA_CACHE_DIR`` still wins.
* **A notice.** Compiling takes seconds, so the first time a ccdrake kernel is compiled (not
  loaded from the cache) in a process the module logs one INFO line and calls the functions
  registered with `on_compile` (the CLI prints one line on stderr).

The locator uses numba's cache-locator interface (``numba.core.caching``), which is internal:
if it changes, registration is skipped with a debug log and numba's default cache applies.
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
from collections.abc import Callable
from pathlib import Path

from numba import njit

__all__ = ["ENV_VAR", "CcdrakeCacheLocator", "cache_folder", "njit", "on_compile"]

log = logging.getLogger(__name__)

#: Environment variable naming the folder of compiled kernels.
ENV_VAR = "CCDRAKE_NUMBA_CACHE_DIR"
_PACKAGE = Path(__file__).resolve().parent
_CALLBACKS: list[Callable[[str], None]] = []
_STATE = {"announced": False}
_LOCK = threading.Lock()


def cache_folder() -> Path:
    """Root of the compiled kernels: ``$CCDRAKE_NUMBA_CACHE_DIR``, else ``<cache>/numba``."""
    env = os.environ.get(ENV_VAR, "").strip()
    if env:
        return Path(os.path.abspath(Path(env).expanduser()))
    from ccdrake.cache import cache_root

    return cache_root() / "numba"


def _ours(py_file: str) -> bool:
    try:
        Path(py_file).resolve().relative_to(_PACKAGE)
    except (ValueError, OSError):
        return False
    return True


def _register_locator():
    try:
        from numba.core import caching, config
    except ImportError:  # pragma: no cover - numba without the caching module
        return None

    class CcdrakeCacheLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
        """Cache path ``<cache_folder()>/<module>-<sha256 of its source>`` for functions of the
        ccdrake package (see the module doc); source stamp: the content hash (numba's mixin)."""

        def __init__(self, py_func, py_file):
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            with open(py_file, "rb") as fh:
                digest = hashlib.sha256(fh.read()).hexdigest()[:24]
            rel = Path(py_file).resolve().relative_to(_PACKAGE).with_suffix("")
            self._cache_path = str(cache_folder() / f"{'.'.join(rel.parts)}-{digest}")

        def get_cache_path(self):
            return self._cache_path

        @classmethod
        def from_function(cls, py_func, py_file):
            if config.CACHE_DIR or not os.path.isfile(py_file) or not _ours(py_file):
                return None  # NUMBA_CACHE_DIR, placeholders and other packages: numba's own
            try:
                self = cls(py_func, py_file)
                self.ensure_cache_path()
            except OSError as exc:  # not writable: numba's in-tree or user-wide cache instead
                log.debug("numba cache folder unusable (%s); using numba's default", exc)
                return None
            return self

    classes = caching.CacheImpl._locator_classes
    if not any(c.__name__ == "CcdrakeCacheLocator" for c in classes):
        classes.insert(0, CcdrakeCacheLocator)
    return CcdrakeCacheLocator


def _register_listener() -> None:
    try:
        from numba.core import event
    except ImportError:  # pragma: no cover
        return

    class _Notice(event.Listener):
        def on_start(self, ev) -> None:
            disp = ev.data.get("dispatcher") if isinstance(ev.data, dict) else None
            module = getattr(getattr(disp, "py_func", None), "__module__", "") or ""
            if not module.startswith("ccdrake"):
                return
            with _LOCK:
                if _STATE["announced"]:
                    return
                _STATE["announced"] = True
            msg = (f"compiling ccdrake's numba kernels (first use of these sources on this "
                   f"machine; once, then cached in {cache_folder()}); the first plan takes "
                   f"longer")
            log.info(msg)
            for cb in list(_CALLBACKS):
                try:
                    cb(msg)
                except Exception:  # a notice must never break a plan
                    log.debug("compile notice callback failed", exc_info=True)

        def on_end(self, ev) -> None:
            pass

    event.register("numba:compile", _Notice())


def on_compile(callback: Callable[[str], None]) -> Callable[[], None]:
    """Call ``callback(message)`` once, when a ccdrake kernel is first compiled in this process
    (not when it is loaded from the cache). Returns a function that unregisters it."""
    _CALLBACKS.append(callback)

    def remove() -> None:
        if callback in _CALLBACKS:
            _CALLBACKS.remove(callback)

    return remove


try:
    CcdrakeCacheLocator = _register_locator()
    _register_listener()
except Exception:  # pragma: no cover - numba internals changed: keep numba's defaults
    log.debug("could not register ccdrake's numba cache locator", exc_info=True)
    CcdrakeCacheLocator = None
