"""Signal processing of simulated time histories (uniform grids)."""

from __future__ import annotations

import numpy as np


def low_pass(signal: np.ndarray, dt: float, cutoff_hz: float) -> np.ndarray:
    """Zero-phase low-pass filter: the magnitude response of a 2nd-order Butterworth filter
    run forward and backward (as ``filtfilt``), ``|H(f)|^2 = 1 / (1 + (f / f_c)^4)``,
    applied in the frequency domain.

    ``signal`` is sampled every ``dt`` seconds; ``cutoff_hz`` is f_c, where the gain is 1/2.
    The ends are extended by odd reflection about the end values (as filtfilt's default
    padding does) so that the filter sees no jump at the edges; constants and straight
    lines pass unchanged.
    """
    return _filtered(signal, dt, cutoff_hz, derivative=False)


def low_pass_derivative(signal: np.ndarray, dt: float, cutoff_hz: float) -> np.ndarray:
    """d/dt of ``low_pass(signal)``, by the same filter times i 2 pi f [signal units / s].

    Since the filter is linear and time-invariant, low_pass(x') = (low_pass(x))': the filtered
    tug angular acceleration follows from the tug's angular *velocity*, a state that is
    accurate at every output point however coarse the grid, where sampling the acceleration
    itself (kHz content during contacts) would alias.
    """
    return _filtered(signal, dt, cutoff_hz, derivative=True)


def _filtered(signal, dt: float, cutoff_hz: float, derivative: bool) -> np.ndarray:
    x = np.asarray(signal, dtype=float)
    if cutoff_hz <= 0 or dt <= 0:
        raise ValueError(f"cutoff_hz and dt must be > 0, not {cutoff_hz!r}, {dt!r}")
    if x.size < 3:
        return np.gradient(x, dt) if derivative and x.size > 1 else (np.zeros_like(x) if derivative else x.copy())
    pad = min(x.size - 1, max(3, int(round(3.0 / (cutoff_hz * dt)))))  # three cut-off periods
    head = 2 * x[0] - x[pad:0:-1]
    tail = 2 * x[-1] - x[-2 : -pad - 2 : -1]
    ext = np.concatenate([head, x, tail])
    # The FFT sees the extended signal as periodic: take out the straight line through its
    # two ends (a zero-phase filter with unit DC gain passes a line unchanged) so that the
    # periodic copy has no jump to ring at.
    line = np.linspace(ext[0], ext[-1], ext.size)
    # Zero-padded to a length of small prime factors (a large prime factor makes the FFT many
    # times slower): the detrended signal is zero at both ends, so its periodic copy stays
    # continuous, and the padding lies beyond the ends' reflections, three cut-off periods out.
    n = _fast_length(ext.size)
    f = np.fft.rfftfreq(n, dt)
    response = 1.0 / (1.0 + (f / cutoff_hz) ** 4)
    if derivative:
        response = response * (2j * np.pi * f)
        if n % 2 == 0:
            response[-1] = 0.0  # the Nyquist bin of a real signal has no derivative
        trend = np.full(ext.size, (ext[-1] - ext[0]) / ((ext.size - 1) * dt))
    else:
        trend = line
    y = np.fft.irfft(np.fft.rfft(ext - line, n=n) * response, n=n)[:ext.size] + trend
    return y[pad : pad + x.size]


def _fast_length(size: int) -> int:
    """The smallest n >= size whose prime factors are 2, 3 and 5."""
    best = 1 << max(0, (size - 1).bit_length())
    p5 = 1
    while p5 < best:
        p35 = p5
        while p35 < best:
            p = p35
            while p < size:
                p *= 2
            best = min(best, p)
            p35 *= 3
        p5 *= 5
    return best
