"""A sweep's files: the output's lock, the verified part files, the final table.

- `OutputLock`: one writer per output. An exclusive `fcntl.flock` on `<out>.lock`, held
  for the whole run and released by the OS when the process exits or is killed; a second
  sweep to the same output is refused with one line naming the holder's pid.
- `Parts`: `<out>.parts/` holds `manifest.json` (what the run is made from, see
  vbi.sweep.provenance; the Arrow schema every part shares; each written part's sha256
  and row count) and `part-NNNNNN.parquet` per finished chunk. A part is written
  atomically, then recorded in the manifest, which is rewritten atomically at most every
  MANIFEST_SAVE_S while parts come in and once more when the run ends or stops (a kill
  leaves the parts written since the last rewrite unrecorded: they are recomputed). A part is
  trusted only if its bytes have the recorded sha256, its schema is the manifest's and
  it holds exactly its chunk's cases (`verify`): on --resume a part that fails is reported
  in one line and recomputed, and assembly refuses one.
- `Assembly` writes the final table (Parquet or CSV) while the run goes, the parts in case
  order, so memory holds a row group and the parts that came early; the output is
  renamed into place at the end, then the sidecar `<out>.json` (its metadata plus the
  table's sha256) is written, then the parts folder is removed. `finished` tells whether
  an output is the complete table of a study (its sidecar matches and the table has the
  sha256 the sidecar names).
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import math
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from .errors import InputError, SimulationError
from .files import AtomicFile, atomic_write, atomic_write_text

#: keys of the manifest that a partial run must share with the study it resumes
RUN_KEYS = ("study_sha256", "inputs", "vbi_version", "vbi_sources_sha256", "kernels",
            "n_cases", "chunk")
#: at most this many one-line reports of bad parts, then one line for the rest
REPORTED = 10
#: rows per row group of the assembled Parquet table (parts are gathered into row groups
#: of at least this many rows): the writer keeps every row group's metadata until it
#: closes, about 7 kB each for 35 columns, so a row group per part (4000 for the million)
#: grew the assembly by 260 MB; gathered, 16 row groups and 18 MB of rows at a time
ROW_GROUP_ROWS = 65536
#: the manifest is rewritten at most this often (s) while parts come in, and when the run
#: ends, fails or is interrupted (`Parts.flush`): rewritten after every part it cost
#: O(parts^2), 4 ms of CPU a part at 2000 parts and 17 at 10 000 (MAX_PARTS); a kill loses the
#: record of the last second's parts at most, which --resume recomputes
MANIFEST_SAVE_S = 1.0
#: bytes of parts that may wait in memory for their turn in the table (`Assembly`); a
#: part beyond them is read back from its file at its turn
PENDING_BYTES = 64 * 1024**2


def note(message: str) -> None:
    """One line on stderr for the user (not an error)."""
    sys.stderr.write(f"vbi: {message}\n")


def sha256_of(path: Path) -> str:
    with open(path, "rb") as fh:
        return hashlib.file_digest(fh, "sha256").hexdigest()


# --- one writer ------------------------------------------------------------------------

#: the lock files' descriptors this process holds (a forked worker closes its copies)
_HELD_LOCKS: set = set()


def close_inherited_locks() -> None:
    """In a forked worker: close its copies of the sweep's lock descriptors. The lock
    stays the sweep's (flock ends when the last copy is closed), and no worker that
    outlived a killed sweep could hold it."""
    for fd in _HELD_LOCKS:
        with contextlib.suppress(OSError):
            os.close(fd)
    _HELD_LOCKS.clear()


class OutputLock:
    """An exclusive flock on `<out>.lock` for the run (a context manager)."""

    def __init__(self, out: Path):
        self.out, self.path, self.fd = out, Path(f"{out}.lock"), None

    def __enter__(self) -> OutputLock:
        while True:
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
            except OSError as e:
                raise InputError(f"--out: cannot create {self.path} in {self.path.parent} "
                                 f"({e.strerror})") from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as e:
                holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "unknown"
                os.close(fd)
                if e.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                    raise InputError(f"--out: cannot lock {self.path} ({e.strerror})") from None
                raise InputError(f"--out: {self.out} is being written by another vbi sweep "
                                 f"(pid {holder}, lock {self.path}); wait for it to finish, "
                                 "or choose another --out") from None
            try:  # the previous holder may have removed the file between open and flock
                if os.stat(self.path).st_ino == os.fstat(fd).st_ino:
                    break
            except FileNotFoundError:
                pass
            os.close(fd)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self.fd = fd
        _HELD_LOCKS.add(fd)
        return self

    def __exit__(self, *exc) -> None:
        if self.fd is not None:
            _HELD_LOCKS.discard(self.fd)
            self.path.unlink(missing_ok=True)  # still held: nobody else can own this file
            os.close(self.fd)
            self.fd = None


# --- the part files ----------------------------------------------------------------------

def arrow_table(columns: dict):
    """The Arrow table of {name: values} (numbers, booleans or strings), each column made
    from its array's buffers with pyarrow.Array.from_buffers: pyarrow.array would import
    pandas to look for pandas types first (0.3 s of CPU at a sweep's first part, while
    its workers want both cores). Other values (an axis of mixed Python objects) go
    through pyarrow.array."""
    import pyarrow as pa

    names = list(columns)
    return pa.Table.from_arrays([arrow_array(np.asarray(columns[n])) for n in names],
                                names=names)


def arrow_array(values: np.ndarray):
    """One column as pyarrow.array(values) makes it (the same type and values)."""
    import pyarrow as pa

    values = values.ravel()  # contiguous (a copy of a strided array)
    if values.dtype.kind in "iuf" and values.dtype.byteorder in "=|":
        return pa.Array.from_buffers(pa.from_numpy_dtype(values.dtype), values.size,
                                     [None, pa.py_buffer(values)])
    if values.dtype.kind == "b":
        bits = np.packbits(values, bitorder="little")
        return pa.Array.from_buffers(pa.bool_(), values.size, [None, pa.py_buffer(bits)])
    if values.dtype.kind in "OU" and all(type(v) in (str, np.str_) for v in values):
        encoded = [str(v).encode() for v in values]
        offsets = np.zeros(values.size + 1, dtype=np.int32)
        np.cumsum([len(e) for e in encoded], out=offsets[1:])
        return pa.Array.from_buffers(pa.string(), values.size,
                                     [None, pa.py_buffer(offsets),
                                      pa.py_buffer(b"".join(encoded))])
    return pa.array(values)


def arrow_schema(data: bytes) -> list[list[str]]:
    """[[column, Arrow type], ...] of a Parquet file's bytes (reads its footer only)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    schema = pq.read_schema(pa.BufferReader(data))
    return [[name, str(schema.field(name).type)] for name in schema.names]


