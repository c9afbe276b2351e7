"""The suite's layout on workers: whole files to a worker, and the tests that compile the
same heavy kernels to the same one.

The suite runs on every core (pytest-xdist, ``-n auto --dist loadgroup`` in pyproject.toml).
Numba compiles a kernel once per process (then loads it from its cache on disk), and some
take minutes cold: the shell's element Hessians (typing costs ~2 ms per emitted operation,
and they have tens of thousands), the sweep engine's parallel loops. So each file is one unit
(its module fixtures run once), and the files that compile the same heavy kernels form one
unit, in file order: test_kernels.py's shell case compiles the shell first, the notebooks that
run the shell in their own kernels (06, 08) then load it from the cache. The byte-identity
test of every emitted file goes with them: it derives the shell (~85 s) among the others in
parallel processes, and the shell case reuses that record instead of deriving it again.
"""

from __future__ import annotations

import pytest

GROUPS = {
    "shell": {"test_plate.py", "test_shell.py", "test_shell_dynamics.py", "test_shell_run.py",
              "test_shell_study.py"},
    "sweep": {"test_bench.py", "test_drive_table.py", "test_sweep.py"},
}
SHELL_NOTEBOOKS = ("06-", "08-")
EVERY_FILE = "test_emitted_files_are_the_committed_ones"


def group_of(item) -> str:
    name = item.path.name
    param = str(item.callspec.params.get("name", "")) if hasattr(item, "callspec") else ""
    if (name == "test_kernels.py" and (param == "shell" or item.originalname == EVERY_FILE)) \
            or (name == "test_notebooks.py" and param.startswith(SHELL_NOTEBOOKS)):
        return "shell"
    return next((group for group, files in GROUPS.items() if name in files), name)


def pytest_collection_modifyitems(config, items):
    for item in items:
        item.add_marker(pytest.mark.xdist_group(group_of(item)))
