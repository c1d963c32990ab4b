"""`python -m vbi.derivation {generate,check,equations}`: the symbolic stage's commands."""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vbi.derivation", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="derive every model and rewrite generated/")
    gen.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder")
    sub.add_parser("check", help="fail if a fresh generation differs from generated/")
    eq = sub.add_parser("equations", help="write the equations of motion in LaTeX")
    eq.add_argument("--out", type=Path, default=ROOT / "docs" / "equations.md")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")

    from .codegen import generate
    from .models import MODELS

    start = time.perf_counter()
    if args.command == "generate":
        changed = generate(MODELS, args.out)
        print(f"generated/: {sum(changed.values())} of {len(changed)} files rewritten "
              f"in {time.perf_counter() - start:.1f} s")
        return 0
    if args.command == "check":
        committed = ROOT / "generated"
        with tempfile.TemporaryDirectory() as tmp:
            generate(MODELS, Path(tmp))
            stale = [p.name for p in sorted(Path(tmp).glob("*.py"))
                     if not (committed / p.name).exists()
                     or (committed / p.name).read_text() != p.read_text()]
        if stale:
            print(f"generated/ is stale: {', '.join(stale)} differ from a fresh generation; "
                  "run `make generate` and commit", file=sys.stderr)
            return 1
        print("generated/ is up to date")
        return 0
    from .equations import write_equations

    write_equations(args.out)
    print(f"wrote {args.out} in {time.perf_counter() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
