"""The retraction OCP's settings, the problem apart from how it is solved: a
:class:`ControlProblem` (what is optimised: the transcription, the objective's weights, the
controls, the model of the start) and :class:`SolverOptions` (how IPOPT solves it), as acados
separates its OCP from its solver options. The manoeuvre (casadock.drive.Manoeuvre) holds the
rest of the problem: the duration, the grid and the bounds."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..params import ParameterError, check, param
from .collocation import SCHEMES

HESSIANS = ("exact", "limited-memory")


@dataclass(frozen=True)
class ControlProblem:
    """What the retraction OCP optimises (casadock.ocp.solve's module docstring)."""

    scheme: str = param("legendre", choices=SCHEMES)  # collocation points: Gauss-Legendre or Radau IIA
    degree: int = param(1, "1", 1, 9, integer=True)  # points per interval (Gauss-Legendre 1: the implicit midpoint rule)
    integral_weight: float = param(0.1, "1", 0)  # w_int: weight of the time-averaged E_vib, relative to E_vib(T)
    # w_jerk: weight of the mean squared jerk / J^2. 1e-2 rather than 1e-3: the same E_vib(T),
    # fewer iterations and a simulated peak mid-probe acceleration nearer the constant rate's
    # (docs/retraction.md, the jerk weight's rows)
    jerk_weight: float = param(1e-2, "1", 0, cli="--jerk-weight")
    extension: bool = param(False, flag=True)  # allow l' > 0 (extending the probe back out)
    torque: bool = param(False, flag=True)  # the tug's attitude torque as a second control
    # elastic modes of the latched state the OCP starts from (retraction.slow_part): the grid
    # resolves the first two; the link modes above carry the docking impact's energy at
    # 10-1100 rad/s, which no profile on it can act on (docs/retraction.md)
    resolved_modes: int = param(2, "1", 0, integer=True)
    # Kelvin-Voigt damping D/EJ [s] added to the optimisation's model of the latched start, so
    # that the link modes the grid cannot follow decay there instead of ringing (first-mode
    # damping ratio omega1 D / (2 EJ) < 0.001); the profile is then simulated undamped
    model_damping: float = param(1e-3, "s", 0)
    # bound every jump of the jerk by the constant-rate profile's largest (False: free jumps)
    limit_jerk_steps: bool = param(True, flag=True)

    def __post_init__(self):
        check(self)


@dataclass(frozen=True)
class SolverOptions:
    """How IPOPT solves the retraction OCP."""

    hessian: str = param("exact", choices=HESSIANS, cli="--hessian")  # or "limited-memory"
    # the interval functions compiled to C (casadock.compiled: cached, and interpreted if no
    # compiler is found) rather than interpreted by CasADi's virtual machine
    compiled: bool = param(True, flag=True)
    # well above what the study's rows take (docs/retraction.md)
    max_iter: int = param(500, "1", 1, integer=True)
    tol: float = param(1e-8, "1", 0, low_open=True)
    print_level: int = param(0, "1", 0, 12, integer=True)  # IPOPT's
    continuation: bool = param(True, flag=True)  # retry from a coarser grid when the direct solve fails
    # further IPOPT options, over casadock's (e.g. {"linear_solver": "ma57"} where HSL is
    # installed, or another "mumps_pivot_order")
    ipopt: dict = field(default_factory=dict)

    def __post_init__(self):
        check(self)
        if not isinstance(self.ipopt, dict) or not all(isinstance(k, str) for k in self.ipopt):
            raise ParameterError(f"ipopt must be a dict of IPOPT option names and values, not {self.ipopt!r}")
