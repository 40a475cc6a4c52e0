"""Benchmark: casadock against a plain SymPy + SciPy baseline, measured in the same run.

    python benchmarks/bench_docking.py           # full run (a few minutes)
    python benchmarks/bench_docking.py --quick   # long case window, n = 4, 8 only (< 1 min)

(a) Docking simulation, n = 10, the paper's long and short probes. casadock (the generated
    CasADi model, its default ``erk`` integrator) against the SAME SymPy equations
    (``derivation.chain.derive("docking", 10)``) turned into numpy by ``sympy.lambdify``
    (``cse=True``; M q'' = F solved by ``numpy.linalg.solve``) and integrated by
    ``scipy.integrate.solve_ivp(method="LSODA")``. Each side is timed at the loosest
    tolerance (rtol = atol, decades) whose states agree with a tight reference to 1e-6
    (max abs over all 32 states, on a 0.1 ms grid, outside contact: see ``accuracy``).
(b) Derivation and code generation for n = 4, 8, 16, 32: ``derive()`` (mass matrix and
    forces) and ``render()`` (derive + CSE + emission of the whole generated module) against
    ``sympy.physics.mechanics.KanesMethod`` forming the mass matrix and forcing of the same
    tug + n-link chain + debris (absolute angles, joint springs and dampers, no contact).
    Every measurement runs in a fresh interpreter (cold SymPy cache); KanesMethod is capped.

SciPy is a benchmark-only dependency (``pip install -e .[benchmark]``): imported here only.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
import time

import numpy as np

AGREEMENT = 1e-6  # required agreement with the reference (max abs over states)
REFERENCE_AGREEMENT = 1e-7  # two independent tight references must agree this well
OUTPUT_STEP = 1e-4  # s, comparison grid (both sides: dense output, not a step limit)
WINDOW = 0.3  # s
TOLERANCES = (1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13)
LINKS = 10
DERIVATION_LINKS_FULL = (4, 8, 16, 32)
DERIVATION_LINKS_QUICK = (4, 8)
KANE_TIMEOUT = 150.0  # s
BASELINE_FULL_RUN_CAP = 240.0  # s of wall time before the baseline's full run is stopped


# --------------------------------------------------------------------------- workers (b)

def _worker(kind: str, n: int) -> dict:
    """One derivation measurement in this (fresh) interpreter; returns seconds."""
    import sympy  # noqa: F401  (import cost excluded from every timing)

    if kind in ("docking", "retraction"):
        from casadock.derivation import chain, chain_module

        original, box = chain.derive, {}

        def timed(*args):
            t = time.perf_counter()
            out = original(*args)
            box["derive"] = time.perf_counter() - t
            return out

        chain.derive = timed  # render() calls chain.derive: time it inside render
        t = time.perf_counter()
        text = chain_module.render(kind, n)
        total = time.perf_counter() - t
        return {"derive": box["derive"], "emit": total - box["derive"], "total": total,
                "chars": len(text)}
    if kind == "kane":
        t = time.perf_counter()
        kane_model(n)
        return {"total": time.perf_counter() - t}
    if kind == "check":
        return kane_check(n)
    raise ValueError(kind)


def kane_model(n: int):
    """KanesMethod on tug + n-link chain (absolute angles) + debris: springs EJ/h and dampers
    D/h at the n joints (root joint tug-link 1), no contact. Returns (q, u, M, forcing)."""
    import sympy as sp
    from sympy.physics import mechanics as me

    q = me.dynamicsymbols("x_tug y_tug theta_tug " + " ".join(f"phi_{i}" for i in range(1, n + 1))
                          + " x_debris y_debris theta_debris")
    u = me.dynamicsymbols(" ".join(f"u{i}" for i in range(len(q))))
    m1, J1, a, l, EJ, mu, D, m2, J2 = sp.symbols(
        "m_tug J_tug a_root l_probe EJ mu D_bend m_debris J_debris", real=True)
    h = l / n
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    A = N.orientnew("A", "Axis", [q[2], N.z])
    A.set_ang_vel(N, u[2] * N.z)
    C1 = O.locatenew("C1", q[0] * N.x + q[1] * N.y)
    C1.set_vel(N, u[0] * N.x + u[1] * N.y)
    bodies = [me.RigidBody("tug", C1, A, m1, (me.inertia(A, 0, 0, J1), C1))]
    P = C1.locatenew("P0", a * A.x)
    P.v2pt_theory(C1, N, A)
    frames = [A]
    for i in range(n):
        L = N.orientnew(f"L{i + 1}", "Axis", [q[3 + i], N.z])
        L.set_ang_vel(N, u[3 + i] * N.z)
        G = P.locatenew(f"G{i + 1}", h / 2 * L.x)
        G.v2pt_theory(P, N, L)
        bodies.append(me.RigidBody(f"link_{i + 1}", G, L, mu * h, (me.inertia(L, 0, 0, mu * h**3 / 12), G)))
        tip = P.locatenew(f"P{i + 1}", h * L.x)
        tip.v2pt_theory(P, N, L)
        P = tip
        frames.append(L)
    angles, rates = [q[2], *q[3:3 + n]], [u[2], *u[3:3 + n]]
    loads = []
    for j in range(1, n + 1):
        moment = -(EJ / h) * (angles[j] - angles[j - 1]) - (D / h) * (rates[j] - rates[j - 1])
        loads += [(frames[j], moment * N.z), (frames[j - 1], -moment * N.z)]
    B = N.orientnew("B", "Axis", [q[-1], N.z])
    B.set_ang_vel(N, u[-1] * N.z)
    C2 = O.locatenew("C2", q[-3] * N.x + q[-2] * N.y)
    C2.set_vel(N, u[-3] * N.x + u[-2] * N.y)
    bodies.append(me.RigidBody("debris", C2, B, m2, (me.inertia(B, 0, 0, J2), C2)))
    km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)])
    km.kanes_equations(bodies, loads)
    return q, u, km.mass_matrix, km.forcing


def kane_check(n: int) -> dict:
    """Same equations? M and F of KanesMethod and of derive() at a random state, contact-free
    (tip far outside the nozzle), with joint damping on."""
    import sympy as sp

    from casadock.derivation.chain import derive
    from casadock.derivation.symbols import PARAMETERS

    q, u, Mk, Fk = kane_model(n)
    ours = derive("docking", n)
    rng = np.random.default_rng(1)
    qv = rng.normal(0, 0.3, len(q))
    qv[0] = -100.0  # tug far away: the tip is outside the nozzle, no contact force
    uv = rng.normal(0, 1.0, len(q))
    vocab = {"tug.mass": 150, "tug.inertia": 100, "tug.probe_offset": 0.3, "probe.length": 10,
             "probe.bending_stiffness": 1900, "probe.mass_per_length": 1.0, "probe.joint_damping": 7.0,
             "debris.mass": 1500, "debris.inertia": 3000, "nozzle.exit_radius": 1.25,
             "nozzle.throat_radius": 0.2, "nozzle.exit_distance": 2.5, "nozzle.throat_distance": 1.0,
             "contact.stiffness": 1e8, "contact.damping": 0, "contact.friction": 0,
             "contact.friction_velocity": 0.01, "contact.tip_radius": 0}
    values = {par.symbol: float(vocab[par.name]) for par in PARAMETERS}
    values.update({qi.name: v for qi, v in zip(ours.q, qv)})
    values.update({qi.name: v for qi, v in zip(ours.qd, uv)})

    def num(expr, extra=None):  # substitute by symbol name: independent of assumptions
        expr = expr.xreplace(extra or {})  # Kane's q(t), u(t) first
        sub = {s: values[s.name] for s in expr.free_symbols if isinstance(s, sp.Symbol)}
        return np.array(expr.xreplace(sub).evalf(), dtype=float)

    kane_qu = {**{qi: v for qi, v in zip(q, qv)}, **{ui: v for ui, v in zip(u, uv)}}
    Mk_v, Fk_v = num(Mk, kane_qu), num(Fk, kane_qu).ravel()
    Mo_v, Fo_v = num(ours.mass_matrix), num(ours.forces).ravel()
    return {"M_rel": float(np.abs(Mk_v - Mo_v).max() / np.abs(Mo_v).max()),
            "F_rel": float(np.abs(Fk_v - Fo_v).max() / np.abs(Fo_v).max())}


def run_worker(kind: str, n: int, timeout: float | None = None) -> dict | None:
    """Run ``_worker`` in a fresh interpreter; None on timeout."""
    cmd = [sys.executable, __file__, "--worker", kind, str(n)]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=True)
    except subprocess.TimeoutExpired:
        return None
    except subprocess.CalledProcessError as exc:
        raise RuntimeError(f"worker {kind} n={n} failed:\n{exc.stderr}") from None
    return json.loads(out.stdout.strip().splitlines()[-1])


# --------------------------------------------------------------------------- helpers

def slope(ns, ts) -> float:
    """Least-squares slope of log t against log n."""
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t is not None and t > 0]
    if len(pts) < 2:
        return float("nan")
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def table(headers, rows, title=None):
    cells = [[str(h) for h in headers]] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    if title:
        print(f"\n{title}")
    line = "  ".join("-" * w for w in widths)
    print("  ".join(h.rjust(w) for h, w in zip(cells[0], widths)))
    print(line)
    for r in cells[1:]:
        print("  ".join(c.rjust(w) for c, w in zip(r, widths)))


def fmt_s(t) -> str:
    if t is None:
        return "-"
    return f"{t:.3f} s" if t < 10 else f"{t:.1f} s"


def median_time(fn, repeats=3):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


class _OverBudget(Exception):
    def __init__(self, t):
        self.t = t


# --------------------------------------------------------------------------- (a) docking

class Baseline:
    """The SymPy equations of derive("docking", n) through lambdify (numpy) + LSODA."""

    def __init__(self, links: int):
        import sympy as sp

        from casadock.derivation.chain import derive
        from casadock.derivation.symbols import parameter_vector

        t = time.perf_counter()
        cm = derive("docking", links)
        self.derive_s = time.perf_counter() - t
        args = list(cm.q) + list(cm.qd) + parameter_vector()
        t = time.perf_counter()
        self.fM = sp.lambdify(args, cm.mass_matrix, "numpy", cse=True)
        self.fF = sp.lambdify(args, cm.forces, "numpy", cse=True)
        self.fs = sp.lambdify(args, cm.tip_local[0], "numpy", cse=True)
        self.lambdify_s = time.perf_counter() - t
        self.nq = len(cm.q)
        self.wall_cap = None

    def rhs(self, p):
        fM, fF, nq = self.fM, self.fF, self.nq

        def f(t, x):
            a = (*x, *p)
            return np.concatenate((x[nq:], np.linalg.solve(fM(*a), fF(*a).ravel())))
        return f

    def solve(self, x0, p, t_end, grid, tol, events=None, wall_cap=None):
        from scipy.integrate import solve_ivp

        f = self.rhs(p)
        if wall_cap is not None:
            start, inner = time.perf_counter(), f

            def f(t, x):  # noqa: F811
                if time.perf_counter() - start > wall_cap:
                    raise _OverBudget(t)
                return inner(t, x)
        return solve_ivp(f, (0.0, t_end), x0, method="LSODA", t_eval=grid, rtol=tol, atol=tol,
                         events=events)


def casadock_run(model, x0, p, grid, integrator="erk", tol=1e-10, repeats=1):
    """Build the chunk integrator of casadock.simulate.functions (setup, untimed), then time its call."""
    from casadock.simulate import SimulationOptions
    from casadock.simulate.functions import chunk_integrator

    F = chunk_integrator(model, SimulationOptions(integrator=integrator, reltol=tol, abstol=tol), grid)
    wall, X = median_time(lambda: F(x0=x0, p=np.r_[p, np.zeros(model.damping.size1_in(1))])["xf"].full().T, repeats)
    return wall, X, F.stats().get("n_steps")


def accuracy(X, ref, free):
    """(max abs error over all states at contact-free grid points, same over all points)."""
    e = np.abs(X - ref).max(axis=1)
    return float(e[free].max()), float(e.max())


def docking_case(name, scenario, model, base, quick, full_run):
    from casadock.simulate.docking import SimulationOptions, initial_state, simulate_docking

    p = model.parameter_vector(scenario)
    x0 = initial_state(model, scenario)
    nq = model.nq
    print(f"\n=== (a) docking, {name} probe (l = {scenario.probe.length:g} m, "
          f"EJ = {scenario.probe.bending_stiffness:g} N m^2), n = {LINKS} ===")

    # Same equations? one right-hand side at a perturbed state, and its cost on each side.
    rng = np.random.default_rng(0)
    xt = x0 + 1e-2 * rng.standard_normal(x0.size)
    f_np = base.rhs(p)
    d_np = f_np(0.0, xt)
    d_ca = model.ode(xt, p, np.zeros(model.damping.size1_in(1))).full().ravel()
    rhs_rel = float(np.abs(d_np - d_ca).max() / np.abs(d_ca).max())
    t_np, _ = median_time(lambda: [f_np(0.0, xt) for _ in range(200)], 3)
    Xb = np.tile(xt[:, None], (1, 2000))
    t_ca, _ = median_time(lambda: model.ode(Xb, p, np.zeros(model.damping.size1_in(1))), 3)
    print(f"right-hand side: numpy (lambdify) {t_np / 200 * 1e6:.1f} us, CasADi {t_ca / 2000 * 1e6:.2f} us "
          f"per evaluation (x{t_np / 200 / (t_ca / 2000):.0f}); relative difference {rhs_rel:.1e}")

    # Reference and window. Two tight references by different methods (erk, cvodes/Adams);
    # the window ends (at a multiple of 10 ms, at most WINDOW) before they part by more than
    # REFERENCE_AGREEMENT outside contact. Contacts rattle in the short case: trajectories
    # diverge there however tight the tolerance (see the report).
    n_out = round(WINDOW / OUTPUT_STEP)
    grid = OUTPUT_STEP * np.arange(1, n_out + 1)
    t_ref, ref, _ = casadock_run(model, x0, p, grid, "erk", 1e-14)
    _, chk, _ = casadock_run(model, x0, p, grid, "cvodes", 1e-14)
    normal = model["contact"](ref[:, :nq].T, ref[:, nq:].T, p)[2].full().max(axis=0)
    free = normal <= 0
    sep = np.abs(ref - chk).max(axis=1)
    bad = np.flatnonzero(free & (sep > REFERENCE_AGREEMENT))
    window = WINDOW if not bad.size else math.floor(grid[bad[0]] / 0.01 + 1e-9) * 0.01
    k = round(window / OUTPUT_STEP)
    grid, ref, free, normal = grid[:k], ref[:k], free[:k], normal[:k]
    touching = normal > 0
    contacts = int(np.sum(touching & ~np.concatenate(([False], touching[:-1]))))
    ref_sep = float(sep[:k][free].max())
    print(f"reference: erk rtol = atol = 1e-14 ({t_ref:.2f} s); cvodes (Adams) 1e-14 agrees to "
          f"{ref_sep:.1e} outside contact over the window")
    print(f"window: 0 .. {window:.2f} s" + ("" if window == WINDOW else
          f" (not {WINDOW} s: the two references part by > {REFERENCE_AGREEMENT:g} outside contact"
          f" at t = {OUTPUT_STEP * (bad[0] + 1):.4f} s)") +
          f"; {contacts} contacts; {100 * (1 - free.mean()):.1f}% of the {k} grid points in contact")

    rows, c_pass, c_default = [], None, None
    for tol in TOLERANCES:
        wall, X, steps = casadock_run(model, x0, p, grid, "erk", tol, repeats=3)
        err, err_all = accuracy(X, ref, free)
        ok = err <= AGREEMENT
        if ok and c_pass is None:
            c_pass = (tol, wall, err, steps)
        if tol == SimulationOptions().reltol:
            c_default = (tol, wall, err, steps)
        rows.append([f"{tol:.0e}", steps, fmt_s(wall), f"{err:.1e}", f"{err_all:.1e}",
                     "yes" if ok else "no", "<- default" if tol == SimulationOptions().reltol else ""])
    table(["rtol=atol", "steps", "wall (median of 3)", "err free", "err all", "<= 1e-6", ""], rows,
          f"casadock: erk, output grid {OUTPUT_STEP:g} s over 0..{window:.2f} s")

    rows, b_pass = [], None
    base_tols = TOLERANCES[1:] if quick else TOLERANCES
    for tol in base_tols:
        wall, sol = median_time(lambda: base.solve(x0, p, window, grid, tol), 1)
        X = sol.y.T
        if sol.status != 0 or X.shape[0] != grid.size:
            rows.append([f"{tol:.0e}", sol.nfev, fmt_s(wall), "failed", "", "no"])
            continue
        err, err_all = accuracy(X, ref, free)
        ok = err <= AGREEMENT
        rows.append([f"{tol:.0e}", sol.nfev, fmt_s(wall), f"{err:.1e}", f"{err_all:.1e}", "yes" if ok else "no"])
        if ok:
            b_pass = (tol, wall, err, sol.nfev)
            break  # looser tolerances were tried first: this is the loosest that agrees
    table(["rtol=atol", "rhs evals", "wall (single run)", "err free", "err all", "<= 1e-6"], rows,
          f"baseline: lambdify + solve_ivp(LSODA), same grid (stops at the first tolerance that agrees)")

    result = {"case": name, "window": window, "c_pass": c_pass, "c_default": c_default, "b_pass": b_pass}
    if c_pass and b_pass:
        result["ratio"] = b_pass[1] / c_pass[1]
        print(f"\nequal accuracy (<= {AGREEMENT:g}): baseline {fmt_s(b_pass[1])} at {b_pass[0]:.0e} vs casadock "
              f"{fmt_s(c_pass[1])} at {c_pass[0]:.0e}: casadock x{result['ratio']:.1f} faster")
    if c_default and b_pass:
        result["ratio_default"] = b_pass[1] / c_default[1]

    # simulate_docking itself over the window (default options: 1e-5 s output grid, 20 ms chunks,
    # accelerations/contact/energy/momentum evaluated at every output point).
    opts = SimulationOptions(time_limit=window)
    simulate_docking(scenario, opts)  # warm
    t_sim, r = median_time(lambda: simulate_docking(scenario, opts), 1)
    result["sim_window"] = t_sim
    print(f"simulate_docking(time_limit={window:.2f}) at its defaults: {fmt_s(t_sim)} "
          f"({r.t.size} output points incl. post-processing; the integrator alone: {fmt_s(c_default[1])})")

    if full_run and c_pass and b_pass:
        result["full"] = full_docking(scenario, model, base, x0, p, c_pass[0], b_pass[0])
    return result


def full_docking(scenario, model, base, x0, p, tol_c, tol_b):
    from casadock.simulate.docking import SimulationOptions, simulate_docking

    rows = []
    out = {}
    for label, opts in (("casadock simulate_docking, defaults", SimulationOptions()),
                        (f"casadock simulate_docking, tol {tol_c:.0e}",
                         SimulationOptions(reltol=tol_c, abstol=tol_c))):
        r = simulate_docking(scenario, opts)
        rows.append([label, r.outcome, f"{r.t_event:.4f} s", fmt_s(r.wall_s), ""])
        out[label] = r.wall_s
        if opts.reltol == tol_c:
            t_end, outcome = r.t_event, r.outcome
    n = round(t_end / OUTPUT_STEP)
    grid = OUTPUT_STEP * np.arange(1, n + 1)
    wall, X, _ = casadock_run(model, x0, p, grid, "erk", tol_c)
    rows.append([f"casadock erk integrator alone, tol {tol_c:.0e}", "(to its t_event)", f"{t_end:.4f} s",
                 fmt_s(wall), ""])
    out["integrator"] = wall

    d_t, d_e = scenario.nozzle.throat_distance, scenario.nozzle.exit_distance
    fs = base.fs

    def docked(t, x):
        return fs(*x, *p) - d_t
    docked.terminal, docked.direction = True, -1

    def exited(t, x):
        return fs(*x, *p) - d_e
    exited.terminal, exited.direction = True, 1
    limit = SimulationOptions().time_limit
    grid = OUTPUT_STEP * np.arange(1, round(limit / OUTPUT_STEP) + 1)
    t0 = time.perf_counter()
    try:
        sol = base.solve(x0, p, limit, grid, tol_b, events=[docked, exited], wall_cap=BASELINE_FULL_RUN_CAP)
        wall_b = time.perf_counter() - t0
        if sol.t_events[0].size:
            b_out, b_t = "docked", sol.t_events[0][0]
        elif sol.t_events[1].size:
            b_out, b_t = "exited", sol.t_events[1][0]
        else:
            b_out, b_t = "timeout", limit
        rows.append([f"baseline LSODA, tol {tol_b:.0e}", b_out, f"{b_t:.4f} s", fmt_s(wall_b), ""])
        out["baseline"], out["baseline_extrapolated"] = wall_b, False
    except _OverBudget as stop:
        wall_b = time.perf_counter() - t0
        est = wall_b * t_end / stop.t
        rows.append([f"baseline LSODA, tol {tol_b:.0e}", f"stopped at t = {stop.t:.4f} s",
                     "-", f"> {wall_b:.0f} s", f"extrapolated to {t_end:.3f} s: ~{est:.0f} s"])
        out["baseline"], out["baseline_extrapolated"] = est, True
    out["ratio_sim"] = out["baseline"] / out[f"casadock simulate_docking, tol {tol_c:.0e}"]
    out["ratio_integrator"] = out["baseline"] / wall
    table(["run to outcome", "outcome", "t_event", "wall", "note"], rows, "full docking run")
    print(f"ratio baseline / casadock: x{out['ratio_sim']:.1f} (simulate_docking), "
          f"x{out['ratio_integrator']:.1f} (integrator alone)"
          + (" [baseline extrapolated]" if out["baseline_extrapolated"] else ""))
    return out


# --------------------------------------------------------------------------- (b) derivation

def derivation_benchmark(links, with_retraction):
    print(f"\n=== (b) derivation and code generation, n = {', '.join(map(str, links))} "
          f"(each in a fresh interpreter) ===")
    chk = run_worker("check", 4)
    print(f"same equations: KanesMethod vs derive() at n = 4, random contact-free state, damping on: "
          f"max rel. difference M {chk['M_rel']:.1e}, F {chk['F_rel']:.1e}")
    res = {"n": list(links), "derive": [], "emit": [], "render": [], "retraction": [], "kane": []}
    rows = []
    for n in links:
        d = run_worker("docking", n)
        r = run_worker("retraction", n) if with_retraction else None
        k = run_worker("kane", n, timeout=KANE_TIMEOUT)
        res["derive"].append(d["derive"])
        res["emit"].append(d["emit"])
        res["render"].append(d["total"])
        res["retraction"].append(r["total"] if r else None)
        res["kane"].append(k["total"] if k else None)
        kane_s = fmt_s(k["total"]) if k else f"> {KANE_TIMEOUT:.0f} s"
        ratio = f"x{k['total'] / d['derive']:.1f}" if k else f"> x{KANE_TIMEOUT / d['derive']:.0f}"
        rows.append([n, fmt_s(d["derive"]), fmt_s(d["emit"]), fmt_s(d["total"]), f"{d['chars'] / 1e3:.0f} kB",
                     fmt_s(r["total"]) if r else "-", kane_s, ratio])
    rows.append(["slope", f"{slope(links, res['derive']):.2f}", f"{slope(links, res['emit']):.2f}",
                 f"{slope(links, res['render']):.2f}", "",
                 f"{slope(links, res['retraction']):.2f}" if with_retraction else "-",
                 f"{slope(links, res['kane']):.2f}", ""])
    table(["n", "derive()", "emit", "render() docking", "module", "render() retraction", "KanesMethod",
           "Kane/derive"], rows, "wall time; slope = d log t / d log n (least squares)")
    print("derive(): M, F (springs, dampers, nozzle contact), energies, momenta, mass properties, tip, gap,\n"
          "          normal force, joint moments, mid point; emit: sympy.cse + printing of the 9 CasADi\n"
          "          builders; render() = derive() + emit, the whole generated module text.\n"
          "KanesMethod: bodies, frames, points (v2pt_theory), joint springs and dampers as torque loads,\n"
          "          kanes_equations + mass_matrix + forcing; no contact, no energies, no code emission.")
    return res


# --------------------------------------------------------------------------- main

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="long case window only, derivation n = 4, 8 (well under a minute)")
    ap.add_argument("--worker", nargs=2, metavar=("KIND", "N"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        print(json.dumps(_worker(args.worker[0], int(args.worker[1]))))
        return 0

    import casadi
    import scipy
    import sympy

    from casadock.model import chain_model
    from casadock.presets import paper_long, paper_short

    wall0 = time.perf_counter()
    print(f"casadock benchmark ({'quick' if args.quick else 'full'}): Python {sys.version.split()[0]}, "
          f"CasADi {casadi.__version__}, SymPy {sympy.__version__}, SciPy {scipy.__version__}, "
          f"NumPy {np.__version__}")
    print(f"accuracy criterion: max abs difference over all {2 * (LINKS + 6)} states (m, rad, m/s, rad/s) "
          f"<= {AGREEMENT:g} at every {OUTPUT_STEP:g} s grid point outside contact, against the reference")

    # One-off setup, reported, never inside a timing.
    t = time.perf_counter()
    model = chain_model("docking", LINKS)
    t_model = time.perf_counter() - t
    base = Baseline(LINKS)
    print(f"\nsetup (excluded from the timings): casadock chain_model('docking', {LINKS}) {fmt_s(t_model)} "
          f"(import of the generated module + CasADi function build{'; it regenerated' if t_model > 2 else ''}); "
          f"baseline derive() {fmt_s(base.derive_s)} + lambdify {fmt_s(base.lambdify_s)}")

    cases = [("long", paper_long())] + ([] if args.quick else [("short", paper_short())])
    results = [docking_case(name, sc, model, base, args.quick, full_run=not args.quick) for name, sc in cases]

    links = DERIVATION_LINKS_QUICK if args.quick else DERIVATION_LINKS_FULL
    der = derivation_benchmark(links, with_retraction=not args.quick)

    # Summary.
    print("\n=== summary ===")
    rows = []
    for r in results:
        if "ratio" in r:
            met = "met" if r["ratio"] >= 10 else "NOT met"
            rows.append([f"(a) {r['case']}, 0..{r['window']:.2f} s, equal accuracy", f"x{r['ratio']:.1f}",
                         ">= x10", met])
        else:
            rows.append([f"(a) {r['case']}, 0..{r['window']:.2f} s", "no tolerance reached 1e-6", ">= x10", "n/a"])
        if r.get("c_default"):
            tol, _, err, _ = r["c_default"]
            rows.append([f"    casadock default tol {tol:.0e} accuracy", f"{err:.1e}", "<= 1e-6",
                         "met" if err <= AGREEMENT else "NOT met"])
        if "ratio_default" in r:
            rows.append([f"    baseline at 1e-6 vs casadock at its default tol", f"x{r['ratio_default']:.1f}", ">= x10",
                         "met" if r["ratio_default"] >= 10 else "NOT met"])
        if "full" in r:
            f = r["full"]
            rows.append([f"    full run to outcome (simulate_docking)", f"x{f['ratio_sim']:.1f}"
                         + (" (extrap.)" if f["baseline_extrapolated"] else ""), ">= x10",
                         "met" if f["ratio_sim"] >= 10 else "NOT met"])
    n_max = der["n"][-1]
    t_ours = der["render"][-1]
    target = 5.0 if n_max == 32 else None
    rows.append([f"(b) render('docking', {n_max}) (derive + emit)", fmt_s(t_ours),
                 "< 5 s at n = 32" if target else "(n = 32 in full run)",
                 ("met" if t_ours < 5 else "NOT met") if target else "-"])
    rows.append([f"(b) derive('docking', {n_max})", fmt_s(der["derive"][-1]), "", ""])
    k = der["kane"][-1]
    rows.append([f"(b) KanesMethod n = {n_max}", fmt_s(k) if k else f"> {KANE_TIMEOUT:.0f} s", "", ""])
    rows.append(["(b) growth exponent derive / render / Kane",
                 f"{slope(der['n'], der['derive']):.2f} / {slope(der['n'], der['render']):.2f} / "
                 f"{slope(der['n'], der['kane']):.2f}", "", ""])
    table(["target", "measured", "goal", ""], rows)
    print(f"\ntotal benchmark wall time {time.perf_counter() - wall0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
