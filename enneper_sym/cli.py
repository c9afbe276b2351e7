"""Command line: `enneper-sym run | quantities | sweep | modes | render | track | fit |
regenerate | figure | bench`.

Bad input (a scene, a --set or --over value) is refused before anything runs or is written:
one line naming the file, the key and the reason, exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


FIGURE_NAME = "plate.png"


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

    from enneper_sym import engine, output, preflight, scene

    try:
        sc = scene.load(args.scene, args.set)
        out = output.check_folder(Path(args.out or f"out/{sc.name}"))
        if sc.model == "shell":
            return _run_shell(sc, out, args)
        estimates = preflight.check(sc)
    except scene.SceneError as err:
        return _refused(err)
    for note in estimates:
        print(f"enneper-sym: {note}", file=sys.stderr, flush=True)
    result = engine.simulate(sc, progress=True)
    written = output.write_run(result, out)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary, indent=2))
    elif not result.solution.success:
        print(f"{sc.name}: FAILED: {summary['message']} (status {summary['status']}, "
              f"{summary['method']}, {summary['nfev']} evaluations)")
    else:
        regime = summary["regime"] or "no regime (see the note)"
        print(f"{sc.name}: {regime}, final theta {summary['final_theta']:.6g} rad, "
              f"max |theta| {summary['max_abs_theta']:.6g} rad ({summary['method']}, "
              f"{summary['nfev']} evaluations)")
    if not args.json:
        for note in summary["notes"]:
            print(f"  note: {note}")
        print(f"wrote {', '.join(written)} to {out}")
    return 0 if result.solution.success else 1


def _run_shell(sc, out, args) -> int:
    """`run` of a model = "shell" scene (enneper_sym.shell_run); refusals raise SceneError."""
    import json

    from enneper_sym import shell_run

    for note in shell_run.check(sc):
        print(f"enneper-sym: {note}", file=sys.stderr, flush=True)
    result = shell_run.simulate(sc, progress=True)
    written = shell_run.write(result, out)
    summary = result["summary"]
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{sc.name} (shell, {summary['rings']} rings): final theta "
              f"{summary['final_theta']:.6g} rad, max residual {summary['max_residual_m']:.3g} m, "
              f"energy balance {summary['energy_balance']:.2g} ({summary['message']})")
        for note in summary["notes"]:
            print(f"  note: {note}")
        print(f"wrote {', '.join(written)} to {out}")
    return 0 if result["success"] else 1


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
    from enneper_sym import chunks

    try:
        return _sweep(args)
    except chunks.Interrupted as stop:
        print(f"enneper-sym: sweep interrupted: {stop.finished} of {stop.total} chunks "
              f"finished, kept in {stop.folder}; run again with --resume to finish",
              file=sys.stderr)
    except KeyboardInterrupt:
        print("enneper-sym: sweep interrupted before it started: nothing computed or "
              "written", file=sys.stderr)
    return 130


def _sweep(args) -> int:
    import os

    import numpy as np

    from enneper_sym import chunks, output, scene
    from enneper_sym import sweep as sweeps

    try:
        workers, notes = chunks.workers_for(args.workers)
        over = args.over or list(scene.load(args.scene, args.set).sweep["over"])
        if not over:
            raise scene.SceneError(args.scene, "--over", "nothing to sweep: give --over "
                                   "KEY=START:STOP:N (the scene has no sweep.over)")
        if args.scheduler is not None:
            chunks.check_scheduler(args.scheduler)
        plan = sweeps.plan(args.scene, over, args.set)
        out = output.check_folder(Path(args.out or f"out/{plan.name}-sweep"))
        store = chunks.Store(out / "chunks", plan)
        resumed = len(store.finished(args.resume))
        cores = os.cpu_count() or 1
        notes += plan.notes + ([] if args.scheduler else sweeps.check_estimate(plan, cores))
    except scene.SceneError as err:
        return _refused(err)
    for note in notes:
        print(f"enneper-sym: {note}", file=sys.stderr, flush=True)
    if args.resume:
        print(f"enneper-sym: resuming: {resumed} of {plan.chunks} chunks already done",
              file=sys.stderr, flush=True)
    result = sweeps.run(plan, workers=workers, scheduler=args.scheduler, store=store,
                        resume=args.resume, progress=not args.quiet)
    written = output.write_sweep(result, out, f"{plan.name}: regimes")
    names, counts = sweeps.REGIMES, np.bincount(result.regime, minlength=3)
    print(f"{plan.size} points: " + ", ".join(f"{c} {names[k]}" for k, c in enumerate(counts)
                                                if c))
    print(f"wrote {', '.join(written)} to {out}")
    if result.failed:
        print(f"enneper-sym: {result.failed} of {plan.size} points failed (their rows in "
              "sweep.csv say why)", file=sys.stderr)
        return 1
    return 0


def modes(args) -> int:
    import json

    from tqdm import tqdm

    from enneper_sym import machine, output, scene
    from enneper_sym import modes as normal_modes

    overrides = list(args.set)
    overrides += [f"modes.mesh={args.mesh}"] if args.mesh is not None else []
    overrides += [f"modes.count={args.count}"] if args.count is not None else []
    try:
        sc = scene.load(args.scene, overrides)
        out = output.check_folder(Path(args.out or f"out/{sc.name}-modes"))
    except scene.SceneError as err:
        return _refused(err)
    m, sheet = sc.modes, sc.sheet
    flag = "--mesh" if args.mesh is not None else f"{sc.source}: modes.mesh"
    need = normal_modes.resources(sheet.r_edge, m["mesh"], m["clamp_radius"], m["count"])
    limit = machine.memory_limit()
    if need["memory_bytes"] > limit:
        return _refused(f"{flag}: {m['mesh']} rings: ~{need['dofs']:,} dofs need an estimated "
                        f"{machine.gigabytes(need['memory_bytes'])} for the sparse "
                        f"factorization, more than the {machine.gigabytes(limit)} a run may use")
    if m["count"] >= need["dofs"] // 2:
        return _refused(f"{'--count' if args.count is not None else 'modes.count'}: "
                        f"{m['count']} modes of a mesh with ~{need['dofs']:,} dofs: ask for "
                        "fewer than half of them")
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
    import math

    from enneper_sym import output, plots
    from enneper_sym.scene import SceneError
    from enneper_sym.sheet import ORDERS

    path = Path(args.out)
    if path.is_dir():  # a folder: the figure goes in it under its default name
        path = path / FIGURE_NAME
    try:
        bad = [a for a in args.angles if not math.isfinite(a)]
        if bad:
            raise SceneError("--angles", str(bad[0]), "Bonnet angles must be finite")
        if args.order not in ORDERS:
            raise SceneError("--order", str(args.order), f"kernels are generated for orders "
                             f"{ORDERS} only")
        output.check_figure(path)
    except SceneError as err:
        return _refused(err)
    path = plots.plate_at_angles(path, args.angles, order=args.order)
    print(f"wrote {path}")
    return 0


RENDER_HELP = """Frames of the plate through the experiment's camera (enneper_sym.camera: a pinhole
at the scene's observables.camera_height above the mount, the same model the orientation
observable integrates). Top view: the filled silhouette, shaded by |n . v|, integrated over
each pixel, blurred, with seeded sensor noise, 8-bit grey. Writes footage.mp4 (H.264 at the
capture frame rate) or footage.gif, optional frames/frame-NNNNN.png, truth.csv (t, theta,
bonnet, orientation of the camera model per frame) and footage.json."""


def render(args) -> int:
    import json

    import numpy as np

    from enneper_sym import engine, output, scene
    from enneper_sym import render as footage

    source = Path(args.source or scene.DEFAULT_SCENE)
    for flag, value, ok in (("--fps", args.fps, args.fps > 0 and np.isfinite(args.fps)),
                            ("--resolution", args.resolution, args.resolution >= 16),
                            ("--blur", args.blur, args.blur >= 0 and np.isfinite(args.blur)),
                            ("--noise", args.noise, args.noise >= 0 and np.isfinite(args.noise)),
                            ("--mesh", args.mesh, args.mesh is None or args.mesh >= 2)):
        if not ok:
            return _refused(f"{flag} {value}: out of range (see enneper-sym render --help)")
    if args.format == "mp4" and args.resolution % 2:
        return _refused(f"--resolution {args.resolution}: an MP4 (H.264, 4:2:0) needs an even "
                        "number of pixels")
    try:
        shell = None
        if source.is_dir() and (source / "shell.npz").exists():  # a shell run's folder
            try:
                shell = dict(np.load(source / "shell.npz"))
                t = shell["t"]
            except (OSError, KeyError, ValueError) as err:
                return _refused(f"{source}/shell.npz: not a shell run's positions ({err})")
        if shell is None and source.is_dir():  # a folder written by `enneper-sym run`
            try:
                data = np.load(source / "timeseries.npz")
                t, theta, omega = data["t"], data["theta"], data["omega"]
            except (OSError, KeyError, ValueError) as err:
                return _refused(f"{source}: not a run folder (timeseries.npz with t, theta, "
                                f"omega: {err})")
        if shell is not None:  # the run recorded its camera; nothing to load
            name, height = str(shell["scene"]), float(shell["camera_height"])
            height, where = (None if np.isnan(height) else height), f"{source}/shell.npz"
        elif source.is_dir():
            name = args.scene
            if name is None:
                try:
                    name = json.loads((source / "summary.json").read_text())["scene"]
                except (OSError, KeyError, ValueError):
                    return _refused(f"{source}: no summary.json naming its scene: give --scene")
            sc = scene.load(name, args.set)
        else:
            sc = scene.load(str(source), args.set)
            # Samples at the frame times; the footage computes what was filmed itself.
            run = engine.simulate(scene.load(str(source), args.set + [
                f"time.output_step={1 / args.fps!r}", "observables.orientation=false",
                "observables.energies=false"]))
            if not run.solution.success:
                print(f"enneper-sym render: {sc.name}: the solver failed "
                      f"({run.solution.message}); nothing written", file=sys.stderr)
                return 1
            t, theta, omega = run.t, run.theta, run.solution.y[1]
        if shell is None:
            name, height, where = sc.name, sc.observables["camera_height"], sc.source
    except scene.SceneError as err:
        return _refused(err)
    rings = args.mesh or (footage.TOP_RINGS if args.camera == "top" else footage.PERSPECTIVE_RINGS)
    view = footage.TopView(args.resolution, args.blur, args.noise, args.shading == "normal",
                           args.seed)
    try:  # before the frames: they are the long part
        out = output.check_folder(Path(args.out or f"out/{name}-{args.camera}"))
    except scene.SceneError as err:
        return _refused(err)
    try:
        if shell is not None:
            film = footage.of_shell(name, t, shell["theta"], shell["positions"],
                                    shell["faces"], shell["marker"], args.fps, height)
        else:
            film = footage.of_trajectory(sc.sheet, sc.name, t, theta, omega, args.fps,
                                         height, rings)
        if len(film.t) < 2:
            return _refused(f"--fps {args.fps}: fewer than two frames in {t[-1] - t[0]:g} s")
        written = footage.write(film, out, camera_view=args.camera, fmt=args.format,
                                frames=args.frames, view=view, progress=not args.quiet,
                                source=str(source))
    except ValueError as err:  # the camera model: a camera not above the plate
        return _refused(f"{where}: observables.camera_height: {err}")
    print(f"{name}: {len(film.t)} frames at {film.fps:g} fps ({args.camera} camera"
          + (f", {height:g} m above the mount" if height else ", orthographic") + ")")
    print(f"wrote {', '.join(written)} to {out}")
    return 0


TRACK_HELP = """Assumes: one sheet filmed from above by a fixed camera; the largest connected region
beyond a global Otsu threshold (skimage.filters.threshold_otsu) per frame is the sheet, bright
on dark (--sheet dark for the reverse), wholly inside every frame; uniformly spaced frames
(the video's frame rate, or --fps for a folder of images sorted by name or a GIF); less than
pi/4 of orientation change between frames. Orientation: skimage.measure.regionprops' angle
(from the image's row axis to the major axis) + pi/2, i.e. counter-clockwise from the image's
column axis (lab x, image up = lab y), unwrapped (pi-periodic) from the first frame's value in
(-pi/2, pi/2]. Writes frame, t, orientation, area (px), eccentricity (regionprops'),
centroid_column, centroid_row, threshold. Refuses (exit 2, nothing written): unreadable files,
blank frames, a lost sheet (area jump > 20 %, touching the border), a round silhouette, a
jump of more than pi/4, fewer than 10 frames."""


def track(args) -> int:
    import numpy as np

    from enneper_sym import track as tracker

    if args.fps is not None and not (args.fps > 0 and np.isfinite(args.fps)):
        return _refused(f"--fps {args.fps}: must be > 0")
    try:
        trace = tracker.track(Path(args.source), args.fps, args.sheet, progress=not args.quiet)
    except tracker.TrackError as err:
        return _refused(err)
    path = tracker.write(trace, Path(args.out))
    c = trace.columns
    print(f"{args.source}: {c['t'].size} frames at {trace.fps:g} fps; orientation "
          f"{c['orientation'].min():.4f}..{c['orientation'].max():.4f} rad; area "
          f"{c['area'].mean():.0f} ± {c['area'].std():.1f} px; eccentricity "
          f"{c['eccentricity'].mean():.4f}")
    print(f"wrote {path}")
    return 0


FIT_HELP = """Reads columns t (s, increasing) and orientation (--angle orientation: converted to the
total Bonnet angle by inverting the camera model at the scene's camera height) or theta
(--angle bonnet). Fits the damped pendulum (theta0, f0, t_relax, phase, offset) to the whole
trace by least squares with covariance errors, runs the Methods' peak procedure on the
small-angle oscillations, and finds the aging and viscosity of the scene's sheet that give the
fitted f0 and t_relax. Writes fitted-scene.toml (for enneper-sym run), summary.json, fit.csv,
fit.png. Refuses (exit 2, nothing written): unreadable or short traces, missing columns, NaNs,
non-increasing time, no peaks, an f0 the sheet cannot reach."""


def fit(args) -> int:
    import json

    from enneper_sym import fit as fitting
    from enneper_sym import output, scene

    window = None
    if args.methods_window:
        try:
            window = tuple(float(v) for v in args.methods_window.split(":"))
            if len(window) != 2 or not window[0] < window[1]:
                raise ValueError
        except ValueError:
            return _refused(f"--methods-window {args.methods_window}: expected START:STOP "
                            "in seconds, START < STOP")
    try:
        out = output.check_folder(Path(args.out or f"out/{Path(args.trace).stem}-fit"))
        sc = scene.load(args.scene, args.set)
        result = fitting.fit(Path(args.trace), sc, args.angle, window)
    except (scene.SceneError, fitting.FitError) as err:
        return _refused(err)
    written = fitting.write(result, sc, out)
    summary = fitting.summary(result, sc)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        p, e, m, s = result.pendulum.values, result.pendulum.errors, result.methods, result.sheet
        print(f"{args.trace}: {result.t.size} samples, {result.angle} -> Bonnet angle"
              + (f" (d orientation / d theta = {result.rate:.6g})" if result.rate else ""))
        print(f"  least squares: f0 = {p['f0']:.6g} ± {e['f0']:.2g} Hz, t_relax = "
              f"{p['t_relax']:.6g} ± {e['t_relax']:.2g} s, theta0 = {p['theta0']:.4g} rad, "
              f"equilibrium {p['offset']:.6g} rad, residual rms "
              f"{result.pendulum.residual_rms:.3g} rad")
        if m is not None:
            print(f"  Methods ({m.peak_times.size} peaks): f0 = {m.natural_frequency:.6g} Hz, "
                  f"t_relax = {m.relaxation_time:.6g} s, f_D = {m.damped_frequency:.6g} Hz")
        print(f"  sheet of {sc.name}: aging {s.aging:.6g} ± {result.errors[0]:.2g}, viscosity "
              f"{s.viscosity:.6g} ± {result.errors[1]:.2g} Pa s")
        for note in result.notes:
            print(f"  note: {note}")
        print(f"wrote {', '.join(written)} to {out}")
    return 0


def bench(args) -> int:
    if args.kernels_only:
        from enneper_sym.bench import effects, kernels

        kernels.main(points=args.points)
        print()
        effects.main()
        return 0
    from enneper_sym.bench import report

    from enneper_sym import output
    from enneper_sym.scene import SceneError

    if args.report and args.only:
        return _refused(SceneError("--report", args.report, "the report there would hold "
                                   "only the --only parts: write it from a whole run"))
    if args.notes and args.only:
        return _refused(SceneError("--notes", "--only", "--notes measures nothing"))
    try:
        out = output.check_folder(Path(args.out or ("out/bench-quick" if args.quick
                                                    else "out/bench")), whole=False)
        if args.notes:
            report.renote(out, args.report)
            print(f"bench --notes: {out / report.NOTES} written into {out / report.REPORT}"
                  + (f" and {args.report}" if args.report else ""))
            return 0
    except SceneError as err:
        return _refused(err)
    command = ("enneper-sym bench" + (" --quick" if args.quick else "") + f" --out {out}"
               + (f" --report {args.report}" if args.report else ""))
    report.run(out, quick=args.quick, command=command, parts=args.only, report=args.report)
    return 0


def parser() -> argparse.ArgumentParser:
    from enneper_sym.bench.report import PARTS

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
    p.add_argument("--workers", type=int, help="local processes (default 1: this one, its "
                   "compiled loop on every core; at most the cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the chunks as tasks on a "
                   "dask.distributed cluster (needs the cluster extra)")
    p.add_argument("--resume", action="store_true", help="keep the chunks an interrupted "
                   "sweep into the same --out finished (OUT/chunks)")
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
    p.add_argument("--out", default=FIGURE_NAME, help="the PNG (a folder: FOLDER/plate.png)")
    p.add_argument("--angles", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75],
                   help="Bonnet angles in units of pi")
    p.add_argument("--order", type=int, default=1)
    p.set_defaults(func=figure)
    p = sub.add_parser("render", help="footage of a scene's (or a run folder's) trajectory "
                       "through the experiment's camera: MP4/GIF, PNG frames, truth.csv",
                       description=RENDER_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("source", nargs="?", metavar="SCENE|RUN_DIR",
                   help="a scene (run first) or a folder written by `enneper-sym run` "
                   "(default: paper-free-aged)")
    p.add_argument("--camera", choices=("top", "perspective"), default="top",
                   help="top: the overhead camera's silhouette; perspective: a 3-D view with "
                   "an edge point's path")
    p.add_argument("--fps", type=float, default=250.0, help="frames per second (default 250)")
    p.add_argument("--resolution", type=int, default=512, help="frame side in pixels (512)")
    p.add_argument("--blur", type=float, default=1.0,
                   help="Gaussian blur, standard deviation in pixels (1; top view)")
    p.add_argument("--noise", type=float, default=0.02,
                   help="sensor noise, standard deviation in units of full scale (0.02)")
    p.add_argument("--shading", choices=("normal", "none"), default="normal",
                   help="shade faces by |n . v| (normal) or a flat silhouette (none)")
    p.add_argument("--seed", type=int, default=0, help="noise seed (0)")
    p.add_argument("--mesh", type=int, help="rings of the disk mesh (top 40, perspective 16)")
    p.add_argument("--format", choices=("mp4", "gif"), default="mp4")
    p.add_argument("--frames", action="store_true", help="also write PNG frames in DIR/frames")
    p.add_argument("--scene", help="a run folder's scene (default: the one its summary names)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--out", metavar="DIR", help="output folder (default out/SCENE-CAMERA)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=render)
    p = sub.add_parser("track", help="the orientation angle of the sheet in a video or a "
                       "folder of frames, as a CSV trace", description=TRACK_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("source", metavar="VIDEO|FRAMES_DIR")
    p.add_argument("--out", default="trace.csv", help="the trace CSV (default trace.csv)")
    p.add_argument("--fps", type=float, help="frame rate (required for a folder or a GIF; "
                   "default: the video's)")
    p.add_argument("--sheet", choices=("bright", "dark"), default="bright",
                   help="the sheet is brighter (default) or darker than the background")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=track)
    p = sub.add_parser("fit", help="fit a free-decay trace: Methods' estimates, least-squares "
                       "damped pendulum, the sheet's aging and viscosity, a fitted scene",
                       description=FIT_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace", metavar="TRACE.csv")
    p.add_argument("--scene", help="the sheet's geometry, material and camera height "
                   "(default: paper-free-aged)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--angle", choices=("orientation", "bonnet"), default="orientation",
                   help="the trace's angle: orientation (column orientation, converted "
                   "through the camera model) or bonnet (column theta)")
    p.add_argument("--methods-window", metavar="START:STOP",
                   help="times (s) for the Methods' peak fit (default: the small-angle "
                   "oscillations above the noise)")
    p.add_argument("--out", metavar="DIR", help="output folder (default out/TRACE-fit)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=fit)
    p = sub.add_parser("bench", help="work-precision sets, alternatives, model hierarchy, "
                       "codegen options and the performance targets: tables, PNGs, "
                       "BENCHMARKS.md in --out")
    p.add_argument("--quick", action="store_true",
                   help="shortened scenes, fewer tolerances and repeats (a few minutes)")
    p.add_argument("--out", help="output folder (default out/bench or out/bench-quick)")
    p.add_argument("--report", metavar="FILE",
                   help="also write BENCHMARKS.md here, its figure links into --out (the "
                        "committed report: --out benchmarks --report BENCHMARKS.md)")
    p.add_argument("--only", nargs="+", metavar="PART",
                   choices=PARTS,
                   help="run only these parts")
    p.add_argument("--notes", action="store_true",
                   help="measure nothing: rewrite the section read by hand in --out's "
                        "BENCHMARKS.md (and --report) from --out's NOTES.md")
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
