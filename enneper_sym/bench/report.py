"""`enneper-sym bench [--quick] [--out DIR] [--report FILE]`: run every measurement, write
the tables (CSV), the work-precision PNGs and ``BENCHMARKS.md`` (machine, versions, command,
figures) in DIR, and the report also at FILE (its figure links into DIR). DIR/NOTES.md, the
reading of the targets by hand, is included in the report as it stands (``--notes``: that
section alone rewritten, nothing measured). The committed report:
``enneper-sym bench --out benchmarks --report BENCHMARKS.md``."""

from __future__ import annotations

import csv
import math
import os
import platform
import re
import sys
import time
from pathlib import Path

PARTS = ("workprecision", "alternatives", "hierarchy", "codegen", "kernels", "sweep",
         "regenerate", "import", "memory", "drive", "phasediagram", "shell")
WP_FIELDS = ("case", "solver", "method", "interpolant", "setting", "value", "status",
             "message", "nfev", "first_s", "time_s", "compile_s", "err_final", "err_dense",
             "err_resolved")
TRAJECTORY_FIELDS = WP_FIELDS + ("duration", "window")
SHELL_FIELDS = ("study", "rings", "theta0", "dt", "dofs", "steps", "f0", "t_relax",
                "f0_step_error", "t_relax_step_error", "f0_order", "t_relax_order",
                "f0_mesh_error", "t_relax_mesh_error", "f0_mode_error", "t_relax_mode_error",
                "balance", "fit_rms", "seconds")
#: The hand-written reading of the targets, kept beside the report in its folder.
NOTES = "NOTES.md"
NOTES_HEADING = "## Reading the targets (by hand)"
REPORT = "BENCHMARKS.md"
QUICK_SWEEP = 20  # --quick: a 20x20 sweep, extrapolated to 100x100
QUICK_MEMORY = ("paper-spinning",)  # --quick: the largest (each scene a fresh process, ~4 s)


def machine() -> dict:
    import numba
    import numpy
    import scipy
    import sympy

    from llvmlite import binding

    info = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            info.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    from enneper_sym import __version__ as ours

    # A virtual machine's model name is often only the vendor's ("AMD EPYC"): the core LLVM
    # compiles for and the clock tell such machines apart (seen here: 2x apart in the time of
    # a sweep's evaluation).
    mhz = info.get("cpu MHz")
    return {"nproc": os.cpu_count(), "cpu": info.get("model name", "unknown"),
            "llvm cpu": binding.get_host_cpu_name(),
            "clock": f"{float(mhz) / 1e3:.2f} GHz" if mhz else "unknown",
            "platform": platform.platform(),
            "python": sys.version.split()[0], "numpy": numpy.__version__,
            "scipy": scipy.__version__, "sympy": sympy.__version__, "numba": numba.__version__,
            "numba SVML": bool(getattr(numba.config, "USING_SVML", False)),
            "enneper_sym": ours}


def write_csv(path: Path, rows, fields=None):
    fields = fields or (list(rows[0]) if rows else [])
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(fields), extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)


WP_PANELS = (("err_dense", "max error over dense output"), ("err_final", "error at final time"))
TRAJECTORY_PANELS = (("err_resolved", "max error over the output times the reference resolves"),
                     ("err_dense", "max error over all output times"))


def plot_workprecision(rows, out: Path, panels=WP_PANELS) -> list[str]:
    from enneper_sym.output import figure

    files = []
    for case in dict.fromkeys(r["case"] for r in rows):
        # fixed margins: tight_layout's extra draw was ~40 % of a figure's 1.2 s (log axes)
        fig = figure(figsize=(11, 4.5))
        fig.subplots_adjust(left=0.07, right=0.985, bottom=0.12, top=0.87, wspace=0.22)
        axes = fig.subplots(1, 2, sharey=False)
        mine = [r for r in rows if r["case"] == case]
        for solver in dict.fromkeys(r["solver"] for r in mine):
            ok = [r for r in mine if r["solver"] == solver and r["status"] == "ok"
                  and r["err_dense"] > 0]
            if not ok:
                continue
            ok.sort(key=lambda r: r["time_s"])
            style = "o-" if solver.startswith("enneper_sym") else "s--"
            for ax, (key, _) in zip(axes, panels):
                ax.loglog([r["time_s"] for r in ok], [max(r[key], 1e-17) for r in ok], style,
                          label=solver, ms=4)
        failed = sorted({r["solver"].split(".")[-1] for r in mine if r["status"] != "ok"})
        for ax, (_, title) in zip(axes, panels):
            ax.set_xlabel("wall time (s, min over repeats; compile excluded)")
            ax.set_ylabel("|theta - theta_ref| (rad)")
            ax.set_title(title)
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.suptitle(f"work-precision: {case}" + (f"  (refused/failed: {', '.join(failed)})"
                                                   if failed else ""), fontsize=10)
        name = "workprecision-" + re.sub(r"[^A-Za-z0-9_.-]+", "-", case).strip("-") + ".png"
        fig.savefig(out / name, dpi=110)
        files.append(name)
    return files


