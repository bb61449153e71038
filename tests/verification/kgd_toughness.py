#!/usr/bin/python3
"""KGD, toughness-dominated (the kgd scene): a plane-strain fracture driven along a path of crack
elements by a fluid of negligible viscosity, against the K vertex

    l = 0.9324 (E' Q0 t / K')^(2/3),  w0 = 0.6828 (K'^2 Q0 t / E'^2)^(1/3),  K' = 4 sqrt(2/pi) K_Ic,

with K_Ic^2 = E' G_Ic from the path's cohesive law, compared once l / l_ch > 20 and l spans at least
20 elements. The same run must keep its balances while it propagates: the flow's mass balance, the
energy balance with the fluid's work, the crack volume against the fluid injected; no NaN, no
negative aperture; and the pressure falls after breakdown."""
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
E, NU, G, FT, Q0, MU, H = 10e9, 0.25, 2.81, 1e6, 1e-3, 1e-9, 0.01  # as in input/kgd.yaml


out, rows, col = run_scene(hydrofrac, scene, prefix="hydrofrac_kgd_", tail=1500)
time, injected = col("time"), col("injected_volume")

e_prime = E / (1 - NU * NU)
k_ic = math.sqrt(e_prime * G)
k_prime = 4 * math.sqrt(2 / math.pi) * k_ic
l_ch = e_prime * G / FT ** 2
toughness = k_prime / (e_prime ** 3 * 12 * MU * Q0) ** 0.25
print(f"K_Ic = {k_ic:.4e} Pa m^0.5, l_ch = {l_ch:.4f} m, dimensionless toughness K = {toughness:.2f} (K vertex: large)")
for t in (0.03, 0.035, 0.04):
    k = int(np.argmin(np.abs(time - t)))
    length = 0.5 * float(rows[k]["fracture_length"])  # tip to tip (sub-element), both wings
    opening = float(rows[k]["well_opening"])
    exact_length = 0.9324 * (e_prime * injected[k] / k_prime) ** (2 / 3)
    exact_opening = 0.6828 * (k_prime ** 2 * injected[k] / e_prime ** 2) ** (1 / 3)
    check(exact_length / l_ch > 20 and exact_length / H >= 20,
          f"t = {time[k]:.4f} s: l / l_ch = {exact_length / l_ch:.1f} (> 20), {exact_length / H:.0f} elements (>= 20)")
    check(abs(length / exact_length - 1) < 0.10,
          f"t = {time[k]:.4f} s: half-length {length:.4f} m against {exact_length:.4f} m, "
          f"error {length / exact_length - 1:+.3f} (tolerance 0.10)")
    check(abs(opening / exact_opening - 1) < 0.10,
          f"t = {time[k]:.4f} s: well opening {opening:.4e} m against {exact_opening:.4e} m, "
          f"error {opening / exact_opening - 1:+.3f} (tolerance 0.10)")

pressure, broken = col("injection_pressure"), col("broken_length")
peak = int(np.argmax(pressure))
check(pressure[-1] < 0.5 * pressure[peak],
      f"the pressure fell after breakdown: {pressure[peak]:.4e} Pa at t = {time[peak]} s, "
      f"{pressure[-1]:.4e} Pa at the end (< half); {broken[-1]:.3f} m broken")
check_balances(rows, col)
lag = abs(col("crack_volume")[-1] / injected[-1] - 1)
check(lag < 0.05, f"crack volume against the fluid injected at the end: {lag:.2e} (tolerance 5e-2)")
with h5py.File(f"{out}/fields.h5", "r") as f:
    frames = sorted(k for k in f if k.startswith("frame_"))
    smallest = min(float(np.min(f[k]["crack_aperture"][:])) for k in frames)
    finite = all(np.all(np.isfinite(f[k]["crack_opening"][:])) for k in frames)
check(smallest >= 0.0 and finite, f"apertures never negative (smallest {smallest:.3e} m) and openings finite")
sys.exit(1 if failures else 0)
