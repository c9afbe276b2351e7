"""Figure-level claims: what the paper reads off its Figs. 3b and 4, against the model's runs.

Paper: "The spinning modes exhibited rational phase-locking ... well described by
theta(t) = 2 pi (f/2)(n/m) t with n/m ~ 1/2" (Fig. 4, d = 5 cm); "a boundary at
d ~ 5-6 cm in the d-f parameter space" (Fig. 3b); "Spinning modes are confined to this
region" (the 2:1 tongue f = 2 f0 + eps sigma_pm / (2 pi)); "the orientation angle measured in
our experiments is twice the Bonnet angle".

A derivation does not run the model, so the model's numbers are stated here as data: from
the shipped scenes paper-spinning (d = 5 cm, 10 s, transient 3 s; its locking at the tight
references of enneper_sym.locking, chaotic where they disagree) and paper-phase-diagram
(its 13 x 11 sweep, d = 4-7 cm, f = 1-6 Hz, at rtol 1e-8, atol 1e-10 with the exact
drive), classified by enneper_sym.analysis, and the damped Floquet regions of
enneper_sym.floquet. tests/test_figure_claims.py recomputes every
number with the runtime and fails when the model no longer says what is written here.
"""

from __future__ import annotations

import sympy as sp

from .record import Derivation, paper_claim

SECTION = "figures"
Q = sp.Rational

# Fig. 4: |n/m| after the transient at d = 5 cm, nearest fraction with denominator <= 8
# (analysis.locking_ratio), of the Bonnet angle and of the camera's orientation angle, at the
# tight references of enneper_sym.locking (rtol 1e-11 and 1e-12, starts 1e-10 rad apart):
# CHAOTIC where their fractions differ. Values to 4 decimals where they agree.
CHAOTIC = sp.Symbol("chaotic")
LOCKING_F_HZ = (3, 4, 5, 6)
LOCKING_THETA = (Q(1), CHAOTIC, Q(7, 8), CHAOTIC)
LOCKING_THETA_VALUES = (0.9732, None, 0.8748, None)
LOCKING_ORIENTATION = (Q(1, 2), CHAOTIC, Q(3, 7), CHAOTIC)
LOCKING_ORIENTATION_VALUES = (0.4866, None, 0.4374, None)
# Fig. 3b's plane (paper-phase-diagram's 13 x 11 grid) as the same tight references label
# it (every point run through, the exact drive), the points where they disagree counted
# apart (CHAOTIC_POINTS: d = 4 cm, f = 4.5 Hz and d = 5.75 cm, f = 3.5 Hz, spinning or not
# by the tolerance or by 1e-10 rad of the start). Which points the references part on moves
# with the code's rounding (a new rotor-phase sincos and step-size root made one of them
# chaotic, 1 -> 2): the counts below are good to a point or two. At the sweep's rtol 1e-8
# a third label differs (a bounded point at d = 4.5 cm, f = 5.5 Hz that every reference
# sees spinning): a count at a working tolerance is not the model's.
CHAOTIC_POINTS = 2
# The d (cm) where the share of spinning frequencies falls through 1/2 (interpolated between
# 5.5 cm, 6/11, and 5.75 cm, 3/10 of its non-chaotic points), to the half centimetre; the
# last d with a spinning point and the first from which every point is bounded.
BOUNDARY_HALF_CM = Q(599, 108)
BOUNDARY_CM = Q(round(2 * BOUNDARY_HALF_CM), 2)
LAST_SPINNING_CM = Q(6)
FIRST_BOUNDED_CM = Q(25, 4)
# The spinning and bounded (non-chaotic) points against the damped Floquet instability
# regions.
SPINNING_POINTS = 56
BOUNDED_POINTS = 85
BOUNDED_UNSTABLE = 80
SPINNING_ORDERS = (2, 13)
PRINCIPAL_LOWEST_HZ = Q(7603, 1000)  # the principal tongue's lowest edge over d = 4-7 cm


