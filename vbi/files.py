"""Reading and writing files: one rule for every input and output of vbi.

Reading (`read_text`): the UTF-8 text of a regular file, a leading BOM dropped (legal in
TOML and CSV), newlines made '\\n'; anything else is one InputError naming the field.

Writing (`atomic_write`): into a temporary `.<name>.vbi-tmp-<pid>` beside the target,
fsync, rename onto the target: a reader (or a kill) sees the old file or the new one,
never a part. The file's mode comes from the umask, as any other program's output. A
failed write (disk full, read-only, permission) removes the temporary and is one
InputError; the target is untouched. `check_writable` refuses, before any work, an
output that could not be written. A folder (`vbi reproduce`) is committed by
`commit_folder`: written whole into a staging folder, then swapped in by renames.

Temporaries name their process: `clean_stale_temporaries` (called by `check_writable`,
at the start of every writing command) removes those of processes that no longer run,
so a killed run leaves nothing behind after the next one.
"""

from __future__ import annotations

import ctypes
import errno
import hashlib
import io
import os
import re
import shutil
import stat
import sys
from pathlib import Path

from .errors import InputError

#: `.<name>.vbi-<kind>-<pid>`: kind tmp (a file being written), staging (a folder being
#: written), old (a folder being replaced)
TEMPORARY = re.compile(r"^\.(?P<name>.+)\.vbi-(?P<kind>tmp|staging|old)-(?P<pid>[0-9]+)$")


def temporary_name(path: Path, kind: str = "tmp") -> Path:
    """`.<name>.vbi-<kind>-<pid>` beside `path`."""
    return path.parent / f".{path.name}.vbi-{kind}-{os.getpid()}"


def _reason(error: OSError) -> str:
    """'No space left on device (ENOSPC)'."""
    name = errno.errorcode.get(error.errno, "")
    text = error.strerror or str(error)
    return f"{text} ({name})" if name else text


# --- reading ------------------------------------------------------------------------------
def check_readable(path, field: str) -> os.stat_result:
    """stat of the regular file `path`; one-line InputError naming `field` if it is
    missing, a broken link or a link loop, a folder, a FIFO, device or socket."""
    path = Path(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        broken = " (a broken symbolic link)" if path.is_symlink() else ""
        raise InputError(f"{field}: {path} does not exist{broken}") from None
    except OSError as e:
        if e.errno == errno.ELOOP:
            raise InputError(f"{field}: {path} is a symbolic link loop; allowed: a file"
                             ) from None
        raise InputError(f"{field}: {path} cannot be read: {_reason(e)}") from None
    if stat.S_ISDIR(info.st_mode):
        raise InputError(f"{field}: {path} is a folder; allowed: a file")
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"{field}: {path} is not a regular file (a FIFO, device or socket); "
                         "allowed: a file")
    return info


def read_text(path, field: str) -> str:
    """UTF-8 text of the regular file `path` (BOM dropped, universal newlines).

    One-line InputError naming `field` if the file is missing, a folder, a FIFO, device or
    socket, a symbolic-link loop, unreadable, or not UTF-8.
    """
    path = Path(path)
    info = check_readable(path, field)
    from .budget import check_memory

    check_memory(field, 4 * info.st_size, f"reading {path} ({info.st_size} bytes)")
    try:
        # O_NONBLOCK: a file swapped for a FIFO since the stat cannot hang the open
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as fh:
            if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
                raise InputError(f"{field}: {path} is not a regular file; allowed: a file")
            data = fh.read()
    except PermissionError:
        raise InputError(f"{field}: {path} cannot be read (permission denied)") from None
    except OSError as e:
        raise InputError(f"{field}: {path} cannot be read: {_reason(e)}") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(f"{field}: {path} is not UTF-8 text (byte 0x{data[e.start]:02x} at "
                         f"offset {e.start}); allowed: a UTF-8 text file") from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


# --- writing ------------------------------------------------------------------------------
def check_writable(path, field: str, suffixes=()) -> Path:
    """Refuse, before any work, an output `path` that could not be written: a wrong suffix
    (allowed: `suffixes`), an existing folder or other non-regular file, a missing or
    read-only folder. Removes the stale temporaries of dead processes in its folder."""
    path = Path(path)
    if suffixes and path.suffix not in suffixes:
        raise InputError(f"{field}: {path} must end in {' or '.join(suffixes)}")
    folder = path.parent
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist; create it first"
        raise InputError(f"{field}: folder {folder} {what}")
    if path.is_dir():
        raise InputError(f"{field}: {path} is an existing folder; allowed: a file name")
    if path.exists() and not path.is_file():
        raise InputError(f"{field}: {path} exists and is not a regular file (a FIFO, device "
                         "or socket); allowed: a file name")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"{field}: folder {folder} is not writable (read-only or permission "
                         "denied)")
    clean_stale_temporaries(folder)
    return path


def atomic_write(path, write, field: str, text: bool = False) -> Path:
    """Call write(fh) on the temporary `.<name>.vbi-tmp-<pid>` beside `path` (binary, or
    UTF-8 text with `text`), fsync it, rename it onto `path`, fsync the folder.

    Mode from the umask (0666 & ~umask). Any error removes the temporary and leaves
    `path` as it was; an OSError (ENOSPC, EROFS, EACCES, ...) becomes one InputError
    naming `field` and the reason."""
    file = AtomicFile(path, field, text)
    file.run(write, file.fh)
    return file.commit()


