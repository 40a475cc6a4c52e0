"""The generated module of the probe's torsional boundary problem (derivation/torsion.py)."""

from __future__ import annotations

import sympy as sp

from . import spatial as sd
from . import torsion as tp
from .chain_module import header
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import torsion_hash

MODULE = "torsion"
COMMAND = "casadock regenerate"

#: below this lambda, sinc is its series 1 - lambda^2/6 + lambda^4/120 (the next term, lambda^6/5040,
#: is below 1e-21 there), so that D(0) evaluates to 1 + beta1 + beta2, not 0/0
SERIES_BELOW = sp.Rational(1, 1000)


def render() -> str:
    problem = tp.torsion_problem()
    lam = tp.lam
    sinc = sp.Piecewise((1 - lam**2 / 6 + lam**4 / 120, lam < SERIES_BELOW), (sp.sin(lam) / lam, True))
    reduced = problem.reduced.subs(sp.sinc(lam), sinc).subs(problem.inertias)
    PS = sd.PS
    scale = sp.sqrt(PS["probe.torsional_stiffness"] / PS["probe.polar_inertia_per_length"]) / PS["probe.length"]
    p = Argument("p", tuple(sd.parameter_vector()), "parameters, see PARAMETERS")
    lam_arg = Argument("lam", (lam,), "frequency parameter lambda = omega l sqrt(iota / GJ) [1]")
    order = "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in sd.SPATIAL_PARAMETERS) + ")"
    fns = [
        FunctionSpec("torsion_determinant", "The reduced determinant D(lambda) of the shaft between the tug and the\n"
                     "debris (its zeros on lambda > 0 are the elastic torsional frequencies) [1].\n\n" + order,
                     (lam_arg, p), (Output("D", sp.Matrix([reduced]), "1"),)),
        FunctionSpec("torsion_frequency_scale", "omega / lambda = sqrt(GJ / iota) / l [rad/s].",
                     (p,), (Output("scale", sp.Matrix([scale]), "rad/s"),)),
        FunctionSpec("torsion_end_inertias", "beta1 = I_tug / (iota l), beta2 = I_debris / (iota l) [1].",
                     (p,), (Output("beta", sp.Matrix([problem.inertias[tp.beta1], problem.inertias[tp.beta2]]), "1"),)),
    ]
    digest = torsion_hash()
    doc = ("The probe's torsion between the tug and the debris (see derivation/torsion.py): the reduced\n"
           "determinant of the continuum boundary problem.\n\n"
           f"Each builder returns a casadi.Function with named inputs and outputs.\n{order}")
    constants = {"PARAMETERS": tuple((par.name, par.unit) for par in sd.SPATIAL_PARAMETERS), "INPUTS_SHA256": digest}
    return render_module(header=header("torsion.py", COMMAND, digest), doc=doc, constants=constants, functions=fns)