def derive() -> Derivation:
    d = Derivation("figures", "Figure-level claims against the model's runs")
    claims = d.claims
    half = sp.Matrix([Q(1, 2)] * len(LOCKING_F_HZ))
    claims.append(paper_claim(
        "figures.locking.bonnet", SECTION,
        "Fig. 4: spinning at d = 5 cm locks as theta(t) = 2 pi (f/2)(n/m) t with n/m ~ 1/2; "
        "the model's |n/m| of the Bonnet angle at f = 3, 4, 5, 6 Hz",
        half, sp.Matrix(LOCKING_THETA), expect="differs",
        because="no 1/2 lock at any of the four: 3 Hz locks at 1 (0.9732) and 5 Hz at 7/8 "
        "(0.8748), the same to 1e-5 at every tight reference; 4 Hz, the paper's own Fig. 3c "
        "case, and 6 Hz are chaotic: the four references' n/m spread over 1.6-1.9 and "
        "0.0-0.5, so a single run's n/m there reflects its roundoff, not the parameters (an "
        "earlier version of this row read 11/7 and 1/2 off single runs at rtol 1e-9). In "
        "the model spinning at d = 5 cm is not one 1/2 lock across 3-6 Hz",
        paper_text="n/m ~ 1/2 at every f"))
    claims.append(paper_claim(
        "figures.locking.orientation", SECTION,
        "Fig. 4 read off the angle the camera measures: the model's |n/m| of the silhouette's "
        "orientation angle (psi = theta/2, ledger observables.orientation_vs_bonnet) at "
        "f = 3, 4, 5, 6 Hz",
        half, sp.Matrix(LOCKING_ORIENTATION), expect="differs",
        because="read off the orientation angle the model's n/m halve (0.4866 at 3 Hz, "
        "0.4374 = 3/7 at 5 Hz; 4 and 6 Hz chaotic): n/m ~ 1/2 at 3 Hz only. Had the "
        "orientation angle been turned into a Bonnet angle with the paper's 'orientation = "
        "twice the Bonnet angle' (theta = psi/2), n/m would be a quarter of the model's "
        "(1/4 and 7/32). Fig. 4 does not say which angle it plots; in either reading the "
        "model has n/m ~ 1/2 at one of the four frequencies at most",
        paper_text="n/m ~ 1/2 at every f"))
    claims.append(paper_claim(
        "figures.boundary", SECTION,
        "Fig. 3b: the boundary between spinning and bounded oscillation lies at d ~ 5-6 cm "
        "(5.5 cm to the half centimetre); the model's: the d at which half the frequencies "
        "1-6 Hz of the paper-phase-diagram sweep spin, to the half centimetre (cm)",
        Q(11, 2), BOUNDARY_CM,
        because="at the tight reference (rtol 1e-11, every point run through) the share of "
        "spinning frequencies falls from 6/11 at 5.5 cm to 3/10 at 5.75 cm (its eleventh "
        f"point chaotic, {CHAOTIC_POINTS} of the grid's 143 in all; half at "
        f"{float(BOUNDARY_HALF_CM):.3g} cm); the last spinning point is at 6 cm (4.5 Hz), "
        "and from 6.25 cm every point is bounded",
        paper_text="d ~ 5-6 cm"))
    claims.append(paper_claim(
        "figures.spinning_in_tongue", SECTION,
        "spinning modes are confined to the principal (2:1) instability region: the share of "
        "the model's spinning points of Fig. 3b's plane (d = 4-7 cm, f = 1-6 Hz) inside the "
        "principal damped Floquet tongue of the same eps mu, eps gamma",
        1, sp.Integer(0), expect="differs",
        because=f"the principal tongue starts at {float(PRINCIPAL_LOWEST_HZ):.3g} Hz or higher "
        "for d = 4-7 cm, above the 1-6 Hz of Fig. 3b, so none of the model's "
        f"{SPINNING_POINTS} spinning points (the reference's, {CHAOTIC_POINTS} chaotic points "
        "apart) is in it. Every one of them is linearly unstable, "
        f"in a higher-order region (orders {SPINNING_ORDERS[0]} to {SPINNING_ORDERS[1]}: "
        f"1:1 ... 2:13), but so are {BOUNDED_UNSTABLE} of the {BOUNDED_POINTS} bounded "
        "points: with the paper's magnets (eps gamma ~ 1-30) the plane is tiled by "
        "instability regions and the linearized motion does not tell spinning from bounded "
        "oscillation; the nonlinear dynamics does",
        paper_text="spinning inside f = 2 f0 + eps sigma_pm/(2 pi)"))
    return d
