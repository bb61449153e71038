#!/usr/bin/python3
"""Thermal strain in the FDEM triangles (the thermal effect with mechanics: elastic): a 0.1 m block
(tests/verification/thermal_block.geo, h = 1 cm, E = 30 GPa, nu = 0.25, alpha_s = 2.4e-5 1/K) cooled
uniformly by theta = -80 K (held at 320 K all round from 400 K, with a conductivity that makes the field
uniform within the first heat step), explicit dynamics damped to rest (0.2 ms held, 2 ms free: the free
block's slowest mode is its own contraction, ten times the element's period).

  - constrained (every side fixed): sigma_xx = sigma_yy = sigma_zz = -E alpha_s theta / (3 (1 - 2 nu))
    (38.4 MPa of tension) in every triangle within 1e-3 at -mech_penalty_normal 1e4 E. The crack
    elements between the triangles are penalty springs: they add the compliance h / p_n in series, so
    the stress falls short by about E / p_n; the test measures that shortfall at 100, 1000 and 1e4 E and
    checks it falls as 1 / p_n (slope 1 +- 0.15);
  - free (no side held, plane strain, the default penalty: a uniform contraction leaves the springs
    unstretched): the in-plane stress vanishes (1e-3 of 38.4 MPa) and the block shrinks by
    (1 + nu) (alpha_s / 3) theta in x and y (1e-3 of it): the strain, not only its stress;
  - quasi-static, with Biot poroelasticity (alpha = 1, M = 1/S = 1e10 Pa, no flow out: undrained), the
    constrained block heated by +80 K: the grains swell into the pores the fixed frame holds, and the pore
    fluid (porosity phi = 0.2, beta_f = 2.4e-4 1/K) swells beyond the pore space by phi (beta_f - alpha_s)
    theta, so that the fluid content alpha (eps_v - alpha_s theta) + p / M - phi (beta_f - alpha_s) theta = 0
    gives p = M (alpha alpha_s + phi (beta_f - alpha_s)) theta (53.8 MPa; McTigue 1986, Coussy 2004: the
    ideal porous material) and the effective stress stays -E alpha_s theta / (3 (1 - 2 nu)) (-38.4 MPa),
    both within 1e-3 at 1e4 E; the mass balance closes to 1e-9 though its parts cancel."""
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, block = sys.argv[1], sys.argv[2]
E, NU, ALPHA, THETA = 3e10, 0.25, 2.4e-5, -80.0
EXPECTED = -E * ALPHA * THETA / (3 * (1 - 2 * NU))
work = tempfile.mkdtemp(prefix="hydrofrac_thermal_stress_")
SIDES = ("left", "right", "top", "bottom")


