"""`vbi sweep`: the grid and its seeds, the table, resuming after a kill, Dask, bad input."""

import hashlib
import json
import multiprocessing
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from vbi import __version__, batch, processes, road, study
from vbi.cli import main
from vbi.crossing import Crossing
from vbi.errors import InputError
from vbi.generated import half_car
from vbi.sweep import Parts, provenance, run_chunk, validate

VBI = [sys.executable, "-m", "vbi.cli"]
ROOT = Path(__file__).resolve().parent.parent

#: 2 x 2 x 2 x 6 = 48 cases in 16 chunks of 3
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


def write(folder, name, text):
    path = folder / name
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """(study path, table) of one uninterrupted local run of STUDY."""
    folder = tmp_path_factory.mktemp("reference")
    path = write(folder, "study.toml", STUDY)
    out = folder / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    return path, pd.read_parquet(out), out


def test_grid_is_the_row_major_product_with_seeds_spawned_by_case_index():
    s = study.parse(STUDY)
    assert s.shape == (2, 2, 2, 6) and s.n_cases == 48 and s.n_chunks == 16
    children = np.random.SeedSequence(7).spawn(48)
    for i in (0, 1, 7, 47):
        row, scenario = s.case(i)
        ei, road_class, speed, realisation = np.unravel_index(i, s.shape)
        assert row["bridge.EI [N m^2]"] == [4e9, 4e11][ei] == scenario.bridge.EI
        assert row["road.class [-]"] == ["A", "C"][road_class] == scenario.road.class_
        assert row["vehicle.speed_kmh [km/h]"] == [54.0, 90.0][speed]
        assert row["road.realisation [-]"] == realisation
        expected = int(children[i].generate_state(1, np.uint64)[0]) >> 11
        assert row["road.seed [-]"] == expected == scenario.road.seed
    common = study.parse(STUDY + "common_roads = true\n")
    seeds = {common.case(i)[1].road.seed for i in range(0, 48, 6)}  # realisation 0 everywhere
    assert len(seeds) == 1
    assert len({s.case(i)[1].road.seed for i in range(48)}) == 48


def test_a_cases_scenario_is_the_base_with_its_axis_values_and_seed(monkeypatch):
    """Study.case keeps its configurations' scenarios (SCENARIOS_KEPT, the most recently
    used) and gives each realisation its own copy with its seed: equal to the base with
    every override applied (the definition), in any order of the cases."""
    monkeypatch.setattr(study, "SCENARIOS_KEPT", 2)
    s = study.parse(STUDY)
    for i in [*range(48), 47, 0, 13, 13, 30, 2]:
        _, scenario = s.case(i)
        *index, realisation = np.unravel_index(i, s.shape)
        overrides = {a.name: a.values[k] for a, k in zip(s.axes, index, strict=True)}
        overrides["road.seed"] = s.road_seed(i, int(realisation))
        assert scenario == s.base.replace(**overrides)
        assert len(s._scenarios) <= 2
    first, again = s.case(5)[1], s.case(5)[1]
    first.road.seed = 1  # a copy per call: changing one changes no other
    assert again.road.seed == s.road_seed(5, 5) != 1
    with pytest.raises(InputError, match="road.seed: -1 is not allowed"):
        s.base.with_road_seed(-1)


def test_grid_index_is_numpys_row_major_unravel_and_refuses_cases_outside():
    for shape in [(3,), (2, 3, 4), (5, 1, 2), (1,)]:
        for i in range(int(np.prod(shape))):
            assert study.grid_index(i, shape) == [int(k) for k in np.unravel_index(i, shape)]
        for outside in (-1, int(np.prod(shape))):
            with pytest.raises(IndexError, match=f"case {outside} is outside"):
                study.grid_index(outside, shape)


