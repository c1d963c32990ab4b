"""`vbi road`: write an ISO 8608 profile to CSV (`generate`) and classify one (`classify`).

    vbi road generate --set road.class=C --out profile.csv [--start -50 --length 200 --dx 0.05]
    vbi road classify profile.csv [--convention variance|paper]

A profile CSV has columns `x [m]` and `elevation [m]` ('#' lines are comments): what
`road.profile_csv` reads, so a generated profile round-trips into `vbi simulate`.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from . import params
from . import road as road_module
from .errors import InputError

COMMAND = "road"

CONVENTIONS_HELP = (
    "amplitude conventions: 'variance' A_i = sqrt(2 G_d dn): the profile's one-sided PSD "
    "is G_d(n) and its variance the PSD's integral (the consistent form); 'paper' A_i = "
    "sqrt(4 G_d dn), eq. (12): the PSD is 2 G_d(n). classify assumes 'variance' (it "
    "reports the true PSD) unless told --convention paper for a profile made by eq. (12).")


def configure(subparsers) -> None:
    road = subparsers.add_parser(
        COMMAND, help="ISO 8608 road profiles: generate one to CSV, classify one",
        description="Generate an ISO 8608 road profile (x, elevation CSV) or classify one "
                    "from its displacement PSD.",
        epilog=CONVENTIONS_HELP)
    sub = road.add_subparsers(dest="road_command", required=True)

    gen = sub.add_parser(
        "generate", help="write the scenario's road profile to a CSV",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Write the scenario's road (road.class or road.G_d, road.seed, band, N, "
                    "amplitude; or road.harmonics_csv) at x = start + k dx as an x, elevation "
                    "CSV, atomically. The tyre filter (road.contact_length) is not applied: "
                    "it models the tyre, not the road.",
        epilog=CONVENTIONS_HELP + "\n\nroad parameters:\n" + "\n".join(
            line for line in params.describe().splitlines() if line.strip().startswith("road.")))
    gen.add_argument("config", nargs="?", type=Path,
                     help="scenario TOML file (default: the paper's scenario)")
    gen.add_argument("--set", dest="overrides", action="append", default=[],
                     metavar="SECTION.KEY=VALUE",
                     help="override one parameter, e.g. --set road.class=C (repeatable)")
    gen.add_argument("--out", type=Path, required=True, help="profile CSV to write")
    gen.add_argument("--start", type=float, default=-50.0,
                     help="first x, m (default -50: 50 m before the bridge)")
    gen.add_argument("--length", type=float, default=200.0, help="profile length, m (200)")
    gen.add_argument("--dx", type=float, default=0.05, help="point spacing, m (0.05)")
    gen.set_defaults(run=run_generate)

    cls = sub.add_parser(
        "classify", help="estimate G_d(n0) of a profile CSV and its ISO 8608 class",
        description="Estimate the displacement PSD by Welch's method (scipy.signal.welch: "
                    "Hann window, segments of the largest power of 2 <= a quarter of the "
                    "points, 50 % overlap, linear detrend), fit G_d(n) = G_d(n0) "
                    "(n/n0)^-2 over the ISO band 0.011-2.83 cycles/m (less 3 frequency "
                    "bins at each end), and name the class by the ISO 8608 bounds.",
        epilog=CONVENTIONS_HELP)
    cls.add_argument("profile", type=Path, help="CSV with columns x (m), elevation (m)")
    cls.add_argument("--convention", choices=road_module.PSD_FACTOR, default="variance",
                     help="amplitude convention the profile was made with (default: "
                          "variance = the profile's true PSD)")
    cls.set_defaults(run=run_classify)


def _positive(name, value, unit="m"):
    if not (math.isfinite(value) and value > 0):
        raise InputError(f"{name}: {value:g} {unit} is not allowed; it must be > 0")


def run_generate(args) -> int:
    from .result import check_output_path

    scenario = params.load(args.config, args.overrides)
    check_output_path(args.out, (".csv",))
    _positive("--length", args.length)
    _positive("--dx", args.dx)
    if not math.isfinite(args.start):
        raise InputError(f"--start: {args.start} m is not allowed; it must be finite")
    r = scenario.road
    if r.profile_csv:
        raise InputError(f"road.profile_csv: {r.profile_csv!r} is set; generate writes a "
                         "synthetic road: allowed: road.profile_csv unset")
    harmonics = road_module.from_config(r)
    nyquist = harmonics.shortest_wavelength / 2
    if not args.dx < nyquist:
        raise InputError(f"--dx: {args.dx:g} m undersamples the shortest wavelength "
                         f"{harmonics.shortest_wavelength:.4g} m; allowed: dx < {nyquist:.4g} m")
    count = math.floor(args.length / args.dx + 1e-9) + 1
    x = args.start + args.dx * np.arange(count)
    elevation, _ = road_module.profile_on_grid(harmonics, args.start, args.dx, count)
    comments = [f"vbi road generate: {road_module.describe(r, tyre_filter=False)}",
                f"{count} points, dx = {args.dx:g} m, x = {x[0]:g} to {x[-1]:g} m",
                f"elevation rms = {np.std(elevation) * 1e3:.4g} mm"]
    road_module.write_profile(args.out, x, elevation, comments)
    print(f"wrote {args.out}: {comments[0].split(': ', 1)[1]}")
    print(comments[1] + "; " + comments[2])
    return 0


def run_classify(args) -> int:
    profile = road_module.read_profile(args.profile, "profile")
    result = road_module.classify(profile.x, profile.elevation, args.convention)
    lower, upper = road_module.CLASS_BOUNDS[result.road_class]
    bounds = (f"{lower * 1e6:g} <= " if lower > 0 else "") + "G_d(n0)" + (
        f" < {upper * 1e6:g}" if math.isfinite(upper) else "")
    factor = road_module.PSD_FACTOR[args.convention]
    print(f"{args.profile}: {len(profile)} points, x = {profile.x[0]:g} to "
          f"{profile.x[-1]:g} m, spacing {result.spacing:g} m")
    print(f"PSD: scipy.signal.welch, Hann window, {result.nperseg}-point segments "
          f"({result.segment_length:g} m), 50 % overlap, {result.segments} segments")
    print(f"fit: G_d(n) = G_d(n0) (n/n0)^-2, n0 = 0.1 cycles/m, over {result.n_lo:.4g}-"
          f"{result.n_hi:.4g} cycles/m ({result.bins} bins, weights 1/n); "
          f"free fit w = {result.waviness_fit:.3g}")
    print(f"convention: {args.convention} (profile PSD = {factor:g} G_d)")
    print(f"G_d(n0) = {result.G_d0 * 1e6:.4g} x 1e-6 m^3: ISO 8608 class {result.road_class} "
          f"({bounds} x 1e-6 m^3)")
    return 0
