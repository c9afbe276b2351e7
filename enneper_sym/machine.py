"""What this machine can hold: the memory a run may plan to use."""

from __future__ import annotations

import os
from pathlib import Path

# A run may plan to use at most this fraction of the memory available when it starts (the
# rest is for the interpreter, the plots and whoever else shares the machine).
MEMORY_FRACTION = 0.5


def available_memory() -> int:
    """Bytes available for new allocations: MemAvailable of /proc/meminfo, else the free
    physical pages (os.sysconf)."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 2**33  # unknown: assume 8 GiB


def memory_limit() -> int:
    """Bytes a run may plan to use: MEMORY_FRACTION of what is available."""
    return int(MEMORY_FRACTION * available_memory())


def gigabytes(n: float) -> str:
    return f"{n / 2**30:.3g} GiB" if n >= 2**30 else f"{n / 2**20:.3g} MiB"