def test_table_rows_equal_single_runs_with_units_and_provenance(reference):
    path, table, out = reference
    assert len(table) == 48
    assert list(table.columns[:6]) == ["case [-]", "bridge.EI [N m^2]", "road.class [-]",
                                       "vehicle.speed_kmh [km/h]", "road.realisation [-]",
                                       "road.seed [-]"]
    assert all(c.endswith("]") for c in table.columns)
    s = study.parse(path.read_text())
    for i in (5, 42):
        _, scenario = s.case(i)
        result = Crossing(scenario).run()
        row = table.iloc[i]
        assert row["y_s2_ddot_peak [m/s^2]"] == pytest.approx(
            np.abs(result["y_s2_ddot"]).max(), rel=1e-12)
        assert row["y_a_ddot_rms [m/s^2]"] == pytest.approx(
            np.sqrt(np.mean(result["y_a_ddot"] ** 2)), rel=1e-12)
        assert row["tyre_force_2_min [N]"] == pytest.approx(result["tyre_force_2"].min(),
                                                            rel=1e-12)
    meta = json.loads(pq.read_schema(out).metadata[b"vbi"])
    sidecar = json.loads(out.with_name(out.name + ".json").read_text())
    assert meta == {k: v for k, v in sidecar.items() if k != "table_sha256"}
    assert sidecar["table_sha256"] == hashlib.sha256(out.read_bytes()).hexdigest()
    assert meta["study_toml"] == STUDY and meta["vbi_version"] == __version__
    assert meta["kernels"] == {"vbi.generated.half_car": half_car.INPUT_HASH}
    assert not Parts(out).folder.exists()


def test_parts_are_gathered_into_row_groups_of_the_same_rows(reference, tmp_path,
                                                               monkeypatch):
    # the writer keeps each row group's metadata until it closes (memory grew with the
    # number of parts): parts of 3 rows gathered into row groups of >= 10 rows (4 parts
    # each), the same table as the reference's single row group
    from vbi import sweep_parts

    path, table, out = reference
    assert pq.ParquetFile(out).metadata.num_row_groups == 1  # 48 rows < ROW_GROUP_ROWS
    monkeypatch.setattr(sweep_parts, "ROW_GROUP_ROWS", 10)
    small = tmp_path / "small.parquet"
    assert main(["sweep", str(path), "--out", str(small), "--quiet"]) == 0
    groups = pq.ParquetFile(small).metadata
    assert [groups.row_group(g).num_rows for g in range(groups.num_row_groups)] == \
        [12, 12, 12, 12]
    pd.testing.assert_frame_equal(pd.read_parquet(small), table)


def test_csv_output_holds_the_same_table_with_a_progress_bar(reference, tmp_path, capsys):
    path, table, _ = reference
    out = tmp_path / "results.csv"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "48/48" in err and "case/s" in err  # tqdm: cases done, rate (and ETA)
    back = pd.read_csv(out, dtype={"road.seed [-]": np.uint64})
    pd.testing.assert_frame_equal(back, table, check_dtype=False, check_exact=True)
    assert json.loads((tmp_path / "results.csv.json").read_text())["n_cases"] == 48


