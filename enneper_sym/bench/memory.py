"""Peak memory of every shipped scene: ``enneper-sym run SCENE`` (simulate, observables,
write the outputs) in a fresh interpreter each, its peak resident set size (the interpreter
and the loaded kernels included, measured as they are).

The peak is the process's own high-water mark, VmHWM of /proc/self/status: getrusage's
ru_maxrss is not, on Linux it carries over the parent's size through fork and exec (a child
of a 800 MB process reports at least 800 MB)."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time

PEAK = """
def peak_mb():
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
"""
SNIPPET = PEAK + """
import json, sys
from enneper_sym import cli
code = cli.main(sys.argv[1:])
print(json.dumps({"exit": code, "peak_rss_mb": peak_mb()}))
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


BASELINE = PEAK + """
import json
import matplotlib.pyplot, enneper_sym.engine, enneper_sym.output
print(json.dumps({"exit": 0, "peak_rss_mb": peak_mb()}))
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


def run(log=print, names=None) -> list[dict]:
    """The baseline, then one row a shipped scene (``names``: those only)."""
    from enneper_sym import scene

    rows = [baseline()]
    for name in names or scene.shipped_scenes():
        rows.append(scene_peak(name))
        log(f"  {name}: {rows[-1]['peak_rss_mb']:.0f} MB")
    return rows
