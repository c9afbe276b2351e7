"""Energy-consistent implicit midpoint for large sparse second-order systems (a Python loop).

The system: dofs ``q`` with a lumped mass ``m`` (zero on massless dofs: their rows are
algebraic), a potential ``V(q, t)``, a Rayleigh function ``D = u.C(q).u/2``:

    m q'' = -grad V(q, t) - C(q) q'.

One step from (q0, v0) at t0 to t1 = t0 + h, with t_m = t0 + h/2, dq = q1 - q0:

    (2/h^2) m (dq - h v0) + gbar + C(q_m) dq/h = 0,   v1 = 2 dq/h - v0 (massive dofs),

``gbar`` the discrete gradient of Gonzalez (J. Nonlinear Sci. 6, 1996) of V(., t_m) in the
metric ``g``: grad V(q_m) + [(V(q1) - V(q0) - grad V(q_m).dq) / dq.g.dq] g dq, so that
gbar.dq = V(q1, t_m) - V(q0, t_m) exactly. Dotted with dq the step is the energy balance

    T1 - T0 + [V(q1, t_m) - V(q0, t_m)] = -dq.C(q_m).dq/h   (the dissipated energy),

exact up to the Newton tolerance: :attr:`Solution.balance` accumulates its terms. Newton
(chord) on the Jacobian (2/h^2) m + H(q_m)/2 + C(q_m)/h, without the discrete gradient's
correction and dC/dq: on the shell's release from pi/2 at 4 ms those are not small (along
a smooth direction, 0.65 of the chord's Jacobian for the correction at the peak rate, 0.9 of
C/h for dC/dq in the first step's overdamped transient), so the plain chord contracts by
only ~0.5 an iteration even on a fresh factorization. Anderson's mixing of the last
``depth`` iterates (:func:`_mixed`) takes the place of the plain chord step. A Newton
iteration needs only the forces (grad V and C u, ``force``); the matrices (``jacobian``)
only when the chord factorizes: at the first step, after ``stale`` iterations on an earlier
step's factorization, and again for a step that a fresh one did not converge (the
factorization is kept across steps while it serves). The predictor extrapolates the mean
rates dq/h of the last three steps (a parabola in time: an error O(h^4) in dq, against
O(h^2) for the last step's rate). Newton stops when the increment is below ``newton_tol``
times the step's max |dq|, on the massive and the massless dofs apart (their units differ),
and the iterate's energy error residual.dq is below ``newton_tol`` times the sum of the
step's |flows| (inertia.dq, gbar.dq, C u.dq): on a stale factorization the increment alone
underestimates the error (a 3-ring driven run: 2e-12 J a step on stale factorizations,
1e-15 J on fresh ones). 1e-9 leaves the energy balance at ~1e-10 relative over the shell
runs of the tests and the bench (the tests assert 1e-9), far below the rule's own error
(~(omega h)^2/12 per period).

Error estimate: the midpoint rule's local error in q is h^3 q'''/12; q''' from the change
of the steps' mean accelerations (v1 - v0)/h, on the massive dofs, in the norm
rms(e / (atol + rtol |q|)). Adaptive (``rtol`` given) or fixed steps (the estimate is still
reported, ``max_error``). Steps land on the save times.

Why not a compiled template loop: the cost is in the element kernels and the sparse LU
(SuperLU), which the callbacks and SciPy already run in compiled code; the loop does a
handful of array operations per Newton iteration, and a Numba loop cannot call SciPy's
factorization. It runs with one BLAS thread: at 10^4 dofs OpenBLAS threads its dot
products, and on the shared 2-core machine a threaded dot product took ~8 ms against
~5 us.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from . import (MESSAGES, STATUS_MAX_STEPS, STATUS_NEWTON, STATUS_NONFINITE,
               STATUS_STEP_UNDERFLOW, STATUS_SUCCESS, Solution, _number)


@dataclass(frozen=True)
class SecondOrderSystem:
    """Callbacks of ``m q'' = -grad V(q, t) - C(q) q'`` (no model behind them here).

    ``force(q, u, t)`` -> (grad V, C u or None: undamped); ``jacobian(q, t)`` -> (sparse
    Hessian of V, sparse C or None); ``energy(q, t)`` -> V; ``mass``: lumped (n,)."""

    mass: np.ndarray
    force: object
    jacobian: object
    energy: object
    factorize: object = None  # sparse matrix -> object with .solve; default SuperLU


def _blocks(values, massive):
    """Each dof's block maximum of ``values``: over the massive dofs, over the massless."""
    top = values[massive].max(initial=0.0)
    return np.where(massive, top, values[~massive].max(initial=0.0))


