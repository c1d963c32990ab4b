"""Results that other tools read: a plain CSV (pandas), netCDF (xarray, and scipy's own
netCDF reader), MATLAB (scipy.io.loadmat), all loaded back with typed metadata; written
atomically with the umask's mode; a short repr."""

import errno
import json
import os
import sys
import tomllib

import numpy as np
import pytest

from vbi import params
from vbi.cli import main
from vbi.errors import InputError
from vbi.result import Result, matlab_names, sidecar_path


@pytest.fixture
def result():
    """A small run: 5 steps of 1 ms, typed metadata, the scenario's TOML."""
    t = np.arange(6) * 1e-3
    columns = {"time": t, "x_front": 20.0 * t, "y_s2_ddot": np.sin(t * 1e3) / 3,
               "q_1": np.cos(t) * 1e-5, "tyre_force_1": 11608.14 + t}
    meta = dict(model="half_car", n_modes=4, dt_s=1e-3, bridge_length_m=100.0,
                kernel_hash="ab12", scenario_toml=params.dumps(params.Scenario()))
    return Result(columns, meta)


def same(a: Result, b: Result):
    assert set(a.names) == set(b.names)
    for n in a.names:
        np.testing.assert_array_equal(a[n], b[n])  # bit for bit
    assert a.meta == b.meta
    assert all(type(a.meta[k]) is type(b.meta[k]) for k in a.meta), b.meta


def test_csv_is_plain_for_pandas_with_typed_metadata_in_a_sidecar(tmp_path, result):
    import pandas as pd

    path = result.save(tmp_path / "run.csv")
    frame = pd.read_csv(path)  # the README's line, no options
    assert list(frame.columns) == ["time [s]", "x_front [m]", "y_s2_ddot [m/s^2]",
                                   "q_1 [m kg^(1/2)]", "tyre_force_1 [N]"]
    np.testing.assert_array_equal(frame["y_s2_ddot [m/s^2]"], result["y_s2_ddot"])
    meta = json.loads(sidecar_path(path).read_text())
    assert meta["n_modes"] == 4 and meta["dt_s"] == 1e-3 and meta["units"]["q_1"] == "m kg^(1/2)"
    same(Result.load(path), result)


def test_csv_and_a_sidecar_of_another_run_are_refused(tmp_path, result):
    path = result.save(tmp_path / "run.csv")
    sidecar = sidecar_path(path).read_text()
    result.columns["time"] = result.time + 1.0
    result.save(path)
    sidecar_path(path).write_text(sidecar)  # a kill between the two renames, say
    with pytest.raises(InputError, match="sha256 differs"):
        Result.load(path)


def test_npz_round_trip_keeps_metadata_types(tmp_path, result):
    same(Result.load(result.save(tmp_path / "run.npz")), result)


def test_netcdf_is_read_by_xarray_and_by_scipys_own_reader(tmp_path, result):
    from scipy.io import netcdf_file

    path = result.save(tmp_path / "run.nc")
    same(Result.load(path), result)
    with netcdf_file(path, "r", mmap=False) as nc:  # an independent netCDF 3 reader
        assert nc.variables["time"].dimensions == ("time",)
        assert nc.variables["y_s2_ddot"].units == b"m/s^2"
        np.testing.assert_array_equal(nc.variables["tyre_force_1"][:], result["tyre_force_1"])
        assert nc.model == b"half_car"


def test_to_xarray_has_time_units_and_the_scenario(result):
    ds = result.to_xarray()
    assert ds["y_s2_ddot"].dims == ("time",) and ds["time"].attrs["units"] == "s"
    assert ds["y_s2_ddot"].attrs["units"] == "m/s^2" and ds["x_front"].attrs["units"] == "m"
    np.testing.assert_array_equal(ds["x_front"].values, result["x_front"])
    scenario = params.from_dict(tomllib.loads(ds.attrs["scenario_toml"]))
    assert scenario == params.Scenario()
    assert ds.attrs["n_modes"] == 4


def test_to_pandas_is_indexed_by_time_with_units(result):
    frame = result.to_pandas()
    assert frame.index.name == "time"
    np.testing.assert_array_equal(frame.index.to_numpy(), result.time)
    np.testing.assert_array_equal(frame["q_1"].to_numpy(), result["q_1"])
    assert frame.attrs["units"]["tyre_force_1"] == "N" and frame.attrs["model"] == "half_car"


def test_mat_file_loads_in_scipy_as_matlab_would(tmp_path, result):
    from scipy.io import loadmat

    path = result.save(tmp_path / "run.mat")
    mat = loadmat(path)  # default options, as a MATLAB user's script would read it
    assert mat["y_s2_ddot"].shape == (6, 1)  # column vectors
    np.testing.assert_array_equal(mat["y_s2_ddot"][:, 0], result["y_s2_ddot"])
    assert mat["units"]["q_1"][0, 0][0] == "m kg^(1/2)"
    assert mat["meta"]["model"][0, 0][0] == "half_car"
    same(Result.load(path), result)