def run(name, *extra, end="2e-4"):
    out = os.path.join(work, name)
    held = [a for side in SIDES for a in (f"-heat_bc_{side}", "temperature 320")]
    done = subprocess.run([hydrofrac, "-mesh_file", block, "-mesh_size", "0.01", "-effects_mechanics", "elastic",
                           "-effects_thermal", "on", "-mech_youngs_modulus", str(E), "-mech_poisson_ratio", str(NU),
                           "-mech_density", "2700", "-heat_thermal_expansion", str(ALPHA),
                           "-heat_initial_temperature", "400", *held, "-heat_conductivity", "1e9",
                           "-heat_heat_capacity", "1", "-heat_dt", "1e-5", "-time_end", end,
                           "-mech_damping_critical", "0.5", "-output_dir", out, "-output_progress_interval", "0",
                           "-output_plots", "0", *extra], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        last = f[max((k for k in f if k.startswith("frame")), key=lambda k: f[k].attrs["time"][0])]
        return (f["mesh/xy"][:], last["stress"][:], last["displacement"][:], last["temperature"][:])


fixed = [a for side in SIDES for a in (f"-mech_bc_{side}", "fixed")]
shortfall = []
for factor in (100, 1000, 10000):
    xy, stress, _, temperature = run(f"fixed_{factor}", *fixed, "-mech_penalty_normal", str(factor * E))
    worst = max(float(np.max(np.abs(stress[:, j] / EXPECTED - 1))) for j in range(3))
    shortfall.append(1 - float(np.mean(stress[:, 0])) / EXPECTED)
    print(f"penalty {factor} E: mean sigma_xx {np.mean(stress[:, 0]) / 1e6:.4f} MPa against {EXPECTED / 1e6:.4f}, "
          f"worst of xx, yy, zz {worst:.2e}; temperature {temperature.min():.6f}-{temperature.max():.6f} K")
check(worst <= 1e-3, f"constrained block at 1e4 E: every triangle's sigma_xx, sigma_yy, sigma_zz within {worst:.2e} "
      f"of -E alpha_s theta / (3 (1 - 2 nu)) = {EXPECTED / 1e6:.2f} MPa (1e-3)")
for k in range(2):
    slope = math.log(shortfall[k] / shortfall[k + 1]) / math.log(10)
    check(abs(slope - 1) <= 0.15, f"the shortfall is the penalty's series compliance: {shortfall[k]:.3e} -> "
          f"{shortfall[k + 1]:.3e} for 10 x the penalty, slope {slope:.3f} (1 +- 0.15)")

xy, stress, displacement, _ = run("free", end="2e-3")
in_plane = float(np.max(np.abs(stress[:, [0, 1, 3]]))) / EXPECTED
check(in_plane <= 1e-3, f"free block: in-plane stress {in_plane:.2e} of {EXPECTED / 1e6:.2f} MPa (1e-3)")
strain = (1 + NU) * ALPHA / 3 * THETA
for axis, name in ((0, "x"), (1, "y")):
    slope = np.polyfit(xy[:, axis], displacement[:, axis], 1)[0]
    check(abs(slope / strain - 1) <= 1e-3, f"free block: strain along {name} {slope:.6e} against (1 + nu) alpha_s "
          f"theta / 3 = {strain:.6e} ({slope / strain - 1:+.2e}; 1e-3)")

# Thermo-poroelastic, quasi-static: the constrained block heated from 320 K to 400 K, undrained.
out = os.path.join(work, "poroelastic")
held = [a for side in SIDES for a in (f"-heat_bc_{side}", "temperature 400")]
M, BIOT, POROSITY, BETA_F = 1e10, 1.0, 0.2, 2.4e-4
done = subprocess.run([hydrofrac, "-mesh_file", block, "-mesh_size", "0.01", "-effects_mechanics", "fdem",
                       "-effects_fluid", "lubrication", "-effects_leakoff", "darcy", "-effects_poroelastic", "on",
                       "-effects_thermal", "on", "-mech_youngs_modulus", str(E), "-mech_poisson_ratio", str(NU),
                       "-mech_density", "2700", "-mech_tensile_strength", "1e9", "-mech_cohesion", "3e9",
                       "-mech_fracture_energy_mode1", "1e6", "-mech_fracture_energy_mode2", "1e7",
                       "-mech_penalty_normal", str(1e4 * E), *fixed, "-flow_permeability", "1e-12",
                       "-flow_storage", str(1 / M), "-flow_viscosity", "1e-3", "-couple_mode", "quasistatic",
                       "-couple_dt", "1", "-couple_iterations", "30", "-couple_tolerance", "1e-10",
                       "-couple_biot_coefficient", str(BIOT), "-heat_thermal_expansion", str(ALPHA),
                       "-heat_porosity", str(POROSITY), "-heat_fluid_thermal_expansion", str(BETA_F),
                       "-heat_initial_temperature", "320", *held, "-heat_conductivity", "1e9", "-heat_heat_capacity",
                       "1", "-time_end", "3", "-output_dir", out, "-output_progress_interval", "0",
                       "-output_plots", "0"],
                      capture_output=True, text=True, timeout=300)
assert done.returncode == 0, done.stderr[-2000:]
with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
    last = f[max((k for k in f if k.startswith("frame")), key=lambda k: f[k].attrs["time"][0])]
    pressure, stress = last["pressure"][:], last["stress"][:]
pore = M * (BIOT * ALPHA + POROSITY * (BETA_F - ALPHA)) * 80.0
effective = -E * ALPHA * 80.0 / (3 * (1 - 2 * NU))
p_error = float(np.max(np.abs(pressure / pore - 1)))
s_error = max(float(np.max(np.abs(stress[:, j] / effective - 1))) for j in range(3))
balance = max(float(r["mass_balance_error"]) for r in csv.DictReader(open(os.path.join(out, "series.csv"))))
check(p_error <= 1e-3, f"thermo-poroelastic: pore pressure {np.mean(pressure) / 1e6:.4f} MPa against M (alpha alpha_s "
      f"+ phi (beta_f - alpha_s)) theta = {pore / 1e6:.4f} MPa, worst vertex {p_error:.2e} (1e-3)")
check(s_error <= 1e-3, f"thermo-poroelastic: effective stress {np.mean(stress[:, 0]) / 1e6:.4f} MPa against "
      f"{effective / 1e6:.4f} MPa, worst of xx, yy, zz {s_error:.2e} (1e-3)")
check(balance <= 1e-9, f"thermo-poroelastic: mass balance {balance:.2e} (1e-9)")
sys.exit(1 if failures else 0)
