"""Command line: `enneper-sym run | quantities | sweep | modes | regenerate | figure | bench`.

Bad input (a scene, a --set or --over value) is refused before anything runs or is written:
one line naming the file, the key and the reason, exit status 2.
"""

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


def _refused(err) -> int:
    print(f"enneper-sym: {err}", file=sys.stderr)
    return 2


def run(args) -> int:
    import json

    from enneper_sym import engine, output, scene

    try:
        sc = scene.load(args.scene, args.set)
    except scene.SceneError as err:
        return _refused(err)
    result = engine.simulate(sc)
    out = Path(args.out or f"out/{sc.name}")
    written = output.write_run(result, out)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{sc.name}: {summary['regime']}, final theta {summary['final_theta']:.6g} rad, "
              f"max |theta| {summary['max_abs_theta']:.6g} rad ({summary['method']}, "
              f"{summary['nfev']} evaluations)")
        for note in summary["notes"]:
            print(f"  note: {note}")
        print(f"wrote {', '.join(written)} to {out}")
    return 0 if result.solution.success else 1


def quantities(args) -> int:
    import json

    from enneper_sym import engine, scene

    try:
        sc = scene.load(args.scene, args.set)
    except scene.SceneError as err:
        return _refused(err)
    values = engine.quantities(sc)
    if args.json:
        print(json.dumps(values, indent=2))
    else:
        for key, value in values.items():
            print(f"{key:<24} {value}")
    return 0


