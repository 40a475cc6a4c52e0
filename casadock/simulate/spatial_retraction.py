"""Simulation of the retraction in three dimensions: the spatial retraction model
(casadock.model.spatial_retraction) integrated over a drive profile, as the planar one
(casadock.simulate.retraction: the same interval loop, quadratures and converged peaks)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.spatial_retraction import FAMILIES, SpatialRetractionModel, compiled_model, family_energies
from ..params import ParameterError
from ..records import Record
from ..drive import Profile
from .peaks import PEAK_STEP, find_peaks, signal_function
from .retraction import RetractionSummary, check_grid, check_steps, integrate, shortest_length


@dataclass(frozen=True)
class FamilyEnergies(Record):
    """E_vib split by family [J] (casadock.model.spatial_retraction.family_energies): bending
    about y, bending about z (the planar model's plane), torsion."""

    bending_y: float
    bending_z: float
    torsion: float

    @classmethod
    def of(cls, row: np.ndarray) -> FamilyEnergies:
        return cls(*(float(v) for v in row))


@dataclass(frozen=True)
class SpatialRetractionSummary(RetractionSummary):
    """The planar summary's figures (the peak torque the largest about any of the tug's axes),
    plus the vibration energy by family at the start and the end."""

    initial_vibration_energy_by_family_J: FamilyEnergies
    final_vibration_energy_by_family_J: FamilyEnergies


@dataclass(frozen=True)
class SpatialRetractionResult:
    """Histories on the output grid (SI) and the summary of one simulated spatial retraction."""

    t: np.ndarray  # (K,) s
    x: np.ndarray  # (K, nx) state, casadock.model.spatial_retraction.RetractionLayout
    length: np.ndarray  # m
    rate: np.ndarray  # m/s
    acceleration: np.ndarray  # m/s^2, l''
    torque: np.ndarray  # (K, 3) N m, the tug's frame (held over the interval that ends at t)
    vibration_energy: np.ndarray  # J
    family_t: np.ndarray  # (N + 1,) s, the control intervals' ends (and t = 0)
    family_energy: np.ndarray  # (N + 1, 3) J, E_vib by family (FAMILIES order) at family_t
    energy: np.ndarray  # J, T + V_el
    work: np.ndarray  # J, actuator and torque work done since t = 0
    dissipated: np.ndarray  # J
    momentum: np.ndarray  # (K, 6): linear [kg m/s], angular about the origin [kg m^2/s]
    mid_acceleration: np.ndarray  # m/s^2, |across the probe's mean direction| at its middle
    actuator_force: np.ndarray  # N, positive pushes the probe out
    summary: SpatialRetractionSummary


def simulate_spatial_retraction(model: SpatialRetractionModel, p: np.ndarray, x0: np.ndarray, profile: Profile,
                                substeps: int = 10, reltol: float = 1e-8, abstol: float = 1e-8, fractions=None,
                                method: str = "cvodes", peak_step: float = PEAK_STEP) -> SpatialRetractionResult:
    """Integrate the spatial retraction over ``profile`` (its torque (N, 3) about the tug's
    axes: :meth:`casadock.drive.Profile.in_space`), as
    :func:`casadock.simulate.retraction.simulate_retraction` does the planar one; ``p`` is
    :meth:`SpatialRetractionModel.parameter_vector`'s. The integrators take the model's ODE
    compiled to C (casadock.model.spatial_retraction.compiled_model)."""
    torque = np.asarray(profile.torque, float)
    if torque.shape != (profile.intervals, 3):
        raise ParameterError(f"the spatial retraction's torque is about the tug's three axes: shape "
                             f"({profile.intervals}, 3), not {torque.shape} (Profile.in_space turns a planar one)")
    N, h = profile.intervals, profile.duration / profile.intervals
    fr = np.asarray(fractions if fractions is not None else np.arange(1, substeps + 1) / substeps, float)
    check_grid(model, N, len(fr))
    planned = check_steps(model, p, shortest_length(x0[model.length_index], x0[model.rate_index],
                                                    x0[model.acceleration_index], profile), profile.duration)
    controls = np.column_stack([profile.jerk, torque])
    fast = compiled_model(model.links, model.pieces)
    t, X, W, starts, _ = integrate(fast, p, x0, controls, h, fr, reltol, abstol, method, planned)
    U = np.vstack([controls[:1], np.repeat(controls, len(fr), axis=0)])  # held just before each output point
    peaks = find_peaks(fast, p, starts, controls, h, reltol, abstol, method, peak_step)
    K, L = len(t), model.layout
    force = np.asarray(model.outputs.map(K)(X.T, U.T, p)[0])
    T, V = (np.asarray(v).ravel() for v in model.energy.map(K)(X.T, p))
    lin, H = (np.asarray(v) for v in model.momentum.map(K)(X.T, p))
    E_vib = np.asarray(model.vibration_energy.map(K)(X.T, p)).ravel()
    signals = np.asarray(signal_function(fast).map(K)(X.T, U.T, p))  # compiled by the peaks' sweep
    # by family on the intervals' ends only: each point takes the frozen chain's modes
    families = family_energies(model, p, X[::len(fr)])
    summary = SpatialRetractionSummary(
        initial_vibration_energy_J=float(E_vib[0]),
        final_vibration_energy_J=float(E_vib[-1]),
        peak_vibration_energy_J=peaks.vibration_energy,
        peak_mid_acceleration_m_s2=peaks.mid_acceleration,
        peak_mid_acceleration_time_s=peaks.mid_acceleration_time,
        peak_actuator_force_N=peaks.actuator_force,
        peak_torque_N_m=float(np.abs(torque).max()),
        final_length_m=float(X[-1, L.length]),
        actuator_work_J=float(W[0, -1]),
        dissipated_energy_J=float(W[1, -1]),
        energy_balance_error_J=float(abs(T[-1] + V[-1] - T[0] - V[0] - W[0, -1] + W[1, -1])),
        initial_vibration_energy_by_family_J=FamilyEnergies.of(families[0]),
        final_vibration_energy_by_family_J=FamilyEnergies.of(families[-1]),
    )
    assert len(FAMILIES) == families.shape[1]
    return SpatialRetractionResult(t=t, x=X, length=X[:, L.length], rate=X[:, L.rate], acceleration=X[:, L.acceleration],
                                   torque=U[:, 1:], vibration_energy=E_vib, family_t=t[::len(fr)], family_energy=families, energy=T + V,
                                   work=W[0], dissipated=W[1], momentum=np.vstack([lin, H]).T,
                                   mid_acceleration=signals[0], actuator_force=force.ravel(), summary=summary)
