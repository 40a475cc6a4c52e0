"""The one-link configurations derived by hand, independently of derivation/, against the
committed generated modules docking_n1 and retraction_n1.

Kinetic and elastic energy are written here in plain SymPy with explicit cos/sin and turned
into M q'' = F by Lagrange's equations (M = d2T/dqd2, F = -dV/dq - dR/dqd - (d2T/dqd dq) qd
+ dT/dq + Q). The nozzle contact is written by hand in world-frame vectors from the geometry of
derivation/chain.py's docstring: the tip in the debris frame, the wall's inward normal and tangent, the
relative velocity of the tip and the debris' material point under it, and the generalised
force by virtual work of the contact force on the tip and its reaction on the debris (no
derivative of the gap). Everything is evaluated with mpmath at 50 digits, so the references
are exact to double precision.

Then an energy balance of the generated equations, also independent of SymPy: with q'' from
CasADi's solve of the generated M and F, d(T + V_el + V_contact)/dt must equal the power of the
joint dampers, the contact damping and the wall friction, computed here by hand.
"""

from __future__ import annotations

import importlib

import casadi as ca
import mpmath
import numpy as np
import pytest
import sympy as sp

NAMES = ["tug.mass", "tug.inertia", "tug.probe_offset", "probe.length", "probe.bending_stiffness",
         "probe.mass_per_length", "probe.joint_damping", "debris.mass", "debris.inertia",
         "nozzle.exit_radius", "nozzle.throat_radius", "nozzle.exit_distance",
         "nozzle.throat_distance", "contact.stiffness", "contact.damping", "contact.friction",
         "contact.friction_velocity", "contact.tip_radius"]
SAMPLES = 30
RTOL, ATOL_REL = 1e-12, 1e-13
EPS = np.finfo(float).eps
mpmath.mp.dps = 50


# --------------------------------------------------------------------------- the hand model
def lagrange_by_hand(configuration: str):
    """(q, qd, p symbols, M, F_without_contact, T, V, R) of the one-link configuration."""
    x1, y1, th1, ph = sp.symbols("x1 y1 th1 ph", real=True)
    m1, J1, a, L, EJ, mu, D, m2, J2, d_t = sp.symbols("m1 J1 a L EJ mu D m2 J2 d_t", positive=True)
    q = [x1, y1, th1, ph]
    if configuration == "docking":
        x2, y2, th2 = sp.symbols("x2 y2 th2", real=True)
        q += [x2, y2, th2]
        l = L  # deployed = whole probe
    else:  # the deployed length is a coordinate; the rest of the probe is stowed at the root
        l = sp.Symbol("l", positive=True)
        q += [l]
    qd = [sp.Symbol(f"{s.name}_d", real=True) for s in q]
    t = sp.Symbol("t")
    path = {s: sp.Function(s.name)(t) for s in q}

    def vel(expr):
        """Time derivative of an expression of q along the path, in terms of q, qd."""
        d = sp.diff(expr.subs(path), t)
        d = d.subs({sp.Derivative(path[s], t): v for s, v in zip(q, qd)})
        return d.subs({path[s]: s for s in q})

    root = (x1 + a * sp.cos(th1), y1 + a * sp.sin(th1))
    centre = (root[0] + l / 2 * sp.cos(ph), root[1] + l / 2 * sp.sin(ph))
    tip = (root[0] + l * sp.cos(ph), root[1] + l * sp.sin(ph))
    if configuration == "docking":
        debris, debris_angle = (x2, y2), th2
    else:  # welded: centre d_throat beyond the tip along the link, axis pointing back at the tip
        debris, debris_angle = (tip[0] + d_t * sp.cos(ph), tip[1] + d_t * sp.sin(ph)), ph + sp.pi
    bodies = [(m1, J1, (x1, y1), th1), (mu * l, mu * l**3 / 12, centre, ph), (m2, J2, debris, debris_angle)]
    if configuration != "docking":
        bodies.append((mu * (L - l), 0, root, th1))
    T = 0
    for m, J, r, ang in bodies:
        T += m * (vel(r[0]) ** 2 + vel(r[1]) ** 2) / 2 + J * vel(ang) ** 2 / 2
    V = EJ / l * (ph - th1) ** 2 / 2
    R = D / l * (qd[3] - qd[2]) ** 2 / 2
    T = sp.expand(T)
    M = sp.Matrix([[sp.diff(T, a_, b_) for b_ in qd] for a_ in qd])
    F = sp.Matrix([
        -sp.diff(V, q[k]) - sp.diff(R, qd[k]) + sp.diff(T, q[k])
        - sum(sp.diff(T, qd[k], q[j]) * qd[j] for j in range(len(q)))
        for k in range(len(q))])
    # the hand model's parameter symbols in the order of the generated p
    p = {"tug.mass": m1, "tug.inertia": J1, "tug.probe_offset": a, "probe.length": L,
         "probe.bending_stiffness": EJ, "probe.mass_per_length": mu, "probe.joint_damping": D,
         "debris.mass": m2, "debris.inertia": J2, "nozzle.throat_distance": d_t}
    return q, qd, p, M, F, T, V