PREDICTOR = 3  # steps whose mean rates the predictor extrapolates (a polynomial of degree 2)


def _extrapolated(rates, steps, step):
    """The mean rate of the next step: the polynomial through the last steps' mean rates
    (at their steps' centres), at the next step's centre (Lagrange)."""
    centres = -np.cumsum(steps[::-1]) + np.asarray(steps[::-1]) / 2  # newest first
    target = step / 2
    out = 0.0
    for i, rate in enumerate(rates[::-1]):
        weight = 1.0
        for j in range(len(rates)):
            if j != i:
                weight *= (target - centres[j]) / (centres[i] - centres[j])
        out = out + weight * rate
    return out


DEPTH = 8  # iterates Anderson's mixing combines
# iterations on an earlier step's factorization before a new one: about what a factorization
# costs in iterations at 20 rings (~28); over the 1 s release there 8 / 16 / 24 / 32 gave
# 9.8 / 12.4 / 14.4 / 15.4 iterations and 0.49 / 0.22 / 0.13 / 0.11 factorizations a step
STALE = 24
STRETCH = 1e-6  # relative: the most a step is lengthened to land on a save time
MIN_STEP = 1e-4  # the smallest step, relative to dt, that Newton's failures may cut to


def _mixed(history, massive):
    """The next iterate of the chord dq -> dq + delta under Anderson's mixing (Walker and
    Ni, SIAM J. Numer. Anal. 49, 2011): the combination of the last iterates whose increments
    cancel best (least squares, the massive and massless dofs each on their own scale), a
    chord step from there. On a linear problem it is GMRES with the factorization as the
    preconditioner; the chord's Jacobian lacks the discrete gradient's correction and dC/dq,
    which are not small at the shell's large rotations per step."""
    dq, delta = history[-1]
    if len(history) == 1:
        return dq + delta
    weight = 1 / np.maximum(_blocks(np.abs(delta), massive), np.finfo(float).tiny)
    dx = np.diff(np.array([pair[0] for pair in history]), axis=0)  # (depth, n)
    df = np.diff(np.array([pair[1] for pair in history]), axis=0)
    scaled = df * weight
    # the normal equations of the small least-squares problem (a third of lstsq's time on
    # the (n, depth) matrix), their near-null directions cut
    gamma = np.linalg.lstsq(scaled @ scaled.T, scaled @ (delta * weight), rcond=1e-14)[0]
    return dq + delta - gamma @ (dx + df)


