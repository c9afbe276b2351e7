"""The suite's layout on workers: whole files to a worker, and the tests that compile the
same heavy kernels to the same one.

The suite runs on every core (pytest-xdist, ``-n auto --dist loadgroup`` in pyproject.toml).
Numba compiles a kernel once per process (then loads it from its cache on disk), and some
take minutes cold: the shell's element Hessians (typing costs ~3 ms per emitted operation,
and they have tens of thousands), the sweep engine's parallel loops. So each file is one unit
(its module fixtures run once), and the files that compile the same heavy kernels form one
unit, in file order. test_kernels.py comes first in the shell's: its byte-identity test of
every emitted file derives every record (~160 s, in parallel processes), and its kernel tests,
the shell's among them (which compiles the shell), take their records from that run instead
of deriving them again (dynamics, mathieu, magnet: ~140 s of derivations that a worker of
their own repeated). The notebooks that run the shell in their own kernels (06, 08) then load
it from the cache.
"""

from __future__ import annotations

import pytest

GROUPS = {
    "shell": {"test_kernels.py", "test_plate.py", "test_shell.py", "test_shell_dynamics.py",
              "test_shell_run.py", "test_shell_study.py"},
    "sweep": {"test_bench.py", "test_drive_table.py", "test_sweep.py"},
}
SHELL_NOTEBOOKS = ("06-", "08-")


def group_of(item) -> str:
    name = item.path.name
    param = str(item.callspec.params.get("name", "")) if hasattr(item, "callspec") else ""
    if name == "test_notebooks.py" and param.startswith(SHELL_NOTEBOOKS):
        return "shell"
    return next((group for group, files in GROUPS.items() if name in files), name)


def pytest_collection_modifyitems(config, items):
    for item in items:
        item.add_marker(pytest.mark.xdist_group(group_of(item)))
