"""Generated Numba kernels against ``sympy.lambdify(..., "numpy", cse=True)``.

Both evaluate the same derived expressions on the same points; time is the minimum over
repeats, as many more as fill ``MIN_TIME`` on each side (wall clock: the array loops run on
numba's threads, and five samples of a few ms on a shared machine can all catch a stall), the Numba
compile (or cache load) excluded and reported apart; the same call on one thread is reported
beside it.
``floor_s``: a loop that only writes an output of the kernel's width (fresh per call, as the
wrapper's and lambdify's are), on numba's threads: no kernel with this interface is faster,
and ``floor_ratio`` = lambdify_s / floor_s is the most any could gain.
"""

from __future__ import annotations

import time

import numba
import numpy as np


@numba.njit(parallel=True, cache=True)
def output_floor(r, width):
    """A fresh (n, width) array written from r alone: the output's cost without a kernel."""
    out = np.empty((r.size, width))
    for i in numba.prange(r.size):
        for j in range(width):
            out[i, j] = r[i]
    return out


def sample_points(points, seed=0):
    """Random (r, phi, theta) on and beyond the paper's plate, with its c and R."""
    rng = np.random.default_rng(seed)
    c, R = 0.7, 0.12
    r = rng.uniform(0, 1.5 * R, points)
    phi = rng.uniform(0, 2 * np.pi, points)
    theta = rng.uniform(-np.pi, np.pi, points)
    return r, phi, theta, c, R


KERNELS = ("surface_rigid", "unit_normal_rigid", "second_fundamental_form", "curvatures")
MIN_TIME = 0.25  # s of samples for each timed call (lambdify's five repeats take ~0.3 s)


def compare(points=10**6, repeats=5, seed=0):
    """Rows {kernel, first_s (the first call), numba_s, numba_1thread_s, lambdify_s, ratio,
    floor_s, floor_ratio, rel_diff (max |difference| relative to max |value|)}."""
    import sympy as sp

    from enneper_sym import geometry
    from enneper_sym.derive import geometry as derivation

    from enneper_sym.bench.workprecision import best_time

    record = derivation.derive(1)
    r, phi, theta, c, R = sample_points(points, seed)
    rows = []
    for kernel in record.kernels:
        if kernel.name not in KERNELS:
            continue
        lam = sp.lambdify(kernel.args, list(kernel.outputs), "numpy", cse=True)
        reference = lambda: np.stack(np.broadcast_arrays(*lam(r, phi, theta, c, R)), -1)  # noqa: E731
        width = len(kernel.outputs)
        start = time.perf_counter()
        ours = geometry._evaluate(kernel.name, width, r[:2], phi[:2], theta[:2], c, R, 1)
        first = time.perf_counter() - start
        run = lambda: geometry._evaluate(kernel.name, width, r, phi, theta, c, R, 1)  # noqa: E731
        t_numba = best_time(run, repeats, min_time=MIN_TIME)[1]
        t_lambdify = best_time(reference, repeats, min_time=MIN_TIME)[1]
        t_floor = best_time(lambda: output_floor(r, width), repeats, min_time=MIN_TIME)[1]
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        try:
            t_one = best_time(run, repeats, min_time=MIN_TIME)[1]
        finally:
            numba.set_num_threads(threads)
        expected = reference()
        ours = run().reshape(expected.shape)
        scale = np.max(np.abs(expected))
        rows.append(dict(kernel=kernel.name, first_s=first, numba_s=t_numba,
                         numba_1thread_s=t_one, lambdify_s=t_lambdify,
                         ratio=t_lambdify / t_numba, floor_s=t_floor,
                         floor_ratio=t_lambdify / t_floor,
                         rel_diff=float(np.max(np.abs(ours - expected)) / scale)))
    return rows


def main(points=10**6):
    rows = compare(points)
    print(f"generated kernels vs sympy.lambdify(numpy, cse=True) on {points:,} points "
          f"(min of 5 runs and more to fill {MIN_TIME} s; first call = compile or cache load, "
          "excluded)")
    print(f"{'kernel':<26}{'first call s':>13}{'numba s':>10}{'1 thread s':>12}{'lambdify s':>12}"
          f"{'ratio':>8}{'max rel diff':>14}")
    for row in rows:
        print(f"{row['kernel']:<26}{row['first_s']:>13.3f}{row['numba_s']:>10.4f}"
              f"{row['numba_1thread_s']:>12.4f}{row['lambdify_s']:>12.4f}{row['ratio']:>7.1f}x"
              f"{row['rel_diff']:>14.2e}")
    return rows