# one BLAS thread: the loop's vectors (10^4 entries at 20 rings) make OpenBLAS thread its
# level-1 calls and SuperLU's, which on a shared machine costs milliseconds a dot product
@threadpool_limits.wrap(limits=1, user_api="blas")
def solve_midpoint(system: SecondOrderSystem, q0, v0, t_span, *, dt, t_eval=None,
                   rtol=None, atol=1e-9, max_steps=100_000, newton_tol=1e-9,
                   max_newton=50, depth=DEPTH, stale=STALE, metric=None,
                   progress=None) -> Solution:
    """Integrate from (q0, v0) over ``t_span``. ``dt``: the (first) step; ``rtol``: adaptive
    steps to that tolerance (None: fixed). ``t_eval``: save times (default t1); ``y`` has the
    rows (q, v). ``progress(t)`` after every accepted step. ``newton_tol``: the Newton
    increment relative to the step's max |dq| (plus the state's roundoff), on the massive
    and the massless dofs apart; ``depth``: the iterates Anderson's mixing combines (0: the
    plain chord); ``stale``: the iterations a step spends on a factorization from an earlier
    step before it factorizes anew at its iterate. ``metric``:
    the discrete gradient's (n,) diagonal (default: the mass, its mean on massless dofs)."""
    t0, t1 = (_number("t_span", t) for t in t_span)
    h = _number("dt", dt, low=0, strict=True)
    if rtol is not None:
        _number("rtol", rtol, low=0, strict=True)
    mass = np.asarray(system.mass, dtype=float)
    massive = mass > 0
    q = np.array(q0, dtype=float)
    v = np.where(massive, np.asarray(v0, dtype=float), 0.0)
    g = metric if metric is not None else np.where(massive, mass, mass[massive].mean())
    saves = np.atleast_1d(np.asarray([t1] if t_eval is None else t_eval, dtype=float))
    if saves.size and (saves[0] < t0 or saves[-1] > t1 or (np.diff(saves) < 0).any()):
        raise ValueError("t_eval must be sorted and inside t_span")
    factorize = system.factorize or (lambda a: spla.splu(sps.csc_matrix(a)))
    out_t, out_y, out_b = [], [], []
    kinetic0 = 0.5 * mass @ v**2
    path = dissipated = 0.0  # sum of V(q1, t_m) - V(q0, t_m), of the dissipated energy
    t, k_save = t0, 0
    while k_save < saves.size and saves[k_save] <= t0:
        out_t.append(t0), out_y.append(np.concatenate([q, v])), out_b.append((0.0, 0.0, kinetic0))
        k_save += 1
    rates, steps = [], []  # the mean rates dq/h of the last steps, and their sizes
    accel = None  # the last step's mean acceleration (v1 - v0)/h
    h_last = h
    lu = None
    nsteps = nrejected = nfev = nlu = 0
    status, max_error = STATUS_SUCCESS, 0.0
    while k_save < saves.size:
        if nsteps >= max_steps:
            status = STATUS_MAX_STEPS
            break
        remaining = saves[k_save] - t
        # a save just beyond one step is landed on by that step, stretched by at most
        # STRETCH: else the sum of cut steps' roundoff (t 4e-15 s short of a save after
        # steps of 3/16 and 3/32 ms) leaves a sliver step, whose inertia 2 m/h^2 no Newton
        # iteration resolves (a 0.6 s release stopped at 0.178 s that way)
        step = remaining if remaining <= h * (1 + STRETCH) else h
        if step <= 4 * np.spacing(max(abs(t), 1.0)):
            status = STATUS_STEP_UNDERFLOW
            break
        tm = t + step / 2
        dq = step * (_extrapolated(rates, steps, step) if rates else v)
        energy0 = system.energy(q, tm)
        floor = 256 * np.finfo(float).eps * _blocks(np.abs(q), massive)
        converged, fresh, refresh = False, False, lu is None
        history = []  # this factorization's (dq, chord increment) pairs, for the mixing
        for it in range(max_newton):
            qm = q + dq / 2
            grad, cu = system.force(qm, dq / step, tm)
            nfev += 1
            energy1 = system.energy(q + dq, tm)
            slack = energy1 - energy0 - grad @ dq
            norm = dq @ (g * dq)
            # below the roundoff of the difference the correction is noise: leave it out
            noise = 64 * np.finfo(float).eps * (abs(energy0) + abs(energy1) + abs(grad @ dq))
            gbar = grad + (slack / norm * g * dq if norm > 0 and abs(slack) > noise else 0.0)
            inertia = 2 / step**2 * mass * (dq - step * v)
            residual = inertia + gbar
            # the iterate's energy balance: residual.dq = its error, against the step's flows
            flows = np.array([inertia @ dq, gbar @ dq, 0.0 if cu is None else cu @ dq])
            if cu is not None:
                residual = residual + cu
            if not np.isfinite(residual).all():
                break
            if refresh or (not fresh and it == stale):  # slow on an earlier step's matrix
                lu = None  # one factorization in memory at a time
                hessian, c = system.jacobian(qm, tm)
                jac = sps.diags(2 / step**2 * mass) + hessian / 2
                if c is not None:
                    jac = jac + c / step
                lu, refresh, fresh, history = factorize(jac), False, True, []
                nlu += 1
            delta = lu.solve(-residual)
            size = np.abs(delta).max()
            # relative to the step, above the roundoff of the state, massive and massless
            # dofs apart (their units differ)
            done = ((np.abs(delta) <= newton_tol * _blocks(np.abs(dq + delta), massive)
                     + floor).all()
                    and abs(flows.sum()) <= newton_tol * np.abs(flows).sum())
            if not done and history and size > 10 * previous:
                break  # diverging: the step again, with a new factorization or shorter
            previous = size
            history = (history + [(dq, delta)])[-(depth + 1):]
            dq = _mixed(history, massive)  # also the last: its error is below the increment's
            if done:
                converged = True
                break
        if not converged:
            if not fresh and np.isfinite(dq).all():  # first a new factorization, same step
                lu, refresh = None, True
                continue
            h = step / 4
            nrejected += 1
            lu = None
            # a step far below dt resolves its increments no better than the state's roundoff
            # (v = 2 dq/h - v0 turns that into noise): Newton has failed
            if h < MIN_STEP * dt:
                status = STATUS_NEWTON if np.isfinite(dq).all() else STATUS_NONFINITE
                break
            continue
        # the converged step's terms, at its final dq (C u of the last iterate: the
        # difference is of the order of the last increment)
        energy1 = system.energy(q + dq, tm)
        v_new = np.where(massive, 2 * dq / step - v, dq / step)
        a_new = (v_new - v) / step
        error = 0.0
        if accel is not None:
            jerk = (a_new - accel) / ((step + h_last) / 2)
            scale = atol + (rtol or 0.0) * np.abs(q + dq)
            error = math.sqrt(np.mean(((step**3 / 12 * jerk / scale)[massive]) ** 2))
        if rtol is not None and error > 1 and step > 1e-12 * abs(t1 - t0):
            h = step * max(0.2, 0.9 * error ** (-1 / 3))
            nrejected += 1
            continue
        path += energy1 - energy0
        if cu is not None:
            dissipated += cu @ dq  # = 2 D(q_m, dq/h) h
        max_error = max(max_error, error)
        q, v, t = q + dq, v_new, t + step
        rates, steps = (rates + [dq / step])[-PREDICTOR:], (steps + [step])[-PREDICTOR:]
        accel, h_last = a_new, step
        nsteps += 1
        if rtol is not None:
            h = step * min(2.0, max(0.2, 0.9 * max(error, 1e-10) ** (-1 / 3)))
        else:  # fixed steps: back to dt after a step that Newton needed smaller
            h = min(2 * step, dt) if step < dt else dt
        if progress is not None:
            progress(t)
        if t >= saves[k_save] - 4 * np.spacing(max(abs(t), 1.0)):
            t = saves[k_save]
            while k_save < saves.size and saves[k_save] <= t:
                out_t.append(t), out_y.append(np.concatenate([q, v]))
                out_b.append((path, dissipated, 0.5 * mass @ v**2))
                k_save += 1
    y = np.array(out_y).T if out_y else np.empty((2 * q.size, 0))
    b = np.array(out_b).reshape(-1, 3)
    return Solution(t=np.array(out_t), y=y, status=status, message=MESSAGES[status],
                    nfev=nfev, nsteps=nsteps, nrejected=nrejected, method="midpoint",
                    t_final=t, y_final=np.concatenate([q, v]), njev=nlu, nlu=nlu,
                    system="second-order",
                    balance={"potential_path": b[:, 0], "dissipated": b[:, 1],
                             "kinetic": b[:, 2], "max_error": max_error})
