"""Peak memory of every shipped scene: ``enneper-sym run SCENE`` (simulate, observables,
write the outputs) in a fresh interpreter each, its peak resident set size from
``getrusage`` (the interpreter and the loaded kernels included, measured as they are)."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time

SNIPPET = """
import json, resource, sys
from enneper_sym import cli
code = cli.main(sys.argv[1:])
print(json.dumps({"exit": code,
                  "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def scene_peak(name: str, overrides=(), timeout=1800) -> dict:
    """Peak RSS (MB), wall time and exit status of ``enneper-sym run NAME`` in a subprocess."""
    from enneper_sym import engine, scene

    sc = scene.load(name, overrides)
    with tempfile.TemporaryDirectory(prefix="enneper-bench-memory-") as out:
        args = ["run", name, "--out", out] + [a for o in overrides for a in ("--set", o)]
        start = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", SNIPPET, *args], capture_output=True,
                              text=True, timeout=timeout)
        seconds = time.perf_counter() - start
    last = (proc.stdout.strip().splitlines() or ["{}"])[-1]
    try:
        measured = json.loads(last)
    except json.JSONDecodeError:
        measured = {"exit": proc.returncode, "peak_rss_mb": float("nan")}
    return dict(scene=name, samples=int(engine.output_times(sc).size),
                orientation=bool(sc.observables["orientation"]), seconds=seconds,
                peak_rss_mb=measured["peak_rss_mb"], exit=measured["exit"],
                error=proc.stderr.strip()[-300:] if proc.returncode else "")


BASELINE = """
import json, resource
import matplotlib.pyplot, enneper_sym.engine, enneper_sym.output
print(json.dumps({"exit": 0,
                  "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def baseline() -> dict:
    """The floor under every row: the interpreter with the engine, output and matplotlib
    imported, nothing run."""
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", BASELINE], capture_output=True, text=True,
                          timeout=600)
    measured = json.loads((proc.stdout.strip().splitlines() or ["{}"])[-1])
    return dict(scene="(imports only)", samples=0, orientation=False,
                seconds=time.perf_counter() - start, **measured, error="")


def run(log=print) -> list[dict]:
    """The baseline, then one row a shipped scene."""
    from enneper_sym import scene

    rows = [baseline()]
    for name in scene.shipped_scenes():
        rows.append(scene_peak(name))
        log(f"  {name}: {rows[-1]['peak_rss_mb']:.0f} MB")
    return rows
