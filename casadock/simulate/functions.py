"""The functions a docking run evaluates, built once per link count and numerical settings and
kept (:func:`docking_functions`): the chunk (the integrator and the model's outputs on its
grid), the contact log's re-integration and Hermite sampler, and the conservation check.

Where a C compiler exists they are compiled whole to C, the erk integrator's adaptive stepping
included, as one shared library (casadock.model.compiled, cached once per machine and set of
numerical settings): the same operations in the same order as the interpreted functions, so the
same numbers to the bit, without the interpreter's cost per step and per call
(docs/performance.md).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Protocol

import casadi as ca
import numpy as np

from ..memo import Memo
from ..model import chain_model
from ..model.chain import PROFILED
from ..model.spatial import spatial_model
from ..model.compiled import compile_functions, compiler
from .contact_log import REFINE_POINTS, hermite_basis, longest_refined
from .conservation import conservation_function
from .integrators import integrator
from .options import SimulationOptions, chunk_grid, steps_per_interval


class DockingModel(Protocol):
    """What a docking run evaluates of a model (casadock.model's PlanarModel, SpatialModel)."""

    parameter_names: tuple[str, ...]
    ode: ca.Function  # (x, p, c) -> x'
    outputs: ca.Function  # (x, p, c) -> the model's output rows at a state

    @property
    def nx(self) -> int: ...  # the state's size

    @property
    def n_c(self) -> int: ...  # the structural damping input's size

    def contact_rows(self, X, p) -> list: ...  # gap, gap rate, normal force rows of states X

    def invariants(self, X, p) -> list: ...  # energies and momenta rows of states X


@dataclass(frozen=True)
class DockingFunctions:
    """The CasADi functions a docking run evaluates, for one link count and numerical settings
    (module docstring); the contact log's pair is its ContactFunctions."""

    chunk: ca.Function  # (x0, (p, c)) -> one chunk: states and outputs on its grid (_stepper)
    refine: ca.Function  # (x0, (p, c, h)) -> states and contact at REFINE_POINTS over [0, h]
    interpolate: ca.Function  # (x0, x1, (p, c, h)) -> the same from the cubic Hermite interpolant
    conservation: ca.Function  # (X, p) -> energies and momenta of a block of states (casadock.simulate.conservation)
    compiled: bool


#: The functions of a run, reused by the runs that share them (a Monte Carlo's samples, a
#: benchmark's repeats); each run evaluates them through its own buffers (Evaluation).
_KEPT: Memo[DockingFunctions] = Memo(32)


#: The docking models by name: the planar chain, the planar chain with a profile (per-link and
#: per-joint parameters: casadock.model.chain.PROFILED) and the spatial one
#: (casadock.model.spatial). Each gives the state's size ``nx``, the damping input's ``n_c``,
#: ``ode`` and ``outputs`` of (x, p, c), ``contact_rows`` and ``invariants`` of a matrix of states.
MODELS = {"planar": lambda links: chain_model("docking", links),
          "profiled": lambda links: chain_model(PROFILED, links), "spatial": spatial_model}

#: The docking models a caller chooses between; a planar docking of a probe with a profile runs
#: the "profiled" one (:func:`model_name`).
CHOICES = ("planar", "spatial")


def model_name(scenario, model: str = "planar") -> str:
    """The :data:`MODELS` entry a docking of ``scenario`` in ``model`` (one of :data:`CHOICES`)
    runs: the profiled chain for a planar docking of a probe with a profile."""
    return "profiled" if model == "planar" and scenario.probe.profile is not None else model


def docking_functions(links: int, options: SimulationOptions, model: str = "planar") -> DockingFunctions:
    """The functions that ``options`` simulate a docking of ``links`` links with, in the
    ``model`` (:data:`MODELS`): compiled to C (casadock.model.compiled: once per machine and set
    of numerical settings, then loaded from the cache) if ``options.compiled``, or, where that
    is None, if the integrator is erk and a C compiler exists; interpreted, with a warning, where
    compilation fails. A compiled set is kept only while the compiler it came from is there (its
    path is in the key)."""
    compiled = options.compiled
    if compiled is None:
        compiled = options.integrator == "erk" and compiler() is not None
    key = (model, links, options.integrator, options.reltol, options.abstol, steps_per_interval(options),
           options.max_step, options.chunk, options.output_step, compiled, compiler() if compiled else None)
    return _KEPT.get(key, lambda: _build(MODELS[model](links), options, compiled))


def _build(model: DockingModel, options: SimulationOptions, compiled: bool) -> DockingFunctions:
    n_c = model.n_c
    functions = [_stepper(model, options, chunk_grid(options)), _refine_function(model, options, n_c),
                 _interpolant_function(model, n_c), conservation_function(model)]
    if compiled:
        try:
            # -O1: -O2 runs the chunk no faster for a compilation several times as long at
            # large link counts (gcc on the unrolled LDL; docs/performance.md)
            functions = compile_functions(functions, "-O1")
        except RuntimeError as exc:
            warnings.warn(f"{exc}; using the interpreted functions", RuntimeWarning, stacklevel=5)
            compiled = False
    return DockingFunctions(*functions, compiled=compiled)


def _refine_function(model: DockingModel, options: SimulationOptions, n_c: int) -> ca.Function:
    """(x0, (p, c, h)) -> the state at REFINE_POINTS equal steps over [0, h] and the contact
    function's gap, gap rate and force there, rows by points: one integrator for every h, in
    scaled time tau = t / h, its steps chosen by its error control (the samples in between from
    its dense output) within max_step."""
    n, n_p = model.nx, len(model.parameter_names)
    x = ca.MX.sym("x", n)
    p = ca.MX.sym("p", n_p)
    c = ca.MX.sym("c", n_c)
    h_sym = ca.MX.sym("h")
    dae = {"x": x, "p": ca.vertcat(p, c, h_sym), "ode": h_sym * model.ode(x, p, c)}
    grid = np.linspace(0.0, 1.0, REFINE_POINTS + 1)[1:]
    # The steps are the integrator's own error control's, within max_step: in tau that is
    # max_step / h for the longest interval re-integrated.
    longest = longest_refined(options.output_step)
    tau_step = min(1.0, options.max_step / longest) if options.max_step else 1.0
    F = integrator("docking_refine", options.integrator, dae, grid, options.reltol,
                   options.abstol, steps_per_interval(options), tau_step)
    x0_sym, pch = ca.MX.sym("x0", n), ca.MX.sym("pch", n_p + n_c + 1)
    X = F(x0=x0_sym, p=pch)["xf"]
    contact = model.contact_rows(X, pch[:n_p])
    return ca.Function("docking_refine_contact", [x0_sym, pch], [ca.vertcat(X, *contact)])


def _interpolant_function(model: DockingModel, n_c: int) -> ca.Function:
    """(x0, x1, (p, c, h)) -> as _refine_function, from the cubic Hermite interpolant between
    (x0, x0') and (x1, x1') over [0, h] (x' from the ODE)."""
    n, n_p = model.nx, len(model.parameter_names)
    a, b = ca.MX.sym("x0", n), ca.MX.sym("x1", n)
    pch = ca.MX.sym("pch", n_p + n_c + 1)
    p, c, h_sym = pch[:n_p], pch[n_p:-1], pch[-1]
    tau = np.linspace(0.0, 1.0, REFINE_POINTS + 1)[1:]
    basis = [ca.DM(v[None, :]) for v in hermite_basis(tau)]
    X = (ca.mtimes(a, basis[0]) + ca.mtimes(h_sym * model.ode(a, p, c), basis[1])
         + ca.mtimes(b, basis[2]) + ca.mtimes(h_sym * model.ode(b, p, c), basis[3]))
    contact = model.contact_rows(X, p)
    return ca.Function("docking_interpolate_contact", [a, b, pch], [ca.vertcat(X, *contact)])


def _stepper(model: DockingModel, options: SimulationOptions, grid: np.ndarray) -> ca.Function:
    """(x0, (p, c)) -> one chunk in one call: the state at each point of ``grid`` and, there,
    the model's outputs, rows (nx + the outputs' rows) by points."""
    n_p = len(model.parameter_names)
    x0 = ca.MX.sym("x0", model.nx)
    pc = ca.MX.sym("pc", n_p + model.n_c)
    X = chunk_integrator(model, options, grid)(x0=x0, p=pc)["xf"]
    Y = model.outputs.map(len(grid))(X, pc[:n_p], pc[n_p:])
    return ca.Function("docking_chunk", [x0, pc], [ca.vertcat(X, Y)])


def chunk_integrator(model: DockingModel, options: SimulationOptions, grid: np.ndarray,
                     name: str = "docking") -> ca.Function:
    """The chunk's integrator of the model's ODE over ``grid`` (parameters and damping input c
    as one vector), its steps per output interval bounding the work (steps_per_interval)."""
    x = ca.MX.sym("x", model.nx)
    n_p = len(model.parameter_names)
    pc = ca.MX.sym("p", n_p + model.n_c)
    dae = {"x": x, "p": pc, "ode": model.ode(x, pc[:n_p], pc[n_p:])}
    return integrator(name, options.integrator, dae, grid, options.reltol, options.abstol,
                      steps_per_interval(options), options.max_step)
