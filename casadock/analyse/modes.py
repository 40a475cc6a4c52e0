"""Natural frequencies, mode shapes and modal response of the probe with tip bodies (Section 3.2).

The probe is a uniform Euler-Bernoulli beam (EJ, mu, length l) welded to the tug (m1, J1) at
xi = 0 and to the debris (m2, J2) at xi = l; the tip bodies' centres are ``tug.probe_offset``
behind the root and ``nozzle.throat_distance`` beyond the tip (0 and 0: the paper's problem;
:func:`classic` sets them). The boundary problem is derived in derivation/boundary.py and
generated into ``casadock.generated.boundary``; here it is solved.

Frequencies. With lambda^4 = omega^2 mu l^4 / EJ (eq. 12),

    omega = lambda^2 sqrt(EJ / (mu l^4))   [rad/s]   (eq. 22 as printed lacks the square root).

The rigid-body modes (translation and rotation of the whole, omega = 0) are excluded exactly:
for lambda <= 6 the roots are those of the deflated determinant det R(lambda), from which the
double root Omega = lambda^4 = 0 has been divided out symbolically (R(0) != 0); above, of the
row-normalised determinant in a bounded exponential basis (|D| <= 1).

Root finding (:func:`spectrum`). D is sampled on a grid of step ``step`` (default pi/24; the
elastic roots are ~pi apart for large lambda); each interval where |D| has an interior minimum
without a sign change is re-sampled 16 times finer, three levels deep, so that pairs of close
roots are split; each sign change is refined by the Illinois method to ~1e-14 relative. The
number of roots found below the bound is then checked against the Wittrick-Williams count
J0 + s{K(omega)} - 2 (J0: clamped-clamped probe frequencies below omega; s: negative eigenvalues
of the dynamic stiffness of probe + tip bodies; 2 rigid modes), an independent count that
needs positive tip masses and inertias, so it is available for the ``physical`` convention. For
``paper`` (a negative tug mass in effect) the check is a repeat at half the step, which must
find the same roots. A mismatch halves the step (up to 5 times), then raises RuntimeError.

Mode shapes are mass-orthonormal including the tip bodies:

    int_0^l mu Phi_i Phi_j dxi + sum_tips (m y_c,i y_c,j + J Phi_i' Phi_j') = delta_ij   [Phi in kg^-1/2]

(the orthogonality relation of the problem with tip masses and inertias), signed so that the
largest |Phi| along the probe is positive. The modal response (eqs. 25-27) projects initial
conditions on the modes with this inner product.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from ..errors import NumericalError
from ..model import boundary
from ..model.boundary import parameter_names, parameter_vector
from ..model.links import stowed_mass
from ..params import ParameterError, Scenario, require

CONVENTIONS = ("physical", "paper")

#: Below this lambda the deflated Krylov determinant is used, above it the exponential basis
#: (the generated module's KRYLOV_LAMBDA_MAX, where its series are accurate to ~1e-26).
LAMBDA_SWITCH = 6.0
#: Rigid-body modes the Wittrick-Williams count includes (translation and rotation).
RIGID_MODES = 2


#: Named variants (what ``casadock modes --convention`` takes): boundary conditions plus, for
#: ``paper-printed``, the paper's printed J1. ``paper-printed`` is eqs. 5-6 as printed with eq.
#: 13's extra 1/EJ on the tug's inertia (J1 -> J1/EJ, numerically): the combination that gives
#: the paper's Table 2 (docs/modes.md), and the rows the report's Table 2 shows.
VARIANTS = CONVENTIONS + ("paper-printed",)


def variant(params: Scenario, name: str) -> tuple[Scenario, str]:
    """The (scenario, boundary convention) of a named variant (:data:`VARIANTS`)."""
    if name in CONVENTIONS:
        return params, name
    if name == "paper-printed":
        # Eq. 13 as printed divides J1 by an extra EJ: the paper's numbers used J1/EJ for J1.
        return params.with_values({"tug.inertia": params.tug.inertia / params.probe.bending_stiffness}), "paper"
    raise ParameterError(f"convention must be one of {', '.join(VARIANTS)}, not {name!r}")


def classic(params: Scenario) -> Scenario:
    """The paper's tip-mass problem: both tip bodies' centres at the probe's ends."""
    return params.with_values({"nozzle.throat_distance": 0.0, "tug.probe_offset": 0.0})


