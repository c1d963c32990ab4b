"""The `vbi` command line: simulate one crossing, show or save a scenario.

Bad input is one line on stderr naming the field, the value and what is allowed,
exit code 2, and nothing written.
"""

from __future__ import annotations

import argparse
import gc
import importlib
import logging
import os
import sys
import time
from pathlib import Path

# One BLAS thread unless the user says otherwise: vbi's linear algebra is small (a bridge's
# eigenproblem, a vehicle's matrices) and a loaded machine's threads only slow it down
# (several times, measured); studies run cases in parallel instead (numba, Dask).
for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

from . import params  # noqa: E402
from .errors import InputError, SimulationError  # noqa: E402

#: modules adding a sub-command: each has COMMAND, configure(subparsers), run(args) -> int
EXTENSIONS: tuple[str, ...] = ("vbi.bridge_cli", "vbi.models_cli", "vbi.reproduce",
                               "vbi.roughness_cli", "vbi.sweep", "vbi.scan.cli")


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2)."""

    def error(self, message):
        sys.stderr.write(f"vbi: error: {message} (see `{self.prog} --help`)\n")
        sys.exit(2)


def check_overrides(args) -> None:
    """Every --set is 'section.key=value'. Without '=' (`--set road.class C`) the value is
    taken as the config file: say what --set wants before that file is looked for."""
    for text in getattr(args, "overrides", None) or ():
        if "=" not in text:
            raise InputError(f"--set: {text!r} is not of the form section.key=value; write "
                             f"--set {text.strip()}=VALUE, with '=' and no space")


def add_scenario_arguments(parser) -> None:
    parser.add_argument("config", nargs="?", type=Path,
                        help="scenario TOML file (default: the paper's scenario)")
    parser.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="SECTION.KEY=VALUE",
                        help="override one parameter, e.g. --set bridge.EI=4e9 (repeatable)")


#: commands that take --max-memory here (`vbi sweep` has its own): their path of names
MEMORY_COMMANDS = (("simulate",), ("road", "generate"), ("reproduce",))


def add_memory_option(parser) -> None:
    parser.add_argument("--max-memory", metavar="SIZE",
                        help="memory budget, e.g. 512M or 8G: a larger run is refused before "
                             "it starts (default: the machine's available memory, or "
                             "VBI_MAX_MEMORY)")


def _subcommand(parser, names):
    """The parser of a (nested) sub-command, e.g. ("road", "generate"), or None."""
    for name in names:
        actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        if not actions or name not in actions[0].choices:
            return None
        parser = actions[0].choices[name]
    return parser


def build_parser() -> Parser:
    parser = Parser(prog="vbi", description="Vehicle-bridge interaction: a vehicle of the "
                    "library (`vbi models`) crossing a bridge (any beam: `vbi bridge show`) "
                    "over an ISO 8608 road.",
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    sim = sub.add_parser(
        "simulate", help="run one crossing and print its summary",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Run one crossing (the paper's scenario by default) and print peak "
                    "and RMS accelerations, peak midspan deflection and minimum tyre force.",
        epilog="parameters (section.key = default [unit]: meaning):\n" + params.describe())
    add_scenario_arguments(sim)
    sim.add_argument("--out", type=Path, help="write the histories to a .npz, .csv (+ .json "
                     "sidecar), .nc (netCDF, needs vbi[io]) or .mat (MATLAB) file")
    sim.add_argument("-v", "--verbose", action="store_true",
                     help="log kernel compilation (or numba cache loads) and timings")
    sim.add_argument("--plot", type=Path,
                     help="write the acceleration histories (like the paper's Fig. 2) to a "
                          ".png, .pdf or .svg file")
    cfg = sub.add_parser("config", help="print (or save) a scenario as TOML",
                         description="Print the resolved scenario as TOML, with units.")
    add_scenario_arguments(cfg)
    cfg.add_argument("--out", type=Path, help="write the TOML to this .toml file instead "
                     "(atomically)")
    cfg.add_argument("--traffic", action="store_true",
                     help="a two-vehicle example: a 3-axle truck and an oncoming half car "
                          "([[vehicles]] tables; run it with vbi simulate)")
    for name in EXTENSIONS:
        importlib.import_module(name).configure(sub)
    for names in MEMORY_COMMANDS:
        command = _subcommand(parser, names)
        if command is not None and not any("--max-memory" in a.option_strings
                                           for a in command._actions):
            add_memory_option(command)
    return parser


def run_simulate(args) -> int:
    from .crossing import Crossing
    from .files import check_writable
    from .plot import FIGURE_SUFFIXES, plot_crossing
    from .result import check_output
    from .road import describe as describe_road
    from .summary import comfort_rows, format_table

    if args.verbose:
        logging.basicConfig(level=logging.INFO, format="vbi: %(message)s")
    scenario = params.load(args.config, args.overrides)
    if args.out:
        check_output(args.out, "--out")
    if args.plot:
        check_writable(args.plot, "--plot", FIGURE_SUFFIXES)
    if scenario.is_traffic:
        return _simulate_traffic(args, scenario)
    start = time.perf_counter()
    crossing = Crossing(scenario)
    result = crossing.run()
    elapsed = time.perf_counter() - start
    comfort = comfort_rows(result)  # refuses a too coarse run.dt before anything is printed
    v, r = scenario.vehicle, scenario.road
    road = describe_road(r)
    print(f"{crossing.kernel.TITLE} ({scenario.model}) at {v.speed_kmh:g} km/h\n"
          f"bridge: {crossing.bridge.description}\nroad: {road}")
    print(f"{len(crossing.time) - 1} RK4 steps of <= {scenario.run.dt:g} s to t = "
          f"{crossing.t_end:.4g} s in {elapsed:.2f} s; {_readings(scenario.run)}\n")
    print(format_table(result, comfort))
    return _write(result, args, lambda: plot_crossing(
        result, args.plot, title=f"{scenario.model} at {v.speed_kmh:g} km/h; "
        f"{crossing.bridge.description}{_stiffness(crossing.bridge)}; "
        f"road: {describe_road(r, short=True)}; {_readings(scenario.run)}"))


def _write(result, args, plot) -> int:
    """`--out` (the Result) and `--plot` (by `plot()`) of a run whose summary is printed."""
    if args.out:
        result.save(args.out, "--out")
        print(f"\nwrote {args.out}")
    if args.plot:
        plot()
        print(f"wrote {args.plot}")
    return 0


def _readings(run) -> str:
    """The run's two modelling choices, which change every result: the tyres' surface
    velocity (eq. 10 or App. A.5) and whether they can leave the road."""
    return f"surface velocity {run.surface_velocity}, {run.contact} tyres"


def _stiffness(bridge) -> str:
    """", EI = ... N m^2" of a computed bridge (its EI, or range of EI with sections and
    damage); "" for modes read from a file (their EI is not vbi's)."""
    if bridge.kind != "sine" and bridge.model is None:
        return ""
    EI = bridge.sections.EI
    if EI.min() == EI.max():
        return f", EI = {EI[0]:.5g} N m^2"
    return f", EI = {EI.min():.5g} to {EI.max():.5g} N m^2"


def _simulate_traffic(args, scenario) -> int:
    """`vbi simulate` of a scenario with [[vehicles]]: a summary per vehicle, then the
    bridge with every vehicle on it."""
    from .plot import plot_traffic
    from .road import describe as describe_road
    from .summary import comfort_rows, format_bridge, format_table
    from .traffic import Traffic

    start = time.perf_counter()
    traffic = Traffic(scenario)
    result = traffic.run()
    elapsed = time.perf_counter() - start
    vehicles = [result.vehicle(i) for i in range(1, len(traffic.scenario.vehicles) + 1)]
    comfort = [comfort_rows(v) for v in vehicles]  # refuses a too coarse run.dt first
    print(f"traffic: {len(vehicles)} vehicles\nbridge: {traffic.bridge.description}\n"
          f"road: {describe_road(scenario.road)}")
    print(f"{len(traffic.time) - 1} RK4 steps of <= {scenario.run.dt:g} s to t = "
          f"{traffic.t_end:.4g} s in {elapsed:.2f} s\n")
    for i, (v, rows) in enumerate(zip(vehicles, comfort, strict=True), start=1):
        m = v.meta
        lane = traffic.scenario.vehicles[i - 1].road_seed
        road = "the shared road" if lane is None else f"its own lane (road.seed = {lane})"
        print(f"vehicle {i}: {m['title']} ({m['model']}) at {m['speed_kmh']:g} km/h, "
              f"{m['direction']}, front on the bridge at t = {m['arrival_s']:.4g} s, on "
              f"{road}")
        print(format_table(v, rows, bridge=False) + "\n")
    print("with every vehicle on it:")
    print("\n".join(format_bridge(result)).rstrip())
    return _write(result, args, lambda: plot_traffic(
        result, args.plot, title=f"{len(vehicles)} vehicles; {traffic.bridge.description}; "
        f"road: {describe_road(scenario.road, short=True)}"))


#: `vbi config --traffic`: a truck, and a half car coming the other way 1.5 s later
TRAFFIC_EXAMPLE = ("vehicles.1.model=truck_3axle", "vehicles.1.speed_kmh=60",
                   "vehicles.2.model=half_car", "vehicles.2.direction=oncoming",
                   "vehicles.2.arrival=1.5")


def run_config(args) -> int:
    """Print the scenario as TOML, or write it atomically to a .toml file (`--out`); a text
    that would not load back as the same scenario is refused, nothing written."""
    import tomllib

    from .files import atomic_write_text, check_writable

    if args.out:
        check_writable(args.out, "--out", (".toml",))
    overrides = ([*TRAFFIC_EXAMPLE, *args.overrides] if getattr(args, "traffic", False)
                 else args.overrides)
    scenario = params.load(args.config, overrides)
    text = params.dumps(scenario)
    try:
        same = params.from_dict(tomllib.loads(text)) == scenario
    except (tomllib.TOMLDecodeError, InputError):
        same = False
    if not same:
        raise InputError("config: the scenario's TOML would not load back as the same "
                         "scenario (a value with a newline or control character?); nothing "
                         "written")
    if args.out:
        atomic_write_text(args.out, text, "--out")
        print(f"wrote {args.out}")
    else:
        print(text, end="")
    return 0


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    handlers = {"simulate": run_simulate, "config": run_config}
    from . import budget

    try:
        budget.set_memory_budget(getattr(args, "max_memory", None))
        check_overrides(args)
        handler = handlers.get(args.command) or args.run
        return handler(args)
    except (InputError, SimulationError) as e:
        sys.stderr.write(f"vbi: error: {e}\n")
        return 2
    except BrokenPipeError:  # the reader went away (`vbi simulate | head`): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    finally:
        budget.set_memory_budget(None)


def console(argv=None) -> int:
    """The `vbi` command (pyproject's script): `main`, then the objects alive at its end
    frozen (gc.freeze), so that the interpreter's exit skips them in its full collections
    (numba's and SciPy's objects: 0.1 to 0.3 s of every command, measured); the operating
    system frees their memory with the process."""
    code = main(argv)
    gc.freeze()
    return code


if __name__ == "__main__":
    sys.exit(console())
