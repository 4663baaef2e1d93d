"""Writing files so that a crash, a full disk or Ctrl-C never leaves half a file.

Every file ccdrake writes (results, cache entries, HTML pages, scene files, OBJ pieces) goes
through `atomic_write_bytes` / `atomic_write_text`: the data is written to a temporary file in
the SAME folder, flushed and fsync'ed, then renamed over the target with ``os.replace`` (atomic
on POSIX and Windows within one file system) and the folder entry is fsync'ed. A reader sees
the old file or the new one, never a mix; on any failure the temporary file is removed, the
previous file is left as it was, and a `ProblemError` says which file and why.

`check_writable` tells before a long computation whether a path can be written at all (its
folder exists or can be created, is a folder, and accepts a new file), so ``ccdrake plan`` can
refuse a bad ``--out`` before planning rather than lose the plan after.

`check_mesh_file` is the reading side for meshes: a file that cannot be a mesh of its type
(binary bytes in a text format, an empty file) is refused with "not a mesh" before trimesh
guesses at it (trimesh then tries text-encoding detection, whose optional module may be
missing, and reports that instead).
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from pathlib import Path

from ccdrake.errors import ProblemError

__all__ = ["atomic_write_bytes", "atomic_write_text", "check_mesh_file", "check_writable"]

#: Mesh formats that are always text (OBJ, OFF, glTF JSON); STL and PLY may be either.
TEXT_MESH_SUFFIXES = (".obj", ".off", ".gltf")


def _reason(exc: OSError) -> str:
    if exc.errno == errno.ENOSPC:
        return "no space left on the device"
    if exc.errno == errno.EFBIG:
        return "file too large for the device or the process's file size limit"
    if exc.errno == errno.EDQUOT:
        return "disk quota exceeded"
    if exc.errno in (errno.EACCES, errno.EPERM):
        return "permission denied"
    if exc.errno == errno.EROFS:
        return "read-only file system"
    if exc.errno == errno.ENOTDIR:
        return exc.strerror if "is a file" in (exc.strerror or "") else (
            "a part of the path is a file, not a folder")
    if exc.errno == errno.EISDIR:
        return "it is a folder"
    return exc.strerror or str(exc)


def _make_folder(folder: Path) -> None:
    """mkdir -p, with a clear error when a FILE sits where a folder of the path should be."""
    for parent in (folder, *folder.parents):
        if parent.exists():
            if not parent.is_dir():
                raise NotADirectoryError(
                    errno.ENOTDIR, f"{parent} is a file, not a folder", str(parent)
                )
            break
    folder.mkdir(parents=True, exist_ok=True)


def _fsync_dir(folder: Path) -> None:
    """Make the rename durable (best effort: some file systems refuse to open folders)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def atomic_write_bytes(path: str | os.PathLike, data: bytes, *, what: str = "file",
                       mkdir: bool = True) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, fsync,
    ``os.replace``). Returns the path. Raises ProblemError naming ``what``, the path and the
    reason (no space, permission, ...); the previous content of ``path`` is then untouched."""
    p = Path(path).expanduser()
    folder = p.parent
    try:
        if mkdir:
            _make_folder(folder)
        if p.is_dir():
            raise IsADirectoryError(errno.EISDIR, "Is a directory", str(p))
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{p.name}.", suffix=".tmp")
    except OSError as exc:
        raise ProblemError(f"cannot write the {what} {p}: {_reason(exc)}") from exc
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        try:  # mkstemp makes the file 0600; give it the usual permissions
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        except OSError:
            pass
        os.replace(tmp, p)
    except BaseException as exc:  # also KeyboardInterrupt: never leave the temporary file
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise ProblemError(
                f"cannot write the {what} {p}: {_reason(exc)}; "
                + ("the previous file is unchanged" if p.exists() else "nothing was written")
            ) from exc
        raise
    _fsync_dir(folder)
    return p


def atomic_write_text(path: str | os.PathLike, text: str, *, what: str = "file",
                      encoding: str = "utf-8", mkdir: bool = True) -> Path:
    """`atomic_write_bytes` of ``text`` encoded with ``encoding``."""
    return atomic_write_bytes(path, text.encode(encoding), what=what, mkdir=mkdir)


def check_writable(path: str | os.PathLike, *, what: str = "output file") -> Path:
    """Check now that ``path`` can be written later; returns it. Raises ProblemError naming the
    path and the reason: a folder in the way, a file where a folder should be, no permission,
    a read-only file system. Creates missing folders (as the later write would) and a
    temporary probe file, which it removes."""
    p = Path(path).expanduser()
    if p.is_dir():
        raise ProblemError(f"cannot write the {what} {p}: it is a folder")
    folder = p.parent
    try:
        _make_folder(folder)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=f".{p.name}.", suffix=".probe")
    except OSError as exc:
        raise ProblemError(f"cannot write the {what} {p}: {_reason(exc)}") from exc
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(probe)
    if p.exists() and not os.access(p, os.W_OK):
        raise ProblemError(f"cannot write the {what} {p}: permission denied")
    return p


def check_mesh_file(path: str | os.PathLike, what: str | None = None) -> None:
    """Raise ProblemError "<what>: not a mesh ..." when ``path`` cannot hold a mesh of its type:
    empty, or (for the text formats OBJ, OFF, glTF) binary data: a NUL byte, or more than 30 %
    of the first 64 KiB outside printable ASCII and UTF-8. Missing files are the caller's."""
    p = Path(path)
    lead = f"{what}: " if what and what != str(p) else ""
    try:
        with open(p, "rb") as fh:
            head = fh.read(65536)
    except OSError as exc:
        raise ProblemError(f"{lead}cannot read the mesh file {p} ({exc.strerror})") from exc
    if not head:
        raise ProblemError(f"{lead}{p} is not a mesh (the file is empty)")
    suffix = p.suffix.lower()
    if suffix in TEXT_MESH_SUFFIXES and _binary(head):
        raise ProblemError(f"{lead}{p} is not a mesh (binary data in a {suffix} file, which "
                           "should be text)")
    if suffix == ".stl":
        # Binary STL: 80-byte header, uint32 triangle count, 50 bytes per triangle. Anything
        # else must be ASCII STL ("solid ..."), i.e. text. (Checked here: trimesh would guess
        # at the text encoding and report a missing optional module instead.)
        size = p.stat().st_size
        count = int.from_bytes(head[80:84], "little") if len(head) >= 84 else -1
        if size != 84 + 50 * count and (not head.lstrip().lower().startswith(b"solid")
                                        or _binary(head)):
            raise ProblemError(
                f"{lead}{p} is not a mesh (neither ASCII STL, which starts with 'solid', nor "
                f"binary STL: {size} bytes, where a binary STL of its stated {max(count, 0)} "
                f"triangles has {84 + 50 * max(count, 0)})")
    if suffix == ".ply" and not head.startswith(b"ply"):
        raise ProblemError(f"{lead}{p} is not a mesh (a PLY file starts with 'ply')")


def _binary(head: bytes) -> bool:
    """A NUL byte, or more than 30 % of the bytes neither printable nor UTF-8 text."""
    text = head.decode("utf-8", errors="replace")
    odd = sum(1 for c in text if c == "\ufffd" or (ord(c) < 32 and c not in "\t\n\r\f\v"))
    return "\x00" in text or odd > 0.3 * len(text)
