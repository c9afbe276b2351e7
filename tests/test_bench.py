"""The bench machinery on a tiny configuration: every solver is in the table, errors are
finite and decrease with tolerance. No timing assertions (timings are measurements)."""

import math

import numpy as np
import pytest

from enneper_sym.bench import alternatives, report, workprecision
from enneper_sym.integrators import ADAPTIVE, METHODS
from enneper_sym.scene import SceneError


@pytest.fixture(scope="module")
def tiny():
    c = workprecision.case("paper-free-aged", 0.2, "tiny-undamped", undamped=True)
    theta_ref, seconds, check = workprecision.reference(c)
    settings = {m: ([("rtol", 1e-4), ("rtol", 1e-7), ("rtol", 1e-10)] if m in ADAPTIVE
                    else [("steps_per_period", 20), ("steps_per_period", 80),
                          ("steps_per_period", 320)]) for m in METHODS}
    rows = workprecision.measure(c, theta_ref, repeats=1, settings=settings)
    return c, theta_ref, check, rows


def test_every_solver_in_the_table(tiny):
    _, _, check, rows = tiny
    assert {r["method"] for r in rows} == set(METHODS)
    assert all(r["status"] == "ok" for r in rows)
    assert check < 1e-10


def test_errors_finite_and_decreasing(tiny):
    _, _, _, rows = tiny
    assert {r["solver"] for r in rows} >= {"enneper_sym.dop853+hermite",
                                           "enneper_sym.dopri5+hermite"}
    for solver in {r["solver"] for r in rows}:
        sel = [r for r in rows if r["solver"] == solver]
        method = sel[0]["solver"]
        errs = [r["err_dense"] for r in sel]
        assert all(math.isfinite(e) and math.isfinite(r["err_final"])
                   for e, r in zip(errs, sel))
        assert errs[0] > errs[1] > errs[2] or errs[2] < 1e-11, (method, errs)


def test_refused_solvers_are_listed():
    c = workprecision.case("paper-free-aged", 0.1)  # damped: the symplectic ones refuse
    theta_ref = np.zeros_like(c.t_eval)
    rows = workprecision.measure(c, theta_ref, repeats=1, methods=("rk4", "verlet", "yoshida4"),
                                 settings={m: [("steps_per_period", 20)]
                                           for m in ("rk4", "verlet", "yoshida4")})
    status = {r["method"]: r["status"] for r in rows}
    assert status == {"rk4": "ok", "verlet": "refused", "yoshida4": "refused"}
    assert all(r["message"] for r in rows if r["status"] == "refused")


def test_alternatives_and_markdown(tiny, tmp_path):
    c, theta_ref, _, rows = tiny
    alt = alternatives.measure(c, theta_ref, repeats=1)
    assert {r["method"] for r in alt} == set(alternatives.SCIPY_METHODS)
    assert len(alt) == 2 * len(alternatives.SCIPY_METHODS)
    assert all(r["status"] == "ok" and math.isfinite(r["err_dense"]) for r in alt)
    # lambdify and the generated rhs give the same trajectory
    by = {r["solver"]: r["err_dense"] for r in alt}
    for m in alternatives.SCIPY_METHODS:
        a, b = by[f"solve_ivp.{m} + lambdify rhs"], by[f"solve_ivp.{m} + generated numba rhs"]
        assert abs(a - b) <= 1e-9
    ours = [dict(r, value=1e-8) if r["value"] == 1e-7 else r for r in rows]
    tr = alternatives.trajectory_ratio([dict(r, value=1e-8) for r in alt], ours, c.name)
    assert tr["their_time_s"] > 0
    text = report.markdown(dict(machine=report.machine(), quick=True, wp=rows,
                                references={c.name: dict(seconds=0.1, self_check=1e-13,
                                                         duration=0.2, points=201, note="")},
                                alt=alt, alt_ours=rows, trajectory_ratio=[tr]))
    assert "## Work-precision sets" in text and "nproc" in text
    target = next(line for line in text.splitlines() if line.startswith("- one trajectory"))
    assert "ours dop853 native" in target and "ours dop853 hermite" in target
    assert ("(target >= 100x: met)" in target) == (tr["ours_equal_error"]["ratio"] >= 100)
    assert report.plot_workprecision(rows, tmp_path)


