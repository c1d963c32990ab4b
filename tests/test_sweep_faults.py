"""`vbi sweep` under faults (issue 13): one writer, verified parts, fingerprinted inputs,
unfinished starts, finished runs, bad schedulers, a secured local cluster, budgets.

Each test provokes the fault for real or injects it (a damaged part file, a tiny budget, an
HTTP server or a silent socket as the scheduler) and checks the one-line refusal, or that
the table is the uninterrupted one, value for value."""

import hashlib
import http.server
import json
import os
import signal
import socket
import ssl
import subprocess
import sys
import threading
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from vbi import processes, road, study, sweep, sweep_cluster, sweep_parts
from vbi.cli import main
from vbi.crossing import Crossing
from vbi.errors import InputError
from vbi.sweep import Parts, provenance, run_chunk

VBI = [sys.executable, "-m", "vbi.cli"]

#: 2 x 2 x 2 x 6 = 48 cases in 16 chunks of 3 (as in test_sweep.py)
STUDY = """\
[road]
seed = 7

[axes]
bridge.EI = [4e9, 4e11]
road.class = ["A", "C"]
vehicle.speed_kmh = {start = 54, stop = 90, num = 2}
road.realisations = 6

[study]
chunk = 3
"""
#: 480 cases: several seconds of work, so that a second sweep can try while it runs
BIG = STUDY.replace("road.realisations = 6", "road.realisations = 60").replace(
    "chunk = 3", "chunk = 6")
A_W = "y_s2_ddot_a_w_Wk [m/s^2]"


def write(folder, name, text):
    path = folder / name
    path.write_text(text)
    return path


