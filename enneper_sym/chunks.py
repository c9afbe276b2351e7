"""Running the chunks of a sweep: in this process, in local processes or as tasks on a
dask.distributed cluster, and the store that keeps the finished ones (Ctrl-C, --resume).

A chunk is computed by a function ``run_chunk(plan, k) -> (k, results)`` (the sweep's), and
each finished one is handed to ``done(k, results)`` in the caller's process, in whatever
order they finish.
"""

from __future__ import annotations

import json
import os
import shutil
import threading
from pathlib import Path

import numpy as np

from .output import mark
from .scene import SceneError


def execute(run_chunk, plan, pending, done, workers=1, scheduler=None):
    """Run the chunks ``pending`` of ``plan``; KeyboardInterrupt stops the workers first."""
    if scheduler is not None:
        _on_cluster(run_chunk, plan, pending, scheduler, done)
    elif workers == 1:
        for k in pending:
            done(*run_chunk(plan, k))
    else:
        _in_processes(run_chunk, plan, pending, workers, done)


class Interrupted(Exception):
    """Ctrl-C: the finished chunks are in the store's folder."""

    def __init__(self, finished: int, total: int, folder=None):
        super().__init__(f"{finished} of {total} chunks finished")
        self.finished, self.total, self.folder = finished, total, folder


class Store:
    """Finished chunks in a folder (``OUTPUT/chunks``): a manifest naming the sweep (its
    digest) and one ``chunk-K.npz`` per finished chunk, each written whole (a temporary
    file renamed)."""

    def __init__(self, folder: Path, plan):
        self.folder, self.plan = Path(folder), plan
        self.digest = plan.digest()

    def finished(self, resume: bool) -> set[int]:
        """The chunks already done (``resume``), or none; refuses chunks of another sweep.
        Reads only: nothing is written before :meth:`start`."""
        if not resume:
            return set()
        manifest = self.folder / "manifest.json"
        if not manifest.exists():
            return set()
        try:
            digest = json.loads(manifest.read_text())["digest"]
        except (OSError, ValueError, KeyError):
            digest = None
        if digest != self.digest:
            raise SceneError("--resume", str(self.folder), "these chunks are of another "
                             "sweep (scene, grid, settings or code differ): run without "
                             "--resume to start again")
        done = set()
        for path in self.folder.glob("chunk-*.npz"):
            try:
                done.add(int(path.stem.split("-")[1]))
            except ValueError:
                continue
        return {k for k in done if k < self.plan.chunks}

    def start(self, resume: bool):
        if not resume and self.folder.exists():
            shutil.rmtree(self.folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        mark(self.folder.parent)  # the sweep's output folder, whose final set replaces it
        (self.folder / "manifest.json").write_text(json.dumps(
            {"digest": self.digest, "scene": self.plan.name, "over": self.plan.over,
             "chunks": self.plan.chunks, "points": self.plan.size}) + "\n")

    def save(self, k: int, part: dict):
        path = self.folder / f"chunk-{k:06d}.npz"
        tmp = path.with_suffix(".tmp.npz")
        np.savez(tmp, **{name: np.asarray(v) for name, v in part.items()})
        os.replace(tmp, path)

    def load(self, k: int) -> dict:
        with np.load(self.folder / f"chunk-{k:06d}.npz") as data:
            part = {name: data[name] for name in data.files}
        if "error" in part:
            part = {"error": str(part["error"]), "points": int(part["points"])}
        return part


_WORK = None


def _worker_init(run_chunk, plan, threads: int):
    """A local worker: Ctrl-C is the parent's to handle; its share of the cores."""
    import signal

    import numba

    global _WORK
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    numba.set_num_threads(threads)
    _WORK = run_chunk, plan


def _worker_chunk(k: int):
    run_chunk, plan = _WORK
    return run_chunk(plan, k)


def _in_processes(run_chunk, plan, pending, workers, done):
    import multiprocessing

    threads = max(1, (os.cpu_count() or 1) // workers)
    pool = multiprocessing.get_context("spawn").Pool(workers, _worker_init,
                                                     (run_chunk, plan, threads))
    try:
        for k, part in pool.imap_unordered(_worker_chunk, pending):
            done(k, part)
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()


_LOCK = threading.Lock()


def _cluster_chunk(run_chunk, plan, k: int):
    """A chunk as a dask task: one parallel loop at a time per worker process (numba's
    threading layers need not be reentrant)."""
    with _LOCK:
        return run_chunk(plan, k)


CONNECT_TIMEOUT = "5s"


def check_scheduler(address: str):
    """Refuse (SceneError naming --scheduler) a scheduler this machine cannot use: no
    distributed package (the cluster extra), an address that does not parse or does not
    answer."""
    try:
        import distributed
    except ImportError:
        raise SceneError("--scheduler", address, "needs the dask.distributed package: "
                         "pip install 'enneper-sym[cluster]'") from None
    try:
        with distributed.Client(address, timeout=CONNECT_TIMEOUT):
            pass
    except Exception as err:  # noqa: BLE001 (whatever the reason, it cannot be used)
        reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise SceneError("--scheduler", address, f"cannot connect ({reason})") from None


def _on_cluster(run_chunk, plan, pending, address, done):
    from distributed import Client, as_completed

    with Client(address, timeout=CONNECT_TIMEOUT) as client:
        shared = client.scatter(plan, broadcast=True)
        futures = [client.submit(_cluster_chunk, run_chunk, shared, k, pure=False)
                   for k in pending]
        try:
            for future in as_completed(futures):
                done(*future.result())
        except BaseException:
            client.cancel(futures)
            raise


def workers_for(asked: int | None) -> tuple[int, list[str]]:
    """Local processes: at least 1, at most the cores (more cannot help a CPU-bound loop).
    The default is this process alone, its compiled loop on every core."""
    cores = os.cpu_count() or 1
    if asked is None:
        return 1, []
    if asked < 1:
        raise SceneError("--workers", str(asked), "must be at least 1")
    if asked > cores:
        return cores, [f"--workers {asked}: capped at {cores}, the cores of this machine "
                       "(more processes do not make a compiled loop faster)"]
    return asked, []