# ---------------------------------------------------------------------------------------------
# Checks of user input
# ---------------------------------------------------------------------------------------------

#: The most elastic modes asked for at once: the root finding's memory and time grow with the
#: count (1000 modes at one length: 2.2 s, 95 MB; `casadock modes --count 1000 --lengths 10`),
#: and a million ended in a MemoryError. The thousandth mode's wavelength, 2 cm on a 10 m
#: probe, is beyond the Euler-Bernoulli beam anyway.
MAX_COUNT = 1000


def _check(params: Scenario, length: float, count: int, convention: str) -> None:
    if convention not in CONVENTIONS:
        raise ParameterError(f"convention must be one of {', '.join(CONVENTIONS)}, not {convention!r}")
    if not (isinstance(length, (int, float)) and math.isfinite(length) and length > 0):
        raise ParameterError(f"probe length = {length!r} m is out of range: must be > 0 m")
    require("count", count, "1", 1, MAX_COUNT, integer=True, cli="--count")
    if convention == "paper" and (params.tug.probe_offset != 0 or params.nozzle.throat_distance != 0):
        raise ParameterError(
            "the paper convention (eqs. 5-6 as printed) has the tip bodies' centres at the probe's ends: "
            f"it needs tug.probe_offset = 0 m and nozzle.throat_distance = 0 m, not "
            f"{params.tug.probe_offset:g} m and {params.nozzle.throat_distance:g} m")


# ---------------------------------------------------------------------------------------------
# The frequency determinant and its roots
# ---------------------------------------------------------------------------------------------

def determinant(lam, p: np.ndarray, convention: str = "physical", branch: str | None = None) -> np.ndarray:
    """D(lambda) whose zeros on lambda > 0 are the elastic roots (rigid modes excluded).

    lambda <= LAMBDA_SWITCH: det R (deflated Krylov reduction); above: det of the exponential-
    basis boundary matrix with its rows normalised (a positive factor: signs are unchanged).
    The two branches differ by a smooth factor of either sign, so roots are bracketed on each
    side of the switch separately; ``branch`` ("krylov" or "exp") forces one of them. ``p`` is
    one parameter vector or one column per lambda.
    """
    lam = np.atleast_1d(np.asarray(lam, dtype=float))
    p = np.asarray(p, dtype=float)
    cols = p[:, None] if p.ndim == 1 else p
    out = np.empty_like(lam)
    low = lam <= LAMBDA_SWITCH if branch is None else np.full(lam.shape, branch == "krylov")
    for mask, kind in ((low, "krylov"), (~low, "exp")):
        if not mask.any():
            continue
        pc = cols if cols.shape[1] == 1 else cols[:, mask]
        if kind == "krylov":
            out[mask] = boundary.call(f"krylov_{convention}", lam[mask][None, :], pc)[2].ravel()
        else:
            B = boundary.call(f"exp_matrix_{convention}", lam[mask][None, :], pc)[0]
            B = B.reshape(4, -1, 4).transpose(1, 0, 2)  # (N, 4, 4)
            B = B / np.linalg.norm(B, axis=2, keepdims=True)
            out[mask] = np.linalg.det(B)
    return out


def clamped_count(lam: float) -> int:
    """J0: number of clamped-clamped beam roots (cos lambda cosh lambda = 1) below lambda."""
    i = math.floor(lam / math.pi)
    # sign(1 - cosh cos) = sign(1/cosh - cos), without overflow
    s = math.copysign(1.0, 1.0 / math.cosh(lam) - math.cos(lam)) if lam < 700 else -math.copysign(1.0, math.cos(lam))
    return int(i - (1 - (-1) ** i * s) / 2)