def schema_difference(found: list, expected: list) -> str:
    """What differs between two schemas, in a few words."""
    found_d, expected_d = dict(map(tuple, found)), dict(map(tuple, expected))
    missing = [c for c in expected_d if c not in found_d]
    extra = [c for c in found_d if c not in expected_d]
    retyped = [f"{c} is {found_d[c]}, not {expected_d[c]}" for c in expected_d
               if c in found_d and found_d[c] != expected_d[c]]
    words = ([f"lacks {', '.join(missing)}"] if missing else []) + \
        ([f"has extra {', '.join(extra)}"] if extra else []) + retyped
    return "; ".join(words) or "its columns are in another order"


class Parts:
    """`<out>.parts/`: manifest.json plus part-NNNNNN.parquet per finished chunk."""

    def __init__(self, out: Path):
        self.folder = Path(f"{out}.parts")
        self.manifest_path = self.folder / "manifest.json"
        self.manifest: dict | None = None
        self._saved_at = -math.inf  # time.monotonic() of the last rewrite
        self._unsaved = False  # parts recorded here since then

    # the manifest
    def exists(self) -> bool:
        return self.read() is not None

    def read(self) -> dict | None:
        """The manifest, or None if there is none or it is not a complete manifest (a kill
        before it was written, or damage): the folder is then an unfinished start."""
        try:
            manifest = json.loads(self.manifest_path.read_bytes())
        except (OSError, ValueError):
            return None
        if not (isinstance(manifest, dict) and all(k in manifest for k in RUN_KEYS)
                and isinstance(manifest.get("parts"), dict) and _is_schema(manifest.get("schema"))):
            return None
        self.manifest = manifest
        return manifest

    def _save(self) -> None:
        text = json.dumps(self.manifest, indent=None, separators=(",", ":"))
        atomic_write_text(self.manifest_path, text, "--out")
        self._saved_at, self._unsaved = time.monotonic(), False

    def flush(self) -> None:
        """Rewrite the manifest if parts were recorded since its last rewrite."""
        if self._unsaved:
            self._save()

    def start(self, meta: dict) -> None:
        """A new, empty parts folder for the run `meta` describes."""
        shutil.rmtree(self.folder, ignore_errors=True)
        self.folder.mkdir()
        self.manifest = dict(meta, schema=None, parts={})
        self._save()

    def check(self, meta: dict, study_path) -> None:
        """Refuse to resume a partial run of another study, input files, version or kernels."""
        old = self.read()
        if old["study_sha256"] != meta["study_sha256"]:
            raise InputError(f"--resume: {study_path} has changed since the partial run in "
                             f"{self.folder} (study sha256 {old['study_sha256'][:12]} "
                             f"then, {meta['study_sha256'][:12]} now); restore it, or "
                             "start over with --force")
        if old["inputs"] != meta["inputs"]:
            raise InputError(f"--resume: {_input_change(old['inputs'], meta['inputs'])}")
        for key in RUN_KEYS:
            if old[key] != meta[key]:
                raise InputError(f"--resume: the partial run in {self.folder} used {key} = "
                                 f"{old[key]}, now {meta[key]}; start over with --force")

    # the parts
    def path(self, chunk: int) -> Path:
        return self.folder / f"part-{chunk:06d}.parquet"

    def done(self) -> set[int]:
        """Chunks whose part file is on disk (verified or not)."""
        return {int(p.stem.split("-")[1]) for p in self.folder.glob("part-*.parquet")}

    def recorded(self) -> set[int]:
        return {int(c) for c in (self.manifest or {}).get("parts", {})}

    def write(self, chunk: int, part):
        """Write a chunk's table part ({column: values}, or a DataFrame; `arrow_table`)
        atomically, then record its sha256 and row count (and, for the first part, the
        schema all parts share) in the manifest, rewritten if MANIFEST_SAVE_S have passed
        since the last; the part as an Arrow table (for `Assembly.add`). The columns become
        an Arrow table directly (pandas' to_parquet converted them one by one: 4.5 ms
        against 1.5 for a part of 250 cases)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = arrow_table(part)
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        data = sink.getvalue().to_pybytes()
        schema = arrow_schema(data)
        if self.manifest["schema"] is None:
            self.manifest["schema"] = schema
        elif schema != self.manifest["schema"]:
            difference = schema_difference(schema, self.manifest["schema"])
            raise SimulationError(f"chunk {chunk}: its table {difference}, unlike the parts "
                                  "before it")
        atomic_write(self.path(chunk), lambda fh: fh.write(data), "--out")
        self.manifest["parts"][str(chunk)] = dict(sha256=hashlib.sha256(data).hexdigest(),
                                                  rows=table.num_rows)
        self._unsaved = True
        if time.monotonic() - self._saved_at >= MANIFEST_SAVE_S:
            self._save()
        return table

    def verify(self, chunk: int, cases: range):
        """(Arrow table, None) of a part that is exactly as recorded, or (None, what is
        wrong) in a few words."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        entry = self.manifest["parts"].get(str(chunk))
        if entry is None:
            return None, "is not in the manifest (written as the run was killed)"
        if not (isinstance(entry, dict) and isinstance(entry.get("sha256"), str)
                and isinstance(entry.get("rows"), int)):
            return None, "has a damaged entry in the manifest"
        try:
            data = self.path(chunk).read_bytes()
        except FileNotFoundError:
            return None, "is missing"
        except OSError as e:
            return None, f"cannot be read ({e.strerror})"
        if not data:
            return None, "is empty (0 bytes)"
        digest = hashlib.sha256(data).hexdigest()
        if digest != entry["sha256"]:
            return None, (f"has sha256 {digest[:12]}, not the {entry['sha256'][:12]} it was "
                          f"written with ({len(data)} bytes: truncated, damaged or altered)")
        try:
            schema = arrow_schema(data)
            table = pq.read_table(pa.BufferReader(data))
        except Exception as e:  # noqa: BLE001 - any reader error means a bad part
            return None, f"is not a readable Parquet file ({str(e).splitlines()[0][:120]})"
        if schema != self.manifest["schema"]:
            return None, schema_difference(schema, self.manifest["schema"])
        if table.num_rows != entry["rows"] or table.num_rows != len(cases):
            return None, f"holds {table.num_rows} rows, not {len(cases)}"
        case = table.column("case [-]").to_numpy()
        if not np.array_equal(case, np.arange(cases.start, cases.stop)):
            return None, f"does not hold cases {cases.start}..{cases.stop - 1}"
        return table, None

    def audit(self, study) -> list[int]:
        """Check every part on disk or in the manifest (resume): report and forget each
        that fails (one line each); the chunks still to run, in order."""
        bad = []
        for chunk in sorted(self.done() | self.recorded()):
            if chunk >= study.n_chunks:
                problem = "is beyond the study's last chunk"
            else:
                problem = self.verify(chunk, study.chunk_cases(chunk))[1]
            if problem:
                bad.append((chunk, problem))
        for k, (chunk, problem) in enumerate(bad):
            if k < REPORTED:
                note(f"{self.path(chunk)} {problem}; recomputing it")
            self.manifest["parts"].pop(str(chunk), None)
            self.path(chunk).unlink(missing_ok=True)
        if len(bad) > REPORTED:
            note(f"... and {len(bad) - REPORTED} more bad parts; recomputing them")
        if bad:
            self._save()
        good = self.recorded()
        return [c for c in range(study.n_chunks) if c not in good]

    def forget(self, chunk: int) -> None:
        self.manifest["parts"].pop(str(chunk), None)
        self._save()
        self.path(chunk).unlink(missing_ok=True)


