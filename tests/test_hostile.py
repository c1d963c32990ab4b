"""Hostile values in every field (issue 13, section 2): one clear line or a correct run.

Every field of `vbi.params` (all sections; the half car's vehicle fields and the moving
force's) gets each value of HOSTILE, once in a scenario TOML (`vbi simulate CONFIG.toml`)
and once on the command line (`vbi simulate --set section.key=VALUE`). Each case must
either

- be refused: exit 2, stderr exactly one line `vbi: error: <the field>: ...`, and nothing
  written (the `--out` folder stays empty); or
- run: exit 0, nothing on stderr, and the written result all finite;

never a traceback, and never a numpy RuntimeWarning: the cases run in one subprocess under
`python -W error`, so any warning becomes an exception and shows as a traceback here.
A value outside the field's documented type and range (`Field.rule()`, listed by
`vbi simulate --help`) must be refused; a value inside it may still be refused by a
check of the whole scenario (a budget, the road's band), but then the message names it.

The driver is this file run as a script (`python -W error tests/test_hostile.py IN OUT`):
one interpreter for all the cases, so the numba kernels load once.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

import pytest

#: name -> (TOML literal, Python value); the command line reads the same literal as TOML
HOSTILE = {
    "1e308": ("1e308", 1e308),
    "-1e308": ("-1e308", -1e308),
    "1e-308": ("1e-308", 1e-308),
    "0": ("0", 0),
    "-1": ("-1", -1),
    "nan": ("nan", math.nan),
    "inf": ("inf", math.inf),
    "numeric string": ('"1e3"', "1e3"),
    "boolean": ("true", True),
    "table": ("{ a = 1 }", {"a": 1}),
    "empty list": ("[]", []),
}
ROUTES = ("toml", "set")

#: bridge fields that vbi.bridge checks (kind "value"): the hostile values they accept
#: (each is the field's "none" / default, or a physical zeta)
VALUE_FIELDS_ALLOWED = {
    "bridge.spans": {"empty list"},
    "bridge.supports": {"empty list"},
    "bridge.sections": {"empty list"},
    "bridge.springs": {"empty list"},
    "bridge.damage": {"empty list"},
    "bridge.outputs": {"empty list"},
    "bridge.zeta": {"0", "1e-308"},
}

#: fields probed a second time where they act: (dotted name, TOML literal) set with them
CONTEXTS = {
    "bridge.zeta": ("bridge.damping", '"modal"'),
    "bridge.alpha": ("bridge.damping", '"rayleigh"'),
    "bridge.beta": ("bridge.damping", '"rayleigh"'),
    "bridge.elements": ("bridge.method", '"fe"'),
}

#: failures outside this task's files, reported to the lead (strict: an XPASS means the
#: fix has landed and the marker must go): (field, context or None) -> (hostile values,
#: where the fix belongs)
#: (field, context) -> (values, reason) of failures reported and not yet fixed: none
REPORTED: dict = {}

#: seconds one case may take (a hang is a failure, not a stuck test run)
CASE_TIMEOUT_S = 120
#: memory budget of the probe's runs (VBI_MAX_MEMORY): none of them needs 100 MB
PROBE_BUDGET = "1G"


def _fields():
    """(model, Field) of every field: all sections with the half car, and the moving
    force's own vehicle parameters."""
    from vbi import params

    out = [(params.DEFAULT_MODEL, f) for s in params.SECTIONS
           for f in params.section_fields(s, params.DEFAULT_MODEL)]
    own = {f.dotted for _, f in out}
    out += [("moving_force", f) for f in params.section_fields("vehicle", "moving_force")
            if f.dotted not in own]
    return out


def in_documented_range(f, value) -> bool:
    """The value passes the field's documented type and range (the rule of `--help`)."""
    if f.kind in ("float", "int"):
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        if not math.isfinite(value):
            return False
        if f.kind == "int" and value != int(value):
            return False
        low = value > f.lower if f.check == "positive" else value >= f.lower
        return low and value <= f.upper
    if f.kind == "value":
        return False  # decided by VALUE_FIELDS_ALLOWED
    return False  # choice, text, path: no hostile value is a valid choice, model or file


def _cases():
    cases = []
    for model, f in _fields():
        contexts = [None] + ([CONTEXTS[f.dotted]] if f.dotted in CONTEXTS else [])
        for context in contexts:
            where = f"[{model}]" if context is None else f"[{model},{context[0]}={context[1]}]"
            for name, (literal, value) in HOSTILE.items():
                if f.kind == "value":
                    may_run = name in VALUE_FIELDS_ALLOWED[f.dotted]
                else:
                    may_run = in_documented_range(f, value)
                reported = name in REPORTED.get((f.dotted, context), ((), ""))[0]
                for route in ROUTES:
                    cases.append(dict(id=f"{f.dotted}{where}={name}@{route}", model=model,
                                      field=f.dotted, literal=literal, route=route,
                                      context=context, may_run=may_run, reported=reported))
    return cases