def wittrick_williams_count(lam: float, p: np.ndarray) -> int:
    """Number of elastic roots below lambda (physical convention; needs m, J > 0).

    J0 + s{K} - RIGID_MODES with K = F U^-1 - lambda^4 Mhat the dynamic stiffness of the probe
    with its tip bodies, s{K} its number of negative eigenvalues.
    """
    name = "end_matrices_krylov" if lam <= LAMBDA_SWITCH else "end_matrices_exp"
    U, F = (np.asarray(m) for m in boundary.function(name)(lam))
    Mhat = np.asarray(boundary.function("tip_mass_matrix")(p))
    K = np.linalg.solve(U.T, F.T).T - lam**4 * Mhat
    asym = np.abs(K - K.T).max() / max(np.abs(K).max(), 1e-300)
    if asym > 1e-6:
        raise RuntimeError(f"dynamic stiffness not symmetric at lambda = {lam:g} (relative {asym:.1e})")
    negative = int(np.sum(np.linalg.eigvalsh((K + K.T) / 2) < 0))
    return clamped_count(lam) + negative - RIGID_MODES


def _illinois(f: Callable, a, b, fa, fb, rtol: float = 1e-14, iters: int = 100) -> np.ndarray:
    """Refine all brackets [a, b] (fa fb < 0) at once: regula falsi with the Illinois rule.

    ``f(c, active)`` evaluates the function of each active bracket at c.
    """
    a, b, fa, fb = (np.array(v, dtype=float) for v in (a, b, fa, fb))
    side = np.zeros(a.shape, dtype=int)
    for _ in range(iters):
        active = np.abs(b - a) > rtol * np.maximum(np.abs(b), 1.0)
        if not active.any():
            break
        c = (a * fb - b * fa) / (fb - fa)
        bad = ~np.isfinite(c) | (c <= np.minimum(a, b)) | (c >= np.maximum(a, b))
        c = np.where(bad, 0.5 * (a + b), c)
        fc = np.zeros_like(c)
        fc[active] = f(c[active], active)
        left = active & (np.sign(fc) == np.sign(fa))  # root in [c, b]
        right = active & ~left
        a, fa = np.where(left, c, a), np.where(left, fc, fa)
        fb = np.where(left & (side == 1), fb / 2, fb)
        b, fb = np.where(right, c, b), np.where(right, fc, fb)
        fa = np.where(right & (side == -1), fa / 2, fa)
        side = np.where(left, 1, np.where(right, -1, side))
        exact = active & (fc == 0)
        a, b = np.where(exact, c, a), np.where(exact, c, b)
    return 0.5 * (a + b)