def _mp(v):
    return mpmath.mpf(float(v))


def _e(angle):
    return (mpmath.cos(angle), mpmath.sin(angle))


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def _perp(u):  # e_z x u
    return (-u[1], u[0])


def _lin(*terms):
    """sum of k * vector."""
    return (sum(k * v[0] for k, v in terms), sum(k * v[1] for k, v in terms))


def chain_tip(q, qd, p, links):
    """Tip position, velocity and its Jacobian (a list of 2-vectors, one per coordinate) for
    the docking chain with `links` equal links (absolute angles)."""
    h = p["probe.length"] / links
    a = p["tug.probe_offset"]
    phis = q[3:3 + links]
    pos = _lin((1, (q[0], q[1])), (a, _e(q[2])), *[(h, _e(ph)) for ph in phis])
    nq = len(q)
    jac = [(0, 0)] * nq
    jac[0], jac[1], jac[2] = (1, 0), (0, 1), _lin((a, _perp(_e(q[2]))))
    for i, ph in enumerate(phis):
        jac[3 + i] = _lin((h, _perp(_e(ph))))
    vel = _lin(*[(qdk, w) for qdk, w in zip(qd, jac)])
    return pos, vel, jac


def contact_by_hand(q, qd, p, links=1):
    """Nozzle contact of the docking chain from the docstring geometry, in world vectors.

    Returns s, zeta, s', zeta', and per wall (upper, lower): gap, gap rate, normal force,
    friction force, slip velocity, plus the generalised force Q and the contact energy.
    """
    tip, tip_v, tip_jac = chain_tip(q, qd, p, links)
    r2, th2 = (q[-3], q[-2]), q[-1]
    v2, om2 = (qd[-3], qd[-2]), qd[-1]
    ex, ey = _e(th2), _perp(_e(th2))
    rho = _lin((1, tip), (-1, r2))
    v_rel = _lin((1, tip_v), (-1, v2), (-om2, _perp(rho)))  # tip relative to the debris point under it
    s, zeta = _dot(ex, rho), _dot(ey, rho)
    s_d, zeta_d = _dot(ex, v_rel), _dot(ey, v_rel)
    d_t, d_e = p["nozzle.throat_distance"], p["nozzle.exit_distance"]
    R_t, R_e = p["nozzle.throat_radius"], p["nozzle.exit_radius"]
    slant = mpmath.sqrt((d_e - d_t) ** 2 + (R_e - R_t) ** 2)
    cos_a, sin_a = (d_e - d_t) / slant, (R_e - R_t) / slant
    radius = R_t + (s - d_t) * (R_e - R_t) / (d_e - d_t)
    inside = d_t <= s <= d_e
    # relative virtual displacement of the tip w.r.t. the debris material point, per coordinate
    nq = len(q)
    rel_jac = []
    for k in range(nq):
        w = tip_jac[k]
        if k == nq - 3:
            w = _lin((1, w), (-1, (1, 0)))
        elif k == nq - 2:
            w = _lin((1, w), (-1, (0, 1)))
        elif k == nq - 1:
            w = _lin((1, w), (-1, _perp(rho)))
        rel_jac.append(w)
    walls = []
    Q = [mpmath.mpf(0)] * nq
    energy = mpmath.mpf(0)
    for side in (1, -1):
        g = (radius - side * zeta) * cos_a - p["contact.tip_radius"]
        normal = _lin((sin_a, ex), (-side * cos_a, ey))  # unit, into the nozzle's free space
        tangent = _lin((cos_a, ex), (side * sin_a, ey))  # along the generatrix, s increasing
        g_d = _dot(normal, v_rel)
        v_t = _dot(tangent, v_rel)
        N = max(mpmath.mpf(0), -p["contact.stiffness"] * g - p["contact.damping"] * g_d) if (g < 0 and inside) else mpmath.mpf(0)
        fric = -p["contact.friction"] * N * mpmath.tanh(v_t / p["contact.friction_velocity"])
        force = _lin((N, normal), (fric, tangent))  # on the tip; its reaction acts on the debris
        for k in range(nq):
            Q[k] += _dot(force, rel_jac[k])
        if g < 0 and inside:
            energy += p["contact.stiffness"] * g**2 / 2
        walls.append(dict(g=g, g_d=g_d, N=N, fric=fric, v_t=v_t))
    return dict(s=s, zeta=zeta, s_d=s_d, zeta_d=zeta_d, walls=walls, Q=Q, energy=energy)


