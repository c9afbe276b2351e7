"""The discrete shell: element derivatives, assembly, the meshes, the associate family at
delta = 0, statics, and the lowest modes against the geometry kernels and the reduced
pendulum under refinement (the classical plates are in test_plate.py)."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from enneper_sym import geometry, machine, mesh, modes, shell
from enneper_sym.generated import shell as kernels
from enneper_sym.sheet import Sheet

SHEET = Sheet()  # the paper-free-aged sheet: f0 = 6.00 Hz
PLATE = Sheet(aging=0.0)  # the non-Euclidean plate


def _coarse(sheet, rings, clamp=None):
    return shell.Shell(sheet, mesh.disk(rings, sheet.r_edge, clamp or sheet.r_edge / 4))


def _element_inputs(kind, rng, count=6):
    """Elements of a coarse mesh on the preferred surface, positions perturbed by 10 % of a
    spacing and director angles by 0.1 rad; boundary elements free and clamped."""
    s = _coarse(SHEET, 6)
    q = s.rest_state()
    nv = s.mesh.n_vertices
    q[:3 * nv] += rng.normal(scale=0.1 * s.mesh.spacing, size=3 * nv)
    q[3 * nv:] += rng.normal(scale=0.1, size=s.n_edges)
    columns = np.stack(s._columns(kind, q), 1)
    parameters = np.stack(s.parameters[kind], 1)
    picks = rng.choice(len(columns), size=count, replace=False)
    if kind == "boundary":  # both kinds of boundary edge
        picks = np.concatenate([np.flatnonzero(s.clamped)[:2], np.flatnonzero(~s.clamped)[:2]])
        assert set(parameters[picks, -1]) == {0.0, 1.0}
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
    for coords, parameters in elements:
        n = coords.size
        values = element(*coords, *parameters)
        assert values[0] == pytest.approx(energy(*coords, *parameters), rel=1e-13)
        g, H = _unpack(values, n)
        unit = np.where(np.arange(n) < n - 3, spacing, 1.0)  # positions (m), angles (rad)
        eye = np.diag(1e-5 * unit)
        g_fd = np.array([(energy(*(coords + e), *parameters) - energy(*(coords - e), *parameters))
                         / (2e-5 * u) for e, u in zip(eye, unit)])
        H_fd = np.array([(np.array(element(*(coords + e), *parameters)[1:1 + n])
                          - np.array(element(*(coords - e), *parameters)[1:1 + n])) / (2e-5 * u)
                         for e, u in zip(eye, unit)])
        # in energy per unit move (a spacing, a radian), so that all entries compare
        assert np.abs((g - g_fd) * unit).max() <= 1e-6 * np.abs(g * unit).max()
        scaled = np.outer(unit, unit)
        assert np.abs((H - H_fd) * scaled).max() <= 1e-6 * np.abs(H * scaled).max()


def test_assembly_matches_directional_differences():
    s = _coarse(SHEET, 6)
    rng = np.random.default_rng(3)
    nv = s.mesh.n_vertices
    q = s.rest_state()
    q[:3 * nv] += rng.normal(scale=0.05 * s.mesh.spacing, size=3 * nv)
    q[3 * nv:] += rng.normal(scale=0.05, size=s.n_edges)
    v = np.concatenate([rng.normal(size=3 * nv) * s.mesh.spacing, rng.normal(size=s.n_edges)])
    energy, gradient, hessian = s.assemble(q)
    assert energy == pytest.approx(s.energy(q), rel=1e-13)
    assert abs(hessian - hessian.T).max() == 0.0
    t = 1e-6
    slope = (s.energy(q + t * v) - s.energy(q - t * v)) / (2 * t)
    assert gradient @ v == pytest.approx(slope, rel=1e-7)
    curvature = (s.assemble(q + t * v)[1] - s.assemble(q - t * v)[1]) / (2 * t)
    assert np.abs(hessian @ v - curvature).max() <= 1e-6 * np.abs(curvature).max()


def _check_triangulation(m):
    uv = m.uv
    e1, e2 = uv[m.faces[:, 1]] - uv[m.faces[:, 0]], uv[m.faces[:, 2]] - uv[m.faces[:, 0]]
    area = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2
    assert (area > 0).all()  # counter-clockwise
    assert area.sum() == pytest.approx(np.pi * (m.r_edge**2 - m.r_inner**2), rel=0.01)
    assert len(m.interior) + len(m.boundary) == len(m.faces)
    # Every edge is in one or two elements; in two it is traversed in opposite senses.
    uses = np.zeros(m.n_edges)
    sense = np.zeros(m.n_edges)
    for kind in mesh.KINDS:
        np.add.at(uses, m.element_edges[kind].ravel(), 1)
        np.add.at(sense, m.element_edges[kind].ravel(), m.element_sense[kind].ravel())
    assert set(uses) == {1.0, 2.0}
    assert (sense[uses == 2] == 0).all()
    assert (uses == 1).sum() == len(m.boundary)  # one open edge per boundary element


def test_mesh_is_a_consistent_disk():
    m = mesh.disk(5, 0.06)
    assert m.n_vertices == 1 + 3 * 5 * 6
    assert len(m.faces) == 6 * 5**2
    _check_triangulation(m)
    assert len(m.boundary) == 6 * 5  # one per edge segment
    assert (m.ring[m.boundary[:, 1]] == 5).all() and (m.ring[m.boundary[:, 2]] == 5).all()
    for bad in (1, 2.5, True):
        with pytest.raises(ValueError, match="rings"):
            mesh.disk(bad, 0.06)


def test_annulus_puts_rings_on_the_clamp_and_grades_towards_it():
    for rings in (10, 20):
        m = mesh.disk(rings, 0.06, 3e-3)
        _check_triangulation(m)
        clamp, edge = m.ring == 0, m.ring == m.levels
        assert np.allclose(m.r[clamp], 3e-3, rtol=0, atol=1e-15)  # a ring on the clamp
        assert np.allclose(m.r[edge], 0.06, rtol=0, atol=1e-15)
        assert m.boundary_on_edge.sum() == edge.sum() and (~m.boundary_on_edge).sum() == clamp.sum()
        # Graded: near the clamp the radial steps grow in proportion to r (a constant count
        # of vertices per ring); outside r_t they are the disk's spacing r_edge / rings.
        radii = np.unique(m.r)
        steps = np.diff(radii)
        graded = radii[:-1] < mesh.GRADING * 0.06 - 1e-12
        assert np.ptp(steps[graded] / radii[:-1][graded]) < 1e-12
        assert np.allclose(steps[~graded], 0.06 / rings)
        # six-fold symmetric: turning by 60 degrees maps the vertex set onto itself
        uv = m.uv
        turned = uv @ np.array([[0.5, np.sqrt(3) / 2], [-np.sqrt(3) / 2, 0.5]])
        nearest = np.min(np.linalg.norm(turned[:, None] - uv[None], axis=2), axis=1)
        assert nearest.max() < 1e-12


def test_reference_area_converges_to_the_metric_area():
    # int Omega^2 dA over the disk, Omega = c (1 + r^2/R^2): closed form by hand.
    c, R, a = SHEET.c, SHEET.R, SHEET.r_edge
    exact = np.pi * c**2 * (a**2 + a**4 / R**2 + a**6 / (3 * R**4))
    errors = [abs(shell.Shell(SHEET, mesh.disk(n, a), clamp="edge").vertex_mass.sum()
                  / (SHEET.density * SHEET.thickness) - exact) for n in (8, 16, 32)]
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    assert (orders > 1.8).all(), orders  # inscribed polygon: second order


def _family(rings, thetas):
    """Shells clamped on the family members at total Bonnet angles ``thetas`` (delta = 0: the
    preferred angle moves only the rest shape and the clamp)."""
    grid = mesh.disk(rings, PLATE.r_edge, PLATE.r_edge / 4)
    return [shell.Shell(PLATE.replace(preferred_angle=float(t)), grid) for t in thetas]


def test_associate_family_has_equal_energy_at_delta_zero_under_refinement():
    angles = PLATE.preferred_angle + np.linspace(0, np.pi, 7)
    spreads, metrics = [], []
    for rings in (4, 8, 16):
        energies, metric = [], 0.0
        for s in _family(rings, angles):
            q = s.rest_state()
            energies.append(s.energy(q))
            for kind in shell.KINDS:
                a = s.forms(q, kind)[:, :3]
                abar = np.stack(s.parameters[kind][:3], 1)
                metric = max(metric, np.abs(a - abar).max() / np.abs(abar).max())
        spreads.append(np.ptp(energies) / np.mean(energies))
        metrics.append(metric)
    metric_orders = np.log2(np.array(metrics[:-1]) / metrics[1:])
    spread_orders = np.log2(np.array(spreads[:-1]) / spreads[1:])
    # The first form of the sampled family converges at second order (chords of an
    # isometry); the energy spread along the family much faster (measured 6.4, 6.0: the
    # mesh's six-fold symmetry is all that breaks the exact degeneracy, ledger
    # shell.family_is_rotation).
    assert (abs(metric_orders - 2) < 0.1).all(), metric_orders
    assert (spread_orders > 4).all(), spread_orders
    assert spreads[-1] < 1e-12


def test_every_family_member_relaxes_to_the_same_equilibrium_energy():
    # Angles unrelated by the mesh's symmetries; each shell clamped on its own member.
    rows = []
    for rings in (8, 16):
        statics = [s.equilibrium() for s in _family(rings, PLATE.preferred_angle
                                                     + np.array([0.0, 0.4, 1.1]))]
        for st in statics:
            assert st.decrement < 1e-15 * PLATE.young * PLATE.thickness**3
        energies = [st.energy for st in statics]
        rows.append(np.ptp(energies) / np.mean(energies))
    order = np.log2(rows[0] / rows[1])
    assert order > 1.8, rows  # measured 2.4 (7.2e-7 -> 1.4e-7; 3.3e-8 at 32 rings)
    assert rows[1] < 1e-6, rows


def test_newton_reaches_roundoff_from_the_preferred_surface():
    s = _coarse(SHEET, 12, 3e-3)
    st = s.equilibrium()
    assert st.iterations <= 8
    decrements = [h[2] for h in st.history]
    assert decrements[-1] < 1e-12 * decrements[0]
    # Quadratic convergence: the decrement is squared (up to a constant) step to step.
    assert decrements[-2] < 1e-3 * decrements[-3]


@pytest.fixture(scope="module")
def plate_modes():
    return modes.of_sheet(PLATE, 10, 4)


def test_bonnet_mode_is_the_softest_of_the_plate_and_overlaps_dx_dtheta(plate_modes):
    lowest = plate_modes.modes[0]
    assert lowest.label == "Bonnet"
    assert lowest.bonnet_overlap >= 0.99
    # "Near zero": its stiffness is the clamp's alone; below the next mode by a factor > 4
    # in frequency, and it vanishes with the clamp (test below).
    assert lowest.frequency < plate_modes.modes[1].frequency / 4


def test_bonnet_mode_of_the_plate_softens_with_the_clamp(plate_modes):
    frequencies = [modes.of_sheet(PLATE, 10, 1, clamp_radius=6e-3).modes[0].frequency,
                   plate_modes.modes[0].frequency,  # the default 3 mm
                   modes.of_sheet(PLATE, 10, 1, clamp_radius=1.5e-3).modes[0].frequency]
    ratios = np.array(frequencies[:-1]) / frequencies[1:]
    assert (ratios > 1.8).all(), frequencies  # f -> 0 with the clamp radius (measured 2.1, 2.0)


@pytest.fixture(scope="module")
def refinement():
    """The aged sheet on 10, 20, 40 rings (the graded mesh refines self-similarly at
    multiples of 5), modes until the flapping mode."""
    return {rings: modes.of_sheet(SHEET, rings, 12, until="flapping") for rings in (10, 20, 40)}


LISTED = modes.LISTED


def test_listed_modes_converge_at_second_order(refinement):
    f = {label: [result.find(label).frequency for result in refinement.values()]
         for label in LISTED}
    for label, values in f.items():
        d = np.diff(values)
        order = np.log2(abs(d[0] / d[1]))
        # measured: Bonnet 1.88, tilt 1.94, twist 1.99, m=0 1.95, flapping 2.02 (at 20, 40,
        # 80 rings: 1.97 - 2.00, notebook 06)
        assert order >= 1.8, (label, values, order)
    for result in refinement.values():
        assert result.modes[0].label == "Bonnet"  # the softest mode (paper's abstract)
        assert result.find("Bonnet").bonnet_overlap >= 0.99


def test_bonnet_mode_of_the_aged_sheet_converges_to_the_reduced_pendulum(refinement):
    f = [result.find("Bonnet").frequency for result in refinement.values()]
    limit = modes.richardson(f[1], f[2], 2.0, 2.0)
    # Above the reduced f0 by the clamp's stiffness, below it by the non-isometric
    # relaxation the reduction leaves out (documented): within 2 %.
    assert limit == pytest.approx(SHEET.natural_frequency, rel=0.02)  # measured +1.0 %


def test_bonnet_mode_turns_the_principal_axes_and_flapping_does_not(refinement):
    result = refinement[20]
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
    assert bonnet.axis_rate == pytest.approx(expected, rel=0.02)  # measured -0.5053
    assert abs(flapping.axis_rate) < 0.01 * abs(expected)  # measured 1e-4: axes fixed
    assert flapping.lobe_phase > 0.99 and flapping.normal_fraction > 0.9
    assert flapping.frequency > 5 * bonnet.frequency


THIN = SHEET.replace(thickness=1e-5)


@pytest.fixture(scope="module")
def thin_coarse():
    """The 10 um sheet on 10 rings: its equilibrium takes ~200 Newton iterations (the line
    search halves the steps for most of them; the paper's sheet takes a few)."""
    return modes.of_sheet(THIN, 10, 6)


def test_a_thin_sheet_on_a_coarse_mesh_is_flagged(thin_coarse, refinement):
    # h = 10 um: the bending length sqrt(h/kappa) is 0.6 mm, which 10 rings' edges do not
    # resolve, and the warning says so; the default sheet is not flagged. About the converged
    # equilibrium the Bonnet mode is 1.19 f0 (measured; 1.07 f0 on 20 rings, the clamp's
    # share), stiffer than the reduced model: the clamp and the coarse mesh only stiffen it.
    assert thin_coarse.statics.converged
    assert thin_coarse.find("Bonnet").frequency > THIN.natural_frequency
    warned = modes.warnings(thin_coarse)
    assert any("bending length" in w for w in warned)
    assert not any("did not converge" in w for w in warned)
    assert modes.resolution(thin_coarse.shell)["bending_length_m"] == pytest.approx(
        np.sqrt(1e-5 * SHEET.c * SHEET.R / 2), rel=0.01)  # kappa ~ 2/(c R) at the centre
    assert not modes.warnings(refinement[10])


def test_modes_about_an_unconverged_equilibrium_are_flagged_and_are_wrong(thin_coarse):
    """Newton stopped by its iteration cap (60, the default before): the spectrum says so,
    and it is wrong. About the 60th iterate of the thin sheet the mode closest to the Bonnet
    motion is 6-8x the Bonnet frequency about the equilibrium (this file once read that as
    a membrane-locked Bonnet mode at 7.6 f0)."""
    shell_ = thin_coarse.shell
    stopped = shell_.equilibrium(max_iterations=60)
    assert not stopped.converged and stopped.iterations == 60
    early = modes.spectrum(shell_, 6, statics=stopped)
    assert any("did not converge" in w for w in modes.warnings(early))
    closest = max(early.modes, key=lambda m: m.bonnet_overlap)
    assert closest.frequency > 3 * thin_coarse.find("Bonnet").frequency


def test_resources_estimate_grows_with_the_mesh_and_refuses_nothing_small():
    small, big = modes.resources(0.06, 20), modes.resources(0.06, 5000)
    assert small["dofs"] == pytest.approx(6 * mesh.disk(20, 0.06, 3e-3).n_vertices)
    assert small["memory_bytes"] < 1e9 < machine.available_memory() < big["memory_bytes"]


def test_cli_modes_prints_the_table_and_writes_pngs(tmp_path):
    out = tmp_path / "modes"
    done = subprocess.run([sys.executable, "-m", "enneper_sym.cli", "modes", "--mesh", "10",
                           "--count", "6", "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    table = json.loads(done.stdout)
    labels = [m["label"] for m in table["modes"]]
    # more than the 6 asked for: the search goes on until the flapping mode
    assert labels[0] == "Bonnet" and "flapping" in labels and len(labels) > 6
    assert table["reduced_f0_hz"] == pytest.approx(6.0, abs=0.01) and not table["warnings"]
    assert sorted(p.name for p in out.glob("mode-*.png")) == [f"mode-{k:02d}.png"
                                                              for k in range(1, len(labels) + 1)]
    assert (out / "modes.csv").read_text().count("\n") == len(labels) + 1
    assert "modes" in done.stderr  # the progress bar


@pytest.mark.parametrize("args, key, reason", [
    (["--set", "modes.clamp_radius=4 cm"], "modes.clamp_radius", "half the plate"),
    (["--count", "0"], "modes.count", "range"),
    (["--count", "100000"], "modes.count", "Lanczos"),
    (["--mesh", "5000"], "--mesh", "a run may use"),
])
def test_cli_modes_refuses_bad_input(tmp_path, args, key, reason):
    done = subprocess.run([sys.executable, "-m", "enneper_sym.cli", "modes", *args,
                           "--out", str(tmp_path / "x")], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 2
    assert key in done.stderr and reason in done.stderr and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()