def _split_dips(f: Callable, grid: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Re-sample around interior minima of |f| without a sign change (a hidden pair of roots)."""
    for _depth in range(3):
        mag = np.abs(values)
        s = np.sign(values)
        dip = np.nonzero((s[:-2] == s[1:-1]) & (s[1:-1] == s[2:])
                         & (mag[1:-1] < mag[:-2]) & (mag[1:-1] < mag[2:]))[0] + 1
        if dip.size == 0:
            break
        extra = np.concatenate([np.linspace(grid[k - 1], grid[k + 1], 34)[1:-1] for k in dip])
        grid = np.concatenate([grid, extra])
        values = np.concatenate([values, f(extra)])
        order = np.argsort(grid, kind="stable")
        grid, values = grid[order], values[order]
    return grid, values


def grid_roots(P: np.ndarray, convention: str, lam_max: float, step: float, ramp: bool = True) -> list[np.ndarray]:
    """All roots in (0, lam_max] for each column of P (one parameter vector per probe length)."""
    K = P.shape[1]
    found: list[list[float]] = [[] for _ in range(K)]
    segments = [("krylov", 0.0, min(LAMBDA_SWITCH, lam_max))]
    if lam_max > LAMBDA_SWITCH:
        segments.append(("exp", LAMBDA_SWITCH, lam_max))
    for branch, lo, hi in segments:
        n = max(2, int(math.ceil((hi - lo) / step)) + 1)
        grid = np.linspace(lo, hi, n)
        if lo == 0.0 and ramp:
            # Heavy tip bodies put roots at lambda ~ (m/(mu l))^(-1/4) -> 0: below the first
            # step the grid is geometric (ratio 1 + step, down to 1e-6 step).
            ramp = grid[1] * (1.0 + step) ** -np.arange(1, int(math.log(1e6) / math.log1p(step)) + 1)
            grid = np.concatenate([[0.0], ramp[::-1], grid[1:]])
            n = grid.size
        values = determinant(np.tile(grid, K), np.repeat(P, n, axis=1), convention, branch).reshape(K, n)
        brackets = []  # (column, a, b, fa, fb)
        for k in range(K):
            g, v = _split_dips(lambda lam, k=k: determinant(lam, P[:, k], convention, branch), grid, values[k])
            found[k] += list(g[v == 0])
            ch = np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]
            brackets += [(k, g[i], g[i + 1], v[i], v[i + 1]) for i in ch]
        if brackets:
            col, a, b, fa, fb = (np.array(z) for z in zip(*brackets))
            col = col.astype(int)
            roots = _illinois(lambda c, act: determinant(c, P[:, col[act]], convention, branch), a, b, fa, fb)
            for k, r in zip(col, roots):
                found[k].append(float(r))
    out = []
    for roots in found:
        r = np.array(sorted(set(roots)))
        r = r[r > 0]
        if r.size:  # a root exactly at the switch is found on both sides
            r = r[np.concatenate([[True], np.diff(r) > 1e-12 * np.maximum(r[1:], 1.0)])]
        out.append(r)
    return out


@dataclass(frozen=True)
class Spectrum:
    """The first ``count`` elastic roots of the boundary problem at one probe length.

    ``lam`` [1] and ``omega`` [rad/s] = lam^2 sqrt(EJ/(mu l^4)); ``check`` says how the number
    of roots was verified; ``bound`` the lambda below which all roots were found.
    """

    convention: str
    length: float
    lam: np.ndarray
    omega: np.ndarray
    check: str
    bound: float


def spectra(params: Scenario, lengths, count: int, convention: str = "physical",
            step: float = math.pi / 24) -> list[Spectrum]:
    """First ``count`` elastic roots at each probe length [m], never missing or duplicating one.

    All lengths are bracketed together (one vectorised evaluation per stage); see the module
    docstring for the verification.
    """
    if params.probe.profile is not None:
        raise ParameterError("probe.profile: this determinant is the uniform probe's; a profiled probe's "
                             "frequencies are casadock.analyse.profile_modes.natural_frequencies")
    for L in np.atleast_1d(np.asarray(lengths, dtype=object)):
        require("length", L, "m", 0, None, low_open=True)
    lengths = [float(L) for L in np.atleast_1d(lengths)]
    for L in lengths:
        _check(params, L, count, convention)
    P = np.stack([parameter_vector(params, L) for L in lengths], axis=1)
    return spectra_for_vectors(P, count, convention, step)


def spectra_for_vectors(P: np.ndarray, count: int, convention: str = "physical",
                        step: float = math.pi / 24) -> list[Spectrum]:
    """:func:`spectra` for raw parameter vectors (columns of P, order of :func:`parameter_names`).

    For limits a Scenario does not allow (zero tip masses, say); no range checks.
    """
    P = np.asarray(P, dtype=float)
    if P.ndim == 1:
        P = P[:, None]
    lengths = list(P[parameter_names().index("probe.length")])
    scales = boundary.call("scales", P)[1].ravel()
    lam_max = (count + 1) * math.pi + 1.0
    if convention == "physical":
        while min(wittrick_williams_count(lam_max, P[:, k]) for k in range(len(lengths))) < count:
            lam_max += math.pi
    pending = list(range(len(lengths)))
    result: dict[int, Spectrum] = {}
    checks = {}
    for _attempt in range(8):
        # The geometric ramp below the first step costs ~100 evaluations: skip it when the
        # count says no root lies there (physical); always use it otherwise.
        ramp = convention != "physical" or any(wittrick_williams_count(step, P[:, k]) > 0 for k in pending)
        roots = grid_roots(P[:, pending], convention, lam_max, step, ramp)
        if convention == "paper" and min(r.size for r in roots) < count:
            lam_max += math.pi * (count - min(r.size for r in roots))
            continue
        if convention == "paper":
            again = grid_roots(P[:, pending], convention, lam_max, step / 2, ramp)
        still = []
        for j, k in enumerate(pending):
            r = roots[j]
            if convention == "physical":
                expected = wittrick_williams_count(lam_max, P[:, k])
                checks[k] = f"Wittrick-Williams count {expected} below lambda = {lam_max:.4g}"
                ok = r.size == expected
            else:
                checks[k] = f"same {r.size} roots below lambda = {lam_max:.4g} at half the step"
                ok = again[j].size == r.size and np.allclose(again[j], r, rtol=1e-10, atol=1e-12)
            if ok:
                lam = r[:count]
                result[k] = Spectrum(convention, lengths[k], lam, lam**2 * scales[k], checks[k], lam_max)
            else:
                still.append(k)
        pending = still
        if not pending:
            return [result[k] for k in range(len(lengths))]
        step /= 2
    raise NumericalError(f"the boundary problem's root finding ({convention}) did not verify for l = "
                         f"{', '.join(f'{lengths[k]:g}' for k in pending)} m: {checks.get(pending[0])}, after 5 "
                         "halvings of the step; likely cause: an extreme parameter (mass, stiffness or length "
                         "orders of magnitude from the presets) that under- or overflows the frequency equation; "
                         "try values nearer the presets (casadock params)")


def spectrum(params: Scenario, length: float, count: int, convention: str = "physical",
             step: float = math.pi / 24) -> Spectrum:
    """First ``count`` elastic roots at one probe length (see :func:`spectra`)."""
    return spectra(params, [length], count, convention, step)[0]


def natural_frequencies(params: Scenario, length: float, count: int, convention: str = "physical") -> np.ndarray:
    """The first ``count`` elastic circular frequencies [rad/s] of the probe with its tip bodies.

    Rigid-body modes (omega = 0) are excluded exactly (see the module docstring); ``params``
    supplies m1, J1, m2, J2, EJ, mu and the tip-centre offsets, ``length`` [m] the probe length.
    """
    return spectrum(params, length, count, convention).omega


# ---------------------------------------------------------------------------------------------
# Mode shapes
# ---------------------------------------------------------------------------------------------

#: Gauss-Legendre points and weights on [0, 1] (96 points: the inner products along the probe)
GAUSS_POINTS, GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(96)
GAUSS_POINTS, GAUSS_WEIGHTS = (GAUSS_POINTS + 1) / 2, GAUSS_WEIGHTS / 2


@dataclass(frozen=True)
class Modes:
    """Elastic modes at one probe length, mass-orthonormal including the tip bodies.

    ``coefficients[i]`` are the coefficients of mode i in ``basis[i]`` ("krylov" or "exp");
    :meth:`shape` evaluates Phi_i(xi) [kg^-1/2] and its xi-derivatives.
    """

    spectrum: Spectrum
    params: Scenario
    basis: tuple[str, ...]
    coefficients: np.ndarray  # (count, 4)
    tip_matrix: np.ndarray  # Mhat of the convention

    @property
    def omega(self) -> np.ndarray:
        return self.spectrum.omega

    @property
    def length(self) -> float:
        return self.spectrum.length

    def shape(self, xi, derivative: int = 0) -> np.ndarray:
        """d^k Phi_i / d xi^k at the points ``xi`` [m] (k = 0, 1, 2): array (count, len(xi))."""
        x = np.atleast_1d(np.asarray(xi, dtype=float)) / self.length
        out = np.empty((len(self.basis), x.size))
        for i, (basis, lam, c) in enumerate(zip(self.basis, self.spectrum.lam, self.coefficients)):
            vals = boundary.call(f"basis_{basis}", np.full((1, x.size), lam), x[None, :])[0]  # (3, 4N)
            vals = vals.reshape(3, x.size, 4)[derivative]
            out[i] = vals @ c
        return out / self.length**derivative

    def end_values(self) -> np.ndarray:
        """(count, 4): Phi(0), Phi'(0) [1/m], Phi(l), Phi'(l) in kg^-1/2 units."""
        v = self.shape([0.0, self.length])
        d = self.shape([0.0, self.length], 1)
        return np.stack([v[:, 0], d[:, 0], v[:, 1], d[:, 1]], axis=1)


def _tip_matrix(p: np.ndarray, convention: str) -> np.ndarray:
    name = "tip_mass_matrix" if convention == "physical" else "tip_mass_matrix_paper"
    return np.asarray(boundary.function(name)(p))


def _null_vector(B: np.ndarray) -> np.ndarray:
    B = B / np.linalg.norm(B, axis=1, keepdims=True)
    return np.linalg.svd(B)[2][-1]


def inner_product(params: Scenario, length: float, convention: str, f_vals, f_ends, g_vals, g_ends) -> np.ndarray:
    """<f, g> = mu l [int_0^1 f g dx + u_f^T Mhat u_g] [kg units], f, g sampled at the Gauss
    points (rows) with end values u = (f(0), l f'(0), f(l), l f'(l))."""
    p = parameter_vector(params, length)
    mu = params.probe.mass_per_length
    Mhat = _tip_matrix(p, convention)
    return mu * length * ((f_vals * GAUSS_WEIGHTS) @ g_vals.T + f_ends @ Mhat @ g_ends.T)


def mode_shapes(params: Scenario, length: float, count: int, convention: str = "physical") -> Modes:
    """The first ``count`` elastic modes, mass-orthonormal including the tip bodies."""
    sp_ = spectrum(params, length, count, convention)
    p = parameter_vector(params, length)
    bases, coeffs = [], []
    for lam in sp_.lam:
        if lam <= LAMBDA_SWITCH:
            E, R, _ = (np.asarray(m) for m in boundary.function(f"krylov_{convention}")(lam, p))
            a12 = _null_vector(R)
            c = np.concatenate([a12, lam**4 * E @ a12])
            bases.append("krylov")
        else:
            c = _null_vector(np.asarray(boundary.function(f"exp_matrix_{convention}")(lam, p)))
            bases.append("exp")
        coeffs.append(c)
    modes = Modes(sp_, params, tuple(bases), np.array(coeffs), _tip_matrix(p, convention))
    # Normalise: <Phi_i, Phi_i> = 1, largest |Phi| positive.
    xs = np.linspace(0.0, length, 201)
    vals = modes.shape(GAUSS_POINTS * length)
    ends = modes.end_values() * np.array([1, length, 1, length])
    mass = np.einsum("ij,ij->i", vals * GAUSS_WEIGHTS, vals) + np.einsum("ij,jk,ik->i", ends, modes.tip_matrix, ends)
    mass *= params.probe.mass_per_length * length
    if np.any(mass <= 0):
        raise RuntimeError(f"non-positive modal mass {mass} ({convention} convention)")
    along = modes.shape(xs)
    sign = np.sign(along[np.arange(count), np.argmax(np.abs(along), axis=1)])
    return replace(modes, coefficients=modes.coefficients * (sign / np.sqrt(mass))[:, None])


# ---------------------------------------------------------------------------------------------
# Modal response (eqs. 25-27)
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class InitialBow:
    """Documented initial condition of Figs. 10-12: the probe bent into a half sine.

    eta(xi, 0) = amplitude sin(pi xi / l) less its rigid-body part (projected out with the
    mass inner product, so the system's momentum and angular momentum are zero and the motion
    is pure vibration), eta_t(xi, 0) = 0; ``amplitude`` [m].
    """

    amplitude: float = 0.1


@dataclass(frozen=True)
class ModalResponse:
    """eta(xi, t) = sum_i Phi_i(xi) (a_i cos omega_i t + b_i sin omega_i t)   (eq. 25).

    ``a``, ``b`` [kg^1/2 m]; ``residual`` is the relative M-norm of the part of the initial
    displacement the retained modes do not represent (a truncation measure).
    """

    modes: Modes
    a: np.ndarray
    b: np.ndarray
    residual: float

    def deflection(self, xi, t, derivative_t: int = 0) -> np.ndarray:
        """d^k eta / dt^k (k = 0, 1, 2) at points xi [m] and times t [s]: array (len(t), len(xi)) [m, m/s, m/s^2]."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        w = self.modes.omega
        phase = np.outer(t, w)
        cos, sin = np.cos(phase), np.sin(phase)
        if derivative_t == 0:
            q = cos * self.a + sin * self.b
        elif derivative_t == 1:
            q = w * (-sin * self.a + cos * self.b)
        elif derivative_t == 2:
            q = -w**2 * (cos * self.a + sin * self.b)
        else:
            raise ValueError("derivative_t must be 0, 1 or 2")
        return q @ self.modes.shape(xi)


def _rigid_basis(params: Scenario, length: float, convention: str):
    """Values at the Gauss points and end values of the rigid modes 1 and xi/l."""
    x = GAUSS_POINTS
    vals = np.stack([np.ones_like(x), x])
    ends = np.array([[1.0, 0.0, 1.0, 0.0], [0.0, 1.0, 1.0, 1.0]])  # (f(0), f_x(0), f(1), f_x(1))
    return vals, ends


def modal_response(modes: Modes, displacement: Callable, velocity: Callable | None = None,
                   remove_rigid: bool = True) -> ModalResponse:
    """Coefficients of eq. 25 from initial conditions by the orthogonality relation (eqs. 26-27).

    ``displacement(xi)``, ``velocity(xi)`` [m, m/s] give eta and eta_t along the probe (numpy
    callables); the tip bodies move with the probe's ends. a_i = <eta0, Phi_i>,
    b_i = <eta_t0, Phi_i> / omega_i. With ``remove_rigid`` the rigid-body part of the initial
    conditions is projected out first (it would translate and rotate the whole, not vibrate).
    """
    params, L, conv = modes.params, modes.length, modes.spectrum.convention
    xg = GAUSS_POINTS * L

    def sampled(func):
        vals = np.asarray(func(xg), dtype=float)
        # end slopes (the tip bodies' rotations) by second-order one-sided differences
        h = 1e-4 * L
        f0 = np.asarray(func(np.array([0.0, h, 2 * h])), dtype=float)
        f1 = np.asarray(func(np.array([L, L - h, L - 2 * h])), dtype=float)
        ends = np.array([f0[0], L * (-3 * f0[0] + 4 * f0[1] - f0[2]) / (2 * h),
                         f1[0], L * (3 * f1[0] - 4 * f1[1] + f1[2]) / (2 * h)])
        return vals[None, :], ends[None, :]

    phi_vals = modes.shape(xg)
    phi_ends = modes.end_values() * np.array([1, L, 1, L])
    ip = lambda fv, fe, gv, ge: inner_product(params, L, conv, fv, fe, gv, ge)  # noqa: E731

    def project(func):
        if func is None:
            return np.zeros(len(modes.omega)), 0.0
        fv, fe = sampled(func)
        if remove_rigid:
            rv, re = _rigid_basis(params, L, conv)
            G = ip(rv, re, rv, re)
            c = np.linalg.solve(G, ip(rv, re, fv, fe)[:, 0])
            fv, fe = fv - c @ rv, fe - c @ re
        coef = ip(phi_vals, phi_ends, fv, fe)[:, 0]
        norm2 = float(ip(fv, fe, fv, fe)[0, 0])
        rest = max(norm2 - float(coef @ coef), 0.0)
        return coef, math.sqrt(rest / norm2) if norm2 > 0 else 0.0

    a, residual = project(displacement)
    bv, _ = project(velocity)
    return ModalResponse(modes, a, bv / modes.omega, residual)


def bow(initial: InitialBow, length: float) -> Callable:
    return lambda xi: initial.amplitude * np.sin(np.pi * np.asarray(xi) / length)


def mid_probe_history(params: Scenario, length: float, t, count: int = 8, convention: str = "physical",
                      initial: InitialBow = InitialBow()) -> tuple[np.ndarray, np.ndarray]:
    """Deflection [m] and acceleration [m/s^2] of the probe's middle against t [s] (Figs. 10-11)."""
    modes = mode_shapes(params, length, count, convention)
    r = modal_response(modes, bow(initial, length))
    mid = [length / 2]
    return r.deflection(mid, t)[:, 0], r.deflection(mid, t, 2)[:, 0]


def mid_probe_peak_acceleration(params: Scenario, lengths, count: int = 8, convention: str = "physical",
                                initial: InitialBow = InitialBow(), periods: float = 3.0) -> np.ndarray:
    """Peak |d^2 eta/dt^2| at the probe's middle [m/s^2] over ``periods`` of the lowest mode,
    for each probe length [m] (Fig. 12)."""
    out = []
    for L in np.atleast_1d(lengths):
        modes = mode_shapes(params, float(L), count, convention)
        r = modal_response(modes, bow(initial, float(L)))
        w = modes.omega
        t = np.linspace(0.0, periods * 2 * np.pi / w[0], int(periods * 40 * w[-1] / w[0]) + 2)
        out.append(np.abs(r.deflection([L / 2], t, 2)[:, 0]).max())
    return np.array(out)


# ---------------------------------------------------------------------------------------------
# The frozen retraction problem
# ---------------------------------------------------------------------------------------------

def frozen_scenario(scenario: Scenario, length: float) -> Scenario:
    """The fixed-length problem at deployed length ``length`` as the modes API sees it: a
    probe of that length on a tug that carries the stowed part mu (L - l) at the root. The
    tug and stowed mass are one rigid body: mass m1 + m_s, its centre m_s a / (m1 + m_s) towards
    the root, inertia J1 + m1 m_s a^2 / (m1 + m_s), the root a m1 / (m1 + m_s) ahead of it. With
    a profile, m_s is the profile's mass beyond l from the tip (casadock.model.links.stowed_mass)."""
    m1, J1, a = scenario.tug.mass, scenario.tug.inertia, scenario.tug.probe_offset
    m_s = stowed_mass(scenario, length)
    total = m1 + m_s
    return scenario.with_values({"probe.length": float(length), "tug.mass": total,
                                 "tug.inertia": J1 + m1 * m_s * a**2 / total, "tug.probe_offset": a * m1 / total})



def frequencies_along(scenario: Scenario, shortest: float, longest: float, count: int = 2, samples: int = 11):
    """First ``count`` elastic frequencies [rad/s] of the frozen problem (stowed mass on the
    tug: :func:`frozen_scenario`) at ``samples`` deployed lengths from ``shortest`` to
    ``longest`` [m]: (lengths [m], omegas (samples, count))."""
    lengths = np.linspace(shortest, longest, samples)
    if scenario.probe.profile is not None:  # no determinant: the profiled continuum
        from .profile_modes import natural_frequencies as profiled

        return lengths, np.array([profiled(frozen_scenario(scenario, L), L, count) for L in lengths])
    return lengths, np.array([natural_frequencies(frozen_scenario(scenario, L), L, count) for L in lengths])
