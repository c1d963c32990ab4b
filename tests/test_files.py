"""vbi.files: every input read and every output written by one rule, under faults.

Faults that root (the CI user) cannot provoke for real (an unreadable file, a read-only
folder, a full disk) are injected as the OSError the system would raise.
"""

import errno
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from vbi import files
from vbi.errors import InputError


def one_line(excinfo, *phrases):
    text = str(excinfo.value)
    assert "\n" not in text, text
    for phrase in phrases:
        assert phrase in text, text


def dead_pid() -> int:
    """The pid of a process that has exited and been reaped."""
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


# --- reading ------------------------------------------------------------------------------
def test_read_text_drops_a_bom_and_normalises_newlines(tmp_path):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\xef\xbb\xbf[bridge]\r\nEI = 4e9\r\n")
    assert files.read_text(path, "config") == "[bridge]\nEI = 4e9\n"


def test_read_text_refuses_what_is_not_a_readable_utf8_file(tmp_path):
    with pytest.raises(InputError) as e:
        files.read_text(tmp_path / "none.toml", "config")
    one_line(e, "config:", "does not exist")
    with pytest.raises(InputError) as e:
        files.read_text(tmp_path, "study")
    one_line(e, "study:", "is a folder")
    latin = tmp_path / "latin.csv"
    latin.write_bytes("x,elevation\n0,0 # \xe9\n".encode("latin-1"))
    with pytest.raises(InputError) as e:
        files.read_text(latin, "road.profile_csv")
    one_line(e, "road.profile_csv:", "is not UTF-8", "0xe9 at offset 18")
    loop = tmp_path / "loop.csv"
    loop.symlink_to(tmp_path / "loop2.csv")
    (tmp_path / "loop2.csv").symlink_to(loop)
    with pytest.raises(InputError) as e:
        files.read_text(loop, "road.harmonics_csv")
    one_line(e, "road.harmonics_csv:", "symbolic link loop")
    broken = tmp_path / "broken.csv"
    broken.symlink_to(tmp_path / "gone.csv")
    with pytest.raises(InputError) as e:
        files.read_text(broken, "config")
    one_line(e, "does not exist (a broken symbolic link)")


def test_read_text_refuses_a_fifo_or_device_without_hanging(tmp_path):
    fifo = tmp_path / "fifo.toml"
    os.mkfifo(fifo)  # opening it for reading would block until a writer comes
    with pytest.raises(InputError) as e:
        files.read_text(fifo, "config")
    one_line(e, "config:", "not a regular file")
    with pytest.raises(InputError) as e:
        files.read_text("/dev/zero", "config")  # would never end
    one_line(e, "not a regular file")


def test_read_text_unreadable_file_is_one_line(tmp_path, monkeypatch):
    path = tmp_path / "secret.toml"
    path.write_text("x = 1\n")
    real_open = os.open

    def denied(p, *args, **kwargs):
        if Path(p) == path:
            raise PermissionError(errno.EACCES, "Permission denied", str(p))
        return real_open(p, *args, **kwargs)

    monkeypatch.setattr(os, "open", denied)
    with pytest.raises(InputError) as e:
        files.read_text(path, "config")
    one_line(e, "config:", "cannot be read (permission denied)")


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads a mode-000 file")
def test_read_text_unreadable_file_for_real(tmp_path):
    path = tmp_path / "secret.toml"
    path.write_text("x = 1\n")
    path.chmod(0)
    with pytest.raises(InputError) as e:
        files.read_text(path, "config")
    one_line(e, "permission denied")


# --- writing ------------------------------------------------------------------------------
@pytest.mark.parametrize("umask", [0o022, 0o002, 0o077])
def test_written_file_gets_the_umask_mode(tmp_path, umask):
    old = os.umask(umask)
    try:
        path = files.atomic_write_text(tmp_path / "out.csv", "a\n", "--out")
    finally:
        os.umask(old)
    assert path.read_text() == "a\n"
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask


def test_disk_full_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "run.npz"
    path.write_bytes(b"precious")

    def fills_the_disk(fh):
        fh.write(b"x" * 1000)
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(InputError) as e:
        files.atomic_write(path, fills_the_disk, "--out")
    one_line(e, "--out: cannot write", "No space left on device (ENOSPC)",
             "nothing was written")
    assert path.read_bytes() == b"precious"
    assert os.listdir(tmp_path) == ["run.npz"]


@pytest.mark.parametrize(("code", "reason"), [(errno.EROFS, "Read-only file system"),
                                              (errno.EACCES, "Permission denied")])
def test_failed_rename_is_one_line_and_leaves_nothing(tmp_path, monkeypatch, code, reason):
    def refuse(src, dst):
        raise OSError(code, reason)

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(InputError) as e:
        files.atomic_write_text(tmp_path / "out.toml", "x = 1\n", "--out")
    one_line(e, "--out:", reason, errno.errorcode[code])
    assert os.listdir(tmp_path) == []


def test_a_bug_in_the_writer_propagates_and_leaves_nothing(tmp_path):
    def broken(fh):
        fh.write(b"half")
        raise KeyError("bug")

    with pytest.raises(KeyError):
        files.atomic_write(tmp_path / "out.csv", broken, "--out")
    assert os.listdir(tmp_path) == []


def test_a_hashed_file_knows_its_sha256_as_written(tmp_path):
    """AtomicFile(digest=True): the SHA-256 of the bytes written equals hashlib's of the
    committed file, binary (pieces and memoryviews), text (UTF-8, through
    io.TextIOWrapper, as a sweep's CSV) and a Parquet file written by pyarrow's writer
    through it (as a sweep's table: row groups, then the footer)."""
    import hashlib

    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    def sha256(path):
        return hashlib.sha256(path.read_bytes()).hexdigest()

    binary = files.AtomicFile(tmp_path / "raw.bin", "--out", digest=True)
    pieces = [b"vbi", bytes(range(256)) * 999, memoryview(np.arange(4097.0)).cast("B"), b""]
    for piece in pieces:
        binary.run(binary.fh.write, piece)
    assert sha256(binary.commit()) == binary.sha256
    assert (tmp_path / "raw.bin").read_bytes() == b"".join(bytes(p) for p in pieces)

    text = files.AtomicFile(tmp_path / "table.csv", "--out", text=True, digest=True)
    text.run(text.fh.write, "a_w [m/s^2],case\n" + "".join(f"{i / 7:.17g},{i}\n"
                                                          for i in range(20000)))
    text.run(text.fh.write, "Δ 0.5\n")
    assert sha256(text.commit()) == text.sha256

    table = pa.table({"case": np.arange(50000), "a_w": np.random.default_rng(1).random(50000)})
    parquet = files.AtomicFile(tmp_path / "table.parquet", "--out", digest=True)
    writer = pq.ParquetWriter(parquet.fh, table.schema)
    for start in range(0, 50000, 12500):
        writer.write_table(table.slice(start, 12500))
    writer.close()
    assert sha256(parquet.commit()) == parquet.sha256
    assert pq.read_table(tmp_path / "table.parquet").equals(table)
    assert sorted(os.listdir(tmp_path)) == ["raw.bin", "table.csv", "table.parquet"]


def test_the_temporary_is_recognisable_while_writing(tmp_path):
    seen = []
    files.atomic_write(tmp_path / "run.npz", lambda fh: seen.extend(os.listdir(tmp_path)),
                       "--out")
    assert seen == [f".run.npz.vbi-tmp-{os.getpid()}"]


