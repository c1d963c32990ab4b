"""The command line end to end, and every kind of bad input of the issue (section 6)."""

import subprocess
import sys

import numpy as np
import pytest

from vbi.cli import main
from vbi.result import Result

VBI = [sys.executable, "-m", "vbi.cli"]


def run_cli(*args, cwd=None):
    return subprocess.run([*VBI, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def test_simulate_end_to_end_writes_loadable_results_and_plot(tmp_path):
    out, csv_out, png = tmp_path / "run.npz", tmp_path / "run.csv", tmp_path / "run.png"
    done = run_cli("simulate", "--out", str(out), "--plot", str(png))
    assert done.returncode == 0, done.stderr
    for label in ("driver seat", "passenger seat", "body bounce", "front axle",
                  "bridge", "contact force"):
        assert label in done.stdout
    result = Result.load(out)
    assert result.meta["model"] == "half_car"
    # the run spans front axle at the entrance to rear axle leaving: t3 = (L + b1 + b2) / v
    assert result.time[-1] == pytest.approx((100 + 1.271 + 1.716) / 20, rel=1e-12)
    assert result["x_front"][0] == pytest.approx(0.0, abs=1e-12)
    # the printed passenger-seat peak is the saved history's peak
    line = next(ln for ln in done.stdout.splitlines() if ln.startswith("passenger seat"))
    assert float(line.split()[2]) == pytest.approx(np.abs(result["y_s2_ddot"]).max(), rel=1e-3)
    assert png.stat().st_size > 10_000
    # the CSV holds the same columns with units, and loads back to the same numbers
    assert main(["simulate", "--out", str(csv_out)]) == 0
    back = Result.load(csv_out)
    header = csv_out.read_text().splitlines()
    assert any("y_s2_ddot [m/s^2]" in h for h in header)
    assert set(back.names) == set(result.names)
    np.testing.assert_allclose(back["y_s2_ddot"], result["y_s2_ddot"], rtol=1e-15)


def test_help_describes_every_option_with_units():
    done = run_cli("simulate", "--help")
    assert done.returncode == 0
    for text in ("--set", "--out", "--plot", "bridge.EI", "[N m^2]", "vehicle.speed_kmh",
                 "[km/h]", "run.dt", "road.class"):
        assert text in done.stdout
    assert run_cli("--help").returncode == 0


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


BAD = [
    (["--set", "vehicle.m_a=0"], "vehicle.m_a: 0.0 kg is not allowed"),
    (["--set", "vehicle.k2=-3"], "vehicle.k2: -3.0 N/m is not allowed"),
    (["--set", "bridge.EI=-1"], "bridge.EI: -1.0 N m^2 is not allowed"),
    (["--set", "bridge.L=0"], "bridge.L: 0.0 m is not allowed"),
    (["--set", "vehicle.speed_kmh=-10"], "vehicle.speed_kmh: -10.0 km/h is not allowed"),
    (["--set", "run.dt=0"], "run.dt: 0.0 s is not allowed"),
    (["--set", "vehicle.c_t1=-0.1"], "vehicle.c_t1: -0.1 N s/m is not allowed; it must be >= 0"),
    (["--set", "road.class=X"], "road.class: 'X' is not one of"),
    (["--set", "bridge.EJ=1"], "did you mean 'bridge.EI'"),
    (["--set", "bridge.modes=0"], "bridge.modes: 0 is not allowed"),
    (["--set", "bridge.modes=64"], "too large for RK4's stability"),
    (["--set", "run.dt=0.005"], "too coarse for the shortest road wavelength"),
    (["--set", "vehicle.acceleration=-5"], "vehicle.acceleration: -5.0 m/s^2 stops the vehicle"),
    (["--set", "nonsense"], "--set: 'nonsense' is not of the form section.key=value"),
]


@pytest.mark.parametrize("args, message", BAD, ids=[b[1][:30] for b in BAD])
def test_bad_input_is_one_line_exit_2_nothing_written(tmp_path, capsys, args, message):
    out = tmp_path / "run.npz"
    code = main(["simulate", *args, "--out", str(out), "--plot", str(tmp_path / "p.png")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("vbi: error: ") and message in err, err
    assert list(tmp_path.iterdir()) == []


def test_bad_config_files(tmp_path, capsys):
    cases = [
        (write(tmp_path, "a.toml", "[bridge]\nEJ = 4e9\n"), "did you mean 'bridge.EI'"),
        (write(tmp_path, "b.toml", "[bridge\n"), "is not valid TOML"),
        (tmp_path / "missing.toml", "does not exist"),
    ]
    for path, message in cases:
        assert main(["simulate", str(path)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and message in err, err


def test_bad_harmonics_csv(tmp_path, capsys):
    cases = [
        ("n,amplitude\n0.1,0.001\n", "lacks column(s) phase"),
        ("n,amplitude,phase\n0.1,nan,0\n", "amplitude on row 1 is nan"),
        ("n,amplitude,phase\n0.1,0.001,0\n-0.2,0.001,0\n", "n on row 2 is -0.2 cycles/m"),
    ]
    for k, (text, message) in enumerate(cases):
        path = write(tmp_path, f"h{k}.csv", text)
        assert main(["simulate", "--set", f"road.harmonics_csv={path}"]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "road.harmonics_csv" in err and message in err, err


def test_output_in_missing_folder_is_refused_before_running(tmp_path, capsys):
    assert main(["simulate", "--out", str(tmp_path / "no" / "run.npz")]) == 2
    assert "--out: folder" in capsys.readouterr().err
    assert main(["simulate", "--out", str(tmp_path / "run.txt")]) == 2
    assert "must end in .npz or .csv" in capsys.readouterr().err


def test_non_finite_state_stops_with_step_and_time_and_writes_nothing(tmp_path, capsys):
    # a road whose amplitude overflows double precision once it is multiplied by k_t
    road = write(tmp_path, "huge.csv", "n,amplitude,phase\n0.5,1e306,0\n")
    out = tmp_path / "run.npz"
    assert main(["simulate", "--set", f"road.harmonics_csv={road}", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "non-finite at step" in err and "t = " in err and err.count("\n") == 1
    assert not out.exists()


def test_failed_run_keeps_an_existing_output(tmp_path, capsys):
    out = tmp_path / "run.npz"
    out.write_bytes(b"precious")
    assert main(["simulate", "--set", "bridge.L=-1", "--out", str(out)]) == 2
    assert out.read_bytes() == b"precious"


def test_errors_have_no_traceback_in_a_real_process(tmp_path):
    done = run_cli("simulate", "--set", "bridge.EI=0")
    assert done.returncode == 2
    assert "Traceback" not in done.stderr and done.stderr.count("\n") == 1


def test_config_prints_toml_that_loads_back(tmp_path, capsys):
    assert main(["config", "--set", "road.class=B"]) == 0
    text = capsys.readouterr().out
    path = write(tmp_path, "s.toml", text)
    assert main(["config", str(path)]) == 0
    assert capsys.readouterr().out == text
    assert 'class = "B"' in text and "[N m^2]" in text


def test_the_vbi_script_is_main_then_its_heap_left_to_the_os():
    """pyproject's `vbi` script is cli.console: main's exit code, then gc.freeze so the
    interpreter's exit does not walk numba's and SciPy's objects (0.1-0.3 s a command)."""
    from importlib.metadata import entry_points

    (script,) = [e for e in entry_points(group="console_scripts") if e.name == "vbi"]
    assert script.value == "vbi.cli:console"
    code = ("import gc, sys; from vbi.cli import console; "
            "codes = [console(['models']), console(['simulate', '--set', 'bridge.L=-1'])]; "
            "print(codes, gc.get_freeze_count() > 1000)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300)
    assert done.stdout.splitlines()[-1] == "[0, 2] True", done.stderr
    assert done.stderr.startswith("vbi: error: bridge.L")
