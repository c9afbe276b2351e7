"""The figure-level claims of the ledger (derive/figures.py states the model's numbers as
data, since a derivation may not run the model) recomputed with the runtime: if the model
no longer says what the ledger says, this fails: the 143-point sweep, the Floquet
classification of the spinning points, and Fig. 4's locking at four tight references each."""

from __future__ import annotations

import functools
from dataclasses import replace
from fractions import Fraction

import numpy as np
import pytest

from enneper_sym import drive, engine, floquet, locking, scene, sweep
from enneper_sym.derive import figures


@functools.cache
def locking_at(f):
    """paper-spinning's locking at f (Hz) at the four tight references."""
    return locking.of_scene("paper-spinning", [f"effects.magnet.f={f!r}"])


#: The ledger's phase-diagram numbers are the tight reference's labels (rtol 1e-11, the
#: exact drive, every point run through), with the points where the four references
#: disagree (chaotic) counted apart (derive/figures.py): at rtol 1e-8 two of the 143 labels
#: moved with the rounding of the rotor's phase.
RUN_THROUGH = ['effects.magnet.drive_model="exact"', "sweep.settle=0.0"]


@functools.cache
def phase_diagram():
    """The shipped paper-phase-diagram grid (13 x 11 points) at the four references: the
    reference's rows of the points they agree on, the base scene, the chaotic count."""
    base = scene.load("paper-phase-diagram", RUN_THROUGH)
    over = list(base.sweep["over"])
    runs = {name: sweep.run(sweep.plan("paper-phase-diagram", over, sets + RUN_THROUGH),
                            progress=False)
            for name, sets in locking.reference_settings().items()}
    reference = runs.pop("reference")
    chaotic = np.zeros(reference.regime.size, bool)
    for other in runs.values():
        chaotic |= other.regime != reference.regime
    rows = [row for row, c in zip(reference.rows(), chaotic) if not c]
    return reference.plan.keys, rows, base, int(np.count_nonzero(chaotic))


def test_locking_ratio_of_the_bonnet_angle():
    for f, frac, value in zip(figures.LOCKING_F_HZ, figures.LOCKING_THETA,
                              figures.LOCKING_THETA_VALUES):
        found = locking_at(float(f))
        assert found.chaotic == (frac == figures.CHAOTIC), (f, found)
        if not found.chaotic:
            assert found.fraction == Fraction(str(frac)), f
            assert found.ratio == pytest.approx(value, abs=5e-5), f


def test_locking_ratio_of_the_orientation_angle():
    for f, frac, value in zip(figures.LOCKING_F_HZ, figures.LOCKING_ORIENTATION,
                              figures.LOCKING_ORIENTATION_VALUES):
        found = locking_at(float(f))
        assert found.chaotic == (frac == figures.CHAOTIC), (f, found)
        if not found.chaotic:
            assert found.orientation_fraction == Fraction(str(frac)), f
            assert found.orientation_ratio == pytest.approx(value, abs=5e-5), f


def test_boundary_distance():
    (d_key, f_key), rows, _, _ = phase_diagram()
    ds = sorted({r[d_key] for r in rows})
    share = np.array([np.mean([r["regime"] == "spinning" for r in rows if r[d_key] == d])
                      for d in ds])
    i = int(np.flatnonzero(share < 0.5)[0])  # spinning at fewer than half the frequencies
    crossing = 100 * (ds[i - 1] + (ds[i] - ds[i - 1]) * (share[i - 1] - 0.5)
                      / (share[i - 1] - share[i]))
    assert crossing == pytest.approx(float(figures.BOUNDARY_HALF_CM), abs=5e-3)
    assert round(2 * crossing) / 2 == float(figures.BOUNDARY_CM)
    spinning = [r for r in rows if r["regime"] == "spinning"]
    assert 100 * max(r[d_key] for r in spinning) == pytest.approx(float(figures.LAST_SPINNING_CM))
    assert 100 * min(d for d, s in zip(ds, share) if s == 0 and d > ds[i - 1]) == \
        pytest.approx(float(figures.FIRST_BOUNDED_CM))


def test_spinning_points_and_the_principal_tongue():
    (d_key, f_key), rows, base, chaotic = phase_diagram()
    assert chaotic == figures.CHAOTIC_POINTS
    sheet, placement = base.sheet, engine.placement(base)
    counts = dict.fromkeys(("spinning", "in principal", "unstable", "bounded",
                            "bounded unstable"), 0)
    orders, lowest = set(), np.inf
    for d in sorted({r[d_key] for r in rows}):
        coef = drive.coefficients(replace(placement, d=d), I=sheet.inertia, beta=sheet.damping,
                                  k=sheet.stiffness)
        w_minus, w_plus = floquet.tongue_edges(coef.eps_mu, coef.eps_gamma)
        lowest = min(lowest, w_minus * coef.f0)
        for r in rows:
            if r[d_key] != d:
                continue
            w = r[f_key] / coef.f0
            unstable = floquet.indicator(coef.eps_mu, coef.eps_gamma, w) > 0
            if r["regime"] == "bounded":
                counts["bounded"] += 1
                counts["bounded unstable"] += unstable
                continue
            counts["spinning"] += 1
            counts["in principal"] += w_minus <= w <= w_plus
            if unstable:
                counts["unstable"] += 1
                orders.add(floquet.tongue_order(coef.eps_mu, coef.eps_gamma, w))
    assert counts == {"spinning": figures.SPINNING_POINTS, "in principal": 0,
                      "unstable": figures.SPINNING_POINTS, "bounded": figures.BOUNDED_POINTS,
                      "bounded unstable": figures.BOUNDED_UNSTABLE}
    assert (min(orders), max(orders)) == figures.SPINNING_ORDERS
    assert lowest == pytest.approx(float(figures.PRINCIPAL_LOWEST_HZ), abs=5e-3)
