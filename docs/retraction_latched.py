"""The latched state of docs/retraction.md: where the docking leaves the vibration energy, and
what the adiabatic rule predicts for it at 5 m.

    python docs/retraction_latched.py

Prints: the angular momentum before and after the latch, E_vib of the latched state and of
its slow part (first two modes), its linear modal energies at 10 m, each mode's frequency
ratio omega(5 m) / omega(10 m), and the energies those ratios predict at 5 m.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from casadock import presets
from casadock.model import (chain_model, chain_modes, latched_state, linearised, retraction_model, retraction_parameters,
                            slow_part)
from casadock.simulate import SimulationOptions, simulate_docking


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    sc = presets.paper_long()
    m = retraction_model(sc.probe.links)
    p = m.chain.parameter_vector(sc)
    nq = m.nq
    docking = simulate_docking(sc, SimulationOptions(compiled=True))
    x = latched_state(m, p, docking.x[-1])
    dock = chain_model("docking", sc.probe.links)
    H_dock = float(dock["momentum"](docking.x[-1][:dock.nq], docking.x[-1][dock.nq:], p)[1])
    H_latch = float(m.chain["momentum"](x[:nq], x[nq:2 * nq], p)[1])
    p_model = retraction_parameters(m, sc)  # the model's whole vector: the chain's numbers and the damping series
    E = lambda y: float(m.vibration_energy(y[:nq], y[nq:2 * nq], p_model))  # noqa: E731
    print(f"docked at {docking.t_event:.4f} s; angular momentum about the origin: docking state {H_dock:.1f}, "
          f"latched {H_latch:.1f} kg m^2/s")
    print(f"E_vib latched: {E(x):.1f} J; its first two modes (slow_part): {E(slow_part(m, p, x, 2)):.1f} J")

    # linear modal energies about the straight probe along the tug's axis, in the tug's axes
    M, _, free = linearised(m, p, 10.0)
    w10, S = chain_modes(m, p, 10.0)
    w5, _ = chain_modes(m, p, 5.0)
    q, qd = x[:nq], x[nq:2 * nq]
    th = q[m.chain.index("theta_tug")]
    c, s = math.cos(th), math.sin(th)
    angles = [k for k in free if m.chain.coordinates[k].startswith(("theta", "phi"))]
    delta = np.zeros(nq)
    delta[angles] = q[angles] - th
    rate = qd.copy()
    rate[0:2] = np.array([[c, s], [-s, c]]) @ qd[0:2]
    eta, eta_d = S.T @ M @ delta[free], S.T @ M @ rate[free]
    modal = 0.5 * (eta_d**2 + (w10 * eta) ** 2)
    ratio = w5 / w10
    print("mode  omega(10 m) [rad/s]  E at 10 m [J]  omega(5 m)/omega(10 m)  E at 5 m, adiabatic [J]")
    for k in range(len(w10)):
        print(f"{k + 1:4d}  {w10[k]:20.3f}  {modal[k]:13.2f}  {ratio[k]:22.3f}  {modal[k] * ratio[k]:24.2f}")
    total, total5 = modal.sum(), (modal * ratio).sum()
    print(f"linear total {total:.1f} J at 10 m -> {total5:.1f} J at 5 m ({(modal[2:] * ratio[2:]).sum() / total5:.0%} "
          f"in modes 3-{len(w10)}); scaled to E_vib {E(x):.1f} J: {total5 * E(x) / total:.0f} J")


if __name__ == "__main__":
    main()