# --------------------------------------------------------------------------- random draws
def _loguniform(rng, lo, hi):
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def random_parameters(rng, k):
    R_t, d_t = rng.uniform(0.05, 0.5), rng.uniform(0.0, 1.5)
    vals = [_loguniform(rng, 50, 500), _loguniform(rng, 20, 300), rng.uniform(0.0, 1.0),
            rng.uniform(2.0, 12.0), _loguniform(rng, 1e3, 5e4), rng.uniform(0.3, 3.0),
            0.0 if k % 3 == 0 else _loguniform(rng, 1.0, 1e3), _loguniform(rng, 500, 3000),
            _loguniform(rng, 1e3, 5e3), R_t + rng.uniform(0.2, 1.5), R_t, d_t + rng.uniform(0.5, 2.5), d_t,
            _loguniform(rng, 1e4, 1e8), 0.0 if k % 2 == 0 else _loguniform(rng, 1e2, 1e6),
            0.0 if k % 4 == 0 else rng.uniform(0.05, 0.8), _loguniform(rng, 1e-3, 0.1),
            0.0 if k % 5 == 0 else rng.uniform(0.0, 0.05)]
    return dict(zip(NAMES, vals))


def random_state(rng, configuration, p, k, links=1):
    """Random (q, qd); for docking the debris is placed to put the tip in contact with the
    upper / lower wall (k % 5 = 0, 1), beyond the throat or exit plane with a negative gap (2),
    free inside the nozzle (3) or anywhere (4)."""
    q = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-np.pi, np.pi)]
    base = rng.uniform(-np.pi, np.pi)
    q += list(base + rng.uniform(-0.4, 0.4, links))
    nq = 3 + links + (3 if configuration == "docking" else 1)
    qd = rng.uniform(-1, 1, nq)
    if configuration != "docking":  # deployed length between a tenth and all of the probe
        return np.array(q + [rng.uniform(0.1, 1.0) * p["probe.length"]]), qd
    h = p["probe.length"] / links
    tip = np.array(q[0:2]) + p["tug.probe_offset"] * np.array([np.cos(q[2]), np.sin(q[2])])
    tip = tip + sum(h * np.array([np.cos(ph), np.sin(ph)]) for ph in q[3:])
    d_t, d_e = p["nozzle.throat_distance"], p["nozzle.exit_distance"]
    R_t, R_e = p["nozzle.throat_radius"], p["nozzle.exit_radius"]
    cos_a = (d_e - d_t) / np.hypot(d_e - d_t, R_e - R_t)
    mode = k % 5
    side = 1 if mode in (0, 3) or (mode == 2 and k % 2) else -1
    if mode == 2:
        s = rng.uniform(d_t - 0.4, d_t - 1e-3) if (k // 5) % 2 else rng.uniform(d_e + 1e-3, d_e + 0.4)
    else:
        s = rng.uniform(d_t, d_e)
    g = rng.uniform(0.005, 0.05) if mode == 3 else -_loguniform(rng, 1e-6, 1e-2)
    radius = R_t + (s - d_t) * (R_e - R_t) / (d_e - d_t)
    zeta = side * (radius - (g + p["contact.tip_radius"]) / cos_a)
    th2 = rng.uniform(-np.pi, np.pi)
    if mode == 4:
        centre = tip + rng.uniform(-3, 3, 2)
    else:
        centre = tip - s * np.array([np.cos(th2), np.sin(th2)]) - zeta * np.array([-np.sin(th2), np.cos(th2)])
    return np.array(q + list(centre) + [th2]), qd


def draws(configuration, seed, links=1):
    rng = np.random.default_rng(seed)
    out = []
    for k in range(SAMPLES):
        p = random_parameters(rng, k)
        q, qd = random_state(rng, configuration, p, k, links)
        out.append((q, qd, p))
    return out


def _close(got, ref, atol=0.0):
    got, ref = np.asarray(got, float), np.asarray(ref, float)
    tol = RTOL * np.abs(ref) + ATOL_REL * np.max(np.abs(ref)) + atol
    return got.shape == ref.shape and bool(np.all(np.abs(got - ref) <= tol))


def _noise(q, qd, p):
    """Forward-error bound of any double evaluation of the gap (a difference of O(L) lengths),
    times the contact stiffness: see tests/test_generated_vs_sympy.py."""
    L = (1 + np.abs(q[0:2]).sum() + np.abs(q[-3:-1]).sum() + p["probe.length"]
         + p["tug.probe_offset"] + p["nozzle.exit_distance"] + p["nozzle.exit_radius"])
    V = (1 + np.abs(qd).sum()) * L
    force = 16 * EPS * (p["contact.stiffness"] * L + p["contact.damping"] * V)
    return dict(gap=16 * EPS * L, rate=16 * EPS * V, N=force, F=force * (1 + p["contact.friction"]) * L)


# --------------------------------------------------------------------------- tests
@pytest.fixture(scope="module", params=["docking", "retraction"])
def hand(request):
    configuration = request.param
    q, qd, p, M, F, T, V = lagrange_by_hand(configuration)
    syms = [q, qd, list(p.values())]
    fM = sp.lambdify(syms, M, modules="mpmath")
    fF = sp.lambdify(syms, F, modules="mpmath")
    fT = sp.lambdify(syms, T, modules="mpmath")
    fV = sp.lambdify(syms, V, modules="mpmath")
    module = importlib.import_module(f"casadock.generated.{configuration}_n1")
    return configuration, p, fM, fF, fT, fV, module


def _args(p_syms, q, qd, p):
    return [[_mp(v) for v in q], [_mp(v) for v in qd], [_mp(p[name]) for name in p_syms]]


def _f64(x):
    if isinstance(x, mpmath.matrix):
        x = x.tolist()
    return np.array(x, dtype=object).astype(float)


def test_coordinates(hand):
    configuration, *_, module = hand
    want = ["x_tug", "y_tug", "theta_tug", "phi_1"] + (["x_debris", "y_debris", "theta_debris"]
                                                       if configuration == "docking" else ["length"])
    assert [c for c, _ in module.COORDINATES] == want
    assert [n for n, _ in module.PARAMETERS] == NAMES


def test_mass_matrix_and_forces_by_hand(hand):
    configuration, p_syms, fM, fF, fT, fV, module = hand
    Mg, Fg = module.mass_matrix(), module.forces()
    touching = 0
    for q, qd, p in draws(configuration, 11 if configuration == "docking" else 12):
        pv = np.array([p[n] for n in NAMES])
        args = _args(p_syms, q, qd, p)
        M_ref = _f64(fM(*args))
        F_ref = fF(*args)
        atol = 0.0
        if configuration == "docking":
            c = contact_by_hand([_mp(v) for v in q], [_mp(v) for v in qd], {k: _mp(v) for k, v in p.items()})
            F_ref = F_ref + mpmath.matrix(c["Q"])
            if any(w["N"] > 0 for w in c["walls"]):
                touching += 1
                atol = _noise(q, qd, p)["F"]
        F_ref = _f64(F_ref).ravel()
        M_got = np.array(Mg(q, pv).full())
        F_got = np.array(Fg(q, qd, pv).full()).ravel()
        assert _close(M_got, M_ref), f"M at q={q.tolist()} p={pv.tolist()}\n{M_got}\n{M_ref}"
        assert _close(F_got, F_ref, atol), f"F at q={q.tolist()} qd={qd.tolist()} p={pv.tolist()}\n{F_got}\n{F_ref}"
    assert touching >= (SAMPLES // 5 if configuration == "docking" else 0)


def test_other_outputs_by_hand(hand):
    """energy, momentum, mass properties, tip, joint moments, middle point, contact."""
    configuration, p_syms, fM, fF, fT, fV, module = hand
    # the functions of the state (nozzle_wall is one of s: tests/test_nozzle.py, test_generated_vs_sympy.py)
    fns = {name: getattr(module, name)() for name in module.FUNCTIONS if name != "nozzle_wall"}
    for q, qd, p in draws(configuration, 21 if configuration == "docking" else 22):
        pv = np.array([p[n] for n in NAMES])
        qm, qdm, pm = [_mp(v) for v in q], [_mp(v) for v in qd], {k: _mp(v) for k, v in p.items()}
        args = _args(p_syms, q, qd, p)
        out = {name: {k: np.array(v.full()).ravel() for k, v in f.call(
            {"q": q, "qd": qd, "p": pv} if "qd" in f.name_in() else {"q": q, "p": pv}).items()}
            for name, f in fns.items()}
        a, L, mu = pm["tug.probe_offset"], pm["probe.length"], pm["probe.mass_per_length"]
        m1, J1, m2, J2 = pm["tug.mass"], pm["tug.inertia"], pm["debris.mass"], pm["debris.inertia"]
        r1, th1, ph = (qm[0], qm[1]), qm[2], qm[3]
        v1, om1, omp = (qdm[0], qdm[1]), qdm[2], qdm[3]
        # deployed length and its rate: the probe, or the coordinate when retracting
        l, l_d = (L, 0) if configuration == "docking" else (qm[-1], qdm[-1])
        root = _lin((1, r1), (a, _e(th1)))
        root_v = _lin((1, v1), (a * om1, _perp(_e(th1))))
        mid = _lin((1, root), (l / 2, _e(ph)))
        mid_v = _lin((1, root_v), (l / 2 * omp, _perp(_e(ph))), (l_d / 2, _e(ph)))
        tip = _lin((1, root), (l, _e(ph)))
        tip_v = _lin((1, root_v), (l * omp, _perp(_e(ph))), (l_d, _e(ph)))
        if configuration == "docking":
            r2, v2, th2, om2 = (qm[4], qm[5]), (qdm[4], qdm[5]), qm[6], qdm[6]
        else:
            d_t = pm["nozzle.throat_distance"]
            r2, v2 = _lin((1, tip), (d_t, _e(ph))), _lin((1, tip_v), (d_t * omp, _perp(_e(ph))))
            th2, om2 = ph + mpmath.pi, omp
        bodies = [(m1, J1, r1, v1, om1), (mu * l, mu * l**3 / 12, mid, mid_v, omp), (m2, J2, r2, v2, om2)]
        if configuration != "docking":  # the stowed probe, a point mass at the root
            bodies.append((mu * (L - l), 0, root, root_v, om1))
        # energy
        T = sum(m * _dot(v, v) / 2 + J * om**2 / 2 for m, J, r, v, om in bodies)
        assert _close(out["energy"]["kinetic"], [T])
        assert _close(out["energy"]["kinetic"], [fT(*args)])  # and the Lagrangian's own T
        k_joint, c_joint = pm["probe.bending_stiffness"] / l, pm["probe.joint_damping"] / l
        assert _close(out["energy"]["elastic"], [k_joint * (ph - th1) ** 2 / 2])
        # momentum, mass properties
        P = _lin(*[(m, v) for m, J, r, v, om in bodies])
        H = sum(m * (r[0] * v[1] - r[1] * v[0]) + J * om for m, J, r, v, om in bodies)
        assert _close(out["momentum"]["linear"], P) and _close(out["momentum"]["angular"], [H])
        total = m1 + mu * L + m2  # the whole probe, deployed or stowed
        G = _lin(*[(m / total, r) for m, J, r, v, om in bodies])
        polar = sum(m * _dot(r, r) + J for m, J, r, v, om in bodies)
        assert _close(out["mass_properties"]["mass"], [total])
        assert _close(out["mass_properties"]["centre"], G)
        assert _close(out["mass_properties"]["polar_inertia"], [polar])
        # joint moment on link 1
        assert _close(out["joint_moments"]["moments"], [-(k_joint * (ph - th1) + c_joint * (omp - om1))])
        # middle of the probe
        assert _close(out["mid_point"]["position"], mid) and _close(out["mid_point"]["velocity"], mid_v)
        # tip in the debris frame: s, zeta and their rates relative to the debris
        rho = _lin((1, tip), (-1, r2))
        v_rel = _lin((1, tip_v), (-1, v2), (-om2, _perp(rho)))
        ex, ey = _e(th2), _perp(_e(th2))
        assert _close(out["tip"]["position"], [_dot(ex, rho), _dot(ey, rho)])
        if configuration == "retraction":
            # welded at the throat: s = d_throat, zeta = 0, no relative motion
            assert abs(out["tip"]["position"][0] - p["nozzle.throat_distance"]) <= 1e-13 * (1 + abs(q[:2]).sum() + p["probe.length"])
            # the tip and the debris both move with the deployed length: no relative motion
            assert np.all(np.abs(out["tip"]["velocity"]) <= 1e-13 * (1 + np.abs(qd).sum()) * (1 + p["probe.length"]))
            assert out["energy"]["contact"][0] == 0
            continue
        assert _close(out["tip"]["velocity"], [_dot(ex, v_rel), _dot(ey, v_rel)])
        c = contact_by_hand(qm, qdm, pm)
        nz = _noise(q, qd, p)
        touching = (p["nozzle.throat_distance"] <= float(c["s"]) <= p["nozzle.exit_distance"]
                    and any(w["g"] < 0 for w in c["walls"]))
        assert _close(out["contact"]["gap"], [w["g"] for w in c["walls"]], nz["gap"])
        assert _close(out["contact"]["gap_rate"], [w["g_d"] for w in c["walls"]], nz["rate"])
        assert _close(out["contact"]["normal_force"], [w["N"] for w in c["walls"]], nz["N"] if touching else 0)
        e_atol = float(pm["contact.stiffness"]) * max(abs(float(w["g"])) for w in c["walls"]) * nz["gap"]
        assert _close(out["energy"]["contact"], [c["energy"]], e_atol if touching else 0)


def _energy_rate_function(module):
    """d(T + V_el + V_c)/dt along the generated equations of motion (CasADi AD)."""
    nq = len(module.COORDINATES)
    q, qd, p = ca.SX.sym("q", nq), ca.SX.sym("qd", nq), ca.SX.sym("p", len(module.PARAMETERS))
    energy = module.energy()(q, qd, p)
    E = energy[0] + energy[1] + energy[2]
    qdd = ca.solve(module.mass_matrix()(q, p), module.forces()(q, qd, p))
    terms = ca.vertcat(ca.jacobian(E, q).T * qd, ca.jacobian(E, qd).T * qdd)
    return ca.Function("dEdt", [q, qd, p], [ca.sum1(terms), ca.sum1(ca.fabs(terms))])


@pytest.mark.parametrize("configuration,links", [("docking", 1), ("docking", 2), ("docking", 3),
                                                 ("retraction", 1), ("retraction", 2)])
def test_energy_balance(configuration, links):
    """dE/dt of the generated model = power of the non-conservative forces, written by hand:
    joint dampers -sum (D/h) (relative rate)^2; per wall in contact, the normal force's power
    minus the penalty spring's, (N - c_N (-g)) g', plus the friction's, F_t v_t."""
    module = importlib.import_module(f"casadock.generated.{configuration}_n{links}")
    rate = _energy_rate_function(module)
    contact_power_seen = 0
    for q, qd, p in draws(configuration, 31 + links, links):
        pv = np.array([p[n] for n in NAMES])
        dE, scale = (float(v) for v in rate(q, qd, pv))
        h = (p["probe.length"] if configuration == "docking" else q[-1]) / links
        rel = np.diff(np.concatenate([[qd[2]], qd[3:3 + links]]))
        P = -p["probe.joint_damping"] / h * float(np.sum(rel**2))
        if configuration == "docking":
            c = contact_by_hand([_mp(v) for v in q], [_mp(v) for v in qd], {k: _mp(v) for k, v in p.items()}, links)
            inside = p["nozzle.throat_distance"] <= float(c["s"]) <= p["nozzle.exit_distance"]
            for w in c["walls"]:
                if w["g"] < 0 and inside:
                    extra = float((w["N"] + p["contact.stiffness"] * w["g"]) * w["g_d"] + w["fric"] * w["v_t"])
                    P += extra
                    contact_power_seen += extra != 0
        assert abs(dE - P) <= 1e-9 * (scale + abs(P)), (q.tolist(), qd.tolist(), pv.tolist(), dE, P, scale)
    assert contact_power_seen >= (5 if configuration == "docking" else 0)