def test_report_targets_notes_and_figure_links():
    """Each kernel's target line says met or MISSED by its own ratio; the notes by hand are
    included as they stand; the copy at the root links its figures into their folder."""
    kernels = [dict(kernel=name, ratio=ratio, floor_ratio=40.0, rel_diff=1e-15)
               for name, ratio in (("surface_rigid", 12.5), ("curvatures", 7.25))]
    text = report.markdown(dict(machine=report.machine(), kernels=kernels,
                                notes="- read by hand: 7.25x is not 10x.\n",
                                wp_png=["workprecision-x.png"], wp=[dict(case="x", status="ok")],
                                references={}))
    line = next(line for line in text.splitlines() if line.startswith("- generated kernels"))
    assert "surface_rigid 12.5x (met" in line and "curvatures 7.2x (MISSED" in line
    assert "## Reading the targets (by hand)" in text and "- read by hand: 7.25x" in text
    assert "](workprecision-x.png)" in text
    assert "](benchmarks/workprecision-x.png)" in report.relinked(text, "benchmarks")


def test_notes_alone_rewrite_the_report_a_whole_run_would_write(tmp_path):
    """`bench --notes`: DIR/BENCHMARKS.md and the copy elsewhere become what the run would
    have written with the NOTES.md of now (changed, added, removed), measured lines kept."""
    kernels = [dict(kernel="surface_rigid", ratio=12.5, floor_ratio=40.0, rel_diff=1e-15)]
    res = dict(machine=report.machine(), kernels=kernels, wp_png=["workprecision-x.png"],
               wp=[dict(case="x", status="ok")], references={})
    out, copy = tmp_path / "benchmarks", tmp_path / "BENCHMARKS.md"
    out.mkdir()
    (out / report.REPORT).write_text(report.markdown(dict(res, notes="- first reading\n")))
    for notes in ("- second reading,\n  over two lines\n", "", "- third reading\n"):
        (out / report.NOTES).write_text(notes)
        report.renote(out, copy)
        expected = report.markdown(dict(res, notes=notes))
        assert (out / report.REPORT).read_text() == expected
        assert copy.read_text() == report.relinked(expected, "benchmarks")
    (out / report.NOTES).write_text("- a reading\n\n## a heading of its own\n")
    with pytest.raises(SceneError, match="use ### inside the notes"):
        report.renote(out, copy)
    assert copy.read_text() == report.relinked(expected, "benchmarks")  # nothing written
    (out / report.REPORT).unlink()
    with pytest.raises(SceneError, match="no report to rewrite"):
        report.renote(out)


def test_hierarchy_mathieu_unchanged_by_the_integrator_library():
    """bench/hierarchy's Mathieu trajectory, now `solve(system="mathieu")`, equals the RK4 +
    cubic Hermite it used to hand-write (re-typed here in plain Python) to 1e-12."""
    from enneper_sym import drive
    from enneper_sym.bench import hierarchy

    coef = drive.dimensionless(0.16, 1.0, 3.0, 0.5, phase_g=0.4, phase_F=-0.3, w=2.05)
    a = (coef.eps_mu, coef.eps_gamma, coef.w, coef.phase_g, coef.eps_F, coef.phase_F)
    tbar = np.linspace(0.0, 40.0, 333)
    n = 4000
    got = hierarchy.mathieu_trajectory(0.05, 0.0, tbar, n, coef)

    def f(t, x, v):
        return v, (-2 * a[0] * v - (1 + a[1] * math.cos(a[2] * t + a[3])) * x
                   + a[4] * math.cos(a[2] * t + a[5]))

    h = tbar[-1] / n
    x, v, tb, out, j = 0.05, 0.0, 0.0, np.full(tbar.size, np.nan), 0
    d0 = f(tb, x, v)
    while j < tbar.size and tbar[j] <= 0.0:
        out[j] = x
        j += 1
    for i in range(n):
        k1 = d0
        k2 = f(tb + h / 2, x + h / 2 * k1[0], v + h / 2 * k1[1])
        k3 = f(tb + h / 2, x + h / 2 * k2[0], v + h / 2 * k2[1])
        k4 = f(tb + h, x + h * k3[0], v + h * k3[1])
        x1 = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v1 = v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        t1 = tbar[-1] if i == n - 1 else (i + 1) * h
        d1 = f(t1, x1, v1)
        while j < tbar.size and tbar[j] <= t1 + 1e-12 * h:
            s = (tbar[j] - tb) / h
            out[j] = ((1 + 2 * s) * (1 - s) ** 2 * x + s * (1 - s) ** 2 * h * d0[0]
                      + s * s * (3 - 2 * s) * x1 + s * s * (s - 1) * h * d1[0])
            j += 1
        x, v, tb, d0 = x1, v1, t1, d1
    assert np.max(np.abs(got - out)) <= 1e-12 * np.max(np.abs(out))


