#!/usr/bin/python3
"""A fluid-driven fracture that propagates (the kgd scene on a coarse path, dynamic sub-cycled
mechanics): the fracture grows along its path, the pressure falls after breakdown, and the balances
hold over the whole run: the flow's mass balance, the energy balance of the mechanics with the work
of the fluid, and the crack volume the mechanics opened against the fluid injected (the split's
lag). No value is NaN and no aperture is negative."""
import csv
import subprocess
import sys
import tempfile

import h5py
import numpy as np

hydrofrac, scene = sys.argv[1], sys.argv[2]
failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


out = tempfile.mkdtemp(prefix="hydrofrac_kgd_")
done = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                       "-mesh_refine_size", "0.02", "-mech_mass_scaling_dt", "2e-6", "-output_plots", "0"],
                      capture_output=True, text=True, timeout=600)
print(done.stdout[-1500:], done.stderr[-1500:])
assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
rows = list(csv.DictReader(open(f"{out}/series.csv")))
col = lambda name: np.array([float(r[name]) for r in rows])
pressure, broken, injected = col("injection_pressure"), col("broken_length"), col("injected_volume")
peak = int(np.argmax(pressure))
check(np.all(np.isfinite(np.array([[float(v) for v in r.values()] for r in rows]))), "every series value is finite")
check(broken[-1] > 0.8, f"the fracture grew along its path: {broken[-1]:.3f} m broken (> 0.8 m)")
check(pressure[-1] < 0.5 * pressure[peak],
      f"the pressure fell after breakdown: {pressure[peak]:.4e} Pa at t = {rows[peak]['time']} s, "
      f"{pressure[-1]:.4e} Pa at the end (< half)")
mass = np.max(np.abs(col("mass_balance_error")))
check(mass < 1e-9, f"flow mass balance at every step: worst {mass:.2e} (tolerance 1e-9)")
energy = np.max(np.abs(col("energy_balance_error")))
check(energy < 0.05, f"energy balance with the fluid's work: worst {energy:.2e} (tolerance 5e-2)")
lag = abs(col("crack_volume")[-1] / injected[-1] - 1)
check(lag < 0.05, f"crack volume against the fluid injected at the end: {lag:.2e} (tolerance 5e-2)")
with h5py.File(f"{out}/fields.h5", "r") as f:
    frames = sorted(k for k in f if k.startswith("frame_"))
    smallest = min(float(np.min(f[k]["crack_aperture"][:])) for k in frames)
    finite = all(np.all(np.isfinite(f[k]["crack_opening"][:])) for k in frames)
check(smallest >= 0.0 and finite, f"apertures never negative (smallest {smallest:.3e} m) and openings finite")
sys.exit(1 if failures else 0)