class Assembly:
    """The final table, written while the run goes: each chunk's part in case order
    into the temporary beside `out` (files.AtomicFile), the parts of this run from
    memory as they are written (`add`), those of a resumed run's earlier chunks read back
    and verified at their turn; `finish` renames it into place, then writes the sidecar
    `<out>.json` (its metadata plus the table's sha256) and removes the parts folder.

    So the end of a sweep costs the last row group and the renames, not a second pass
    over every part (23 s of the million's 11 minutes, in the sweep's own process while
    the workers had stopped), nor a read of the table for its sha256: it is hashed as it
    is written (AtomicFile's digest). Parts that come in out of order wait in memory up to
    PENDING_BYTES, later ones are read back from disk at their turn (memory stays flat);
    Parquet rows are gathered into row groups of at least ROW_GROUP_ROWS. A part read
    back that fails verification stops the run (nothing is written) and is forgotten, so
    that --resume recomputes it. An error or interrupt anywhere leaves `out` as it was:
    `discard` (the sweep's cleanup) removes the temporary; a kill leaves it, and the next
    sweep to that folder removes it (files.clean_stale_temporaries)."""

    def __init__(self, parts: Parts, study, out: Path, meta: dict, todo):
        self.parts, self.study, self.out, self.meta = parts, study, Path(out), dict(meta)
        self.coming = set(todo)  # chunks this run computes, not yet added
        self.pending: dict = {}  # chunk -> its part (Arrow table), added before its turn
        self.pending_bytes = 0
        self.next = 0  # the next chunk to write
        self.writer, self.gathered, self.gathered_rows = None, [], 0
        self.csv = self.out.suffix == ".csv"
        self.file = AtomicFile(self.out, "--out", text=self.csv, digest=True)

    def add(self, chunk: int, table) -> None:
        """Chunk `chunk`'s part, just written to its file: written to the table at its
        turn (now, or kept until then, or read back then if too much is waiting)."""
        self.coming.discard(chunk)
        if chunk < self.next or chunk in self.pending:  # a chunk that came twice
            return
        if chunk == self.next or self.pending_bytes + table.nbytes <= PENDING_BYTES:
            self.pending[chunk] = table
            self.pending_bytes += table.nbytes
        self._advance()

    def _advance(self) -> None:
        """Write every chunk from `next` on that is done, in order."""
        last = self.study.n_chunks - 1
        while self.next <= last and self.next not in self.coming:
            table = self.pending.pop(self.next, None)
            if table is None:
                table = self._read_back(self.next)
            else:
                self.pending_bytes -= table.nbytes
            self.file.run(self._append, table, self.next == last)
            self.next += 1

    def _read_back(self, chunk: int):
        table, problem = self.parts.verify(chunk, self.study.chunk_cases(chunk))
        if problem:
            self.discard()
            self.parts.forget(chunk)
            raise SimulationError(f"{self.parts.path(chunk)} {problem}; nothing was "
                                  "assembled: rerun with --resume to recompute it")
        return table

    def _append(self, table, last: bool) -> None:
        if self.csv:
            table.to_pandas().to_csv(self.file.fh, index=False, header=self.next == 0)
            return
        import pyarrow as pa
        import pyarrow.parquet as pq

        if self.writer is None:
            self._name_columns()
            schema = table.schema.with_metadata(
                {**(table.schema.metadata or {}), b"vbi": json.dumps(self.meta).encode()})
            self.writer = pq.ParquetWriter(self.file.fh, schema)
        self.gathered.append(table)
        self.gathered_rows += table.num_rows
        if self.gathered_rows >= ROW_GROUP_ROWS or last:
            self.writer.write_table(pa.concat_tables(self.gathered))  # one row group
            self.gathered, self.gathered_rows = [], 0
        if last:
            self.writer.close()
            self.writer = None

    def _name_columns(self) -> None:
        """The metadata's "columns": the parts' (the manifest's schema, set by the first)."""
        self.meta["columns"] = [name for name, _ in self.parts.manifest["schema"]]

    def finish(self) -> int:
        """Rename the table into place (every chunk written), write the sidecar, remove
        the parts; the number of rows."""
        self._advance()
        if self.next < self.study.n_chunks:
            raise SimulationError(f"chunks {sorted(self.coming)[:5]} of {self.study.n_chunks} "
                                  "never came back; the parts written so far are kept: "
                                  "continue with --resume")
        self._name_columns()
        sidecar = Path(f"{self.out}.json")
        sidecar.unlink(missing_ok=True)  # a sidecar names the table only once it is in place
        self.file.commit()
        self.meta["table_sha256"] = self.file.sha256  # hashed as written
        atomic_write_text(sidecar, json.dumps(self.meta, indent=1), "--out")
        shutil.rmtree(self.parts.folder, ignore_errors=True)
        return self.study.n_cases

    def discard(self) -> None:
        """Remove the unfinished table (nothing once it is in place)."""
        if self.writer is not None:
            try:
                self.writer.close()
            except Exception:  # noqa: BLE001 - the file is removed either way
                pass
            self.writer = None
        self.file.discard()