def test_shipped_driven_scene_runs_well_under_a_gigabyte():
    """`enneper-sym run paper-spinning` (10 s, 10 001 samples, orientation on) measured in a
    subprocess by the bench's memory part: it peaked at 5.7 GB before the orientation was
    computed from moments per Bonnet angle; measured ~234 MB (of which ~130 MB the imports,
    the baseline row). Asserted < 512 MB."""
    from enneper_sym.bench import memory

    row = memory.scene_peak("paper-spinning")
    assert row["exit"] == 0 and row["samples"] == 10001, row
    assert row["peak_rss_mb"] < 512, row
    floor = memory.baseline()["peak_rss_mb"]
    assert 50 < floor < row["peak_rss_mb"]


def test_phase_diagram_and_drive_parts_on_a_tiny_grid(tmp_path, monkeypatch):
    """bench --only phasediagram drive on 4 x 4 points and one tolerance: every setting is a
    row, the reference agrees with itself, chaotic points are counted, the sections and the
    figure are written; the tabulated drive meets its tolerances and gives nearly the exact
    trajectory."""
    from enneper_sym.bench import drive, phasediagram

    res = phasediagram.run(n=4, rtols=(1e-5,))
    assert [(r["model"], r["rtol"], r["settle"]) for r in res["rows"]] == [
        (m, 1e-5, s) for m in ("exact", "tabulated") for s in phasediagram.SETTLES]
    assert res["points"] == 16 and 0 <= res["chaotic"] <= res["points"]
    assert all(0 <= r["differ_share"] <= 1 and r["failed"] == 0 for r in res["rows"])
    monkeypatch.setattr(drive, "EVALUATIONS", 1000)
    dr = drive.run(quick=True, repeats=1)
    assert all(r["error"] <= r["tolerance"] for r in dr["rows"])
    assert dr["rows"][-1]["dtheta_paper-bounded"] < 1e-7
    text = report.markdown(dict(machine=report.machine(), quick=True, phasediagram=res,
                                phasediagram_png=phasediagram.plot(res, tmp_path), drive=dr))
    assert "## Phase diagram: what accuracy costs" in text and "## Tabulated drive" in text
    assert (tmp_path / "phasediagram.png").exists()
    # the labels target is judged on the 100 x 100 grid only
    shipped = dict(res["shipped"], rtol=1e-5, model="exact", settle=0.0)
    row = next(r for r in res["rows"] if (r["model"], r["settle"]) == ("exact", 0.0))
    for grid, verdict in (("4x4", "not judged on this grid"),
                          ("100x100", "met" if row["differ_share"] <= 0.01 else "MISSED")):
        text = report.markdown(dict(machine=report.machine(), quick=True,
                                    phasediagram=dict(res, shipped=shipped, grid=grid)))
        line = next(t for t in text.splitlines() if t.startswith("- phase-diagram labels"))
        assert f"(target >= 99 % on 100x100: {verdict})" in line


def test_quick_sweep_line_scales_the_integration_alone():
    """A 20 x 20 sweep of 4.0 s wall whose integration took 0.3 s: 100 x 100 is
    4.0 + 0.3 (10^4 / 400 - 1) = 11.2 s, not 4.0 x 25 = 100 s."""
    sweep = dict(points=400, grid="20x20", seconds=4.0, runs=[4.0], returncode=0,
                 per_point_ms=10.0, command="enneper-sym sweep paper-phase-diagram")
    breakdown = dict(points=400, plan_s=0.02, load_s=0.1, run_s=0.3, cpu_s=0.6, write_s=0.3,
                     nfev=13000.0, ns_per_rhs=110.0, threads=2, method="dop853", stopped=1,
                     settled=2)
    text = report.markdown(dict(machine=report.machine(), quick=True, sweep=sweep,
                                sweep_breakdown=breakdown))
    line = next(t for t in text.splitlines() if t.startswith("- `enneper-sym sweep"))
    assert "scaled to 10^4 points: ~11.2 s" in line and "MISSED by ~1.2 s" in line


def test_codegen_option_rows_emit_and_agree_with_the_shipped_module():
    """bench codegen (its quick rows) emits the geometry module under each option and runs
    its array loops: each agrees with the shipped module to rounding."""
    from enneper_sym.bench import codegen_options

    rows = codegen_options.run(points=2000, repeats=1, quick=True)
    assert {r["options"] for r in rows} == {o for o, _ in codegen_options.QUICK_OPTIONS}
    assert all(r["rel_err"] <= 1e-14 for r in rows), rows
