"""Where ccdrake keeps results that are slow to recompute (convex decompositions).

The root is ``$CCDRAKE_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/ccdrake`` when that is set,
else ``~/.cache/ccdrake``. Entries are content-addressed by their callers, so deleting the folder
is always safe: it only costs recomputation.
"""

from __future__ import annotations

import os
from pathlib import Path, PurePosixPath

from ccdrake.errors import ProblemError

ENV_VAR = "CCDRAKE_CACHE_DIR"


def cache_root() -> Path:
    """The cache root folder (not created)."""
    env = os.environ.get(ENV_VAR, "").strip()
    if env:
        return Path(env).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME", "").strip()
    if xdg:
        return Path(xdg).expanduser() / "ccdrake"
    return Path.home() / ".cache" / "ccdrake"


def cache_dir(sub: str = "") -> Path:
    """The cache folder ``<root>/<sub>``, created if missing.

    ``sub`` is a relative path of plain names (e.g. ``"decompositions"``); an absolute path or a
    ``..`` component raises ProblemError, so a caller cannot escape the cache root.
    """
    root = cache_root()
    if sub:
        parts = PurePosixPath(sub.replace("\\", "/")).parts
        if PurePosixPath(sub).is_absolute() or ".." in parts or Path(sub).is_absolute():
            raise ProblemError(
                f"cache sub-folder must be a relative path without '..'; got {sub!r}"
            )
        root = root.joinpath(*parts)
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ProblemError(
            f"cannot create the cache folder {root} ({exc.strerror}); set {ENV_VAR} to a "
            f"writable folder"
        ) from exc
    return root