def plot_hierarchy(rows, out: Path) -> str:
    from enneper_sym.output import figure

    fig = figure(figsize=(6, 4.5))
    ax = fig.subplots()
    for model in dict.fromkeys(r["model"] for r in rows):
        if model.startswith("full"):
            continue
        sel = [r for r in rows if r["model"] == model]
        ax.loglog([r["amplitude"] for r in sel], [max(r["err_rel"], 1e-17) for r in sel], "o-",
                  label=f"{model} ({sel[0]['scene']})")
    ax.set_xlabel("amplitude: max |theta| of the full model (rad)")
    ax.set_ylabel("max |theta - theta_full| / max |theta_full|")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("model hierarchy against the full nonlinear pendulum")
    fig.tight_layout()
    fig.savefig(out / "hierarchy.png", dpi=110)
    return "hierarchy.png"


def _g(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, float):
        if math.isnan(x):
            return "nan"
        return f"{x:.{digits}g}"
    return str(x)


def _table(rows, cols, headers=None):
    lines = ["| " + " | ".join(headers or cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(_g(r.get(c)) for c in cols) + " |")
    return "\n".join(lines)


def run(out: Path, quick=False, log=print, command=None, parts=None, report=None) -> dict:
    """Run the measurements; write DIR/*.csv, DIR/*.png, DIR/BENCHMARKS.md (and the same at
    ``report``, its figure links relative to it). Returns results."""
    from enneper_sym.bench import (alternatives, codegen_options, drive, hierarchy, kernels,
                                   memory, performance, phasediagram, workprecision)
    from enneper_sym.bench import shell as shell_bench

    parts = set(parts or PARTS)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    res: dict = {"machine": machine(), "quick": quick, "command": command,
                 "load_before": os.getloadavg()}
    repeats = 1 if quick else 3  # repeats after the first call, which counts too
    points = 2 * 10**5 if quick else 10**6

    def run_workprecision():
        res["wp"], res["references"] = workprecision.run(quick=quick, repeats=repeats, log=log)
        write_csv(out / "workprecision.csv", res["wp"], WP_FIELDS)
        res["wp_png"] = plot_workprecision(res["wp"], out)

    def run_alternatives():
        res["trajectory"], res["trajectory_ratio"] = alternatives.trajectories(
            quick=quick, repeats=repeats, log=log)
        write_csv(out / "trajectory.csv", res["trajectory"], TRAJECTORY_FIELDS)
        res["trajectory_png"] = plot_workprecision(
            [dict(r, case="trajectory-" + r["case"]) for r in res["trajectory"]], out,
            TRAJECTORY_PANELS)
        c = workprecision.case("paper-free-aged")  # always the shipped 2 s
        theta_ref, _, _ = workprecision.reference(c)
        res["alt"] = alternatives.measure(
            c, theta_ref, repeats=repeats + 2,
            methods=alternatives.QUICK_SCIPY_METHODS if quick else alternatives.SCIPY_METHODS)
        ladder = {"dop853": [("rtol", 10.0 ** -k) for k in range(6, 13)],
                  "dopri5": [("rtol", 10.0 ** -k) for k in range(6, 13)]}
        res["alt_ours"] = workprecision.measure(c, theta_ref, methods=("dopri5", "dop853"),
                                                repeats=max(repeats, 5), settings=ladder)
        rows = res["alt"] + res["alt_ours"]
        write_csv(out / "alternatives.csv", rows, WP_FIELDS)
        res["alt_png"] = plot_workprecision([dict(r, case="alternatives-" + r["case"])
                                             for r in rows], out)

    def run_hierarchy():
        res["hierarchy"] = hierarchy.run(quick=quick, repeats=repeats)
        write_csv(out / "hierarchy.csv", res["hierarchy"])
        res["hierarchy_png"] = plot_hierarchy(res["hierarchy"], out)

    def run_codegen():
        res["codegen"] = codegen_options.run(points=points, repeats=repeats, quick=quick)
        write_csv(out / "codegen_options.csv", res["codegen"])

    def run_kernels():
        # each call takes milliseconds: compare's default repeats and windows cost a few s,
        # and --quick's one repeat is noise (a 2.9x of a kernel that runs 8.6x)
        res["kernels"] = kernels.compare(10**6)
        write_csv(out / "kernels.csv", res["kernels"])

    def run_sweep():
        res["sweep"] = performance.sweep(QUICK_SWEEP if quick else 100,
                                         repeats=1 if quick else 3)
        res["sweep_breakdown"] = performance.sweep_breakdown(QUICK_SWEEP if quick else 100)

    def run_regenerate():
        res["regenerate"] = performance.regenerate_cold()

    def run_import():
        res["import"] = performance.import_first_call(2 if quick else 3)

    def run_memory():
        res["memory"] = memory.run(log=log, names=QUICK_MEMORY if quick else None)
        write_csv(out / "memory.csv", res["memory"])

    def run_drive():
        res["drive"] = drive.run(quick=quick, repeats=repeats)
        write_csv(out / "drive.csv", res["drive"]["rows"])

    def run_phasediagram():
        res["phasediagram"] = phasediagram.run(quick=quick, log=log)
        write_csv(out / "phasediagram.csv", res["phasediagram"]["rows"])
        res["phasediagram_png"] = phasediagram.plot(res["phasediagram"], out)

    def run_shell():
        res["shell"] = shell_bench.run(quick=quick, log=log)
        acc = res["shell"]["accuracy"]
        write_csv(out / "shell.csv", [dict(study="step", **r) for r in acc["by_step"]]
                  + [dict(study="mesh", **r) for r in acc["by_mesh"]]
                  + [dict(study="amplitude", **r) for r in acc["by_amplitude"]], SHELL_FIELDS)
        res["shell_png"] = shell_bench.plot(res["shell"], out)

    steps = (("workprecision", "work-precision sets", run_workprecision),
             ("alternatives", "alternatives (solve_ivp) and the trajectory target",
              run_alternatives),
             ("hierarchy", "model hierarchy", run_hierarchy),
             ("codegen", "codegen options", run_codegen),
             ("kernels", "kernels vs lambdify (10^6 points)", run_kernels),
             ("sweep", f"sweep {QUICK_SWEEP if quick else 100}x{QUICK_SWEEP if quick else 100}",
              run_sweep),
             ("regenerate", "regenerate --check, cold", run_regenerate),
             ("import", "import + first call", run_import),
             ("memory", "peak memory of the shipped scenes", run_memory),
             ("drive", "tabulated drive: error, cost, trajectories", run_drive),
             ("phasediagram", "phase diagram: labels against tolerance and drive",
              run_phasediagram),
             ("shell", "the shell in time: 1 s at 20 rings, accuracy against step and mesh",
              run_shell))
    res["part_seconds"] = {}
    for name, what, step in steps:
        if name not in parts or (quick and name == "regenerate"):
            continue
        log(f"{what} ...")
        begun = time.perf_counter()
        step()
        res["part_seconds"][name] = time.perf_counter() - begun
        log(f"  {name}: {res['part_seconds'][name]:.0f} s")
    res["seconds"] = time.perf_counter() - started
    res["load_after"] = os.getloadavg()
    res["notes"] = _notes(out)
    _write(out, markdown(res), report)
    log(f"bench: wrote {out}" + (f" and {report}" if report is not None else "")
        + f" in {res['seconds']:.0f} s")
    return res


def _notes(out: Path) -> str:
    notes = out / NOTES
    return notes.read_text() if notes.is_file() else ""


def _write(out: Path, text: str, report) -> None:
    """DIR/BENCHMARKS.md, and the copy at ``report`` with its figure links into DIR."""
    (out / REPORT).write_text(text)
    if report is not None:
        report = Path(report)
        report.write_text(relinked(text, os.path.relpath(out.resolve(), report.resolve().parent)))


def renote(out: Path, report=None) -> None:
    """Rewrite the section read by hand in DIR/BENCHMARKS.md (and at ``report``) from
    DIR/NOTES.md as it stands now, every measured line kept: the report a whole run would
    write with these notes."""
    from enneper_sym.scene import SceneError

    out = Path(out)
    path = out / REPORT
    if not path.is_file():
        raise SceneError(str(path), "bench --notes", "no report to rewrite: run the bench first")
    text = path.read_text()
    start = text.find(NOTES_HEADING)
    if start < 0:  # written without notes: they go where markdown puts them, after the targets
        start = end = text.find("\n## ", text.find("## Performance targets")) + 1 or len(text)
    else:
        end = text.find("\n## ", start) + 1 or len(text)
    notes = _notes(out)
    if re.search(r"^## ", notes, re.MULTILINE):  # it would end the section for the next rewrite
        raise SceneError(str(out / NOTES), "## heading", "a level-2 heading ends the report's "
                         "section: use ### inside the notes")
    section = _notes_section(notes)
    _write(out, text[:start] + ("\n".join(section) + "\n" if section else "") + text[end:],
           report)


def _targets(res) -> list[str]:
    lines = []
    k = res.get("kernels")
    if k:
        agree = max(r["rel_diff"] for r in k)
        each = "; ".join(f"{r['kernel']} {r['ratio']:.1f}x ({'met' if r['ratio'] >= 10 else 'MISSED'}"
                         f", floor {r['floor_ratio']:.0f}x)" for r in k)
        lines.append(f"- generated kernels vs `sympy.lambdify(numpy, cse=True)` on 10^6 points "
                     f"(target >= 10x each; in brackets the floor ratio, the most a kernel "
                     f"writing a fresh output could reach): {each}; "
                     f"largest difference from lambdify {agree:.2g} of max |value| (target "
                     f"1e-14: {'met' if agree <= 1e-14 else 'MISSED'}).")
    for tr in res.get("trajectory_ratio") or ():
        lines.append(_trajectory_line(tr))
    sw = res.get("sweep")
    if sw:
        # the integration scales with the points, the rest (interpreter, imports, planning,
        # writing) hardly: extrapolate the breakdown's integration alone (the sweep part
        # measures both)
        b = res["sweep_breakdown"]
        total = sw["seconds"] + b["run_s"] * (10000 / sw["points"] - 1)
        runs = ", ".join(f"{t:.1f}" for t in sw["runs"])
        line = (f"- `{sw['command']}` (the shipped settings): {sw['seconds']:.1f} s wall for "
                f"{sw['grid']} points, the best of runs of {runs} s "
                f"({sw['per_point_ms']:.2f} ms/point")
        if sw["points"] != 10000:
            line += (f"; 100x100 extrapolated, its integration ({b['run_s']:.2f} s in one "
                     f"process) scaled to 10^4 points: ~{total:.1f} s")
        line += (f"). Target 100x100 <= 10 s: "
                 f"{'met' if total <= 10 else f'MISSED by ~{total - 10:.1f} s'}"
                 + ("" if sw["returncode"] == 0 else f" (exit {sw['returncode']})") + ".")
        lines.append(line)
        lines.append(
            f"  Where its time goes (in one process, {b['threads']} threads, "
            f"{b['points']} points, {b['method']}): planning (every axis value validated) "
            f"{b['plan_s']:.2f} s, loading the compiled loop {b['load_s']:.2f} s, "
            f"integration {b['run_s']:.2f} s wall ({b['cpu_s']:.2f} s of the threads; "
            f"{b['nfev']:.0f} evaluations a point, {b['ns_per_rhs']:.0f} ns each with the "
            f"loop's work; {b['stopped']} points stopped at their deciding crossing, "
            f"{b.get('settled', 0)} settled on a periodic orbit), "
            f"writing {b['write_s']:.2f} s; the rest of the command's wall time is the "
            "interpreter and imports.")
    pd = res.get("phasediagram")
    if pd:
        shipped = pd["shipped"]
        row = next((r for r in pd["rows"] if r["model"] == shipped["model"]
                    and r["rtol"] == shipped["rtol"]
                    and r.get("settle", 0.0) == shipped.get("settle", 0.0)), None)
        if row is None:
            lines.append(f"- phase-diagram labels at the shipped settings (rtol "
                         f"{shipped['rtol']:g}, {shipped['model']} drive): not in the "
                         "measured ladder.")
        else:
            share = 1 - row["differ_share"]
            verdict = ("met" if share >= 0.99 else "MISSED") if pd["grid"] == "100x100" else \
                "not judged on this grid"
            lines.append(
                f"- phase-diagram labels at the shipped settings (rtol {shipped['rtol']:g}, "
                f"{shipped['model']} drive, settle {shipped.get('settle', 0.0):g} rad), "
                f"{pd['grid']}: {100 * share:.2f} % of the "
                f"{pd['points'] - pd['chaotic']} non-chaotic points as the reference (rtol "
                f"1e-11, exact) labels them (target >= 99 % on 100x100: {verdict}), in "
                f"{row['seconds']:.1f} s of "
                "sweep (in one process, compile excluded); see the phase-diagram section.")
    sh = res.get("shell")
    if sh:
        lines.append(_shell_target(sh["timing"]))
    rg = res.get("regenerate")
    if rg:
        lines.append(f"- `enneper-sym regenerate --check` from a cold process (every derivation "
                     f"and emission, nothing written): {rg['seconds']:.1f} s wall (target < 60 s: "
                     f"{'met' if rg['seconds'] < 60 else 'MISSED'}; exit {rg['returncode']}, "
                     f"`{rg['output']}`).")
    elif res.get("quick"):
        lines.append("- `enneper-sym regenerate` cold: not measured by --quick (run the full "
                     "bench).")
    im = res.get("import")
    if im and "error" not in im:
        first = im["import_kernel_s"] + im["first_call_s"]
        lines.append(f"- import + first call of a cached kernel (fresh interpreter): import "
                     f"`generated.dynamics` {im['import_kernel_s']:.3f} s + first "
                     f"`pendulum_rhs` call {im['first_call_s']:.3f} s = {first:.3f} s; whole "
                     f"process including interpreter start and a first `solve()` "
                     f"{im['process_s']:.2f} s (target < 1 s: "
                     f"{'met' if first < 1 else 'MISSED'}).")
    return lines


def _shell_target(t) -> str:
    how = (f"{t['seconds']:.1f} s for {t['simulated_s']:g} s simulated, extrapolated linearly "
           f"to 1 s: ~{t['per_simulated_s']:.0f} s" if t["extrapolated"]
           else f"{t['per_simulated_s']:.1f} s")
    return (f"- 1 s of paper-free-aged (theta0 = pi/2) on the shell at {t['rings']} rings "
            f"({t['dofs']} dofs, dt {t['dt'] * 1e3:g} ms, {t['newton_per_step']:.1f} Newton "
            f"iterations and {t['lu_per_step']:.2f} factorizations a step): {how} wall "
            f"(target <= {t['target_s']:g} s: {'met' if t['met'] else 'MISSED'}; statics "
            f"{t['statics_s']:.1f} s apart; energy balance {t['balance']:.1e}).")


def _shell_section(sh, png) -> list[str]:
    from enneper_sym.bench import shell

    acc = sh["accuracy"]
    cols = ["rings", "dt", "steps", "f0", "t_relax", "f0_step_error", "t_relax_step_error",
            "f0_order", "t_relax_order", "balance", "seconds"]
    mesh = ["rings", "dt", "dofs", "f0", "t_relax", "f0_mesh_error", "t_relax_mesh_error",
            "balance", "seconds"]
    amplitude = ["rings", "theta0", "dt", "f0", "t_relax", "f0_mode_error",
                 "t_relax_mode_error", "fit_rms", "balance", "seconds"]
    limit = acc["limit"]

    def precise(rows):  # f0 and t_relax to 6 digits: their step differences are ~1e-3
        return [dict(r, **{k: f"{r[k]:.6g}" for k in ("f0", "t_relax")}) for r in rows]

    return ["## The shell in time", "", " ".join(shell.__doc__.split("\n\n", 1)[1].split()), "",
            _shell_target(sh["timing"]), "", f"![shell]({png})", "",
            f"Against the step ({acc['rings']} rings; the limit dt -> 0: f0 "
            f"{limit['f0']:.5f} Hz, t_relax {limit['t_relax']:.5f} s):", "",
            _table(precise(acc["by_step"]), cols), "",
            f"Against the mesh (the Bonnet mode's mesh limit {acc['extrapolated'][0]} Hz, "
            f"{acc['extrapolated'][1]} s):", "", _table(precise(acc["by_mesh"]), mesh), "",
            f"Against the amplitude ({acc['rings']} rings, beside the Bonnet mode of that mesh, "
            f"{acc['mode'][0]} Hz, {acc['mode'][1]} s):", "",
            _table(precise(acc["by_amplitude"]), amplitude), ""]


def _trajectory_line(tr) -> str:
    eq, same = tr["ours_equal_error"], tr["ours_same_rtol"]
    where = ("at the output times" if tr["window"] is None else
             f"at the output times of the first {tr['window']:g} s, which the reference "
             "resolves (chaotic beyond)")
    span = f", {tr['duration']:g} s" if tr.get("duration") else ""
    other = tr.get("alternative_case", tr["case"])
    against = ("" if other == tr["case"] else
               f" (on {other}: the alternative lambdifies the exact torque, and our errors are "
               "against its reference)")
    text = (f"- one trajectory ({tr['case']}{span}) at rtol {tr['rtol']:g}: "
            f"solve_ivp(DOP853) + lambdify rhs{against} {tr['their_time_s'] * 1e3:.1f} ms "
            f"(max error {tr['their_err']:.2g} rad {where})")
    for interpolant in ("native", "hermite"):
        if interpolant in same:
            s = same[interpolant]
            text += (f"; ours dop853 {interpolant} at rtol {tr['rtol']:g} "
                     f"{s['time_s'] * 1e3:.3f} ms (error {s['err']:.2g}): {s['ratio']:.0f}x")
    if eq:
        text += (f"; cheapest ours at equal or smaller error (dop853 {eq['interpolant']}, "
                 f"rtol {eq['rtol']:.2g}) {eq['time_s'] * 1e3:.3f} ms (error {eq['err']:.2g}): "
                 f"**{eq['ratio']:.0f}x** (target >= 100x: "
                 f"{'met' if eq['ratio'] >= 100 else 'MISSED'})")
    else:
        text += "; none of ours reaches its error (target >= 100x: MISSED)"
    return text + "."


def _loads(values):
    return "-" if not values else ", ".join(f"{v:.2f}" for v in values)


def _notes_section(notes) -> list[str]:
    """The report's lines for NOTES.md (none without notes)."""
    if not notes:
        return []
    return [NOTES_HEADING, "", f"_{NOTES} beside this report's tables and figures, written by "
            "hand from them, included as it stands._", "", notes.strip(), ""]


def relinked(text: str, folder: str) -> str:
    """The report with its figure links (``](name.png)``) into ``folder``."""
    folder = Path(folder).as_posix()
    return re.sub(r"\]\(([^)/]+\.png)\)", lambda m: f"]({folder}/{m[1]})", text)


def markdown(res) -> str:
    m = res["machine"]
    parts = ["<!-- Written by `enneper-sym bench` (enneper_sym/bench/report.py); the section "
             f"\"Reading the targets\" is {NOTES} from the same folder, by hand. -->",
             "# Benchmarks", ""]
    if res.get("quick"):
        parts += ["**These are `--quick` figures** (shortened scenes, fewer tolerances, "
                  "options and repeats, no Radau among the solve_ivp alternatives, a "
                  f"{QUICK_SWEEP}x{QUICK_SWEEP} sweep with its integration extrapolated to "
                  "100x100, a 12x12 phase diagram, the shell timed over a few steps and its "
                  "accuracy at 5 rings, the memory of two scenes, no cold regenerate). "
                  "The full run is `enneper-sym bench --out DIR`.", ""]
    times = ", ".join(f"{k} {v:.0f} s" for k, v in res.get("part_seconds", {}).items())
    parts += [f"Produced by `{res.get('command') or 'enneper-sym bench'}` in "
              f"{res.get('seconds', 0):.0f} s" + (f" ({times})" if times else "") + ".", "",
              "Machine: " + ", ".join(f"{k} {v}" for k, v in m.items()), "",
              "Timing: minimum over repeats, wall clock, compile (or cache load) excluded "
              "and reported apart; the machine is shared, so small times carry noise of tens "
              "of percent. Load average (1, 5, 15 min) at the start "
              f"{_loads(res.get('load_before'))}, at the end {_loads(res.get('load_after'))}.",
              "", "## Performance targets", ""]
    parts += _targets(res)
    parts.append("")
    parts += _notes_section(res.get("notes"))
    if res.get("kernels"):
        from enneper_sym.bench import kernels

        parts += ["## Generated kernels vs lambdify (10^6 points)", "",
                  _table(res["kernels"], ["kernel", "first_s", "numba_s", "numba_1thread_s",
                                          "lambdify_s", "ratio", "floor_s", "floor_ratio",
                                          "rel_diff"]), "",
                  KERNELS_NOTE.format(svml=m["numba SVML"], parallel_min=_parallel_min(),
                                      min_time=kernels.MIN_TIME), ""]
    if res.get("wp"):
        parts += ["## Work-precision sets", "",
                  "Reference: SciPy `solve_ivp(DOP853, rtol=1e-13, atol=1e-16)` with the "
                  "compiled right-hand side (an independent integrator implementation); "
                  "its self-check is the max difference from the same solve at rtol 1e-12: errors "
                  "below a case's self-check are not resolved by its reference.", "",
                  _table([dict(case=k, **v) for k, v in res["references"].items()],
                         ["case", "duration", "points", "seconds", "self_check", "note"]), "",
                  "Adaptive methods: atol = 1e-3 rtol. Fixed-step methods: dt = period / "
                  "steps_per_period (period = 1/f0). Errors in rad; `err_dense` = max over "
                  "t_eval, `err_final` at the last time.", ""]
        for png in res.get("wp_png", []):
            parts.append(f"![{png}]({png})")
        parts += ["", _table(res["wp"], ["case", "method", "interpolant", "setting", "value",
                                          "status", "nfev", "time_s", "compile_s",
                                          "err_final", "err_dense"]), ""]
        bad = [r for r in res["wp"] if r["status"] != "ok"]
        if bad:
            parts += ["Refused or failed (listed, not hidden):", ""]
            seen = set()
            for r in bad:
                key = (r["case"], r["method"], r["status"])
                if key not in seen:
                    seen.add(key)
                    parts.append(f"- {r['case']} / {r['method']}: {r['status']}: {r['message']}")
            parts.append("")
    if res.get("trajectory"):
        parts += ["## Trajectory target", "", TRAJECTORY_NOTE, "",
                  _table(res["trajectory"], ["case", "duration", "solver", "value", "nfev",
                                             "time_s", "err_final", "err_dense",
                                             "err_resolved"]), ""]
        parts += [f"![{png}]({png})" for png in res.get("trajectory_png", [])] + [""]
    if res.get("alt"):
        parts += ["## Alternatives: scipy.integrate.solve_ivp", "",
                  "paper-free-aged (2 s, 2001 output times), rtol 1e-8, atol 1e-11; the "
                  "lambdified rhs is `sympy.lambdify(args, outputs, 'numpy', cse=True)` of the "
                  "derivation's `pendulum_rhs` expressions.", "",
                  _table(res["alt"] + res["alt_ours"], ["solver", "value", "status", "nfev",
                                                        "time_s", "err_final", "err_dense"]),
                  ""]
        for png in res.get("alt_png", []):
            parts.append(f"![{png}]({png})")
        parts.append("")
    if res.get("hierarchy"):
        parts += ["## Model hierarchy", "", hierarchy_doc(), "",
                  f"![hierarchy]({res['hierarchy_png']})", "",
                  _table(res["hierarchy"], ["model", "scene", "parameter", "amplitude",
                                            "err_max", "err_rel", "time_s", "full_time_s"]),
                  ""]
    if res.get("memory"):
        parts += ["## Memory of the shipped scenes", "",
                  "`enneper-sym run SCENE` (simulate, observables, write the outputs) in a "
                  "fresh interpreter each: peak resident set size (VmHWM), the "
                  "interpreter, NumPy, SciPy, Numba and the loaded kernels included.", "",
                  _table(res["memory"], ["scene", "samples", "orientation", "peak_rss_mb",
                                         "seconds", "exit"],
                         ["scene", "output samples", "orientation", "peak RSS (MB)",
                          "wall (s)", "exit"]), ""]
    if res.get("drive"):
        parts += _drive_section(res["drive"])
    if res.get("shell"):
        parts += _shell_section(res["shell"], res.get("shell_png"))
    if res.get("phasediagram"):
        parts += _phasediagram_section(res["phasediagram"], res.get("phasediagram_png"))
    if res.get("codegen"):
        parts += ["## Code generator options", "",
                  "The geometry derivation (order 1) emitted with `module_source(..., config)` "
                  "into a temporary directory, the shipped `CodegenConfig` with the changes "
                  f"named; array loops on {res['codegen'][0]['points']:,} points into a "
                  "preallocated output (no wrapper); error relative to the shipped module.", "",
                  _table(res["codegen"], ["options", "kernel", "time_s", "compile_s",
                                          "rel_err"]), ""]
    return "\n".join(parts) + "\n"


TRAJECTORY_NOTE = (
    "One trajectory of each scene at its shipped duration and output times (1 ms): SciPy "
    "`solve_ivp(DOP853, rtol=1e-8, atol=1e-11)` with the lambdified right-hand side "
    "(`sympy.lambdify(..., 'numpy', cse=True)` of the derivations' `pendulum_rhs` and, driven, "
    "`dipole_torque` outputs) and with the compiled one, against our dop853 over half-decade "
    "tolerances (atol = 1e-3 rtol) with its own 7th-order interpolant (`native`, 3 extra "
    "evaluations a step) and the cubic Hermite one (`+hermite`, none). Errors against the "
    "work-precision reference at the output times: `err_resolved` over the window the reference "
    "resolves (all of it for the free scene; the first 3 s of the chaotic spinning one), which "
    "the target compares. Time: wall clock, minimum over the first call and the repeats (3 of "
    "SciPy's, 5 of ours, and on both sides as many more as fill 0.2 s: "
    "`alternatives.TARGET_MIN_TIME`); ours includes the Python "
    "front of `solve()`. Drive models measured: exact (and tabulated, once a scene offers "
    "`effects.magnet.drive_model`).")


KERNELS_NOTE = (
    "`numba_s`: `enneper_sym.geometry` (the wrapper and the generated array loop, on numba's "
    "threads); `numba_1thread_s`: the same with `numba.set_num_threads(1)`; `floor_s`: a loop "
    "that only writes a fresh output of the kernel's width (no kernel with this interface is "
    "faster; `floor_ratio` = lambdify_s / floor_s, the most any kernel could gain); "
    "`rel_diff`: max |ours - lambdify| / max |lambdify|. Each time is the minimum over 5 "
    "repeats and as many more as fill {min_time} s (`kernels.MIN_TIME`), the same on every side. "
    "What the generator does (`CodegenConfig(unit_phases="
    "('phi', 'theta'), array_loops='parallel', contract=True, nonnegative=('r',))` in the "
    "geometry modules' headers): fused multiply-adds (no reassociation; 10-16 % of a loop's "
    "time), the check r >= 0 counted inside the loop (no pass of its own over r), and the angles "
    "enter as their unit phases, one sincos of phi and one of theta per point, and "
    "cos(3 phi + 2 theta) etc. are real and imaginary parts of products of their powers; a "
    "kernel whose trig is of one sum alone (the normal: phi + theta, the second form: "
    "2 phi + theta) takes one sincos of that sum, taken exactly as a head and a tail "
    "(derive/unit_phases.py, with the error analysis); numba SVML here: {svml}, so the sincos "
    "is a branch-free fdlibm reduction and kernel (< 1 ulp) that LLVM vectorizes, where a libm "
    "call would keep the loop scalar; the loop writes through a flat view of the output (a "
    "constant stride), runs in spans on numba's threads from {parallel_min} points, and takes "
    "c and R "
    "as one value for all points (no broadcast copies). Against mpmath at hard points "
    "(tests/test_unit_phases.py) the unit-phase kernels stay within 8 u of the expression's "
    "scale, where libm on a rounded 3 phi + 2 theta is up to 57 u off at moderate angles and "
    "1e8 u at angles of 1e5: most of `rel_diff` is lambdify's own rounding of the combined "
    "angles.")


def _parallel_min():
    from enneper_sym.generated import geometry_n1

    return geometry_n1.PARALLEL_MIN


def hierarchy_doc():
    from enneper_sym.bench import hierarchy

    return " ".join(hierarchy.__doc__.split("\n\n", 1)[1].split())


def _drive_section(dr) -> list[str]:
    from enneper_sym.bench import drive

    return ["## Tabulated drive", "", " ".join(drive.__doc__.split("\n\n", 1)[1].split()), "",
            f"One evaluation of the right-hand side: {dr['exact_ns']:.0f} ns with the "
            f"generated exact torque, {dr['free_ns']:.0f} ns without a drive.", "",
            _table(dr["rows"], ["tolerance", "pieces", "error", "build_ms", "table_kb", "ns",
                                "dtheta_paper-bounded", "dtheta_paper-spinning"],
                   ["drive_tolerance", "pieces", "measured error / max Q", "build (ms)",
                    "table (KiB)", "ns per rhs", "max dtheta paper-bounded 10 s (rad)",
                    "max dtheta paper-spinning 3 s (rad)"]), ""]


def _phasediagram_section(pd, png) -> list[str]:
    from enneper_sym.bench import phasediagram

    choice, shipped = pd["choice"], pd["shipped"]
    lines = ["## Phase diagram: what accuracy costs", "",
             " ".join(phasediagram.__doc__.split("\n\n", 1)[1].split()), "",
             f"Grid {pd['grid']}: {pd['spinning']} points spin in the reference (rtol 1e-11, "
             f"exact drive, {pd['reference_seconds']:.1f} s); chaotic: {pd['chaotic']} "
             f"({pd['chaotic_tolerance']} by tolerance, rtol 1e-11 against 1e-12; "
             f"{pd['chaotic_perturbation']} by a 1e-10 rad perturbation of the start). "
             f"Locking ratios on {pd['locking_grid']}: {pd['locking_chaotic']} chaotic.", ""]
    if png:
        lines += [f"![{png}]({png})", ""]
    lines += [_table(pd["rows"], ["model", "rtol", "settle", "seconds", "cost_s", "nfev",
                                  "settled",
                                  "differ", "differ_share", "differ_strict_share", "failed",
                                  "locking_seconds", "locking_differ_share"],
                     ["drive", "rtol", "settle (rad)", "wall (s)", "ranked by (s)",
                      "evaluations a point",
                      "points settled",
                      "labels differing (non-chaotic)", "share", "share, chaotic by "
                      "tolerance only", "failed", "locking: wall (s)",
                      "locking: n/m differing (non-chaotic)"]), ""]
    if choice:
        lines.append(f"The cheapest setting with >= {100 * phasediagram.AGREEMENT:g} % of the "
                     f"non-chaotic labels right: rtol {choice['rtol']:g} with the "
                     f"{choice['model']} drive, settle {choice.get('settle', 0.0):g} rad "
                     f"({choice['seconds']:.1f} s measured, {choice['cost_s']:.1f} s as "
                     "ranked, "
                     f"{100 * (1 - choice['differ_share']):.2f} %).")
    else:
        lines.append(f"No measured setting has >= {100 * phasediagram.AGREEMENT:g} % of the "
                     "non-chaotic labels right.")
    lines += [f"Shipped in paper-phase-diagram.toml: rtol {shipped['rtol']:g}, atol "
              f"{shipped['atol']:g}, the {shipped['model']} drive (drive_tolerance "
              f"{shipped['drive_tolerance']:g}), settle {shipped.get('settle', 0.0):g} rad.", ""]
    return lines
