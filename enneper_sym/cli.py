"""Command line: `enneper-sym regenerate | figure | bench`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _generated_dir() -> Path:
    import enneper_sym.generated

    return Path(enneper_sym.generated.__file__).parent


def regenerate(args) -> int:
    from enneper_sym.derive import build

    try:
        files = build.build(args.only)
    except KeyError as err:
        print(f"enneper-sym regenerate: {err.args[0]}", file=sys.stderr)
        return 2
    directory = _generated_dir()
    complete = not args.only
    if args.check:
        problems = build.check(directory, files, complete=complete)
        if problems:
            sys.stdout.write("".join(problems))
            print(f"regenerate --check: {len(problems)} generated file(s) stale", file=sys.stderr)
            return 1
        print(f"regenerate --check: {len(files)} file(s) up to date")
        return 0
    changed = build.write(directory, files, complete=complete)
    print(f"regenerate: {len(changed)} file(s) written" + (f": {', '.join(changed)}" if changed else ""))
    return 0


def figure(args) -> int:
    from enneper_sym import plots

    path = plots.plate_at_angles(Path(args.out), args.angles, order=args.order)
    print(f"wrote {path}")
    return 0


def bench(args) -> int:
    from enneper_sym.bench import kernels

    kernels.main(points=args.points)
    return 0


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="enneper-sym", description=__doc__)
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser("regenerate", help="run the derivations and rewrite generated/")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit 1 with a unified diff if generated/ is stale")
    p.add_argument("--only", nargs="+", metavar="NAME", help="only these derivations")
    p.set_defaults(func=regenerate)
    p = sub.add_parser("figure", help="the plate at several Bonnet angles, as a PNG")
    p.add_argument("--out", default="plate.png")
    p.add_argument("--angles", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75],
                   help="Bonnet angles in units of pi")
    p.add_argument("--order", type=int, default=1)
    p.set_defaults(func=figure)
    p = sub.add_parser("bench", help="generated kernels against sympy.lambdify")
    p.add_argument("--points", type=int, default=10**6)
    p.set_defaults(func=bench)
    return top


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
