#!/usr/bin/python3
"""KGD with Carter leak-off: a plane-strain fracture driven along a path of crack elements, losing
fluid through both faces at q_L = C_L / sqrt(t - t_exposed), against the leak-off-dominated limit

    l = Q0 sqrt(t) / (pi C'),  C' = 2 C_L,

in either storage regime (the limit is the same):
  toughness  the kgd_leakoff scene (K~ vertex), t_kk~ = K'^4 Q0^2 / (E'^4 C'^6), K' = 4 sqrt(2/pi) K_Ic;
  viscosity  the kgd_leakoff_viscous scene (M~ vertex), t_mm~ = mu' Q0^3 / (E' C'^6), mu' = 12 mu;
compared well past the transition time, t / t_tr > 100 (the gate this test was written with, d699cbd;
Detournay 2016: the vertex holds for t >> t_tr), at the times among 0.12-0.16 s that pass it (at least
three), with at most 10 % of the fluid still in the fracture and l spanning at least 20 elements;
tolerance 10 %. Why 10 % for both: the limit is the fracture that stores nothing. By the volume balance
Q0 t = V_fracture + V_leaked, and for l = a sqrt(t) the Carter leak-off of both faces of both wings is
V_leaked = 4 C' int_0^l sqrt(t - (x/a)^2) dx = pi C' l sqrt(t), so l / (Q0 sqrt(t) / (pi C')) = 1 - eta
with eta the fraction of the fluid still in the fracture: eta < 0.10 puts l within 10 % of the limit. The growth must follow the leak-off
exponent l ~ t^(1/2), not the storage one (K: 2/3, M: 2/3). The same run must keep the flow's mass
balance, the energy balance and the crack volume against the fluid the fracture holds."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene, regime = sys.argv[1], sys.argv[2], sys.argv[3]
E, NU, G, H = 10e9, 0.25, 2.81, 0.01  # the kgd block and path (input/kgd.yaml, input/kgd_viscous.yaml)
e_prime = E / (1 - NU * NU)
if regime == "toughness":  # as in input/kgd_leakoff.yaml
    Q0, C_L = 1e-3, 2.1e-4
    k_prime = 4 * math.sqrt(2 / math.pi) * math.sqrt(e_prime * G)
    transition = k_prime ** 4 * Q0 ** 2 / (e_prime ** 4 * (2 * C_L) ** 6)
elif regime == "viscosity":  # as in input/kgd_leakoff_viscous.yaml
    Q0, C_L, MU = 0.02, 5.3e-3, 0.05
    transition = 12 * MU * Q0 ** 3 / (e_prime * (2 * C_L) ** 6)
else:
    sys.exit(f"kgd_leakoff.py: regime '{regime}' (allowed: toughness, viscosity)")

out, rows, col = run_scene(hydrofrac, scene, prefix=f"hydrofrac_kgd_leakoff_{regime}_", tail=1200)
time, injected, stored = col("time"), col("injected_volume"), col("fracture_volume")
half_length = 0.5 * col("fracture_length")  # tip to tip (sub-element), both wings

exact = lambda t: Q0 * math.sqrt(t) / (math.pi * 2 * C_L)  # noqa: E731
print(f"{regime}: transition time {transition:.3e} s")
GATE = 100  # t / t_tr: well past the transition
times = [t for t in (0.12, 0.13, 0.14, 0.15, 0.16) if t / transition > GATE]
check(len(times) >= 3, f"{len(times)} comparison times past {GATE} t_tr among 0.12-0.16 s: {times} (at least 3)")
for t in times:
    k = int(np.argmin(np.abs(time - t)))
    efficiency = stored[k] / injected[k]
    check(time[k] / transition > GATE and efficiency < 0.10 and exact(time[k]) / H >= 20,
          f"t = {time[k]:.4f} s: t / t_tr = {time[k] / transition:.0f} (> {GATE}), {efficiency:.3f} of the fluid in the "
          f"fracture (< 0.10), l = {exact(time[k]):.3f} m spans {exact(time[k]) / H:.0f} elements (>= 20)")
    check(abs(half_length[k] / exact(time[k]) - 1) < 0.10,
          f"t = {time[k]:.4f} s: half-length {half_length[k]:.4f} m against {exact(time[k]):.4f} m, "
          f"error {half_length[k] / exact(time[k]) - 1:+.3f} (tolerance 0.10)")

late = time >= 0.08
exponent = np.polyfit(np.log(time[late]), np.log(half_length[late]), 1)[0]
check(abs(exponent - 0.5) < 0.1,
      f"growth exponent over t = 0.08-0.16 s: l ~ t^{exponent:.3f} (leak-off 1/2, storage 2/3; tolerance 0.1)")
check_balances(rows, col)
held = abs((col("crack_volume")[-1] - col("crack_volume")[0]) / stored[-1] - 1)
check(held < 0.05, f"crack volume opened against the fluid the fracture holds at the end: {held:.2e} "
      f"(tolerance 5e-2; {held * stored[-1] / injected[-1]:.1e} of the fluid injected)")
pressure = col("injection_pressure")[len(time) // 10:]
check(np.min(pressure) > 0.0, f"the well pressure stays positive once pumping is under way: lowest "
      f"{np.min(pressure) / 1e6:.3f} MPa")
sys.exit(1 if failures else 0)