CASES = _cases()


def _bound_cases():
    """Each numeric field at its documented bounds (inside: may run or be refused by a check
    of the whole scenario, in one line) and just outside them (refused, naming the field)."""
    cases = []
    for model, f in _fields():
        if f.kind not in ("float", "int"):
            continue
        step = 1 if f.kind == "int" else None
        values = []
        if math.isfinite(f.upper):
            outside = f.upper + 1 if step else math.nextafter(f.upper, math.inf) * (1 + 1e-9)
            values += [("upper", f.upper, True), ("above upper", outside, False)]
        if f.check == "positive":
            values += [("lower", f.lower, False)]
        else:
            below = f.lower - 1 if step else f.lower - max(abs(f.lower), 1.0) * 1e-9
            values += [("lower", f.lower, True), ("below lower", below, False)]
        for name, value, inside in values:
            literal = repr(int(value)) if step else repr(float(value))
            cases.append(dict(id=f"{f.dotted}[{model}]={name}", model=model, field=f.dotted,
                              literal=literal, route="set", context=None, may_run=inside,
                              reported=False))
    return cases


BOUND_CASES = _bound_cases()


# --- the driver (run in a subprocess under -W error) ------------------------------------
def _argv(case, folder: Path) -> list[str]:
    """`vbi simulate CONFIG.toml --out ...` or `vbi simulate --set ... --out ...`."""
    out = str(folder / "out" / "run.npz")
    values = [("vehicle.model", f'"{case["model"]}"')] if case["model"] != "half_car" else []
    values += [tuple(case["context"])] if case["context"] else []
    values.append((case["field"], case["literal"]))
    if case["route"] == "toml":
        sections: dict[str, list[str]] = {}
        for dotted, literal in values:
            section, _, key = dotted.partition(".")
            sections.setdefault(section, []).append(f"{key} = {literal}\n")
        config = folder / "config" / "case.toml"
        config.write_text("".join(f"[{s}]\n" + "".join(lines)
                                  for s, lines in sections.items()), encoding="utf-8")
        return ["simulate", str(config), "--out", out]
    argv = ["simulate", "--out", out]
    for dotted, literal in values:
        argv += ["--set", f"{dotted}={literal}"]
    return argv


def _timeout(signum, frame):
    raise TimeoutError(f"case took more than {CASE_TIMEOUT_S} s")


def _run_case(case) -> dict:
    from vbi import cli
    from vbi.result import Result

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "out").mkdir()
        (folder / "config").mkdir()
        argv = _argv(case, folder)
        stdout, stderr = io.StringIO(), io.StringIO()
        code, crash = None, ""
        signal.alarm(CASE_TIMEOUT_S)
        try:
            with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
                code = cli.main(argv)
        except SystemExit as e:  # argparse
            code = e.code
        except BaseException:
            crash = traceback.format_exc()
        finally:
            signal.alarm(0)
        written = sorted(p.name for p in (folder / "out").iterdir())
        finite = None
        if code == 0 and "run.npz" in written and not crash:
            try:
                result = Result.load(folder / "out" / "run.npz")
                import numpy as np

                finite = all(bool(np.isfinite(result[n]).all()) for n in result.names
                             if np.issubdtype(np.asarray(result[n]).dtype, np.number))
            except BaseException:
                crash = traceback.format_exc()
        return dict(id=case["id"], code=code, stderr=stderr.getvalue(), crash=crash,
                    written=written, finite=finite, argv=argv)


def _drive(cases_path: str, out_path: str) -> None:
    signal.signal(signal.SIGALRM, _timeout)
    cases = json.loads(Path(cases_path).read_text())
    results = {}
    for case in cases:
        results[case["id"]] = _run_case(case)
        Path(out_path).write_text(json.dumps(results))


# --- the tests ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    """Every case's outcome, from one `python -W error` subprocess."""
    folder = tmp_path_factory.mktemp("hostile")
    cases_path, out_path = folder / "cases.json", folder / "outcomes.json"
    cases_path.write_text(json.dumps(CASES + BOUND_CASES))
    env = dict(os.environ, PYTHONWARNINGS="error", VBI_MAX_MEMORY=PROBE_BUDGET)
    proc = subprocess.run([sys.executable, "-W", "error", __file__, str(cases_path),
                           str(out_path)], capture_output=True, text=True, env=env,
                          timeout=CASE_TIMEOUT_S * 10 + 60 * len(CASES))
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(out_path.read_text())


