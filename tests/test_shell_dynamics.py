"""The shell in time: its Kelvin–Voigt dissipation against the pendulum's beta, its drive
against the pendulum's, and the energy balance of the midpoint run (small meshes)."""

from __future__ import annotations

import numpy as np
import pytest

from enneper_sym import drive, modes
from enneper_sym import shell_dynamics as sd
from enneper_sym.generated import dynamics
from enneper_sym.mesh import disk
from enneper_sym.shell import CLAMP_RADIUS, Shell
from enneper_sym.sheet import Sheet

SHEET = Sheet()


def _shell(rings, clamp="inner"):
    return Shell(SHEET, disk(rings, SHEET.r_edge, CLAMP_RADIUS), clamp=clamp)


def test_dissipation_of_the_bonnet_motion_is_the_pendulums_beta():
    """D of the velocity dX/dtheta (+ the directors' rate) on the annulus equals beta =
    (tau h^3/6) int(-K) dA over it (the generated closed form, disk minus clamp disk); the
    plate is held nowhere, so that the rate is the family's everywhere. Observed: relative
    errors -1.5e-3, -5.6e-4, -1.5e-4 at 10/20/40 rings (order 1.88 from 20 to 40)."""
    s = SHEET
    beta = (dynamics.damping(s.r_edge, s.R, s.thickness, s.viscosity, 1)
            - dynamics.damping(CLAMP_RADIUS, s.R, s.thickness, s.viscosity, 1))
    errors = []
    for rings in (10, 20, 40):
        shell = _shell(rings, "free")
        u = shell.state(*modes.bonnet_field(shell))
        d, _, _ = shell.dissipation(shell.q_rest, u)
        errors.append(d / beta - 1)
    assert abs(errors[-1]) < 0.01
    order = np.log2(abs(errors[1] / errors[2]))
    assert order > 1.5, (errors, order)


def test_damping_matrix_is_the_velocity_gradient_of_the_rayleigh_function():
    shell = _shell(3)
    rng = np.random.default_rng(3)
    q = shell.q_rest + 1e-3 * rng.standard_normal(shell.n_dofs)
    u, w = rng.standard_normal((2, shell.n_dofs))
    d, cu, c = shell.dissipation(q, u)
    assert np.isclose(u @ (c @ u) / 2, d, rtol=1e-12)
    assert np.allclose(c @ u, cu, rtol=1e-12, atol=1e-12 * np.abs(cu).max())
    eps = 1e-3  # D is quadratic in u: the central difference is exact up to roundoff
    fd = (shell.dissipation(q, u + eps * w)[0] - shell.dissipation(q, u - eps * w)[0]) / (2 * eps)
    assert np.isclose(fd, w @ cu, rtol=1e-8)
    assert abs(c - c.T).max() <= 1e-14 * abs(c).max()


def test_forces_without_matrices_and_the_free_assembly():
    """force_{kind} (J^T dE/dF and J^T W J u, first-order chains) against the energy's
    central difference and the matrix kernels' gradients (a second-order chain); the
    assembly onto the free dofs against the full one restricted to them."""
    shell = _shell(3)
    rng = np.random.default_rng(5)
    q = shell.q_rest + 1e-3 * rng.standard_normal(shell.n_dofs)
    u, w = rng.standard_normal((2, shell.n_dofs))
    free = shell.free
    gradient, viscous = shell.forces(q, u)
    energy, g_all, k_all = shell.assemble(q)
    _, cu_all, c_all = shell.dissipation(q, u)
    assert np.allclose(gradient, g_all[free], rtol=0, atol=1e-12 * np.abs(g_all).max())
    assert np.allclose(viscous, cu_all[free], rtol=0, atol=1e-12 * np.abs(cu_all).max())
    w[:3 * shell.mesh.n_vertices] *= shell.mesh.spacing  # a direction on the mesh's scale
    w[~free] = 0.0
    t = 1e-6
    slope = (shell.energy(q + t * w) - shell.energy(q - t * w)) / (2 * t)
    assert gradient @ w[free] == pytest.approx(slope, rel=1e-7)
    e, g, k = shell.assemble(q, "free")
    _, cu, c = shell.dissipation(q, u, "free")
    assert e == energy and np.array_equal(g, g_all[free]) and np.array_equal(cu, cu_all[free])
    assert abs(k - k_all[free][:, free]).max() == 0.0
    assert abs(c - c_all[free][:, free]).max() == 0.0


PLACEMENT = drive.Placement(c=SHEET.c, R=SHEET.R, r_m=0.05, phi_m=0.4,
                            theta_bar=SHEET.preferred_angle, d=0.05, m1=0.18, m2=32.0)