def test_check_writable_refuses_before_any_work_naming_the_field(tmp_path, monkeypatch):
    with pytest.raises(InputError) as e:
        files.check_writable(tmp_path / "run.txt", "--plot", (".png", ".pdf", ".svg"))
    one_line(e, "--plot:", "must end in .png or .pdf or .svg")
    with pytest.raises(InputError) as e:
        files.check_writable(tmp_path / "no" / "run.png", "--plot", (".png",))
    one_line(e, "--plot: folder", "does not exist")
    (tmp_path / "dir.png").mkdir()
    with pytest.raises(InputError) as e:
        files.check_writable(tmp_path / "dir.png", "--plot", (".png",))
    one_line(e, "--plot:", "is an existing folder")
    os.mkfifo(tmp_path / "fifo.csv")
    with pytest.raises(InputError) as e:
        files.check_writable(tmp_path / "fifo.csv", "--out", (".csv",))
    one_line(e, "--out:", "not a regular file")
    monkeypatch.setattr(os, "access", lambda path, mode: False)  # a read-only folder
    with pytest.raises(InputError) as e:
        files.check_writable(tmp_path / "run.csv", "--out", (".csv",))
    one_line(e, "--out: folder", "is not writable")


def test_stale_temporaries_of_dead_processes_are_removed(tmp_path):
    dead, alive = dead_pid(), os.getpid()
    for name in (f".run.npz.vbi-tmp-{dead}", f".run.npz.vbi-tmp-{alive}", ".hidden",
                 f"run.npz.vbi-tmp-{dead}"):
        (tmp_path / name).write_text("x")
    (tmp_path / f".figures.vbi-staging-{dead}").mkdir()
    removed = files.check_writable(tmp_path / "run.npz", "--out", (".npz",))
    assert removed == tmp_path / "run.npz"
    assert sorted(os.listdir(tmp_path)) == sorted(
        [f".run.npz.vbi-tmp-{alive}", ".hidden", f"run.npz.vbi-tmp-{dead}"])


# --- committing a folder ------------------------------------------------------------------
def make_folder(path: Path, content: str) -> None:
    path.mkdir(exist_ok=True)
    for name in ("fig2.png", "results.csv"):
        (path / name).write_text(content)


def contents(path: Path) -> dict:
    return {p.name: p.read_text() for p in path.iterdir()}


@pytest.mark.parametrize("exchange", [True, False])
def test_commit_folder_replaces_the_whole_folder(tmp_path, monkeypatch, exchange):
    if not exchange:
        monkeypatch.setattr(files, "_exchange", lambda a, b: False)
    target = tmp_path / "figures"
    for content in ("first", "second"):
        staging = files.staging_folder(target)
        make_folder(staging, content)
        files.commit_folder(staging, target)
        assert contents(target) == {"fig2.png": content, "results.csv": content}
        assert os.listdir(tmp_path) == ["figures"]


KILLED_COMMIT = """
import os, shutil, signal, sys
from pathlib import Path
import vbi.files as f
if sys.argv[2] == "between-renames":
    f._exchange = lambda a, b: False
    real, calls = os.rename, []
    def rename(a, b):
        real(a, b)
        calls.append(b)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGKILL)
    os.rename = rename
elif sys.argv[2] == "after-exchange":
    shutil.rmtree = lambda *a, **k: os.kill(os.getpid(), signal.SIGKILL)
elif sys.argv[2] == "while-staging":
    Path.write_text = lambda *a, **k: os.kill(os.getpid(), signal.SIGKILL)
target = Path(sys.argv[1])
staging = f.staging_folder(target)
(staging / "fig2.png").write_text("new")
(staging / "results.csv").write_text("new")
f.commit_folder(staging, target)
"""


@pytest.mark.parametrize(("moment", "survivor"), [("while-staging", "old"),
                                                  ("between-renames", "old"),
                                                  ("after-exchange", "new")])
def test_a_kill_during_the_commit_leaves_one_complete_folder(tmp_path, moment, survivor):
    target = tmp_path / "figures"
    make_folder(target, "old")
    done = subprocess.run([sys.executable, "-c", KILLED_COMMIT, str(target), moment],
                          timeout=60)
    assert done.returncode == -signal.SIGKILL
    assert len(os.listdir(tmp_path)) > 1  # the kill left something behind
    files.clean_stale_temporaries(tmp_path)  # what the next run does first
    assert os.listdir(tmp_path) == ["figures"]
    assert contents(target) == {"fig2.png": survivor, "results.csv": survivor}