def describe(outcome) -> str:
    return (f"argv {outcome['argv']}\nexit {outcome['code']}; written {outcome['written']}\n"
            f"stderr: {outcome['stderr']!r}\n{outcome['crash']}")


def _marks(case):
    if not case["reported"]:
        return ()
    context = tuple(case["context"]) if case["context"] else None
    return (pytest.mark.xfail(strict=True, reason="reported to the lead: "
                              + REPORTED[case["field"], context][1]),)


@pytest.mark.parametrize("case", [pytest.param(c, id=c["id"], marks=_marks(c)) for c in CASES])
def test_hostile_value_is_one_line_or_a_clean_run(case, outcomes):
    outcome = outcomes[case["id"]]
    assert not outcome["crash"], describe(outcome)
    if outcome["code"] == 0:
        assert case["may_run"], "accepted a value outside the field's rule\n" + \
            describe(outcome)
        assert outcome["stderr"] == "", describe(outcome)
        assert outcome["written"] == ["run.npz"], describe(outcome)
        assert outcome["finite"], "a run wrote non-finite values\n" + describe(outcome)
        return
    assert outcome["code"] == 2, describe(outcome)
    lines = outcome["stderr"].splitlines()
    assert len(lines) == 1, describe(outcome)
    assert lines[0].startswith(f"vbi: error: {case['field']}"), describe(outcome)
    assert outcome["written"] == [], describe(outcome)


#: what a refusal of an in-range value may name: a field (a check of the whole scenario,
#: e.g. run.dt against a budget or RK4's stability), the road table's budget, or an
#: unstable run
SCENARIO_REFUSAL = re.compile(r"^vbi: error: ([a-z_]+\.[A-Za-z_0-9]+: |road: |the state left "
                              r"its physical bounds)")


@pytest.mark.parametrize("case", BOUND_CASES, ids=[c["id"] for c in BOUND_CASES])
def test_documented_bounds_hold(case, outcomes):
    """Just outside a field's range: refused, naming it. At its bounds: no traceback, no
    warning; a run is finite, a refusal one line."""
    outcome = outcomes[case["id"]]
    assert not outcome["crash"], describe(outcome)
    lines = outcome["stderr"].splitlines()
    if not case["may_run"]:
        assert outcome["code"] == 2 and len(lines) == 1, describe(outcome)
        assert lines[0].startswith(f"vbi: error: {case['field']}: "), describe(outcome)
        assert outcome["written"] == [], describe(outcome)
    elif outcome["code"] == 0:
        assert lines == [] and outcome["written"] == ["run.npz"], describe(outcome)
        assert outcome["finite"], describe(outcome)
    else:
        assert outcome["code"] == 2 and len(lines) == 1, describe(outcome)
        assert SCENARIO_REFUSAL.match(lines[0]), describe(outcome)
        assert outcome["written"] == [], describe(outcome)


def test_every_field_is_probed():
    """The probe covers every field of every section, and both models' vehicles."""
    from vbi import params

    probed = {(c["model"], c["field"]) for c in CASES}
    for section in params.SECTIONS:
        for f in params.section_fields(section):
            assert ("half_car", f.dotted) in probed
    assert ("moving_force", "vehicle.P") in probed
    assert len(CASES) == (len(_fields()) + len(CONTEXTS)) * len(HOSTILE) * len(ROUTES)


def test_a_hostile_value_in_a_real_cli_process_is_one_line():
    """The same promise through the installed entry point (not the in-process driver)."""
    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run([sys.executable, "-W", "error", "-m", "vbi.cli", "simulate",
                               "--set", "bridge.EI=1e308", "--out", "run.npz"], cwd=tmp,
                              capture_output=True, text=True)
        assert proc.returncode == 2, proc.stderr
        assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("vbi: error: bridge.EI")
        assert os.listdir(tmp) == []