def test_dipole_on_the_shell_is_the_pendulums_drive_along_the_family():
    """The shell's dipole energy on family members theta (the magnet at its face's point,
    moment along the face normal) converges to the pendulum's U(theta, t): at first order,
    the face normal's (observed 2.8e-2, 2.6e-2, 9.2e-3 at 10/20/40 rings, irregular with the
    point's place in its face)."""
    thetas, t, f = (-0.4, 0.0, 0.3), 0.01, 3.0
    exact = np.array([drive.energy(th, t, f, PLACEMENT) for th in thetas])
    errors = []
    for rings in (10, 20, 40):
        shell = _shell(rings)
        magnet = sd.Magnet(shell, PLACEMENT, f)
        values = [magnet.jet(shell.rest(SHEET.preferred_angle + th), t)[0] for th in thetas]
        errors.append(np.abs(np.array(values) - exact).max() / np.abs(exact).max())
    assert errors[-1] < 0.01 and errors[-1] < errors[0] / 2, errors


def test_dipole_gradient_and_hessian_against_differences():
    shell = _shell(5)
    magnet = sd.Magnet(shell, PLACEMENT, 3.0)
    x = shell.rest(SHEET.preferred_angle + 0.2)
    u, g, h = magnet.jet(x, 0.02)
    rng = np.random.default_rng(1)
    w = np.zeros_like(x)
    w[magnet.vertices] = rng.standard_normal((3, 3)) * 1e-3
    eps = 1e-4
    plus, minus = (magnet.jet(x + s * eps * w, 0.02) for s in (1, -1))
    step = w[magnet.vertices].ravel()
    assert np.isclose((plus[0] - minus[0]) / (2 * eps), g @ step, rtol=1e-6)
    assert np.allclose((plus[1] - minus[1]) / (2 * eps), h @ step, rtol=1e-5,
                       atol=1e-6 * np.abs(h @ step).max())


def test_driven_damped_run_balances_its_energy():
    """Kinetic + elastic + dissipated - work of the drive is constant along a midpoint run
    (the discrete gradient makes it exact up to Newton's tolerance)."""
    shell = _shell(3)
    magnet = sd.Magnet(shell, PLACEMENT, 5.0)
    dyn = sd.ShellDynamics(shell, magnet)
    q0 = sd.released(shell, 0.2)
    run = dyn.run(q0, np.zeros_like(q0), 0.03, dt=2e-3, t_eval=np.linspace(0, 0.03, 4))
    assert run.solution.success
    total = run.kinetic + run.elastic + run.dissipated - run.work
    scale = run.elastic[0] - run.elastic.min() + run.kinetic.max()
    assert run.dissipated[-1] > 1e-3 * scale and np.abs(run.work).max() > 1e-3 * scale
    assert np.abs(total - total[0]).max() < 1e-6 * scale


def test_bonnet_angle_and_flapping_amplitude_of_a_known_configuration():
    """A family member alone: its angle, no residual. Plus a multiple a of the flapping mode
    (largest displacement a): the residual is the mode's, its projection returns a, and
    the angle moves little (the mode is nearly mass-orthogonal to the Bonnet motion;
    observed 0.013 a / r_edge at theta = 0.2, amplitude to 4e-5 relative). Members far
    from the guess are found too (the search window's end is no minimum)."""
    shell = _shell(5)
    flapping = modes.spectrum(shell, 8, until="flapping").find("flapping")
    shape = flapping.shape / np.linalg.norm(flapping.shape, axis=1).max()
    member = shell.rest(SHEET.preferred_angle + 0.2)
    theta, residual = sd.bonnet_angle(shell, member)
    assert abs(theta - 0.2) < 1e-8 and residual < 1e-9 * SHEET.r_edge
    # beyond the search window around the guess 0: Brent's minimum of a quadratic is as
    # sharp as sqrt(eps) |theta| (observed 7e-9 at -2.5)
    for far in (np.pi / 2, -2.5):
        theta, residual = sd.bonnet_angle(shell, shell.rest(SHEET.preferred_angle + far))
        assert abs(theta - far) < 1e-7 and residual < 1e-7 * SHEET.r_edge
    amplitude = 1e-4  # m
    theta, residual = sd.bonnet_angle(shell, member + amplitude * shape, 0.1)
    assert abs(theta - 0.2) < 0.05 * amplitude / SHEET.r_edge
    assert residual > 0.1 * amplitude
    assert sd.flapping_amplitude(shell, member + amplitude * shape, theta, flapping) == \
        pytest.approx(amplitude, rel=1e-3)


