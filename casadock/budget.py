"""What a run may hold in memory on this machine, checked before it allocates.

A command whose inputs set the size of what it keeps (a docking's history: time limit over
output step, times the state; a retraction's output grid; a Monte Carlo's samples) estimates
that size first and, beyond :func:`budget`, refuses with one line naming the input and the
largest value that fits (ParameterError, exit 2), instead of growing until the machine
swaps or Python's MemoryError.
"""

from __future__ import annotations

import os

from .params import ParameterError

#: The share of the memory available when the run starts that one run may plan to use: the
#: rest is for the interpreter, CasADi's functions and whatever else runs on the machine.
SHARE = 0.5


def available() -> int:
    """Memory available to a new allocation now [bytes]: the kernel's MemAvailable on Linux,
    else the physical memory."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 8 << 30  # no way to ask: assume a small machine


def budget() -> int:
    """The bytes one run may plan to hold (:data:`SHARE` of :func:`available`)."""
    return int(SHARE * available())


def size(nbytes: float) -> str:
    """``nbytes`` as a short figure: 330 GB, 12 MB."""
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if nbytes >= scale:
            return f"{nbytes / scale:.3g} {unit}"
    return f"{nbytes / 1e3:.3g} kB"


def check(needed: float, what: str, bound) -> None:
    """ParameterError unless ``needed`` bytes fit :func:`budget`. ``what`` says what would be
    kept (naming the input that sets it); ``bound(budget)`` the input's largest value that
    fits, as the sentence's end ("--time-limit must be <= 171 s here")."""
    limit = budget()
    if needed > limit:
        raise ParameterError(f"{what}: about {size(needed)} of memory, and this machine has {size(limit)} to spare "
                             f"for one run (half its available memory); {bound(limit)}")
