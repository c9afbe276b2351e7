"""The performance targets of issue 6, measured (never asserted):

* generated kernels against ``sympy.lambdify(numpy, cse=True)`` on 10^6 points
  (:mod:`enneper_sym.bench.kernels`);
* one trajectory at rtol 1e-8 against ``solve_ivp(DOP853)`` with the lambdified right-hand
  side (:mod:`enneper_sym.bench.alternatives`);
* the ``paper-phase-diagram`` sweep at N x N points (subprocess, wall time, the shipped
  settings), and where its time goes (planning, loading the compiled loop, integration,
  writing);
* ``enneper-sym regenerate --check`` from a cold process (the derivations and the emission,
  nothing written), wall time;
* import plus the first call of a cached kernel, in a fresh interpreter.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _cli():
    exe = Path(sys.executable).with_name("enneper-sym")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "enneper_sym.cli"]


def _wall(cmd, env=None, timeout=1800):
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout)
    return time.perf_counter() - start, proc


def sweep(n=100, workers=None, repeats=3):
    """Wall time of ``enneper-sym sweep paper-phase-diagram`` over an n x n (d, f) grid: the
    best of ``repeats`` runs (each a new process; this shared machine's speed swings by tens
    of percent between runs), all of them listed."""
    cmd = _cli() + ["sweep", "paper-phase-diagram",
                    "--over", f"effects.magnet.d=4cm:7cm:{n}",
                    "--over", f"effects.magnet.f=1:6:{n}", "--quiet"]
    if workers:
        cmd += ["--workers", str(workers)]
    runs = []
    for _ in range(repeats):
        out = tempfile.mkdtemp(prefix="enneper-bench-sweep-")
        try:
            seconds, proc = _wall(cmd + ["--out", out])
        finally:
            shutil.rmtree(out, ignore_errors=True)
        runs.append(seconds)
        if proc.returncode:
            break
    seconds = min(runs)
    return dict(points=n * n, grid=f"{n}x{n}", seconds=seconds, runs=runs,
                returncode=proc.returncode, per_point_ms=1e3 * seconds / (n * n),
                workers=workers or os.cpu_count(),
                command=" ".join(["enneper-sym"] + cmd[len(_cli()):]),
                stderr=proc.stderr[-500:] if proc.returncode else "")


def sweep_breakdown(n=100):
    """Where the time of the shipped ``paper-phase-diagram`` sweep over n x n goes, in this
    process: planning (every axis value validated), loading the compiled loop, the
    integration (wall and process time of the threads), writing; evaluations per point."""
    import numpy as np

    from enneper_sym import output, sweep as sweeps
    from enneper_sym.sweep_kernel import SETTLED

    over = [f"effects.magnet.d=4cm:7cm:{n}", f"effects.magnet.f=1:6:{n}"]
    t0 = time.perf_counter()
    plan = sweeps.plan("paper-phase-diagram", over)
    t1 = time.perf_counter()
    sweeps.integrate(plan, np.arange(1))
    t2 = time.perf_counter()
    cpu = time.process_time()
    result = sweeps.run(plan, progress=False)
    t3, cpu = time.perf_counter(), time.process_time() - cpu
    out = tempfile.mkdtemp(prefix="enneper-bench-sweep-")
    try:
        output.write_sweep(result, Path(out) / "sweep", "breakdown")
    finally:
        shutil.rmtree(out, ignore_errors=True)
    t4 = time.perf_counter()
    nfev = float(np.mean(result.nfev))
    return dict(points=plan.size, plan_s=t1 - t0, load_s=t2 - t1, run_s=t3 - t2, cpu_s=cpu,
                write_s=t4 - t3, nfev=nfev, ns_per_rhs=1e9 * cpu / (nfev * plan.size),
                threads=_threads(), method=plan.method,
                stopped=int(np.count_nonzero(result.status == 2)),
                settled=int(np.count_nonzero(result.status == SETTLED)))


def _threads():
    import numba

    return numba.get_num_threads()


def regenerate_cold():
    """Wall time of ``enneper-sym regenerate --check`` in a new process."""
    seconds, proc = _wall(_cli() + ["regenerate", "--check"])
    return dict(seconds=seconds, returncode=proc.returncode,
                output=(proc.stdout.strip().splitlines() or [""])[-1][:200])


IMPORT_SNIPPET = """
import time
t0 = time.perf_counter()
from enneper_sym.generated.dynamics import pendulum_rhs
t1 = time.perf_counter()
pendulum_rhs(0.1, 0.0, 1.0, 0.0, 1.0)
t2 = time.perf_counter()
from enneper_sym.integrators import solve
from enneper_sym import equation
t3 = time.perf_counter()
solve("dop853", (0.5, 0.0), (0.0, 1.0), equation.make_effects((1.0, 1.0)))
t4 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, t4 - t3)
"""


def import_first_call(repeats=3):
    """Fresh interpreters: import of a generated module + first call of its (cached) kernel;
    and import of the integrators + first solve(). Best of ``repeats``; the first, which may
    compile into the cache, is discarded."""
    best = None
    for i in range(repeats + 1):
        seconds, proc = _wall([sys.executable, "-c", IMPORT_SNIPPET])
        if proc.returncode:
            return dict(error=proc.stderr[-500:])
        parts = [float(x) for x in proc.stdout.split()]
        row = dict(process_s=seconds, import_kernel_s=parts[0], first_call_s=parts[1],
                   import_integrators_s=parts[2], first_solve_s=parts[3])
        if i and (best is None or row["process_s"] < best["process_s"]):
            best = row
    return best