class _Hashed(io.RawIOBase):
    """A binary output that hands every byte written to `raw` and to a SHA-256: the hash
    of the file as it is written, without reading it back."""

    def __init__(self, raw):
        super().__init__()
        self.raw, self.digest = raw, hashlib.sha256()

    def writable(self) -> bool:
        return True

    def write(self, data) -> int:
        written = self.raw.write(data)  # a BufferedWriter: all of it, or an OSError
        self.digest.update(data)
        return written

    def tell(self) -> int:
        return self.raw.tell()

    def flush(self) -> None:
        self.raw.flush()

    def fileno(self) -> int:
        return self.raw.fileno()

    def close(self) -> None:
        if not self.closed:
            super().close()  # flushes
            self.raw.close()


class AtomicFile:
    """`atomic_write` in steps, for an output written piece by piece (a sweep's table as
    its parts come in): the temporary is opened here, `run(action, ...)` calls an action
    that writes to `fh`, `commit()` fsyncs and renames it onto `path`; `discard()` (or
    any error in `run` or `commit`, an OSError as one InputError naming the field)
    removes it and leaves `path` as it was. With `digest`, `sha256` is the hex SHA-256
    of the bytes written (of the whole file once committed)."""

    def __init__(self, path, field: str, text: bool = False, digest: bool = False):
        self.path, self.field = Path(path), field
        self.tmp = temporary_name(self.path)
        self.fh = self._raw = self._hashed = None
        self.committed = False
        self.run(self._open, text, digest)

    def _open(self, text: bool, digest: bool) -> None:
        self.tmp.unlink(missing_ok=True)  # a dead process of the same pid left it
        fd = os.open(self.tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        self._raw = os.fdopen(fd, "wb")
        binary = self._raw
        if digest:
            binary = self._hashed = _Hashed(self._raw)
        self.fh = io.TextIOWrapper(binary, encoding="utf-8", newline="") if text else binary

    @property
    def sha256(self) -> str:
        """The hex SHA-256 of the bytes written so far (`digest`; after `commit`: the
        file's)."""
        return self._hashed.digest.hexdigest()

    def run(self, action, *args):
        """action(*args); an error discards the temporary."""
        try:
            return action(*args)
        except OSError as e:
            self.discard()
            raise InputError(f"{self.field}: cannot write {self.path}: {_reason(e)}; nothing "
                             "was written") from None
        except BaseException:
            self.discard()
            raise

    def _close(self) -> None:
        self.fh.flush()
        os.fsync(self._raw.fileno())
        self.fh.close()
        self.fh = None
        os.replace(self.tmp, self.path)

    def commit(self) -> Path:
        self.run(self._close)
        self.committed = True
        _fsync_folder(self.path.parent)
        return self.path

    def discard(self) -> None:
        """Remove the temporary (nothing once committed)."""
        if self.fh is not None:
            try:
                self.fh.close()
            except OSError:
                pass
            self.fh = None
        if not self.committed:
            _discard(self.tmp)


def atomic_write_text(path, text: str, field: str) -> Path:
    """`atomic_write` of a str, UTF-8."""
    return atomic_write(path, lambda fh: fh.write(text), field, text=True)


def _discard(path: Path) -> None:
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass


def _fsync_folder(folder: Path) -> None:
    """Make a rename durable (ignored where a folder cannot be opened or synced)."""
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


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's live process
        return True
    except (OverflowError, OSError):
        return False
    return True


def clean_stale_temporaries(folder) -> list[Path]:
    """Remove the temporaries (`.<name>.vbi-tmp|staging|old-<pid>`) of processes that no
    longer run; a folder caught between the renames of `commit_folder` (its target gone,
    the old copy left) is put back. Returns what was removed or restored."""
    folder = Path(folder)
    done = []
    try:
        entries = sorted(os.listdir(folder))
    except OSError:
        return done
    for entry in entries:
        match = TEMPORARY.match(entry)
        if not match or _pid_alive(int(match["pid"])):
            continue
        item, target = folder / entry, folder / match["name"]
        try:
            if match["kind"] == "old" and not os.path.lexists(target):
                os.rename(item, target)  # killed between commit_folder's two renames
            elif item.is_dir() and not item.is_symlink():
                shutil.rmtree(item)
            else:
                item.unlink()
        except OSError:
            continue
        done.append(item)
    return done


def staging_folder(target) -> Path:
    """A new, empty `.<name>.vbi-staging-<pid>` beside `target`, for `commit_folder`."""
    staging = temporary_name(Path(target), "staging")
    if staging.exists():
        shutil.rmtree(staging)
    staging.mkdir()
    return staging


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux renameat2 RENAME_EXCHANGE); False if unsupported."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def commit_folder(staging, target, field: str = "--out") -> Path:
    """Replace the folder `target` by the complete folder `staging` (beside it) so that a
    kill at any moment leaves either the old complete folder or the new one.

    A new target: one rename. An existing one: an atomic exchange (renameat2) where the
    system has it, else target -> `.<name>.vbi-old-<pid>`, staging -> target (a kill
    between the two is undone by `clean_stale_temporaries`); then the old copy is
    removed."""
    staging, target = Path(staging), Path(target)
    _fsync_folder(staging)
    try:
        if not target.exists():
            os.rename(staging, target)
        elif _exchange(staging, target):
            shutil.rmtree(staging, ignore_errors=True)  # now the old folder
        else:
            old = temporary_name(target, "old")
            os.rename(target, old)
            try:
                os.rename(staging, target)
            except BaseException:
                os.rename(old, target)
                raise
            shutil.rmtree(old, ignore_errors=True)
    except OSError as e:
        raise InputError(f"{field}: cannot replace the folder {target}: {_reason(e)}; it is "
                         "unchanged") from None
    finally:
        if staging.exists() and staging.name.startswith("."):
            shutil.rmtree(staging, ignore_errors=True)
    _fsync_folder(target.parent)
    return target
