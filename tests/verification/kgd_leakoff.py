#!/usr/bin/python3
"""KGD with Carter leak-off (the kgd_leakoff scene): the viscous KGD fracture of kgd_viscous, losing
fluid through both faces at q_L = C_L / sqrt(t - t_exposed), against the leak-off-dominated limit

    l = Q0 sqrt(t) / (pi C'),  C' = 2 C_L,

compared well past the transition time t_mm~ = mu' Q0^3 / (E' C'^6) (t / t_mm~ > 100), where most of
the fluid has left the fracture, and where l spans at least 20 elements; tolerance 10 %. The growth
must follow the leak-off exponent l ~ t^(1/2), not the storage one (t^(2/3)). The same run must keep
the flow's mass balance, the energy balance and the crack volume against the fluid the fracture
holds (injected minus leaked)."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
E, NU, Q0, MU, C_L, H = 10e9, 0.25, 0.02, 0.05, 5.3e-3, 0.01  # as in input/kgd_leakoff.yaml

out, rows, col = run_scene(hydrofrac, scene, prefix="hydrofrac_kgd_leakoff_", tail=1200)
time, injected, stored = col("time"), col("injected_volume"), col("fracture_volume")
half_length = 0.5 * col("fracture_length")  # wet length, both wings

e_prime, mu_prime, c_prime = E / (1 - NU * NU), 12 * MU, 2 * C_L
transition = mu_prime * Q0 ** 3 / (e_prime * c_prime ** 6)
exact = lambda t: Q0 * math.sqrt(t) / (math.pi * c_prime)  # noqa: E731
for t in (0.12, 0.14, 0.16):
    k = int(np.argmin(np.abs(time - t)))
    efficiency = stored[k] / injected[k]
    check(time[k] / transition > 100 and exact(time[k]) / H >= 20,
          f"t = {time[k]:.4f} s: t / t_mm~ = {time[k] / transition:.0f} (> 100), l = {exact(time[k]):.3f} m spans "
          f"{exact(time[k]) / H:.0f} elements (>= 20); {efficiency:.3f} of the fluid is in the fracture")
    check(abs(half_length[k] / exact(time[k]) - 1) < 0.10,
          f"t = {time[k]:.4f} s: half-length {half_length[k]:.4f} m against {exact(time[k]):.4f} m, "
          f"error {half_length[k] / exact(time[k]) - 1:+.3f} (tolerance 0.10)")

late = time >= 0.08
exponent = np.polyfit(np.log(time[late]), np.log(half_length[late]), 1)[0]
check(abs(exponent - 0.5) < 0.1,
      f"growth exponent over t = 0.08-0.16 s: l ~ t^{exponent:.3f} (leak-off 1/2, storage 2/3; tolerance 0.1)")
efficiency = stored[-1] / injected[-1]
check(efficiency < 0.15, f"leak-off dominates: {efficiency:.3f} of the injected fluid is in the fracture at the "
      f"end, {col('leaked_volume')[-1] / injected[-1]:.3f} has leaked (stored fraction < 0.15)")

check_balances(rows, col)
held = abs((col("crack_volume")[-1] - col("crack_volume")[0]) / stored[-1] - 1)
check(held < 0.05, f"crack volume opened against the fluid the fracture holds at the end: {held:.2e} "
      f"(tolerance 5e-2)")
pressure = col("injection_pressure")[len(time) // 10:]
check(np.min(pressure) > 0.0, f"the well pressure stays positive once pumping is under way: lowest "
      f"{np.min(pressure) / 1e6:.2f} MPa")
sys.exit(1 if failures else 0)
