"""Output files: checked before any work starts, written whole or not at all (temp file + rename, or a whole line)."""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

_PSEUDO = (Path("/proc"), Path("/sys"), Path("/dev"))


class OutputPathError(ValueError):
    """An output path that cannot be written: names the path and why."""

    def __init__(self, path: str | Path, why: str, what: str = "output") -> None:
        self.path, self.why = str(path), why
        super().__init__(f"{what} {path}: {why}")


def state_dir() -> Path:
    """The per-user folder bt_pour keeps its state in (audit logs, the calibrated camera): $XDG_STATE_HOME/bt_pour,
    default ~/.local/state/bt_pour. Nothing is written where a command happens to run unless a flag says so."""
    state = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(state) / "bt_pour"


def audit_dir() -> Path:
    """The per-user folder runs write their audit logs to: $BT_POUR_AUDIT_DIR, else $XDG_STATE_HOME/bt_pour/audit
    (default ~/.local/state/bt_pour/audit)."""
    explicit = os.environ.get("BT_POUR_AUDIT_DIR")
    if explicit:
        return Path(explicit)
    return state_dir() / "audit"


def check_output_path(path: str | Path, what: str = "output") -> Path:
    """The path resolved, if a regular file can be written there; OutputPathError otherwise (nothing written)."""
    p = Path(path).expanduser()
    resolved = p.resolve()
    if any(resolved == d or d in resolved.parents for d in _PSEUDO):
        raise OutputPathError(
            path,
            f"is under {next(d for d in _PSEUDO if d == resolved or d in resolved.parents)}, not a place for files",
            what,
        )
    if resolved.is_dir():
        raise OutputPathError(path, "is a directory; give a file name", what)
    parent = resolved.parent
    for anc in [parent, *parent.parents]:
        if anc.exists():
            if not anc.is_dir():
                raise OutputPathError(path, f"{anc} is a file, not a directory", what)
            if not os.access(anc, os.W_OK | os.X_OK):
                raise OutputPathError(path, f"{anc} is not writable", what)
            break
    return resolved


def _umask() -> int:
    """The process's umask (read by setting it and putting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_bytes_atomic(path: str | Path, data: bytes) -> Path:
    """Write a whole file: to a temporary file beside it, fsynced, then renamed over the target."""
    target = check_output_path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # mkstemp makes it 0600; an output file gets the mode open() would give
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def write_text_atomic(path: str | Path, text: str) -> Path:
    """Write a whole UTF-8 text file atomically."""
    return write_bytes_atomic(path, text.encode("utf-8"))


REPORT_FORMATS = {".html": "html", ".htm": "html", ".md": "md"}


def report_format(path: str | Path) -> str:
    """The format a report path asks for by its suffix ("html" or "md"); OutputPathError for any other."""
    fmt = REPORT_FORMATS.get(Path(path).suffix.lower())
    if fmt is None:
        raise OutputPathError(path, f"a report is .html or .md, not {Path(path).suffix or 'a file without a suffix'}",
                              "report")  # fmt: skip
    return fmt


class AppendOnlyLog:
    """A file of lines, each appended whole or not at all; opened by repairing a torn last line.

    A write cut short (a full disk) or killed midway leaves a fragment without its newline; glued
    to the next line it would make both unreadable. So the file is opened by cutting such a tail
    off, and a short write is undone (truncated back) before the error is raised: every line on
    disk is one whole line. The file is opened without following a symbolic link, created 0600
    (it is the owner's record; others need not read it) and must be a regular file.
    """

    def __init__(self, path: str | Path, mode: int = 0o600) -> None:
        self.path = Path(path)
        if self.path.is_symlink():
            raise OSError(f"{self.path} is a symbolic link (refused: a log is written where it is named)")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        flags = os.O_RDWR | os.O_APPEND | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
        self._fd = os.open(self.path, flags, mode)
        try:
            st = os.fstat(self._fd)
            if not stat.S_ISREG(st.st_mode):
                raise OSError(f"{self.path} is not a regular file")
            if st.st_uid == os.getuid() and stat.S_IMODE(st.st_mode) & ~mode:
                os.fchmod(self._fd, mode)  # an older log made readable by others: no longer
            self._size = self._repair(st.st_size)
        except BaseException:
            os.close(self._fd)
            self._fd = -1
            raise

    def _repair(self, size: int) -> int:
        """Cut a torn last line off (a kill or a full disk mid-write); the size of what is kept."""
        if size == 0:
            return 0
        tail = 4096
        end = size
        while end > 0:
            start = max(0, end - tail)
            chunk = os.pread(self._fd, end - start, start)
            if end == size and chunk.endswith(b"\n"):
                return size
            cut = chunk.rfind(b"\n")
            if cut >= 0:
                keep = start + cut + 1
                os.ftruncate(self._fd, keep)
                os.fsync(self._fd)
                return keep
            end = start
        os.ftruncate(self._fd, 0)
        os.fsync(self._fd)
        return 0

    @property
    def closed(self) -> bool:
        """Whether the file is closed."""
        return self._fd < 0

    def append(self, line: bytes, verify: bool = False) -> None:
        """Write one whole line (it must end with a newline) and fsync; on any failure nothing of it stays.

        `verify` reads the line back from the disk's page cache after the fsync (a record something
        depends on, e.g. the intent before motion). Not thread-safe: callers hold their own lock.
        """
        if self._fd < 0:
            raise OSError(f"{self.path} is closed")
        if not line.endswith(b"\n"):
            raise ValueError("a line ends with a newline")
        if os.fstat(self._fd).st_size != self._size:  # someone else wrote, or a failed undo: start clean
            self._size = self._repair(os.fstat(self._fd).st_size)
        start = self._size
        try:
            written = os.write(self._fd, line)
            if written != len(line):
                raise OSError(f"short write to {self.path} ({written} of {len(line)} bytes; disk full?)")
            os.fsync(self._fd)
            if verify and os.pread(self._fd, len(line), start) != line:
                raise OSError(f"{self.path}: the line just written does not read back")
        except OSError:
            self._undo(start)
            raise
        self._size = start + len(line)

    def _undo(self, size: int) -> None:
        """Truncate back to `size` (best effort: a later append or open repairs what is left)."""
        try:
            os.ftruncate(self._fd, size)
            os.fsync(self._fd)
        except OSError:
            pass

    def close(self) -> None:
        """Close the file."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
