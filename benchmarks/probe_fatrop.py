"""Probe: does CasADi's structure-exploiting solver (the ``fatrop`` nlpsol plugin) accept the
retraction OCP's NLP as an optimal control problem?

    python benchmarks/probe_fatrop.py

Builds the OCP of casadock.ocp (2 links, 60 intervals, rate and torque, interpreted interval
functions: fatrop differentiates the NLP itself, and the compiled ones have no second
derivatives) and hands the same NLP to fatrop with ``structure_detection: auto`` and the
``equality`` flags of its rows (the equations of motion and the continuity per interval).
CasADi prints a warning per row that the structure detection rejects; the probe prints the
verdict. Fatrop's stage form is
x_(k+1) = F_k(x_k, u_k) with path constraints of one stage; the implicit collocation couples
x_k and x_(k+1) in the equations of motion (the last point's accelerations are those that
reach x_(k+1)'s velocities) and the slew bounds couple u_(k-1) and u_k, so it needs another
transcription.
"""

from __future__ import annotations

import casadi as ca

import casadock.ocp.solve as solve
from casadock import ControlProblem, Manoeuvre, SolverOptions, presets
from casadock.drive import constant_rate_profile
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.ocp import output_fractions
from casadock.simulate import simulate_retraction
from casadock.studies.latched import optimal_plan

N = 60
nlpsol = ca.nlpsol


def with_fatrop(name, plugin, nlp, opts):
    """ca.nlpsol for the transcription: first offers its NLP to fatrop and reports, then IPOPT."""
    fn = solve.interval_functions(model, 1, "legendre", True, False)
    ng, n_eq = fn.ng, fn.rows.mid.start
    equality = [i % ng < n_eq for i in range(nlp["g"].numel())]
    try:
        nlpsol(name, "fatrop", nlp, {"structure_detection": "auto", "equality": equality})
        print("fatrop accepted the NLP")
    except RuntimeError as exc:
        print("fatrop refused the NLP:", " ".join(str(exc).strip().splitlines()[:2])[-400:])
    return nlpsol(name, plugin, nlp, opts)


solve.ca.nlpsol = with_fatrop
sc = presets.paper_long().with_values({"probe.links": 2})
model = retraction_model(2)
p = retraction_parameters(model, sc)
man = Manoeuvre(duration=30.0, intervals=N)
problem, solver = ControlProblem(torque=True), SolverOptions(compiled=False)
x0 = mode_state(model, p, 10.0, 1.0)
base = constant_rate_profile(man)
fr = output_fractions(problem.degree, problem.scheme)
optimal_plan(model, p, x0, man, base, simulate_retraction(model, p, x0, base, fractions=fr), problem, solver, "mode",
             fr, 1e-8)
