"""The probe's torsional frequencies between the tug and the debris, from the continuum.

The zeros of the generated reduced determinant D(lambda) (derivation/torsion.py) on lambda > 0
are the elastic torsional frequencies omega = lambda sqrt(GJ / iota) / l. D is smooth; its
zeros are simple and, beyond the first, one in each interval (k pi, (k + 1) pi) (the shaft is a
Sturm-Liouville problem whose end bodies only shift its fixed-free and fixed-fixed roots); the
first lies below pi and, for end bodies much heavier than the shaft (beta_i = I_i/(iota l) >> 1),
near sqrt(1/beta1 + 1/beta2), the two bodies twisting against each other on the shaft's
spring. So the roots are bracketed on a grid that is geometric from 1e-8 to 1 and then in
steps of pi/16, and refined by bisection to the last bit.
"""

from __future__ import annotations

import numpy as np

from ..model.cache import torsion_module
from ..params import Scenario, require
from ..params.tube import spatial_value

#: The most modes asked for at once (as casadock.analyse.modes'): the grid below reaches 4096.
MAX_COUNT = 1000

_GRID = np.r_[np.geomspace(1e-8, 1.0, 400)[:-1], np.arange(1.0, 4096 * np.pi, np.pi / 16)]


def _functions():
    module = torsion_module()
    return module.torsion_determinant(), module.torsion_frequency_scale()


def torsional_frequencies(scenario: Scenario, length: float, count: int) -> np.ndarray:
    """The first ``count`` elastic torsional circular frequencies [rad/s] of the probe of
    ``length`` [m] between the tug and the latched debris: ``scenario`` gives GJ, rho J_p (where
    unset, a thin-walled tube's: casadock.params.tube) and the two axial inertias."""
    names = [name for name, _ in torsion_module().PARAMETERS]
    values = {**{name: spatial_value(scenario, name) for name in names}, "probe.length": float(length)}
    return torsion_roots(np.array([values[name] for name in names]), count)


def torsion_roots(p: np.ndarray, count: int) -> np.ndarray:
    """As :func:`torsional_frequencies`, from the spatial parameter vector ``p`` (the order of
    casadock.model.spatial's)."""
    require("count", count, "1", 1, MAX_COUNT, integer=True, cli="--count")
    determinant, scale = _functions()
    p = np.asarray(p, dtype=float)
    grid = _GRID[: int(np.searchsorted(_GRID, (count + 2) * np.pi))]
    D = np.asarray(determinant.map(grid.size)(grid, p)).ravel()
    changes = np.flatnonzero(np.sign(D[:-1]) * np.sign(D[1:]) < 0)[:count]
    lo, hi = grid[changes], grid[changes + 1]
    d_lo = D[changes]
    for _ in range(64):  # bisection: every bracket at once
        mid = (lo + hi) / 2
        d_mid = np.asarray(determinant.map(mid.size)(mid, p)).ravel()
        left = np.sign(d_mid) == np.sign(d_lo)
        lo, d_lo = np.where(left, mid, lo), np.where(left, d_mid, d_lo)
        hi = np.where(left, hi, mid)
    return (lo + hi) / 2 * float(scale(p))
