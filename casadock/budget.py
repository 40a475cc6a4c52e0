"""What a run may hold in memory on this machine, and how long it may integrate, checked before
it starts.

A command whose inputs set the size of what it keeps (a docking's history: time limit over
output step, times the state; a retraction's output grid; a Monte Carlo's samples) estimates
that size first and, beyond :func:`budget`, refuses with one line naming the input and the
largest value that fits (ParameterError, exit 2), instead of growing until the machine
swaps or Python's MemoryError. Likewise a simulation whose inputs set its integrator's steps
(a retraction: its stiffest mode's frequency times its duration) estimates them and refuses
beyond :data:`MAX_STEPS` (:func:`check_steps`), instead of running for days.
"""

from __future__ import annotations

import math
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


#: The integrator steps one simulation may plan: the 10-link default probe retracted over the
#: longest duration (3600 s) plans 4.1e6 (its top elastic mode, 1140 rad/s at 5 m, times 3600 s),
#: about 18 min (casadock.drive.Manoeuvre.duration); a probe 1e4 times stiffer plans a
#: hundred times more, days.
MAX_STEPS = 5e6


def check_steps(needed: float, what: str, bound) -> None:
    """ParameterError unless about ``needed`` integrator steps are within :data:`MAX_STEPS`.
    ``what`` says what needs them (naming the inputs that set them); ``bound(MAX_STEPS)`` the
    inputs' values that fit, as the sentence's end."""
    if not needed <= MAX_STEPS:
        raise ParameterError(f"{what} needs about {needed:.2g} integrator steps, beyond the {MAX_STEPS:.0e} one run "
                             f"may take (the default probe over the longest duration, 3600 s, needs 4.1e+06); "
                             f"{bound(MAX_STEPS)}")


def below(value: float) -> str:
    """``value`` to three significant digits, rounded down: a bound that still fits when read
    back from the message."""
    if not (math.isfinite(value) and value > 0):
        return f"{value:.3g}"
    step = 10.0 ** (math.floor(math.log10(value)) - 2)
    return f"{math.floor(value / step) * step:.3g}"
