"""What this machine can give: the memory a batch or a solve may take before it starts."""

from __future__ import annotations

__all__ = ["available_memory", "format_bytes", "format_duration"]


def available_memory() -> int | None:
    """Bytes of memory this machine can still give without swapping, or None if unknown.

    psutil's figure where psutil is installed (it comes with dask; it is not a
    dependency of ringwing), else Linux's ``MemAvailable``, else the free pages
    of ``os.sysconf`` (which leaves out the page cache, so it errs low).
    """
    try:
        import psutil
    except ImportError:
        pass
    else:
        return int(psutil.virtual_memory().available)
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    import os

    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def format_duration(seconds) -> str:
    """An estimate's time for a message: ``"12 s"``, ``"4 min"``, ``"2.1 h"``."""
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def format_bytes(n_bytes) -> str:
    """An estimate's memory for a message: ``"40 MiB"`` or ``"1.5 GiB"``."""
    return f"{n_bytes / 2**30:.1f} GiB" if n_bytes >= 2**30 else f"{n_bytes / 2**20:.0f} MiB"