def test_the_reduction_claims_numbers_at_ci_size():
    """The ledger's shell.reduction rows quote the Bonnet mode's frequency and modal t_relax
    per mesh; recomputed at 5 and 10 rings (the 20 and 40 ring values, as the note says, are
    the same computation, too costly here), and the sheet's reduced f0 and t_relax."""
    from enneper_sym.derive import shell as claims

    for rings, f, t in list(zip(claims.RELEASE_RINGS, claims.RELEASE_F_HZ,
                                claims.RELEASE_T_RELAX_S))[:2]:
        spectrum = modes.spectrum(_shell(rings), 4)
        bonnet = spectrum.find("Bonnet")
        assert bonnet.frequency == pytest.approx(f, abs=1e-4)
        assert sd.modal_relaxation(spectrum, bonnet) == pytest.approx(t, abs=1e-5)
    assert SHEET.natural_frequency == pytest.approx(claims.REDUCED_F0_HZ, abs=1e-4)
    assert SHEET.relaxation_time == pytest.approx(claims.REDUCED_T_RELAX_S, abs=1e-5)


def test_free_release_oscillates_and_relaxes_like_the_shells_bonnet_mode():
    """The nonlinear run from theta0 = 0.3 (the pendulum fitted to its Bonnet angle) against
    the linear analysis of the same mesh: the family is isometric, so the amplitude does not
    shift the frequency beyond the pendulum's sin(theta) (observed at 5 rings, dt = 1 ms:
    1e-4 in f, 3e-4 in t_relax; here, at 3 rings and 4 ms, -1.4e-3 and 3.0e-3)."""
    spectrum = modes.spectrum(_shell(3), 4)
    bonnet = spectrum.find("Bonnet")
    run = sd.free_release(SHEET, 3, 0.3, 0.4, 4e-3)
    assert run["balance"] < 1e-9
    assert run["f0"] == pytest.approx(bonnet.frequency, rel=2e-3)
    assert run["t_relax"] == pytest.approx(sd.modal_relaxation(spectrum, bonnet), rel=5e-3)


def test_free_release_from_the_papers_angle_relaxes_like_the_mode():
    """From theta0 = pi/2, beyond the Bonnet angle's search window around 0: the traced angle
    starts at pi/2 and the fitted t_relax is the mode's (observed at 3 rings, 4 ms: +0.2 %,
    f0 -0.8 %; at 10 rings, 1 ms: -0.35 % and -0.29 %). Tracing from 0 had put the first
    two samples at the window's ends (0.6, 1.2 rad) and the fit at +6.6 % (10 rings)."""
    spectrum = modes.spectrum(_shell(3), 4)
    bonnet = spectrum.find("Bonnet")
    run = sd.free_release(SHEET, 3, np.pi / 2, 0.4, 4e-3)
    assert run["theta"][0] == pytest.approx(np.pi / 2, abs=0.02)
    assert run["t_relax"] == pytest.approx(sd.modal_relaxation(spectrum, bonnet), rel=1e-2)
    assert run["f0"] == pytest.approx(bonnet.frequency, rel=1e-2)


def test_a_release_the_stepper_did_not_finish_is_refused(monkeypatch):
    """A run that stopped early (here at its max_steps) is not fitted as if it were the
    release: a fit to its first part passes for one (the bench's small-angle release was
    once such a fit, 190 steps of 1 ms of the 0.6 s, quoted in the ledger)."""
    import functools

    monkeypatch.setattr(sd, "solve_midpoint", functools.partial(sd.solve_midpoint,
                                                                max_steps=20))
    with pytest.raises(RuntimeError, match=r"stopped at t = 0\.08 s of 0\.4 s"):
        sd.free_release(SHEET, 3, 0.3, 0.4, 4e-3)


def test_the_release_in_time_the_ledger_quotes_is_the_benchmarks():
    """derive/shell.py RELEASE_IN_TIME (10 rings, 1 ms) against benchmarks/shell.csv, where
    `bench --only shell` measured it (the step study from pi/2, the amplitude study)."""
    import csv
    from pathlib import Path

    from enneper_sym.derive import shell as claims

    path = Path(__file__).resolve().parents[1] / "benchmarks" / "shell.csv"
    rows = [r for r in csv.DictReader(open(path)) if r["study"] == "amplitude"]
    measured = {float(r["theta0"]): (float(r["f0"]), float(r["t_relax"])) for r in rows
                if r["rings"] == "10" and float(r["dt"]) == 1e-3}
    for label, theta0 in (("0.3", 0.3), ("pi/2", np.pi / 2)):
        key = min(measured, key=lambda t: abs(t - theta0))
        assert key == pytest.approx(theta0)
        f, t = claims.RELEASE_IN_TIME[label]
        assert measured[key][0] == pytest.approx(f, abs=1e-4)
        assert measured[key][1] == pytest.approx(t, abs=1e-5)