def sweep(args) -> int:
    from enneper_sym import output, scene
    from enneper_sym import sweep as sweeps

    try:
        over = args.over or list(scene.load(args.scene).sweep["over"])
        if not over:
            raise scene.SceneError(args.scene, "--over", "nothing to sweep: give --over "
                                   "KEY=START:STOP:N (the scene has no sweep.over)")
        keys, points, built = sweeps.grid(args.scene, over, args.set)
    except scene.SceneError as err:
        return _refused(err)
    rows = sweeps.run(keys, points, built, workers=args.workers, scheduler=args.scheduler,
                      progress=not args.quiet)
    out = Path(args.out or f"out/{built[0].name}-sweep")
    written = output.write_sweep(rows, keys, out, f"{built[0].name}: regimes")
    counts = {}
    for row in rows:
        counts[row["regime"]] = counts.get(row["regime"], 0) + 1
    print(f"{len(rows)} points: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    print(f"wrote {', '.join(written)} to {out}")
    return 0


def modes(args) -> int:
    import json

    from tqdm import tqdm

    from enneper_sym import output, scene
    from enneper_sym import modes as normal_modes

    overrides = list(args.set)
    overrides += [f"modes.mesh={args.mesh}"] if args.mesh is not None else []
    overrides += [f"modes.count={args.count}"] if args.count is not None else []
    try:
        sc = scene.load(args.scene, overrides)
    except scene.SceneError as err:
        return _refused(err)
    m, sheet = sc.modes, sc.sheet
    flag = "--mesh" if args.mesh is not None else f"{sc.source}: modes.mesh"
    need = normal_modes.resources(sheet.r_edge, m["mesh"], m["clamp_radius"], m["count"])
    limit = normal_modes.available_memory()
    if need["memory_bytes"] > limit:
        return _refused(f"{flag}: {m['mesh']} rings: ~{need['dofs']:,} dofs need an estimated "
                        f"{need['memory_bytes'] / 1e9:.3g} GB for the sparse factorization, more "
                        f"than the {limit / 1e9:.3g} GB available")
    if m["count"] >= need["dofs"] // 2:
        return _refused(f"{'--count' if args.count is not None else 'modes.count'}: "
                        f"{m['count']} modes of a mesh with ~{need['dofs']:,} dofs: ask for "
                        "fewer than half of them")
    out = Path(args.out or f"out/{sc.name}-modes")
    if need["seconds"] > 30:
        print(f"{sc.name}: {m['mesh']} rings, ~{need['dofs']:,} dofs: estimated "
              f"{need['seconds']:.0f} s and {need['memory_bytes'] / 1e9:.2g} GB", file=sys.stderr)
    with tqdm(total=None, desc="modes", unit="stage", disable=args.quiet,
              file=sys.stderr) as bar:
        def progress(stage):
            bar.set_postfix_str(stage)
            bar.update()

        result = normal_modes.of_sheet(sheet, m["mesh"], m["count"],
                                       clamp_radius=m["clamp_radius"], until="flapping",
                                       progress=progress)
    facts = normal_modes.resolution(result.shell)
    warnings = normal_modes.warnings(result)
    summary = {
        "scene": sc.name, "mesh_rings": m["mesh"], "free_dofs": int(result.shell.free.sum()),
        "clamp_radius_m": m["clamp_radius"], "aging": sheet.aging,
        "reduced_f0_hz": sheet.natural_frequency,
        "newton_iterations": result.statics.iterations,
        "equilibrium_energy_j": result.statics.energy,
        "equilibrium_residual": result.statics.residual,
        "count_asked": m["count"], "count_computed": len(result.modes),
        "bending_length_m": facts["bending_length_m"], "locking_ratio": facts["locking_ratio"],
        "warnings": warnings,
    }
    written = output.write_modes(result, summary, out)
    for text in warnings:
        print(f"enneper-sym modes: warning: {text}", file=sys.stderr)
    if args.json:
        print(json.dumps({**summary, "modes": result.table()}, indent=2))
    else:
        extra = len(result.modes) - m["count"] if result.find("flapping") else 0
        print(f"{sc.name}: {m['mesh']} rings, {summary['free_dofs']} free dofs, clamped at "
              f"r = {1e3 * result.shell.clamp_radius:g} mm, aging {sheet.aging:g}; equilibrium "
              f"in {result.statics.iterations} Newton steps (residual "
              f"{result.statics.residual:.2g})")
        print(f"reduced pendulum f0 = {sheet.natural_frequency:.4f} Hz"
              + (f"; {len(result.modes)} modes computed to reach the flapping mode"
                 if extra > 0 else ""))
        print(f"{'mode':>4} {'f (Hz)':>10}  {'label':<24} {'m':>2} {'Bonnet overlap':>14} "
              f"{'axis turn':>9} {'stretching':>10}")
        for row in result.table():
            print(f"{row['rank']:>4} {row['frequency_hz']:>10.4f}  {row['label']:<24} "
                  f"{row['harmonic']:>2} {row['bonnet_overlap']:>14.4f} {row['axis_rate']:>+9.4f}"
                  f" {row['membrane_share']:>10.3f}")
        print("axis turn: principal-direction rotation per unit mode scaled to |dX/dtheta| "
              "(the Bonnet motion's is -1/(n+1)); stretching: share of the mode's stiffness")
        print(f"wrote {', '.join(written)} to {out}")
    return 0


def figure(args) -> int:
    from enneper_sym import plots

    path = plots.plate_at_angles(Path(args.out), args.angles, order=args.order)
    print(f"wrote {path}")
    return 0


def bench(args) -> int:
    if args.kernels_only:
        from enneper_sym.bench import effects, kernels

        kernels.main(points=args.points)
        print()
        effects.main()
        return 0
    from enneper_sym.bench import report

    out = Path(args.out or ("out/bench-quick" if args.quick else "out/bench"))
    command = "enneper-sym bench" + (" --quick" if args.quick else "") + f" --out {out}"
    report.run(out, quick=args.quick, command=command, parts=args.only)
    return 0


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="enneper-sym", description=__doc__)
    sub = top.add_subparsers(dest="command", required=True)
    scene_help = "a scene file or a shipped scene's name (default: paper-free-aged)"
    set_help = "override a scene key, e.g. --set sheet.aging=0.5 (validated like the file)"
    p = sub.add_parser("run", help="simulate a scene; write its time series, plot and summary")
    p.add_argument("scene", nargs="?", help=scene_help)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--out", help="output folder (default out/SCENE)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=run)
    p = sub.add_parser("quantities", help="the derived model quantities of a scene")
    p.add_argument("scene", nargs="?", help=scene_help)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=quantities)
    p = sub.add_parser("sweep", help="a scene over a grid of values: table and phase diagram")
    p.add_argument("scene", help=scene_help)
    p.add_argument("--over", action="append", metavar="KEY=START:STOP:N",
                   help="a swept key (repeat for a grid; default: the scene's sweep.over)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--out", help="output folder (default out/SCENE-sweep)")
    p.add_argument("--workers", type=int, help="local processes (default: all cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on a dask.distributed cluster")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=sweep)
    p = sub.add_parser("modes", help="normal modes of the sheet as a discrete shell: "
                       "frequencies, labels, mode-shape PNGs")
    p.add_argument("scene", nargs="?", help=scene_help)
    p.add_argument("--mesh", type=int, help="rings of the mesh (default: the scene's "
                   "modes.mesh, 40)")
    p.add_argument("--count", type=int, help="number of modes (default: modes.count, 8; more "
                   "are computed until the flapping mode is among them)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--out", help="output folder (default out/SCENE-modes)")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=modes)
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
    p = sub.add_parser("bench", help="work-precision sets, alternatives, model hierarchy, "
                       "codegen options and the performance targets: tables, PNGs, "
                       "BENCHMARKS.md in --out")
    p.add_argument("--quick", action="store_true",
                   help="shortened scenes, fewer tolerances and repeats (a few minutes)")
    p.add_argument("--out", help="output folder (default out/bench or out/bench-quick)")
    p.add_argument("--only", nargs="+", metavar="PART",
                   choices=("workprecision", "alternatives", "hierarchy", "codegen", "kernels",
                            "sweep", "regenerate", "import"),
                   help="run only these parts")
    p.add_argument("--kernels-only", action="store_true",
                   help="the old quick print: kernels vs lambdify and the cost of each effect")
    p.add_argument("--points", type=int, default=10**6, help="points for --kernels-only")
    p.set_defaults(func=bench)
    return top


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
