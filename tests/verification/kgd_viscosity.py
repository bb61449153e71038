#!/usr/bin/python3
"""KGD, viscosity-dominated (the kgd_viscous scene): a plane-strain fracture driven along a path of
crack elements by a viscous fluid under a confining stress, against the M vertex (zero lag)

    l = 0.6152 (E' Q0^3 t^4 / mu')^(1/6),  w0 = 1.1329 (mu' Q0^3 t^2 / E')^(1/6),  mu' = 12 mu,

with the dimensionless toughness K = K' / (E'^3 mu' Q0)^(1/4) < 0.1 (K' = 4 sqrt(2/pi) K_Ic,
K_Ic^2 = E' G_Ic), compared once l is well past the 0.1 m notch and spans at least 20 elements;
tolerance 10 % on l and 15 % on w0. The fluid lags the tip (only broken, joined elements carry its
pressure), and the confinement keeps the lag short, as the closed form assumes. The same run must keep
the flow's mass balance, the energy balance and the crack volume against the fluid injected."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
E, NU, G, Q0, MU, H, CONFINEMENT = 10e9, 0.25, 2.81, 0.02, 0.05, 0.01, 20e6  # as in input/kgd_viscous.yaml

out, rows, col = run_scene(hydrofrac, scene, prefix="hydrofrac_kgd_viscous_", tail=1200)
time, injected = col("time"), col("injected_volume")

e_prime, mu_prime = E / (1 - NU * NU), 12 * MU
k_prime = 4 * math.sqrt(2 / math.pi) * math.sqrt(e_prime * G)
toughness = k_prime / (e_prime ** 3 * mu_prime * Q0) ** 0.25
check(toughness < 0.1, f"dimensionless toughness K = {toughness:.3f} (M vertex: < 0.1)")
for t in (0.03, 0.035, 0.04):
    k = int(np.argmin(np.abs(time - t)))
    length = 0.5 * float(rows[k]["fracture_length"])  # tip to tip (sub-element), both wings
    opening = float(rows[k]["well_opening"])
    exact_length = 0.6152 * (e_prime * Q0 ** 3 * time[k] ** 4 / mu_prime) ** (1 / 6)
    exact_opening = 1.1329 * (mu_prime * Q0 ** 3 * time[k] ** 2 / e_prime) ** (1 / 6)
    net = float(rows[k]["injection_pressure"]) - CONFINEMENT
    check(exact_length / H >= 20 and exact_length > 3 * 0.1,
          f"t = {time[k]:.4f} s: l = {exact_length:.3f} m, {exact_length / H:.0f} elements (>= 20), "
          f"{exact_length / 0.1:.1f} x the notch (> 3); net pressure at the well {net / 1e6:.2f} MPa "
          f"(confinement {CONFINEMENT / net:.1f} x it)")
    check(abs(length / exact_length - 1) < 0.10,
          f"t = {time[k]:.4f} s: half-length {length:.4f} m against {exact_length:.4f} m, "
          f"error {length / exact_length - 1:+.3f} (tolerance 0.10)")
    check(abs(opening / exact_opening - 1) < 0.15,
          f"t = {time[k]:.4f} s: well opening {opening:.4e} m against {exact_opening:.4e} m, "
          f"error {opening / exact_opening - 1:+.3f} (tolerance 0.15)")

check_balances(rows, col)
held = abs((col("crack_volume")[-1] - col("crack_volume")[0]) / injected[-1] - 1)
check(held < 0.05, f"crack volume opened against the fluid injected at the end: {held:.2e} (tolerance 5e-2)")
pressure = col("injection_pressure")
check(pressure[-1] < pressure[len(pressure) // 2],
      f"the well pressure falls as the fracture grows (p ~ t^-1/3): {pressure[len(pressure) // 2] / 1e6:.3f} MPa at "
      f"t = {time[len(time) // 2]:.3f} s, {pressure[-1] / 1e6:.3f} MPa at the end")
sys.exit(1 if failures else 0)
