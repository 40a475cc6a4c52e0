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
    x = np.asarray(signal, dtype=float)
    if cutoff_hz <= 0 or dt <= 0:
        raise ValueError(f"cutoff_hz and dt must be > 0, not {cutoff_hz!r}, {dt!r}")
    if x.size < 3:
        return x.copy()
    pad = min(x.size - 1, max(3, int(round(3.0 / (cutoff_hz * dt)))))  # three cut-off periods
    head = 2 * x[0] - x[pad:0:-1]
    tail = 2 * x[-1] - x[-2 : -pad - 2 : -1]
    ext = np.concatenate([head, x, tail])
    # The FFT sees the extended signal as periodic: take out the straight line through its
    # two ends (a zero-phase filter with unit DC gain passes a line unchanged) so that the
    # periodic copy has no jump to ring at.
    line = np.linspace(ext[0], ext[-1], ext.size)
    f = np.fft.rfftfreq(ext.size, dt)
    gain = 1.0 / (1.0 + (f / cutoff_hz) ** 4)
    y = np.fft.irfft(np.fft.rfft(ext - line) * gain, n=ext.size) + line
    return y[pad : pad + x.size]
