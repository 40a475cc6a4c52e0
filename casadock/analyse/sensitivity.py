"""How sensitive a retraction is to its start: nearby starts, their separation, ensembles.

The latched state leaves the probe's link modes strongly excited (links turning at up to
14 rad/s), and their nonlinear exchange is chaotic: two starts 1e-9 apart separate like
exp(lambda t) with lambda of 6-8 /s and are unrelated after a few seconds
(docs/retraction.md). A single simulated E_vib(T) from such a start is then one draw from a
distribution, and no integrator tolerance makes it converge. This module gives the tools to
measure that and to report the distribution instead:

* :func:`nearby_states`: starts whose speeds differ from x0's by a relative ``spread``;
* :func:`separation`: the distance of two trajectories in the kinetic-energy metric,
  d = sqrt(dq'^T M(q) dq') [sqrt(J)], and :func:`growth_rate`, the exponent it grows with;
* :func:`simulate_ensemble`: E_vib(T) of one or more profiles from the same nearby starts
  (in a process pool), summarised by :class:`Ensemble` with the paired ratio of the means.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model import RetractionModel
from ..params import ParameterError, require

#: speeds below this [m/s or rad/s] are perturbed as if they were this large (a resting
#: coordinate is perturbed too)
SPEED_FLOOR = 1e-3


def check_ensemble(count: int, spread: float, workers: int = 1) -> None:
    """ParameterError unless an ensemble of ``count`` starts, relative ``spread``, on
    ``workers`` processes can be run and summarised (a standard deviation needs two)."""
    require("ensemble", count, "1", 2, 10000, integer=True, cli="--ensemble")
    _check_spread(spread)
    require("workers", workers, "1", 1, 256, integer=True, cli="--workers")


def _check_spread(spread: float) -> None:
    require("spread", spread, "1", 0, 1e-2, low_open=True, cli="--spread")  # relative


def nearby_states(model: RetractionModel, x0: np.ndarray, count: int, spread: float = 1e-9,
                  seed: int = 0) -> np.ndarray:
    """``count`` starts near ``x0``: each speed q'_k except the length's multiplied by
    (1 + spread z_k), z_k standard normal (a speed below SPEED_FLOOR counts as SPEED_FLOOR);
    positions, l' and l'' as in x0. Start i depends only on (seed, i). Shape (count, nx)."""
    require("count", count, "1", 1, integer=True)
    _check_spread(spread)
    nq, il = model.nq, model.length_index
    x0 = np.asarray(x0, float)
    speeds = x0[nq:2 * nq]
    scale = np.maximum(np.abs(speeds), SPEED_FLOOR)
    scale[il] = 0.0
    out = np.tile(x0, (count, 1))
    for i in range(count):
        z = np.random.default_rng((seed, i)).standard_normal(nq)
        out[i, nq:2 * nq] = speeds + spread * z * scale
    return out


def separation(model: RetractionModel, p: np.ndarray, a, b) -> np.ndarray:
    """Distance of two simulated trajectories (RetractionResults on the same grid) at each
    output point, in the kinetic-energy metric: d = sqrt(dq'^T M(q) dq') [sqrt(J)], M at
    the first one's q."""
    nq = model.nq
    qa, dv = a.x[:, :nq].T, (a.x[:, nq:2 * nq] - b.x[:, nq:2 * nq]).T
    K = qa.shape[1]
    M = np.asarray(model.chain["mass_matrix"].map(K)(qa, model.generated(p))).reshape(nq, K, nq)  # M[i, k, j]: point k
    d2 = np.einsum("ik,ikj,jk->k", dv, M, dv)
    return np.sqrt(np.maximum(d2, 0.0))


def growth_rate(t: np.ndarray, d: np.ndarray, ceiling: float) -> tuple[float, float]:
    """(lambda [1/s], t_c [s]): the least-squares slope of ln d over [0, t_c], t_c the first
    time d reaches ``ceiling`` (or the end). lambda ~ 0 for a regular motion, where nearby
    trajectories separate at most linearly; > 0 for a chaotic one."""
    t, d = np.asarray(t, float), np.asarray(d, float)
    above = np.nonzero(d >= ceiling)[0]
    end = int(above[0]) if len(above) else len(t) - 1
    keep = slice(0, end + 1)
    ok = d[keep] > 0
    if ok.sum() < 3:
        raise ParameterError("growth_rate needs at least three nonzero separations before the ceiling")
    slope = np.polyfit(t[keep][ok], np.log(d[keep][ok]), 1)[0]
    return float(slope), float(t[end])


@dataclass(frozen=True)
class Ensemble:
    """E_vib(T) [J] of each profile (rows, in the order given) from the same ``count`` nearby
    starts (columns), and their peak mid-probe accelerations [m/s^2]."""

    spread: float
    seed: int
    final_vibration_energy: np.ndarray  # (profiles, count) J
    peak_mid_acceleration: np.ndarray  # (profiles, count) m/s^2

    @property
    def count(self) -> int:
        return self.final_vibration_energy.shape[1]

    def mean(self) -> np.ndarray:
        return self.final_vibration_energy.mean(axis=1)

    def std(self) -> np.ndarray:
        """Sample standard deviation (ddof 1) of each profile's E_vib(T) [J]."""
        return self.final_vibration_energy.std(axis=1, ddof=1)

    def ratio(self, num: int = 1, den: int = 0) -> tuple[float, float]:
        """(r, se): r = mean E_num / mean E_den and its standard error from the paired
        samples, se = sqrt(var(E_num,i - r E_den,i) / K) / mean E_den (the delta method:
        the pairing removes what the two profiles' samples have in common)."""
        a, b = self.final_vibration_energy[num], self.final_vibration_energy[den]
        r = a.mean() / b.mean()
        se = math.sqrt(np.var(a - r * b, ddof=1) / len(a)) / b.mean() if len(a) > 1 else math.nan
        return float(r), float(se)

    def statistics(self, k: int) -> ProfileStatistics:
        """Profile ``k``'s mean, std and standard error of the mean of E_vib(T), and its
        peak's mean and std (NaN where one start gives no spread)."""
        std = float(self.std()[k]) if self.count > 1 else math.nan
        peak = self.peak_mid_acceleration[k]
        return ProfileStatistics(float(self.mean()[k]), std, std / math.sqrt(self.count), float(peak.mean()),
                                 float(peak.std(ddof=1)) if self.count > 1 else math.nan)


@dataclass(frozen=True)
class ProfileStatistics:
    """One profile's E_vib(T) [J] and peak mid-probe acceleration [m/s^2] over an ensemble."""

    final_vibration_energy_J_mean: float
    final_vibration_energy_J_std: float
    final_vibration_energy_J_sem: float
    peak_mid_acceleration_m_s2_mean: float
    peak_mid_acceleration_m_s2_std: float
