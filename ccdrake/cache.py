"""Where ccdrake keeps results that are slow to recompute, and how entries are trusted.

The root is ``$CCDRAKE_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/ccdrake`` when that is set,
else ``~/.cache/ccdrake``. Entries are content-addressed by their callers, so deleting the folder
is always safe: it only costs recomputation. Three kinds live here: CoACD decompositions
(``decompositions/``), the Franka meshes converted to OBJ (``panda_meshes/``) and MoveIt inline
meshes (``moveit_meshes/``).

Any cached file can be cut short by a crash or a full disk, or edited by hand, and a wrong mesh
silently changes the geometry (a truncated hand mesh once made a state 2.6 mm deep in an
obstacle read free). So an entry is trusted only when verified:

* `write_entry` writes the data atomically (`ccdrake.io`), THEN a stamp beside it
  (``<file>.sha256``: the SHA-256 and the size of the data), also atomically. A file without a
  matching stamp was never completely written (or was changed since).
* `read_entry` / `entry_is_valid` check the stamp against the data; a missing or wrong stamp
  logs a warning naming the file and the entry is rebuilt by its caller.
* `entry_lock` serialises builders of one entry across processes (``flock`` on
  ``<file>.lock``): when two processes need the same entry, one builds it and the other waits
  and then reads it, instead of both building and racing on the rename.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
from collections.abc import Iterator
from pathlib import Path, PurePosixPath

from ccdrake.errors import ProblemError
from ccdrake.io import atomic_write_bytes

log = logging.getLogger(__name__)

STAMP_SUFFIX = ".sha256"
LOCK_SUFFIX = ".lock"

ENV_VAR = "CCDRAKE_CACHE_DIR"


def cache_root() -> Path:
    """The cache root folder (not created), always an absolute path (a relative
    ``$CCDRAKE_CACHE_DIR`` is read against the current folder)."""
    env = os.environ.get(ENV_VAR, "").strip()
    if env:  # a relative value is taken against the current folder, once, here
        return Path(os.path.abspath(Path(env).expanduser()))
    xdg = os.environ.get("XDG_CACHE_HOME", "").strip()
    if xdg:
        return Path(os.path.abspath(Path(xdg).expanduser())) / "ccdrake"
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


def _stamp_path(path: Path) -> Path:
    return path.with_name(path.name + STAMP_SUFFIX)


def _stamp_text(data: bytes) -> str:
    return f"{hashlib.sha256(data).hexdigest()} {len(data)}\n"


def read_entry(path: str | os.PathLike) -> bytes | None:
    """The content of a cache entry if its stamp matches, else None (missing, no stamp,
    truncated or changed: a warning names the file, so the caller rebuilds it)."""
    p = Path(path)
    if not p.is_file():
        return None
    stamp = _stamp_path(p)
    try:
        data = p.read_bytes()
        expected = stamp.read_text(encoding="ascii") if stamp.is_file() else None
    except (OSError, UnicodeDecodeError) as exc:
        log.warning("cache file %s cannot be read (%s); rebuilding it", p, exc)
        return None
    if expected is None:
        log.warning("cache file %s has no stamp %s (cut short, or written by an older ccdrake); "
                    "rebuilding it", p, stamp.name)
        return None
    if _stamp_text(data) != expected:
        parts = expected.split()
        size = parts[1] if len(parts) == 2 else "?"
        log.warning("cache file %s is corrupt (%d bytes, its stamp says %s, or a different "
                    "content hash); rebuilding it", p, len(data), size)
        return None
    return data


def entry_is_valid(path: str | os.PathLike) -> bool:
    """Whether a cache entry exists and matches its stamp (see `read_entry`)."""
    return read_entry(path) is not None


def write_entry(path: str | os.PathLike, data: bytes) -> Path:
    """Write a cache entry: the data atomically, then its stamp. Raises ProblemError (from
    `ccdrake.io.atomic_write_bytes`) naming the file when it cannot be written."""
    p = Path(path)
    with contextlib.suppress(OSError):  # a stale stamp must never vouch for new data
        _stamp_path(p).unlink()
    atomic_write_bytes(p, data, what="cache file")
    atomic_write_bytes(_stamp_path(p), _stamp_text(data).encode("ascii"), what="cache stamp")
    return p


@contextlib.contextmanager
def entry_lock(path: str | os.PathLike) -> Iterator[None]:
    """Hold an exclusive inter-process lock on one cache entry while checking or building it.

    ``flock`` on ``<file>.lock`` (POSIX). Where locking is unavailable (no ``fcntl``, or a file
    system that refuses it) the block runs unlocked: entries are still written atomically and
    verified, a race only costs a second build.
    """
    lock = Path(path).with_name(Path(path).name + LOCK_SUFFIX)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - Windows
        yield
        return
    try:
        fh = open(lock, "a+b")  # noqa: SIM115 - held for the whole block
    except OSError as exc:
        log.debug("cannot open the lock file %s (%s); building without a lock", lock, exc)
        yield
        return
    try:
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        except OSError as exc:
            log.debug("cannot lock %s (%s); building without a lock", lock, exc)
        yield
    finally:
        with contextlib.suppress(OSError):
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)
        fh.close()


def in_cache(path: str | os.PathLike) -> bool:
    """Whether ``path`` lies inside the cache root (for messages about bad cached files)."""
    try:
        Path(path).resolve().relative_to(cache_root().resolve())
    except (ValueError, OSError):
        return False
    return True