def test_matlab_names_are_valid_identifiers_and_unique():
    names = matlab_names(["time", "1st", "a-b", "a_b", "x" * 80, "x" * 70])
    assert names["time"] == "time" and names["1st"] == "v_1st" and names["a-b"] == "a_b"
    assert names["a_b"] != names["a-b"]
    assert len(set(names.values())) == 6
    for safe in names.values():
        assert len(safe) <= 63 and safe[0].isalpha() and safe.replace("_", "").isalnum()


def test_outputs_get_the_umask_mode(tmp_path, result):
    old = os.umask(0o022)
    try:
        for suffix in (".npz", ".csv", ".nc", ".mat"):
            path = result.save(tmp_path / f"run{suffix}")
            assert path.stat().st_mode & 0o777 == 0o644, suffix
        assert sidecar_path(tmp_path / "run.csv").stat().st_mode & 0o777 == 0o644
    finally:
        os.umask(old)


def test_full_disk_keeps_an_existing_result(tmp_path, result, monkeypatch):
    path = tmp_path / "run.npz"
    path.write_bytes(b"precious")

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(np, "savez", full)
    with pytest.raises(InputError, match="--out: cannot write .* No space left on device"):
        result.save(path)
    assert path.read_bytes() == b"precious" and os.listdir(tmp_path) == ["run.npz"]


def test_repr_is_one_short_line(result):
    text = repr(result)
    assert text == ("Result(half_car, 0.005 s, 5 steps, 5 columns: time, x_front, y_s2_ddot, "
                    "q_1, tyre_force_1)")


def test_netcdf_without_xarray_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "xarray", None)  # import xarray raises ImportError
    assert main(["simulate", "--out", str(tmp_path / "run.nc")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "needs xarray" in err and "vbi[io]" in err
    assert os.listdir(tmp_path) == []


def test_bad_output_paths_are_refused_before_the_run_naming_their_option(tmp_path, capsys):
    (tmp_path / "run.npz").mkdir()
    assert main(["simulate", "--out", str(tmp_path / "run.npz")]) == 2
    assert "--out:" in capsys.readouterr().err
    assert main(["simulate", "--plot", str(tmp_path / "run.jpg")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vbi: error: --plot:") and "must end in .png or .pdf or .svg" in err
    assert main(["simulate", "--plot", str(tmp_path / "no" / "run.png")]) == 2
    assert capsys.readouterr().err.startswith("vbi: error: --plot: folder")


def test_simulate_writes_a_mat_file(tmp_path, capsys):
    from scipy.io import loadmat

    assert main(["simulate", "--out", str(tmp_path / "run.mat")]) == 0
    capsys.readouterr()
    mat = loadmat(tmp_path / "run.mat", squeeze_me=True)
    assert mat["meta"]["model"].item() == "half_car"
    assert mat["time"][-1] == pytest.approx((100 + 1.271 + 1.716) / 20, rel=1e-12)


def test_simulate_plots_vector_svg_and_pdf(tmp_path, capsys):
    assert main(["simulate", "--plot", str(tmp_path / "run.svg")]) == 0
    assert main(["simulate", "--plot", str(tmp_path / "run.pdf")]) == 0
    capsys.readouterr()
    assert "<svg" in (tmp_path / "run.svg").read_text()
    assert (tmp_path / "run.pdf").read_bytes()[:5] == b"%PDF-"
    assert sorted(os.listdir(tmp_path)) == ["run.pdf", "run.svg"]


def test_derived_columns_are_made_once_when_read_and_a_run_keeps_the_scenario_it_ran(tmp_path):
    """A run's derived columns (road under the contacts, bridge outputs, static response)
    are Deferred: made at the first read, then kept; pickling and saving make them all; the
    scenario's TOML is the one that ran, whatever changes the scenario later."""
    import pickle

    from vbi.crossing import Crossing

    scenario = params.Scenario().replace(**{"bridge.L": 20.0, "run.run_out": 0.0,
                                            "road.class": "B"})
    crossing = Crossing(scenario)
    run = crossing.run()
    scenario.road.class_ = "E"
    assert 'class = "B"' in run.meta["scenario_toml"]
    first = run["deflection_x10"]
    assert run["deflection_x10"] is first
    modal = np.column_stack([run[f"q_{j}"] for j in range(1, crossing.n_modes + 1)])
    np.testing.assert_array_equal(first, crossing.bridge.deflection([10.0], modal)[:, 0])
    np.testing.assert_array_equal(run["static_deflection_x10"],
                                  crossing.static_response()[:, 0])
    for loaded in (pickle.loads(pickle.dumps(run)), Result.load(run.save(tmp_path / "r.npz"))):
        assert set(loaded.names) == set(run.names)
        for name in run.names:
            np.testing.assert_array_equal(loaded[name], run[name], err_msg=name)
        assert dict(loaded.meta) == dict(run.meta)