def one_line(err: str) -> str:
    assert err.startswith("vbi: error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err
    return err


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """(study path, table, out) of one uninterrupted local run of STUDY."""
    folder = tmp_path_factory.mktemp("reference")
    path = write(folder, "study.toml", STUDY)
    out = folder / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    return path, pd.read_parquet(out), out


def partial_run(folder, text=STUDY, chunks=(0, 1, 2, 3)):
    """A study file and a partial run of it (`chunks` done), as a killed sweep leaves them."""
    study_file = write(folder, "study.toml", text)
    out = folder / "results.parquet"
    s = study.load(study_file)
    parts = Parts(out)
    parts.start(provenance(s))
    for c in chunks:
        parts.write(c, run_chunk(s, c, threads=1)[0])
    parts.flush()  # recorded, as a sweep that stops records them
    return study_file, out, parts


# --- 1. one writer ------------------------------------------------------------------------

def test_a_second_sweep_to_the_same_output_is_refused_naming_the_holder(tmp_path, capsys):
    big, other = write(tmp_path, "big.toml", BIG), write(tmp_path, "other.toml", STUDY)
    out = tmp_path / "results.parquet"
    lock = Path(f"{out}.lock")
    first = subprocess.Popen([*VBI, "sweep", str(big), "--out", str(out), "--quiet"],
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while first.poll() is None and time.monotonic() < deadline:
        if lock.exists() and lock.read_text().strip():
            break
        time.sleep(0.005)
    assert lock.read_text().strip() == str(first.pid)
    # another study, even with --force, or --resume: all refused while the first one writes
    for extra in ([], ["--force"], ["--resume"]):
        assert main(["sweep", str(other), "--out", str(out), "--quiet", *extra]) == 2
        err = one_line(capsys.readouterr().err)
        assert f"is being written by another vbi sweep (pid {first.pid}" in err
    assert first.poll() is None  # the refusals happened while it held the lock
    assert first.wait(timeout=300) == 0, first.stderr.read()
    table = pd.read_parquet(out)
    assert len(table) == 480
    assert json.loads(Path(f"{out}.json").read_text())["study_toml"] == BIG
    assert not lock.exists()  # released and removed at exit


def test_the_lock_is_released_by_the_os_when_its_holder_is_killed(tmp_path, capsys):
    out = tmp_path / "results.parquet"
    holder = subprocess.Popen([sys.executable, "-c", (
        "import sys, time\nfrom pathlib import Path\nfrom vbi.sweep_parts import OutputLock\n"
        f"lock = OutputLock(Path({str(out)!r})).__enter__()\nprint('held', flush=True)\n"
        "time.sleep(60)\n")], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
        assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 2
        assert f"pid {holder.pid}" in one_line(capsys.readouterr().err)
    finally:
        holder.kill()
        holder.wait()
    assert Path(f"{out}.lock").exists()  # a stale file, but nobody holds its lock
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0


# --- 2. verified parts ----------------------------------------------------------------------

def damage(path: Path, how: str) -> None:
    data = path.read_bytes()
    if how == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif how == "zero-length":
        path.write_bytes(b"")
    elif how == "random bytes":
        path.write_bytes(np.random.default_rng(1).bytes(len(data)))
    elif how == "a_w x10":
        frame = pd.read_parquet(path)
        frame[A_W] *= 10
        frame.to_parquet(path, index=False)
    elif how == "column missing":
        pd.read_parquet(path).drop(columns=[A_W]).to_parquet(path, index=False)
    else:
        raise ValueError(how)


DAMAGE = ["truncated", "zero-length", "random bytes", "a_w x10", "column missing"]


@pytest.mark.parametrize("how", DAMAGE)
def test_resume_reports_a_damaged_part_in_one_line_and_recomputes_it(reference, tmp_path,
                                                                     capsys, how):
    _, table, _ = reference
    study_file, out, parts = partial_run(tmp_path)
    damage(parts.path(2), how)
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith(f"vbi: {parts.path(2)} ") and err.endswith("; recomputing it\n")
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_a_part_written_but_not_recorded_is_recomputed(reference, tmp_path, capsys):
    """A kill between a part's rename and the manifest's update leaves it unrecorded."""
    _, table, _ = reference
    study_file, out, parts = partial_run(tmp_path)
    manifest = json.loads(parts.manifest_path.read_text())
    del manifest["parts"]["3"]
    parts.manifest_path.write_text(json.dumps(manifest))
    damage(parts.path(3), "a_w x10")
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    assert "is not in the manifest" in capsys.readouterr().err
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_a_part_altered_before_it_is_read_back_is_refused_and_resume_recomputes_it(
        reference, tmp_path, capsys, monkeypatch):
    """A resumed run reads its earlier chunks' parts back at their turn in the table: one
    altered after the resume's audit (here: between the audit and chunk 2's turn) stops
    the run, nothing is written, and the next --resume recomputes it."""
    _, table, _ = reference
    path, out, parts = partial_run(tmp_path, chunks=(0, 1, 2, 3))
    audit = Parts.audit

    def audit_then_alter(self, s):
        todo = audit(self, s)
        damage(self.path(2), "a_w x10")
        return todo

    monkeypatch.setattr(Parts, "audit", audit_then_alter)
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--resume"]) == 2
    err = one_line(capsys.readouterr().err)
    assert f"{parts.path(2)} has sha256" in err and "rerun with --resume" in err
    assert not out.exists() and not Path(f"{out}.json").exists()
    assert not [p.name for p in tmp_path.iterdir() if ".vbi-tmp-" in p.name]
    monkeypatch.undo()
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--resume"]) == 0
    assert "recomputing" not in capsys.readouterr().err  # forgotten when it was refused
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_the_table_written_as_parts_come_in_is_the_one_read_back_from_the_parts(
        tmp_path, suffix, monkeypatch):
    """The same bytes, whether each part goes into the table from memory as it is written
    (a run straight through), is read back from its file (a resumed run whose chunks are
    all on disk), or comes out of order with nothing allowed to wait in memory (each part
    read back at its turn); the sidecars name that sha256."""
    path = write(tmp_path, "study.toml", STUDY)
    s = sweep.part_files(study.load(path))
    meta = provenance(s)
    outs = [tmp_path / name / f"t{suffix}" for name in ("straight", "read_back", "shuffled")]
    for out in outs:
        out.parent.mkdir()
    assert main(["sweep", str(path), "--out", str(outs[0]), "--quiet"]) == 0
    parts = Parts(outs[1])  # every part on disk, as a run killed at its end leaves them
    parts.start(meta)
    for chunk in range(s.n_chunks):
        parts.write(chunk, run_chunk(s, chunk, threads=1)[0])
    parts.flush()
    assert main(["sweep", str(path), "--out", str(outs[1]), "--quiet", "--resume"]) == 0
    monkeypatch.setattr(sweep_parts, "PENDING_BYTES", 0)
    parts = Parts(outs[2])
    parts.start(meta)
    assembly = sweep_parts.Assembly(parts, s, outs[2], meta, range(s.n_chunks))
    order = [5, 0, 2, 1, 15, 3, 4, 9, 8, 6, 7, 10, 14, 11, 12, 13]
    assert sorted(order) == list(range(s.n_chunks))
    for k, chunk in enumerate(order):
        assembly.add(chunk, parts.write(chunk, run_chunk(s, chunk, threads=1)[0]))
        assert assembly.next == min(set(range(s.n_chunks)) - set(order[:k + 1]),
                                    default=s.n_chunks)
        assert not assembly.pending  # none may wait: the next is written, the rest read back
    monkeypatch.setattr(sweep_parts, "PENDING_BYTES", 1 << 30)
    assembly.add(5, parts.write(5, run_chunk(s, 5, threads=1)[0]))  # one that comes twice
    assert not assembly.pending and assembly.next == s.n_chunks
    assert not outs[2].exists()  # in place only when finished
    assert assembly.finish() == 48 and not parts.folder.exists()
    digests = {hashlib.sha256(out.read_bytes()).hexdigest() for out in outs}
    assert len(digests) == 1
    assert {json.loads(Path(f"{out}.json").read_text())["table_sha256"] for out in outs} \
        == digests


def test_an_unfinished_table_is_removed_and_the_old_output_kept_when_a_run_stops(
        reference, tmp_path, capsys, monkeypatch):
    """The table is written beside the output while the run goes; a run that stops (here:
    an error after three parts) removes it and leaves the output of an earlier run, and
    its sidecar, as they were."""
    path = write(tmp_path, "study.toml", STUDY)
    out = tmp_path / "results.parquet"
    out.write_bytes(b"an earlier table")
    Path(f"{out}.json").write_text("{}")
    original = Parts.write

    def write_then_fail(self, chunk, part):
        table = original(self, chunk, part)
        if len(self.recorded()) == 3:
            assert [p.name for p in tmp_path.iterdir() if ".vbi-tmp-" in p.name]
            raise sweep.SimulationError("stopped here")
        return table

    monkeypatch.setattr(Parts, "write", write_then_fail)
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--force"]) == 2
    assert "stopped here" in one_line(capsys.readouterr().err)
    assert out.read_bytes() == b"an earlier table" and Path(f"{out}.json").read_text() == "{}"
    assert not [p.name for p in tmp_path.iterdir() if ".vbi-tmp-" in p.name]


def test_manifest_records_each_parts_sha256_rows_and_the_shared_schema(tmp_path):
    _, _, parts = partial_run(tmp_path, chunks=(0, 1))
    manifest = json.loads(parts.manifest_path.read_text())
    for c in (0, 1):
        entry = manifest["parts"][str(c)]
        assert entry["sha256"] == hashlib.sha256(parts.path(c).read_bytes()).hexdigest()
        assert entry["rows"] == 3
    schema = dict(map(tuple, manifest["schema"]))
    assert schema["case [-]"] == "int64" and schema["road.seed [-]"] == "uint64"
    assert schema[A_W] == "double" and schema["lift_off [-]"] == "bool"


def test_a_part_is_the_arrow_table_pyarrow_array_makes_and_imports_no_pandas():
    """sweep_parts.arrow_table builds the columns from their buffers; pyarrow.array would
    import pandas (0.3 s of a sweep's start). Same types, values and Parquet bytes as
    pyarrow.table, for every kind of column a part has: int64 (case), uint64 (seed),
    float64 with NaN (metrics), bool (lift-off, odd length), str (a class axis, non-ASCII
    too), and a strided array; mixed objects fall back to pyarrow.array."""
    script = (
        "import sys\nimport numpy as np\nimport pyarrow as pa\nimport pyarrow.parquet as pq\n"
        "from vbi.sweep_parts import arrow_table\n"
        "n = 13\n"
        "part = {'case [-]': np.arange(n),\n"
        "        'road.seed [-]': np.arange(n, dtype=np.uint64) * 2**61,\n"
        "        'a_w [m/s^2]': np.where(np.arange(n) == 3, np.nan, np.linspace(0, 1, n)),\n"
        "        'lift_off [-]': np.arange(n) % 3 == 0,\n"
        "        'road.class [-]': np.array(list('ABCDEABCDEABÄ'), dtype=object),\n"
        "        'label [-]': np.array(['x%d' % i for i in range(n)]),\n"
        "        'strided [m]': np.linspace(0, 1, 2 * n)[::2]}\n"
        "table = arrow_table(part)\n"
        "print('pandas' in sys.modules)\n"
        "def written(t):\n"
        "    sink = pa.BufferOutputStream(); pq.write_table(t, sink); return sink.getvalue()\n"
        "expected = pa.table({k: np.asarray(v) for k, v in part.items()})\n"
        "print(table.schema.equals(expected.schema),\n"
        "      repr(table.to_pylist()) == repr(expected.to_pylist()),  # NaN as NaN\n"
        "      written(table).equals(written(expected)))\n"
        "mixed = {'flag [-]': np.array([True, False, None], dtype=object)}\n"
        "print(arrow_table(mixed).equals(pa.table(mixed)))\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert out.stdout.split() == ["False", "True", "True", "True", "True"], \
        out.stdout + out.stderr


def test_the_manifest_is_rewritten_at_most_every_second_and_once_more_when_a_run_stops(
        reference, tmp_path, monkeypatch):
    """Rewriting it after every part was O(parts^2). Parts written within MANIFEST_SAVE_S
    of the last rewrite are recorded in memory only until the next rewrite or the flush;
    a run that stops on an error records every part it wrote (the flush in a finally)."""

    clock = [100.0]
    monkeypatch.setattr(sweep_parts.time, "monotonic", lambda: clock[0])
    s = study.load(reference[0])
    parts = Parts(tmp_path / "results.parquet")
    parts.start(provenance(s))
    part = run_chunk(s, 0, threads=1)[0]

    def on_disk():
        return set(json.loads(parts.manifest_path.read_text())["parts"])

    for chunk, at in [(0, 100.2), (1, 100.9), (2, 101.0), (3, 101.5), (4, 101.99)]:
        clock[0] = at
        parts.write(chunk, part)
    assert on_disk() == {"0", "1", "2"}  # rewritten at 101.0 (1 s after the start) only
    assert parts.recorded() == {0, 1, 2, 3, 4}
    parts.flush()
    assert on_disk() == {"0", "1", "2", "3", "4"}
    saved = parts.manifest_path.stat().st_mtime_ns
    parts.flush()  # nothing new: not rewritten
    assert parts.manifest_path.stat().st_mtime_ns == saved

    # a sweep stopped by an error after six parts, none rewritten meanwhile: all six recorded
    monkeypatch.setattr(sweep_parts, "MANIFEST_SAVE_S", float("inf"))
    original = Parts.write

    def write_then_fail(self, chunk, part):
        rows = original(self, chunk, part)
        if len(self.recorded()) == 6:
            raise sweep_parts.SimulationError("stopped here")
        return rows

    monkeypatch.setattr(Parts, "write", write_then_fail)
    out = tmp_path / "stopped.parquet"
    assert main(["sweep", str(reference[0]), "--out", str(out), "--quiet"]) == 2
    written = Parts(out)
    assert len(written.done()) == 6 and written.read() is not None
    assert written.recorded() == written.done()


# --- 3. fingerprinted inputs -----------------------------------------------------------------

ROAD_STUDY = """\
[road]
harmonics_csv = "road.csv"

[axes]
bridge.EI = [4e9, 4e11]
vehicle.speed_kmh = [54, 72, 90]

[study]
chunk = 1
"""


def road_csv(folder, scale=1.0):
    """Three harmonics (n cycles/m, amplitude m, phase rad); `scale` multiplies amplitudes."""
    path = folder / "road.csv"
    rows = [(0.05, 5e-3, 0.0), (0.2, 1e-3, 1.0), (1.0, 2e-4, 2.0)]
    path.write_text("n,amplitude,phase\n" + "".join(f"{n},{a * scale},{p}\n"
                                                     for n, a, p in rows))
    return path


def test_files_are_read_next_to_the_study_file_from_any_folder(tmp_path, monkeypatch):
    here, elsewhere = tmp_path / "study", tmp_path / "elsewhere"
    here.mkdir()
    elsewhere.mkdir()
    study_file = write(here, "study.toml", ROAD_STUDY)
    road, decoy = road_csv(here), road_csv(elsewhere, scale=3.0)
    monkeypatch.chdir(elsewhere)  # where a relative "road.csv" would find the decoy
    out = elsewhere / "results.parquet"
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet"]) == 0
    table = pd.read_parquet(out)
    s = study.load(study_file)
    assert s.base.road.harmonics_csv == str(road.resolve())  # the cases get absolute paths
    for i in (0, 5):
        _, scenario = s.case(i)
        ours = Crossing(scenario.replace(**{"road.harmonics_csv": str(road)})).run()
        theirs = Crossing(scenario.replace(**{"road.harmonics_csv": str(decoy)})).run()
        peak = table.iloc[i]["y_s2_ddot_peak [m/s^2]"]
        assert peak == pytest.approx(np.abs(ours["y_s2_ddot"]).max(), rel=1e-12)
        assert peak != pytest.approx(np.abs(theirs["y_s2_ddot"]).max(), rel=1e-3)
    sidecar = json.loads(Path(f"{out}.json").read_text())
    assert sidecar["inputs"] == [dict(field="road.harmonics_csv", path=str(road.resolve()),
                                      sha256=hashlib.sha256(road.read_bytes()).hexdigest())]


def test_resume_refuses_an_input_file_changed_since_the_partial_run(tmp_path, capsys):
    road = road_csv(tmp_path)
    study_file, out, parts = partial_run(tmp_path, ROAD_STUDY, chunks=(0, 1))
    road_csv(tmp_path, scale=2.0)
    assert main(["sweep", str(study_file), "--out", str(out), "--resume"]) == 2
    err = one_line(capsys.readouterr().err)
    assert f"road.harmonics_csv: {road.resolve()} has changed since the partial run" in err
    assert parts.done() == {0, 1} and not out.exists()


def test_resume_refuses_a_copy_of_the_study_whose_file_resolves_elsewhere(tmp_path, capsys):
    first, second = tmp_path / "first", tmp_path / "second"
    first.mkdir()
    second.mkdir()
    road_csv(first)
    study_file, out, parts = partial_run(first, ROAD_STUDY, chunks=(0,))
    copy = write(second, "study.toml", ROAD_STUDY)  # the same text, the same sha256
    road_csv(second, scale=2.0)
    assert main(["sweep", str(copy), "--out", str(out), "--resume"]) == 2
    err = one_line(capsys.readouterr().err)
    assert (f"road.harmonics_csv: resolves to {(second / 'road.csv').resolve()} now, "
            f"{(first / 'road.csv').resolve()} in the partial run") in err
    assert parts.done() == {0} and not out.exists()


@pytest.mark.parametrize("processes", [False, True])
def test_an_input_file_changed_during_the_run_stops_it_naming_the_file(tmp_path, capsys,
                                                                        monkeypatch,
                                                                        processes):
    """Here, or in worker processes (each checks the file before each chunk)."""
    road = road_csv(tmp_path)
    path = write(tmp_path, "study.toml", ROAD_STUDY)
    out = tmp_path / "results.parquet"
    original = Parts.write
    if processes:
        in_processes(monkeypatch)

    def write_then_edit(self, chunk, part):
        rows = original(self, chunk, part)
        if not self.done() - {chunk}:  # the first part: chunks are still to run
            road_csv(tmp_path, scale=2.0)  # another road, another file size
        return rows

    monkeypatch.setattr(Parts, "write", write_then_edit)
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 2
    err = one_line(capsys.readouterr().err)
    assert f"road.harmonics_csv: {road.resolve()} has changed since the sweep started" in err
    assert not out.exists()


def in_processes(monkeypatch, processes: int = 2):
    """Make `vbi sweep` (called in this process) run any study's chunks in worker
    processes."""
    monkeypatch.setattr(sweep, "PROCESS_MIN_CASES", 1)
    monkeypatch.setattr(sweep, "_cores", lambda: processes)


def test_a_worker_process_that_dies_is_one_line_and_keeps_the_parts(reference, tmp_path,
                                                                     capsys, monkeypatch):
    """A worker process killed under its chunk (here: os._exit as the chunk's work, as the
    OOM killer would) stops the sweep with a SimulationError; the parts written are kept
    and --resume finishes the table."""
    path, table, _ = reference
    out = tmp_path / "results.parquet"
    in_processes(monkeypatch)
    run = sweep._run_in_processes
    monkeypatch.setattr(sweep, "_run_in_processes", lambda pool, todo, finished, ahead:
                        run(pool, todo, finished, ahead, work=os._exit))
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 2
    err = one_line(capsys.readouterr().err)
    assert "a worker process of the sweep ended without its chunk (killed, or out of " \
           "memory); the parts written so far are kept: continue with --resume" in err
    assert not out.exists() and Parts(out).manifest_path.exists()
    monkeypatch.setattr(sweep, "_run_in_processes", run)
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--resume"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def children(pid: int) -> set[int]:
    """Processes whose parent is `pid` (Linux /proc)."""
    found = set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.add(int(stat.parent.name))
    return found


def _link(fd: Path) -> str:
    """Where a /proc/PID/fd entry points ('' if it went meanwhile)."""
    try:
        return os.readlink(fd)
    except OSError:
        return ""


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_a_killed_sweep_leaves_no_worker_processes_and_resumes(tmp_path):
    """SIGKILL to a sweep running its chunks in worker processes: the processes it started
    (workers, forked on Linux; elsewhere a forkserver and workers) end by themselves, none
    holds a descriptor of the output lock (a forked worker closes its copy), and --resume
    gives the uninterrupted table."""
    # 192 cases in 32 chunks (below TOGETHER_MIN_CASES: no lanes kernel to compile)
    text = STUDY.replace("road.realisations = 6", "road.realisations = 24").replace(
        "chunk = 3", "chunk = 6")
    study_file = write(tmp_path, "study.toml", text)
    out, whole = tmp_path / "results.parquet", tmp_path / "whole.parquet"
    parts = Parts(out)
    forced = ("import sys; from vbi import sweep; sweep.PROCESS_MIN_CASES = 1; "
              "from vbi.cli import main; sys.exit(main(sys.argv[1:]))")
    command = [sys.executable, "-c", forced, "sweep", str(study_file), "--out", str(out),
               "--quiet"]
    running = subprocess.Popen(command, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not parts.done() and running.poll() is None and time.monotonic() < deadline:
        time.sleep(0.002)
    started = children(running.pid)
    started |= {p for child in started for p in children(child)}
    lock = Path(f"{out}.lock").resolve()
    holding = {p for p in started for fd in Path(f"/proc/{p}/fd").glob("*")
               if _link(fd) == str(lock)}
    held_by_sweep = any(_link(fd) == str(lock) for fd in Path(f"/proc/{running.pid}/fd").glob("*"))
    running.kill()
    running.wait()
    assert len(started) >= 2  # two workers, or the forkserver and at least one worker
    assert held_by_sweep and not holding
    gone = time.monotonic() + 30
    while time.monotonic() < gone and any(Path(f"/proc/{p}").exists() for p in started):
        time.sleep(0.05)
    alive = [p for p in started if Path(f"/proc/{p}/stat").exists()
             and Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"]
    assert not alive
    assert 0 < len(parts.done()) < 32 and not out.exists()
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    assert main(["sweep", str(study_file), "--out", str(whole), "--quiet"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(whole),
                                  check_exact=True)


@pytest.mark.parametrize("numba_threads", [False, True])
def test_worker_processes_do_not_write_the_callers_output_again(tmp_path, numba_threads):
    """A script that printed (stdout a pipe: block-buffered, not flushed) and then calls
    vbi.cli.main(["sweep", ...]) with worker processes: forked on Linux (no other thread
    runs in a fresh process), from a forkserver if the script started numba's thread pool
    (GNU OpenMP's would end a forked child that used it). Its text appears once (a forked
    worker that inherited the unflushed buffer would write it again when it ends), and
    the sweep's own line once; the workers' table is the one-process table, bit for
    bit."""
    study_file = write(tmp_path, "study.toml", STUDY)
    out, here = tmp_path / "results.parquet", tmp_path / "here.parquet"
    launch = "import numba; numba.get_num_threads()\n" if numba_threads else ""
    script = (launch + "import sys; from vbi import sweep; sweep.PROCESS_MIN_CASES = 1\n"
              "start = sweep.start_processes\n"
              "def started(study, n):\n"
              "    pool = start(study, n)\n"
              "    print('start method', pool._mp_context.get_start_method(), file=sys.stderr)\n"
              "    return pool\n"
              "sweep.start_processes = started\n"
              "print('printed before the sweep'); from vbi.cli import main\n"
              "if __name__ == '__main__':\n    sys.exit(main(sys.argv[1:]))")
    done = subprocess.run([sys.executable, "-c", script, "sweep", str(study_file), "--out",
                           str(out)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    method = "fork" if processes.FORK and not numba_threads else "forkserver"
    assert f"start method {method}\n" in done.stderr
    assert done.stdout.count("printed before the sweep") == 1, done.stdout
    assert done.stdout.count(f"wrote {out}") == 1, done.stdout
    assert main(["sweep", str(study_file), "--out", str(here), "--quiet"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(here), check_exact=True)


#: run in a child sweep: Ctrl-C as a terminal delivers it (a child inherits an ignored
#: SIGINT, and Python then installs no KeyboardInterrupt handler), the manifest never
#: rewritten while parts come in, and the run held after its third part is recorded, so
#: that the signal lands there: "held" on stdout says so
HELD_AFTER_THREE_PARTS = """
import signal, sys, time
from vbi import sweep, sweep_parts
signal.signal(signal.SIGINT, signal.default_int_handler)
sweep_parts.MANIFEST_SAVE_S = float("inf")
write = sweep_parts.Parts.write
def held(self, chunk, part):
    rows = write(self, chunk, part)
    if len(self.recorded()) == 3:
        print("held", flush=True)
        time.sleep(120)
    return rows
sweep_parts.Parts.write = held
"""


@pytest.mark.parametrize("processes", [False, True])
def test_ctrl_c_records_every_part_written_and_resume_finishes(tmp_path, processes):
    """SIGINT to a sweep (here, or in worker processes, which ignore it): exit 130, one
    line naming the chunks kept, and every part on disk recorded in the manifest although
    none was rewritten while the run went (the flush on the way out records them);
    --resume gives the uninterrupted table."""
    study_file = write(tmp_path, "study.toml", BIG)  # 480 cases in 80 chunks
    out, whole = tmp_path / "results.parquet", tmp_path / "whole.parquet"
    parts = Parts(out)
    setup = HELD_AFTER_THREE_PARTS + ("sweep.PROCESS_MIN_CASES = 1\n" if processes else "")
    command = [sys.executable, "-c", setup + "from vbi.cli import main\n"
               "sys.exit(main(sys.argv[1:]))", "sweep", str(study_file), "--out", str(out),
               "--quiet"]
    running = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    try:
        assert running.stdout.readline() == "held\n"  # EOF if the sweep ended instead
        running.send_signal(signal.SIGINT)
        _, err = running.communicate(timeout=60)
    finally:
        running.kill()
    assert running.returncode == 130, err
    assert err == (f"vbi: interrupted; 3 of 80 chunks are in {parts.folder}: continue with "
                   "--resume\n")
    assert parts.read() is not None and parts.recorded() == parts.done() and \
        len(parts.done()) == 3 and not out.exists()
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    assert main(["sweep", str(study_file), "--out", str(whole), "--quiet"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(whole),
                                  check_exact=True)


# --- 4, 5. unfinished starts and finished runs ------------------------------------------------

@pytest.mark.parametrize("manifest", [None, b"", b'{"study_sha256": "0', b'{"parts": {}}'])
@pytest.mark.parametrize("resume", [False, True])
def test_a_parts_folder_without_a_valid_manifest_is_an_unfinished_start(
        reference, tmp_path, capsys, manifest, resume):
    path, table, _ = reference
    out = tmp_path / "results.parquet"
    parts = Parts(out)
    parts.folder.mkdir()
    if manifest is not None:
        parts.manifest_path.write_bytes(manifest)
    args = ["sweep", str(path), "--out", str(out), "--quiet"] + (["--resume"] if resume else [])
    assert main(args) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "has no valid manifest" in err and "starting over" in err
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_resume_of_a_finished_run_says_it_is_complete(reference, capsys):
    path, _, out = reference
    before = out.read_bytes(), out.stat().st_mtime_ns
    assert main(["sweep", str(path), "--out", str(out), "--resume"]) == 0
    assert f"{out} is complete (48 cases" in capsys.readouterr().out
    assert (out.read_bytes(), out.stat().st_mtime_ns) == before


def test_kills_during_assembly_resume_to_the_same_table(reference, tmp_path, capsys):
    path, table, done = reference
    study_file, out, parts = partial_run(tmp_path, chunks=range(16))
    # killed after the table was renamed into place, before its sidecar was written
    out.write_bytes(done.read_bytes())
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)
    assert not parts.folder.exists() and Path(f"{out}.json").exists()
    # killed after the sidecar, while the parts folder was being removed
    parts.folder.mkdir()
    parts.path(3).write_bytes(b"left over")
    assert main(["sweep", str(study_file), "--out", str(out), "--resume"]) == 0
    assert "is complete" in capsys.readouterr().out and not parts.folder.exists()
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_resume_onto_an_output_that_is_not_this_runs_table_is_refused(reference, tmp_path,
                                                                       capsys):
    path, _, done = reference
    out = tmp_path / "results.parquet"
    out.write_bytes(done.read_bytes()[:-1] + b"x")  # the sidecar's sha256 no longer matches
    Path(f"{out}.json").write_bytes(Path(f"{done}.json").read_bytes())
    assert main(["sweep", str(path), "--out", str(out), "--resume", "--quiet"]) == 2
    assert "exists (it is not this study's finished table); use --force" in \
        one_line(capsys.readouterr().err)


# --- 6. schedulers ----------------------------------------------------------------------------

@pytest.mark.parametrize("address", ["", "localhost:8786", "http://127.0.0.1:8786",
                                     "tcp://127.0.0.1", "tcp://127.0.0.1:0",
                                     "tcp://127.0.0.1:65536", "tcp://:8786",
                                     "tcp://127.0.0.1:8786/x", "tcp://127.0.0.1:port"])
def test_a_bad_scheduler_address_is_one_line_and_writes_nothing(tmp_path, capsys, address):
    path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet"),
                 "--scheduler", address]) == 2
    err = one_line(capsys.readouterr().err)
    assert f"--scheduler: {address!r} is not a scheduler address" in err
    assert list(tmp_path.iterdir()) == [path]


def sweep_against(tmp_path, port: int):
    path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
    start = time.monotonic()
    done = subprocess.run([*VBI, "sweep", str(path), "--out", str(tmp_path / "r.parquet"),
                           "--scheduler", f"tcp://127.0.0.1:{port}"],
                          capture_output=True, text=True, timeout=60)
    return done, time.monotonic() - start


def test_an_http_server_as_scheduler_fails_in_one_line_not_an_exabyte_allocation(tmp_path):
    class Quiet(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Quiet)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        done, elapsed = sweep_against(tmp_path, server.server_address[1])
    finally:
        server.shutdown()
    address = f"tcp://127.0.0.1:{server.server_address[1]}"
    assert done.returncode == 2 and elapsed < 15
    err = one_line(done.stderr)
    assert f"--scheduler: {address} " in err and "Dask scheduler" in err and "EiB" not in err


def test_a_scheduler_that_accepts_and_never_answers_fails_within_the_timeout(tmp_path):
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(8)
    held = []
    stop = threading.Event()

    def accept_and_sleep():
        listener.settimeout(0.2)
        while not stop.is_set():
            try:
                held.append(listener.accept()[0])
            except TimeoutError:
                pass

    thread = threading.Thread(target=accept_and_sleep, daemon=True)
    thread.start()
    try:
        done, elapsed = sweep_against(tmp_path, listener.getsockname()[1])
    finally:
        stop.set()
        thread.join()
        for s in held:
            s.close()
        listener.close()
    assert held  # it did accept the connection
    assert done.returncode == 2 and elapsed < 15
    err = one_line(done.stderr)
    assert "did not answer as a Dask scheduler within 4 s" in err


def test_a_scheduler_without_workers_fails_in_one_line(tmp_path, capsys, monkeypatch):
    from distributed import LocalCluster

    monkeypatch.setattr(sweep_cluster, "WORKERS_WAIT_S", 0.5)
    path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
    with LocalCluster(n_workers=0, protocol="tcp://", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet"),
                     "--scheduler", cluster.scheduler_address]) == 2
    err = one_line(capsys.readouterr().err)
    assert f"--scheduler: {cluster.scheduler_address} has no workers" in err


def test_tls_needs_credentials_and_security_needs_a_tls_scheduler(tmp_path, capsys):
    path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
    base = ["sweep", str(path), "--out", str(tmp_path / "r.parquet")]
    assert main([*base, "--scheduler", "tls://127.0.0.1:8786"]) == 2
    assert "needs TLS credentials; give --security FILE" in one_line(capsys.readouterr().err)
    security = write(tmp_path, "security.toml", 'tls_ca_file = "ca.pem"\n')
    assert main([*base, "--scheduler", "tcp://127.0.0.1:8786", "--security", str(security)]) == 2
    assert "is not a tls:// address" in one_line(capsys.readouterr().err)
    assert main([*base, "--workers", "2", "--security", str(security)]) == 2
    assert "--workers makes its own credentials" in one_line(capsys.readouterr().err)
    assert main([*base, "--scheduler", "tls://127.0.0.1:8786", "--security", str(security)]) == 2
    assert "ca.pem" in one_line(capsys.readouterr().err)  # names the missing file


def write_security(folder, security) -> Path:
    """A --security file (TOML, paths relative to it) holding `security`'s client PEMs."""
    (folder / "ca.pem").write_text(security.tls_ca_file)
    (folder / "client.pem").write_text(security.tls_client_cert)
    (folder / "client.key").write_text(security.tls_client_key)
    return write(folder, "security.toml", 'tls_ca_file = "ca.pem"\n'
                 'tls_client_cert = "client.pem"\ntls_client_key = "client.key"\n')


def test_a_remote_tls_cluster_with_a_security_file_gives_the_same_table(reference, tmp_path,
                                                                        capsys):
    from distributed.security import Security

    path, table, _ = reference
    client, cluster = sweep_cluster.local_cluster(1)  # stands for a remote TLS cluster
    try:
        address = cluster.scheduler_address
        assert address.startswith("tls://127.0.0.1:")
        good = write_security(tmp_path, cluster.security)
        out = tmp_path / "results.parquet"
        assert main(["sweep", str(path), "--out", str(out), "--quiet", "--scheduler", address,
                     "--security", str(good)]) == 0
        pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)
        strangers = tmp_path / "strangers"
        strangers.mkdir()
        bad = write_security(strangers, Security.temporary())
        assert main(["sweep", str(path), "--out", str(tmp_path / "other.parquet"), "--quiet",
                     "--scheduler", address, "--security", str(bad)]) == 2
        assert f"--scheduler: cannot reach {address}" in one_line(capsys.readouterr().err)
    finally:
        sweep_cluster.close(client, cluster)


# --- 7. the local cluster runs only our code ---------------------------------------------------

def listening_ports(pid: int) -> set[int]:
    """TCP ports process `pid` listens on (/proc/net/tcp{,6} LISTEN sockets it holds)."""
    inodes = {}
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            fields = line.split()
            if fields[3] == "0A":  # TCP_LISTEN
                inodes[fields[9]] = int(fields[1].rsplit(":", 1)[1], 16)
    ports = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if target.startswith("socket:[") and target[8:-1] in inodes:
            ports.add(inodes[target[8:-1]])
    return ports


def answers_http(port: int) -> bool:
    with socket.create_connection(("127.0.0.1", port), timeout=2) as s:
        s.sendall(b"GET / HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n")
        try:
            return s.recv(16).startswith(b"HTTP/")
        except (TimeoutError, ConnectionError):
            return False


def test_the_local_cluster_refuses_a_client_without_its_credentials_and_serves_no_http():
    from distributed import Client
    from distributed.security import Security

    before = listening_ports(os.getpid())
    client, cluster = sweep_cluster.local_cluster(2)
    try:
        address = cluster.scheduler_address
        assert client.submit(sum, [1, 2]).result(timeout=30) == 3  # with credentials: works
        info = client.scheduler_info()
        workers = {urlport(w): v["nanny"] for w, v in info["workers"].items()}
        # the cluster's processes listen on the scheduler's, nannies' and workers' ports only
        ours = listening_ports(os.getpid()) - before
        assert ours == {urlport(address)} | {urlport(n) for n in workers.values()}
        pids = client.run(os.getpid)
        assert set().union(*(listening_ports(p) for p in pids.values())) == set(workers)
        assert info["services"] == {} and all(w["services"] == {} for w in
                                               info["workers"].values())
        for port in ours | set(workers):
            assert port != 8787 and not answers_http(port)
        # without credentials: plain TCP, someone else's certificates, TLS without a client
        # certificate; every one is refused
        with pytest.raises(OSError):
            Client(address.replace("tls://", "tcp://"), timeout=3)
        with pytest.raises(OSError):
            Client(address, security=Security.temporary(), timeout=3)
        assert refuses_tls_without_a_certificate(urlport(address))
        assert all(refuses_tls_without_a_certificate(urlport(n)) for n in workers.values())
    finally:
        sweep_cluster.close(client, cluster)


def urlport(address: str) -> int:
    return int(address.rsplit(":", 1)[1])


def refuses_tls_without_a_certificate(port: int) -> bool:
    """A TLS client that shows no certificate (and checks none): does the server close the
    connection (an alert, or end of stream) instead of speaking Dask to it?"""
    context = ssl.create_default_context()
    context.check_hostname, context.verify_mode = False, ssl.CERT_NONE
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=3) as raw, \
                context.wrap_socket(raw) as tls:
            tls.sendall(b"\0" * 8)
            return tls.recv(8) == b""
    except (ssl.SSLError, ConnectionError):
        return True
    except TimeoutError:
        return False


# --- 8. budgets ------------------------------------------------------------------------------

def test_a_study_of_too_many_cases_is_refused_before_it_is_expanded(tmp_path, capsys):
    path = write(tmp_path, "huge.toml", STUDY.replace("road.realisations = 6",
                                                      "road.realisations = 1000000000"))
    start = time.monotonic()
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet")]) == 2
    assert time.monotonic() - start < 5
    err = one_line(capsys.readouterr().err)
    assert ("[axes] road.realisations: the study's number of cases (1000000000 x 8 of the "
            "other axes) would be 8e+09; the limit is 1e+07; raise it with --max-cases") in err
    path = write(tmp_path, "long.toml", "[axes]\nbridge.EI = {start = 1e9, stop = 1e10, "
                 "num = 1000000000000}\n")
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet")]) == 2
    assert "[axes] bridge.EI: 1e+12 values; an axis may list at most 100000" in \
        one_line(capsys.readouterr().err)
    path = write(tmp_path, "study.toml", STUDY)
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet"),
                 "--max-cases", "47"]) == 2
    assert "would be 48; the limit is 47" in one_line(capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["huge.toml", "long.toml", "study.toml"]
    doc = " ".join(study.__doc__.split())  # the limits the help text states are these
    assert f"at most {study.MAX_CASES // 10**6} million cases" in doc
    assert f"at most {study.MAX_AXIS_VALUES:,} values".replace(",", " ") in doc


def test_memory_estimate_of_a_case_matches_what_its_crossing_allocates():
    """held_bytes (the arrays a prepared case holds) against tracemalloc's count of what
    preparing a chunk of 12 cases allocated and kept (numpy reports to tracemalloc): the
    chunk's arrays counted once (its realisations share their configuration's bridge and
    grid), and the budget's bound, every case as if it shared nothing, above it."""
    s = study.parse(STUDY.replace("chunk = 3", "chunk = 12"))
    sweep.prepare_chunk(s, 0, 1)  # warm caches (kernels, eigenvalues, weightings)
    tracemalloc.start()
    rows, crossings = sweep.prepare_chunk(s, 1, 1)
    # less what vbi.road keeps for later cases (a few tables and phase draws, bounded)
    road.clear_kept_tables()
    road._random_phases.cache_clear()
    kept, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    seen = set()
    assert sum(sweep.held_bytes(c, seen=seen) for c in crossings) == pytest.approx(kept,
                                                                                  rel=0.15)
    assert sum(sweep.held_bytes(c) for c in crossings) >= kept


def test_chunks_beyond_the_memory_budget_are_refused_naming_the_chunk_that_fits(
        reference, tmp_path, capsys):
    path, table, _ = reference
    s = study.load(path)
    per_case = sweep.validate(s, 1).bytes_per_case
    budget = 7 * 3 * per_case  # 3 chunks in flight (one integrating, its copy, one ahead)
    out = tmp_path / "results.parquet"
    big = write(tmp_path, "big.toml", STUDY.replace("chunk = 3", "chunk = 12"))
    assert main(["sweep", str(big), "--out", str(out), "--max-memory", str(budget)]) == 2
    err = one_line(capsys.readouterr().err)
    assert "[study] chunk: 12 cases per chunk (3 chunks in memory at once" in err
    assert "allowed: chunk <= 7" in err and not out.exists()
    fits = write(tmp_path, "fits.toml", STUDY.replace("chunk = 3", "chunk = 7"))
    assert main(["sweep", str(fits), "--out", str(out), "--max-memory", str(budget),
                 "--quiet"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_too_many_part_files_get_a_larger_chunk_and_the_same_table(reference, tmp_path,
                                                                    capsys, monkeypatch):
    path, table, _ = reference
    monkeypatch.setattr(sweep, "MAX_PARTS", 4)
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    assert ("[study] chunk: 3 cases per chunk would write 16 part files (the limit is 4); "
            "using chunk = 12") in capsys.readouterr().err
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)
    assert json.loads(Path(f"{out}.json").read_text())["chunk"] == 12
    # and if the larger chunk does not fit in memory: a clear refusal (4 MiB: a single
    # crossing's road table, about 3.5 MiB, still fits)
    assert main(["sweep", str(path), "--out", str(tmp_path / "r.parquet"), "--quiet",
                 "--max-memory", "4M"]) == 2
    assert "need chunk >= 12 to stay within 4 part files" in capsys.readouterr().err


def test_workers_are_capped_at_what_the_machine_can_run(reference, tmp_path, capsys,
                                                        monkeypatch):
    monkeypatch.setattr(sweep_cluster, "cores", lambda: 64)
    monkeypatch.setattr(sweep_cluster.resource, "getrlimit", lambda _: (300, 4096))
    assert sweep_cluster.worker_limit() == (10, "64 cores, open-file limit 300")  # (300-128)/16
    monkeypatch.setattr(sweep_cluster.resource, "getrlimit", lambda _: (100000, 100000))
    assert sweep_cluster.worker_limit()[0] == 64
    monkeypatch.setattr(sweep_cluster, "worker_limit", lambda: (1, "1 core, open-file limit 9"))
    path, table, _ = reference
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--workers", "10000"]) == 0
    assert ("--workers: 10000 is more than this machine can run (1 core, open-file limit 9); "
            "using 1") in capsys.readouterr().err
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_a_large_grid_is_validated_at_its_corners_and_an_even_sample(tmp_path):
    # 72 and 144 km/h: the fastest speed breaks the road-resolution check at dt = 1 ms
    s = study.parse("[axes]\nbridge.EI = {start = 4e9, stop = 4e11, num = 50}\n"
                    "vehicle.speed_kmh = {start = 72, stop = 144, num = 40}\n")
    assert s.n_configurations == 2000
    indices = sweep.sample(s, 60)
    assert len(indices) <= 60 and {0, 39, 1960, 1999} <= set(indices)
    with pytest.raises(InputError, match="vehicle.speed_kmh = 144.0.*too coarse"):
        sweep.validate(s, 1, limit=4)  # the four corners: two have the fastest speed
    ok = study.parse("[axes]\nbridge.EI = {start = 4e9, stop = 4e11, num = 50}\n"
                     "vehicle.speed_kmh = {start = 36, stop = 72, num = 40}\n")
    assert sweep.validate(ok, 1, limit=8).validated == 8


def test_an_output_that_could_not_be_written_is_refused_before_any_work(tmp_path, capsys):
    """--out is checked as every writing command's output (files.check_writable): a FIFO
    or a folder is refused in one line, and nothing is started (no lock, no parts)."""
    path = write(tmp_path, "study.toml", STUDY)
    fifo = tmp_path / "results.parquet"
    os.mkfifo(fifo)
    assert main(["sweep", str(path), "--out", str(fifo), "--quiet"]) == 2
    assert "exists and is not a regular file (a FIFO, device or socket)" in one_line(
        capsys.readouterr().err)
    folder = tmp_path / "folder.parquet"
    folder.mkdir()
    assert main(["sweep", str(path), "--out", str(folder), "--quiet"]) == 2
    assert f"--out: {folder} is an existing folder; allowed: a file name" in one_line(
        capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder.parquet", "results.parquet",
                                                         "study.toml"]


@pytest.mark.parametrize("missing, option, needs", [
    (("tqdm",), [], "vbi sweep needs tqdm, which is not installed; install it with "
                    "pip install 'vbi[study]'"),
    (("pyarrow", "pandas"), [], "vbi sweep needs pyarrow and pandas, which are not installed; "
                                "install them with pip install 'vbi[study]'"),
    (("pyarrow", "pandas", "tqdm"), [], "vbi sweep needs pyarrow, pandas and tqdm, which are"),
    (("distributed",), ["--workers", "2"], "--workers needs distributed, which is not "
                                           "installed; install it with pip install 'vbi[study]'"),
    (("distributed",), ["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler needs distributed"),
])
def test_a_sweep_without_the_study_extra_is_refused_before_anything_is_written(
        tmp_path, capsys, monkeypatch, missing, option, needs):
    """What `make simulate` installs has no study extra: `vbi sweep` names the packages it
    lacks and the extra in one line (exit 2), before the study is read: no lock, no parts
    folder (it used to end in a ModuleNotFoundError at the progress bar, its parts begun)."""
    for module in missing:
        monkeypatch.setitem(sys.modules, module, None)  # find_spec and import: not there
    path = write(tmp_path, "study.toml", STUDY)
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet", *option]) == 2
    assert needs in one_line(capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]


def test_the_sweep_freezes_its_heap_for_the_run_only(reference, tmp_path, monkeypatch):
    """The objects alive after the validation are kept out of the collector while the
    chunks run (a full collection skips them; forked workers do not write to the pages
    they share), and given back when the sweep ends: a process that runs sweeps one after
    another collects their garbage as before; a caller's own freeze is left alone."""
    import gc

    seen = []
    execute_before = sweep._execute

    def watching(*args, **kwargs):
        seen.append(gc.get_freeze_count())
        return execute_before(*args, **kwargs)

    monkeypatch.setattr(sweep, "_execute", watching)
    path, table, _ = reference
    assert gc.get_freeze_count() == 0
    out = tmp_path / "again.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    assert seen and min(seen) > 1000 and gc.get_freeze_count() == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table)
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with processes.frozen_heap():
            assert gc.get_freeze_count() == frozen
        assert gc.get_freeze_count() == frozen
    finally:
        gc.unfreeze()