def _is_schema(schema) -> bool:
    """None (no part written yet) or [[column, type], ...] of strings."""
    return schema is None or (isinstance(schema, list) and all(
        isinstance(c, list) and len(c) == 2 and all(isinstance(x, str) for x in c)
        for c in schema))


def finished(out: Path, meta: dict) -> bool:
    """Whether `out` is the complete table of the run `meta` describes: its sidecar
    names the same study, inputs, code and cases, and the table's sha256."""
    try:
        sidecar = json.loads(Path(f"{out}.json").read_bytes())
        return (isinstance(sidecar, dict) and all(sidecar.get(k) == meta[k] for k in RUN_KEYS)
                and sidecar.get("table_sha256") == sha256_of(out))
    except (OSError, ValueError):
        return False


def _input_change(old: list, new: list) -> str:
    """The first input file that differs between a partial run and now, in one phrase
    (both lists are sorted by field, then path)."""
    for was, item in zip(old, new, strict=False):
        if was["field"] != item["field"]:
            break
        if was["path"] != item["path"]:
            return (f"{item['field']}: resolves to {item['path']} now, {was['path']} in the "
                    "partial run (file names are read relative to the study file's "
                    "folder); resume the same study file, or start over with --force")
        if was["sha256"] != item["sha256"]:
            return (f"{item['field']}: {item['path']} has changed since the partial run "
                    f"(sha256 {was['sha256'][:12]} then, {item['sha256'][:12]} now); "
                    "restore it, or start over with --force")
    def names(items):
        return ", ".join(f"{i['field']} = {i['path']}" for i in items) or "no file"

    return (f"the partial run read {names(old)}; this study reads {names(new)}; start over "
            "with --force")
