"""The discrete shell: element derivatives, assembly, the associate family at delta = 0,
statics, and the lowest modes against the geometry kernels and the reduced pendulum."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from enneper_sym import geometry, mesh, modes, shell
from enneper_sym.generated import shell as kernels
from enneper_sym.sheet import Sheet

SHEET = Sheet()  # the paper-free-aged sheet: f0 = 6.00 Hz
PLATE = Sheet(aging=0.0)  # the non-Euclidean plate


def _coarse(sheet, rings):
    """A coarse shell, clamped at its first ring (the 3 mm default needs 20 rings)."""
    return shell.Shell(sheet, mesh.disk(rings, sheet.r_edge), clamp_radius=sheet.r_edge / rings)


def _element_inputs(kind, rng, count=6):
    """Elements of a coarse mesh on the preferred surface, perturbed by 10% of a spacing."""
    s = _coarse(SHEET, 6)
    x = s.rest() + rng.normal(scale=0.1 * s.mesh.spacing, size=(s.mesh.n_vertices, 3))
    columns = np.stack(s._columns(kind, x), 1)
    parameters = np.stack(s.parameters[kind], 1)
    picks = rng.choice(len(columns), size=count, replace=False)
    return [(columns[i], parameters[i]) for i in picks], s.mesh.spacing


def _unpack(values, n):
    g = np.array(values[1:1 + n])
    H = np.zeros((n, n))
    H[np.triu_indices(n)] = values[1 + n:]
    return g, H + np.triu(H, 1).T


@pytest.mark.parametrize("kind", shell.KINDS)
def test_element_gradient_and_hessian_match_finite_differences(kind):
    rng = np.random.default_rng(7)
    elements, spacing = _element_inputs(kind, rng)
    energy = getattr(kernels, f"energy_{kind}")
    element = getattr(kernels, f"element_{kind}")
    step = 1e-5 * spacing
    for coords, parameters in elements:
        n = coords.size
        values = element(*coords, *parameters)
        assert values[0] == pytest.approx(energy(*coords, *parameters), rel=1e-13)
        g, H = _unpack(values, n)
        eye = np.eye(n) * step
        g_fd = np.array([(energy(*(coords + e), *parameters) - energy(*(coords - e), *parameters))
                         / (2 * step) for e in eye])
        H_fd = np.array([(np.array(element(*(coords + e), *parameters)[1:1 + n])
                          - np.array(element(*(coords - e), *parameters)[1:1 + n])) / (2 * step)
                         for e in eye])
        assert np.abs(g - g_fd).max() <= 1e-6 * np.abs(g).max()
        assert np.abs(H - H_fd).max() <= 1e-6 * np.abs(H).max()


def test_assembly_matches_directional_differences():
    s = _coarse(SHEET, 6)
    rng = np.random.default_rng(3)
    x = s.rest() + rng.normal(scale=0.05 * s.mesh.spacing, size=(s.mesh.n_vertices, 3))
    v = rng.normal(size=x.shape) * s.mesh.spacing
    energy, gradient, hessian = s.assemble(x)
    assert energy == pytest.approx(s.energy(x), rel=1e-13)
    assert abs(hessian - hessian.T).max() == 0.0
    t = 1e-6
    slope = (s.energy(x + t * v) - s.energy(x - t * v)) / (2 * t)
    assert gradient @ v.ravel() == pytest.approx(slope, rel=1e-7)
    curvature = (s.assemble(x + t * v)[1] - s.assemble(x - t * v)[1]) / (2 * t)
    assert np.abs(hessian @ v.ravel() - curvature).max() <= 1e-6 * np.abs(curvature).max()


def test_mesh_is_a_consistent_disk():
    m = mesh.disk(5, 0.06)
    assert m.n_vertices == 1 + 3 * 5 * 6
    assert len(m.faces) == 6 * 5**2
    uv = m.uv
    e1, e2 = uv[m.faces[:, 1]] - uv[m.faces[:, 0]], uv[m.faces[:, 2]] - uv[m.faces[:, 0]]
    area = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2
    assert (area > 0).all()  # counter-clockwise
    assert len(m.interior) + len(m.boundary) == len(m.faces)
    assert len(m.boundary) == 6 * 5  # one per edge segment
    assert (m.ring[m.boundary[:, 1]] == 5).all() and (m.ring[m.boundary[:, 2]] == 5).all()
    for bad in (1, 2.5, True):
        with pytest.raises(ValueError, match="rings"):
            mesh.disk(bad, 0.06)


def test_reference_area_converges_to_the_metric_area():
    # int Omega^2 dA over the disk, Omega = c (1 + r^2/R^2): closed form by hand.
    c, R, a = SHEET.c, SHEET.R, SHEET.r_edge
    exact = np.pi * c**2 * (a**2 + a**4 / R**2 + a**6 / (3 * R**4))
    errors = [abs(_coarse(SHEET, n).vertex_mass.sum()
                  / (SHEET.density * SHEET.thickness) - exact) for n in (8, 16, 32)]
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    assert (orders > 1.8).all(), orders  # inscribed polygon: second order


def _family_errors(rings):
    s = _coarse(PLATE, rings)
    angles = PLATE.preferred_angle + np.linspace(0, np.pi, 7)
    energies, metric = [], 0.0
    for theta in angles:
        x = s.rest(theta)
        energies.append(s.energy(x))
        for kind in shell.KINDS:
            a = s.forms(x, kind)[:, :3]
            abar = np.stack(s.parameters[kind][:3], 1)
            metric = max(metric, np.abs(a - abar).max() / np.abs(abar).max())
    return np.ptp(energies) / np.mean(energies), metric


def test_associate_family_has_equal_energy_at_delta_zero_under_refinement():
    spreads, metrics = zip(*(_family_errors(n) for n in (4, 8, 16, 32)))
    metric_orders = np.log2(np.array(metrics[:-1]) / metrics[1:])
    spread_orders = np.log2(np.array(spreads[:-1]) / spreads[1:])
    # The first form of the sampled family converges at second order (chords of an
    # isometry); the energy spread along the family faster (measured ~5: the mesh's six-fold
    # symmetry is all that breaks the exact degeneracy, ledger shell.family_is_rotation).
    assert (abs(metric_orders - 2) < 0.1).all(), metric_orders
    assert (spread_orders > 4).all(), spread_orders
    assert spreads[-1] < 1e-10


def test_every_family_member_relaxes_to_the_same_equilibrium_energy():
    # Angles unrelated by the mesh's symmetries (at theta = pi/3 multiples the relaxed
    # energies agree to roundoff: the family is a reference rotation, the mesh six-fold).
    rows = []
    for rings in (8, 16):
        s = shell.Shell(PLATE, mesh.disk(rings, PLATE.r_edge), clamp_radius=PLATE.r_edge / 4)
        statics = [s.equilibrium(s.rest(PLATE.preferred_angle + t)) for t in (0.0, 0.4, 1.1)]
        for st in statics:
            assert st.decrement < 1e-15 * PLATE.young * PLATE.thickness**3
        energies = [st.energy for st in statics]
        rows.append(np.ptp(energies) / np.mean(energies))
    order = np.log2(rows[0] / rows[1])
    assert order > 1.5, rows  # measured 1.8 (1.7e-4 -> 4.9e-5; 1.4e-5 at 32 rings)
    assert rows[1] < 1e-4, rows


def test_newton_reaches_roundoff_from_the_preferred_surface():
    s = _coarse(SHEET, 12)
    st = s.equilibrium()
    assert st.iterations <= 8
    decrements = [h[2] for h in st.history]
    assert decrements[-1] < 1e-12 * decrements[0]
    # Quadratic convergence: the decrement is squared (up to a constant) step to step.
    assert decrements[-2] < 1e-3 * decrements[-3]


@pytest.fixture(scope="module")
def plate_modes():
    return modes.of_sheet(PLATE, 40, 4)


def test_bonnet_mode_is_the_softest_of_the_plate_and_overlaps_dx_dtheta(plate_modes):
    lowest = plate_modes.modes[0]
    assert lowest.label == "Bonnet"
    assert lowest.bonnet_overlap >= 0.99
    # "Near zero": its stiffness is the clamp's alone; below the next mode by a factor > 4
    # in frequency, and it vanishes with the clamp (test below).
    assert lowest.frequency < plate_modes.modes[1].frequency / 4


def test_bonnet_mode_of_the_plate_softens_with_the_clamp(plate_modes):
    frequencies = [modes.of_sheet(PLATE, 40, 1, clamp_radius=6e-3).modes[0].frequency,
                   plate_modes.modes[0].frequency,  # the default 3 mm
                   modes.of_sheet(PLATE, 40, 1, clamp_radius=1.5e-3).modes[0].frequency]
    ratios = np.array(frequencies[:-1]) / frequencies[1:]
    assert (ratios > 2).all(), frequencies  # f -> 0 with the clamp radius (measured 2.3, 2.5)


@pytest.fixture(scope="module")
def aged_modes():
    return {rings: modes.of_sheet(SHEET, rings, count) for rings, count in ((20, 12), (40, 6))}


def test_bonnet_mode_of_the_aged_sheet_converges_to_the_reduced_pendulum(aged_modes):
    f = {rings: result.find("Bonnet").frequency for rings, result in aged_modes.items()}
    for result in aged_modes.values():
        assert result.find("Bonnet").bonnet_overlap >= 0.99
    # First-order convergence (the boundary edges' mid-edge normal); the extrapolated
    # frequency differs from the reduced f0 by the clamp and the finite-thickness
    # relaxation (documented): within 2 %.
    assert abs(f[40] - f[20]) < 0.005 * f[40]
    limit = modes.richardson(f[20], f[40], 2.0, 1.0)
    assert limit == pytest.approx(SHEET.natural_frequency, rel=0.02)


def test_bonnet_mode_turns_the_principal_axes_and_flapping_does_not(aged_modes):
    result = aged_modes[20]
    s = result.shell.sheet
    # dpsi/dtheta of the smooth family from the geometry kernel (-1/2 for n = 1: a member is
    # the reference disk turned by theta/2), at points of the annulus the rate averages over.
    r, phi = np.meshgrid(np.linspace(0.3, 0.7, 5) * s.r_edge, np.linspace(0, 2 * np.pi, 9))
    step = 1e-5
    turn = modes._turn(
        geometry.principal_direction_angle(r, phi, s.preferred_angle - step, s.c, s.R),
        geometry.principal_direction_angle(r, phi, s.preferred_angle + step, s.c, s.R))
    expected = turn.mean() / (2 * step)
    assert expected == pytest.approx(-0.5, rel=1e-6)
    bonnet, flapping = result.find("Bonnet"), result.find("flapping")
    assert bonnet.axis_rate == pytest.approx(expected, rel=0.01)  # measured -0.5013
    assert abs(flapping.axis_rate) < 0.01 * abs(expected)  # measured 7e-4: axes fixed
    assert flapping.lobe_phase > 0.99 and flapping.normal_fraction > 0.9
    assert flapping.frequency > 5 * bonnet.frequency


def test_cli_modes_prints_the_table_and_writes_pngs(tmp_path):
    out = tmp_path / "modes"
    done = subprocess.run([sys.executable, "-m", "enneper_sym.cli", "modes", "--mesh", "20",
                           "--count", "6", "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    table = json.loads(done.stdout)
    labels = [m["label"] for m in table["modes"]]
    assert "Bonnet" in labels and table["reduced_f0_hz"] == pytest.approx(6.0, abs=0.01)
    assert sorted(p.name for p in out.glob("mode-*.png")) == [f"mode-{k:02d}.png"
                                                              for k in range(1, 7)]
    assert (out / "modes.csv").read_text().count("\n") == 7


@pytest.mark.parametrize("args, key", [
    (["--mesh", "10"], "modes.mesh"),
    (["--set", "modes.clamp_radius=4 cm"], "modes.clamp_radius"),
    (["--count", "0"], "modes.count"),
])
def test_cli_modes_refuses_bad_input(tmp_path, args, key):
    done = subprocess.run([sys.executable, "-m", "enneper_sym.cli", "modes", *args,
                           "--out", str(tmp_path / "x")], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 2
    assert key in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "x").exists()