# --- resource budgets (issue 13, section 1) ----------------------------------------------
#: a budget far below what each probe would need, and far above what refusing it takes
TINY_BUDGET = "64M"
#: (argv after `vbi`, the field the refusal names, what it says): "budget" is an estimate
#: against the budget, "range" the field's documented range (both before the work)
BUDGET_PROBES = [
    (["simulate", "--set", "run.dt=1e-9"], "run.dt", "budget"),
    (["simulate", "--set", "run.approach=1e9"], "run.approach", "range"),
    (["simulate", "--set", "run.approach=1e5"], "run.approach", "budget"),
    (["simulate", "--set", "run.run_out=1e5"], "run.run_out", "budget"),
    (["simulate", "--set", "vehicle.speed_kmh=1e-6"], "vehicle.speed_kmh", "budget"),
    (["simulate", "--set", "bridge.L=1e6"], "bridge.L", "range"),
    (["simulate", "--set", "bridge.L=1e4"], "road", "budget"),
    # at a step RK4 can take for mode 5000 (8.7e-8 s): else run.dt is refused first,
    # from the fields alone (tests/test_stability.py)
    (["simulate", "--set", "bridge.modes=5000", "--set", "run.dt=8e-8"], "bridge.modes",
     "budget"),
    (["simulate", "--set", "bridge.modes=1000", "--set", "bridge.method=fe"], "bridge.modes",
     "budget"),
    (["simulate", "--set", "bridge.modes=100", "--set", "bridge.elements=20000", "--set",
      "bridge.method=fe"], "bridge.elements", "budget"),
    (["simulate", "--set", "road.N=1e8"], "road.N", "range"),
    (["simulate", "--set", "road.N=1e6"], "road", "budget"),
    (["road", "generate", "--length", "1e12", "--out", "p.csv"], "--length/--dx", "budget"),
    (["road", "generate", "--dx", "1e-9", "--out", "p.csv"], "--length/--dx", "budget"),
    (["reproduce", "--seeds", "100000000", "--out", "figures"], "--seeds", "budget"),
]
#: what a refused probe may have allocated (tracemalloc peak, after the kernels are loaded):
#: no more than the budget it was refused by
REFUSAL_PEAK_BYTES = 64 * 1024**2
#: address space of the probe process: a budget that leaks fails here, not the machine
PROBE_ADDRESS_SPACE = 3 * 1024**3

_BUDGET_DRIVER = """
import contextlib, io, json, os, sys, tracemalloc
from vbi import cli, kernels
for model in ("half_car", "moving_force"):
    kernels.load(model, "total")
cli.build_parser()
out = []
for argv in json.loads(sys.argv[1]):
    err = io.StringIO()
    tracemalloc.start()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        try:
            code = cli.main(argv)
        except SystemExit as e:
            code = e.code
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    out.append(dict(code=code, stderr=err.getvalue(), peak=peak, files=sorted(os.listdir("."))))
print(json.dumps(out))
"""


def _limit_address_space():
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (PROBE_ADDRESS_SPACE, PROBE_ADDRESS_SPACE))


@pytest.fixture(scope="module")
def budget_outcomes(tmp_path_factory):
    """Each probe with --max-memory TINY_BUDGET, in one `python -W error` process."""
    folder = tmp_path_factory.mktemp("budget")
    argvs = [argv[:1] + (argv[1:2] if argv[0] == "road" else []) + ["--max-memory", TINY_BUDGET]
             + argv[2 if argv[0] == "road" else 1:] for argv, _, _ in BUDGET_PROBES]
    proc = subprocess.run([sys.executable, "-W", "error", "-c", _BUDGET_DRIVER,
                           json.dumps(argvs)], cwd=folder, capture_output=True, text=True,
                          preexec_fn=_limit_address_space, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return dict(zip([" ".join(a) for a, _, _ in BUDGET_PROBES], json.loads(proc.stdout),
                    strict=True))


@pytest.mark.parametrize("argv, field, kind", BUDGET_PROBES,
                         ids=[" ".join(a) for a, _, _ in BUDGET_PROBES])
def test_oversized_run_is_refused_before_it_allocates(argv, field, kind, budget_outcomes):
    """One line naming the field (with the estimate and the budget, for a budget refusal),
    exit 2, nothing written, and at most REFUSAL_PEAK_BYTES allocated on the way."""
    outcome = budget_outcomes[" ".join(argv)]
    lines = outcome["stderr"].splitlines()
    assert outcome["code"] == 2 and len(lines) == 1, outcome
    assert lines[0].startswith(f"vbi: error: {field}: "), outcome
    if kind == "budget":
        assert "would need about" in lines[0], outcome
        assert " of 1 columns" not in lines[0], outcome  # the time grid says so
        assert "the memory budget is 64 MiB (--max-memory)" in lines[0], outcome
    else:
        assert "is not allowed; it must be" in lines[0], outcome
    assert outcome["peak"] < REFUSAL_PEAK_BYTES, outcome
    assert outcome["files"] == [], outcome


def test_the_default_run_fits_a_small_budget():
    """The paper's crossing needs far less than 64 MiB: --max-memory does not refuse it."""
    from vbi import cli

    with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(io.StringIO()):
        assert cli.main(["simulate", "--max-memory", TINY_BUDGET, "--out",
                         str(Path(tmp) / "run.npz")]) == 0


if __name__ == "__main__":
    _drive(sys.argv[1], sys.argv[2])