def test_sweep_killed_midway_resumes_to_the_uninterrupted_table(tmp_path):
    # 240 cases in 40 chunks: a second or more of work, so the kill lands midway
    text = STUDY.replace("road.realisations = 6", "road.realisations = 30").replace(
        "chunk = 3", "chunk = 6")
    study_file = write(tmp_path, "study.toml", text)
    out, whole = tmp_path / "results.parquet", tmp_path / "whole.parquet"
    parts = Parts(out)
    sweep = subprocess.Popen([*VBI, "sweep", str(study_file), "--out", str(out), "--quiet"],
                             stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not parts.done() and sweep.poll() is None and time.monotonic() < deadline:
        time.sleep(0.002)
    sweep.send_signal(signal.SIGKILL)
    sweep.wait()
    assert sweep.returncode == -signal.SIGKILL
    finished = parts.done()
    assert 0 < len(finished) < 40 and not out.exists()
    assert Path(f"{out}.lock").exists()  # left by the killed sweep; the OS released its lock
    unfinished = out.parent / f".{out.name}.vbi-tmp-{sweep.pid}"
    assert unfinished.is_file()  # its table, written as the parts came in
    # a plain rerun neither overwrites nor resumes silently
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet"]) == 2
    assert main(["sweep", str(study_file), "--out", str(out), "--quiet", "--resume"]) == 0
    assert not unfinished.exists()  # a dead process's temporary, removed by the next run
    assert main(["sweep", str(study_file), "--out", str(whole), "--quiet"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(whole),
                                  check_exact=True)


def partial_run(folder, text=STUDY):
    """A study file and a partial run of it (chunk 0 done), as a killed sweep leaves them."""
    study_file = write(folder, "study.toml", text)
    out = folder / "results.parquet"
    s = study.load(study_file)
    parts = Parts(out)
    parts.start(provenance(s))
    parts.write(0, run_chunk(s, 0, threads=1)[0])
    parts.flush()
    return study_file, out, parts


def test_resume_refuses_a_study_file_changed_since_the_partial_run(tmp_path, capsys):
    study_file, out, parts = partial_run(tmp_path)
    study_file.write_text(STUDY.replace("4e11", "4e10"))
    assert main(["sweep", str(study_file), "--out", str(out), "--resume"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "has changed since the partial run" in err
    assert parts.done() == {0} and not out.exists()


def test_resume_refuses_a_partial_run_made_by_other_vbi_sources(tmp_path, capsys):
    study_file, out, parts = partial_run(tmp_path)
    manifest = json.loads(parts.manifest_path.read_text())
    parts.manifest_path.write_text(json.dumps(dict(manifest, vbi_sources_sha256="0" * 64)))
    assert main(["sweep", str(study_file), "--out", str(out), "--resume"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "used vbi_sources_sha256 = 000" in err


def test_existing_output_is_kept_without_force(reference, tmp_path, capsys):
    path, table, _ = reference
    out = tmp_path / "results.parquet"
    out.write_bytes(b"precious")
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 2
    assert "exists; use --force" in capsys.readouterr().err
    assert out.read_bytes() == b"precious"
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--force"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_local_dask_cluster_of_two_workers_gives_the_same_table(reference, tmp_path):
    path, table, _ = reference
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet", "--workers", "2"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


@pytest.mark.parametrize("fork, other_thread, method", [
    (True, False, "fork"), (True, True, "forkserver"), (False, False, "forkserver")])
def test_chunks_run_in_worker_processes_give_the_same_table(reference, tmp_path,
                                                            monkeypatch, fork, other_thread,
                                                            method):
    """A large study's chunks run whole in a pool of worker processes (sweep.chunk_
    processes, forced here for the 48 cases in 16 chunks): the table is the thread path's,
    bit for bit, whatever order the parts come back in; forked from the sweep's process
    (processes.FORK, Linux) unless another Python thread runs in it (or numba's thread pool
    was started), else from a forkserver (both in fresh processes: test_sweep_faults.py's
    caller-output test)."""
    import threading

    from vbi import sweep

    if method == "forkserver" and "forkserver" not in multiprocessing.get_all_start_methods():
        pytest.skip("no forkserver here")
    path, table, _ = reference
    monkeypatch.setattr(sweep, "PROCESS_MIN_CASES", 1)
    monkeypatch.setattr(sweep, "_cores", lambda: 2)
    monkeypatch.setattr(processes, "FORK", fork)
    assert sweep.chunk_processes(study.load(path)) == 2
    started = []
    start = sweep.start_processes

    def recorded(s, n):
        pool = start(s, n)
        started.append((n, pool._mp_context.get_start_method()))
        return pool

    monkeypatch.setattr(sweep, "start_processes", recorded)
    out = tmp_path / "results.parquet"
    if not processes.can_fork():  # an earlier test here left a thread (Dask's offload thread)
        method = "forkserver"  # or started numba's thread pool
    release = threading.Event()
    waiting = threading.Thread(target=release.wait)
    if other_thread:
        waiting.start()
    try:
        assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    finally:
        release.set()
    assert started == [(2, method)]
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)
    # small studies and one core stay in this process
    monkeypatch.setattr(sweep, "PROCESS_MIN_CASES", 49)
    assert sweep.chunk_processes(study.load(path)) == 0
    monkeypatch.setattr(sweep, "PROCESS_MIN_CASES", 1)
    monkeypatch.setattr(sweep, "_cores", lambda: 1)
    assert sweep.chunk_processes(study.load(path)) == 0


def test_configurations_are_prepared_once_across_chunks(reference, tmp_path, monkeypatch):
    """A sweep keeps its configurations' Crossings from chunk to chunk (batch.prepare's
    templates): the 48 cases of 8 configurations in 16 chunks of 3 prepare 8 Crossings in
    full (not one per chunk: 16), and the table is the reference's (each chunk preparing
    its own), bit for bit."""
    from vbi import batch

    path, table, _ = reference
    made = []
    prepared = batch._prepared
    monkeypatch.setattr(batch, "_prepared", lambda s: made.append(s) or prepared(s))
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    assert len(made) == 8 + 8  # the validation's 8 up front, then once per configuration
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


AXES = "[axes]\n"
BAD = [
    (AXES + "bridge.EJ = [4e9]\n", "[axes] bridge.EJ: unknown parameter; did you mean "
                                   "'bridge.EI'?"),
    (AXES + "road.realisation = 10\n", "did you mean 'road.realisations'?"),
    (AXES + "bridge.EI = []\n", "[axes] bridge.EI: the axis is empty"),
    (AXES + "vehicle.speed_kmh = {start = 36, stop = 72, num = 0}\n", "the axis is empty"),
    (AXES + 'bridge.EI = [4e9, "stiff"]\n', "bridge.EI: 'stiff' is not allowed"),
    (AXES + "bridge.modes = [4, 4.5]\n", "bridge.modes: 4.5 is not allowed"),
    (AXES + "bridge.EI = [4e9, -1.0]\n", "bridge.EI: -1.0 N m^2 is not allowed; it must "
                                         "be >= 1"),
    (AXES + 'road.class = ["A", "Z"]\n', "road.class: 'Z' is not one of"),
    (AXES + "road.realisations = 0\n", "road.realisations: 0 is not allowed"),
    # the step-size checks of a single run, for the combination that breaks them
    (AXES + "vehicle.speed_kmh = [72, 144]\n", "run.dt: 0.001 s is too coarse"),
    # the ISO 2631-1 weightings need >= 250 Hz (a smooth road passes the road check)
    ('[road]\nclass = "smooth"\n[axes]\nrun.dt = [1e-3, 5e-3]\n',
     "run.dt: 0.005 s samples the accelerations at 200"),
    ("[study]\nmetrics = [\"comfrot\"]\n", "did you mean 'comfort'?"),
    ("[study]\nchunk = 0\n", "[study] chunk: 0 is not allowed"),
    (AXES + "road.seed = [1, 2]\nroad.realisations = 3\n", "[axes] road.seed: not allowed "
                                                          "with road.realisations"),
]


@pytest.mark.parametrize("text, message", BAD)
def test_bad_study_is_one_line_exit_2_and_writes_nothing(tmp_path, capsys, text, message):
    path = write(tmp_path, "bad.toml", text)
    out = tmp_path / "results.parquet"
    assert main(["sweep", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vbi: error: ") and err.count("\n") == 1
    assert message in err
    assert list(tmp_path.iterdir()) == [path]


def test_unreachable_scheduler_fails_in_one_line_within_10_s(tmp_path):
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    path = write(tmp_path, "study.toml", "[axes]\nbridge.EI = [4e9]\n")
    # what a process pays before it can try the scheduler (imports), measured beside it, so
    # that a loaded machine's slow start is not counted as waiting for the scheduler
    start = time.monotonic()
    subprocess.run([sys.executable, "-c", "import vbi.cli, vbi.sweep, distributed"],
                   check=True, timeout=60)
    imports = time.monotonic() - start
    start = time.monotonic()
    done = subprocess.run([*VBI, "sweep", str(path), "--out", str(tmp_path / "r.parquet"),
                           "--scheduler", f"tcp://127.0.0.1:{port}"],
                          capture_output=True, text=True, timeout=60)
    assert time.monotonic() - start - imports < 10
    assert done.returncode == 2
    assert done.stderr.startswith("vbi: error: --scheduler: ")  # refused, or no answer
    assert f"tcp://127.0.0.1:{port}" in done.stderr
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr


def test_batch_columns_follow_the_study_metrics():
    kernel = half_car
    assert batch.metric_columns(kernel, 1, ("tyres",)) == [
        "tyre_force_1_min [N]", "tyre_force_2_min [N]", "tyre_force_1_lift_offs [-]",
        "tyre_force_2_lift_offs [-]", "tyre_force_1_airborne [s]", "tyre_force_2_airborne [s]",
        "lift_off [-]"]
    assert batch.metric_columns(kernel, 2, ("deflection",)) == [
        "deflection_1_peak [m]", "deflection_1_static_peak [m]", "deflection_2_peak [m]",
        "deflection_2_static_peak [m]", "daf_1 [-]", "daf_2 [-]"]


@pytest.mark.parametrize("together", [False, True])
def test_the_million_on_common_roads_gives_each_case_its_single_run(together, monkeypatch):
    # examples/million.toml with 2 realisations (40 cases, one chunk): the 20 cases of a
    # realisation are consecutive and share its seed; through the sweep's chunk (shared,
    # class-scaled road tables; one case per kernel call, or four, as the full study runs)
    # a case's metrics are those of its own single run
    monkeypatch.setattr(batch, "TOGETHER_MIN_CASES", 40 if together else 41)
    text = (ROOT / "examples" / "million.toml").read_text()
    s = study.parse(text.replace("road.realisations = 50000", "road.realisations = 2")
                    .replace("chunk = 250", "chunk = 40"))
    assert s.n_cases == 40 and s.common_roads
    assert len({s.case(i)[1].road.seed for i in range(20)}) == 1
    assert s.case(19)[1].road.seed != s.case(20)[1].road.seed
    frame = pd.DataFrame(run_chunk(s, 0, threads=2)[0])
    for i in (1, 4, 23):  # class B and E after class A of realisation 0; realisation 1
        _, scenario = s.case(i)
        road.clear_kept_tables()  # the single run makes its own table
        result = Crossing(scenario).run()
        row = frame.iloc[i]
        assert row["y_s1_ddot_peak [m/s^2]"] == pytest.approx(
            np.abs(result["y_s1_ddot"]).max(), rel=1e-12)
        assert row["tyre_force_1_min [N]"] == pytest.approx(result["tyre_force_1"].min(),
                                                            rel=1e-12)


def test_example_studies_are_valid_and_the_readme_one_has_10000_crossings():
    big = study.load(ROOT / "examples" / "study.toml")
    assert big.n_cases == 10_000 and big.base.run.dt == 1e-3
    assert validate(big, threads=2).validated == 100  # every step-size check of a single run
    assert study.load(ROOT / "examples" / "small_study.toml").n_cases == 24


def test_the_progress_bar_starts_no_thread(capsys):
    """vbi.progress.progress_bar: a visible tqdm bar on stderr, without the monitor thread
    plain tqdm starts with its first bar and keeps (a sweep forks its workers only when no
    other thread runs: sweep.start_processes)."""
    import threading

    from vbi.progress import progress_bar

    before = set(threading.enumerate())
    bar = progress_bar(total=3, unit="case", desc="study", mininterval=0)
    for _ in range(3):
        bar.update()
    during = set(threading.enumerate())
    bar.close()
    assert during == before == set(threading.enumerate())
    assert "study: 100%" in capsys.readouterr().err
