#!/usr/bin/python3
"""Thermal pressurisation of the matrix pore fluid (McTigue 1986, the uncoupled half-space): a porous rock
whose surface x = 0 is suddenly heated by theta and held drained (p = 0). The heat conducts,
T = T0 + theta erfc(x / (2 sqrt(kappa t))), and the pore fluid (porosity phi, expansion beta_f) swells
beyond its pores (alpha_s), a source phi (beta_f - alpha_s) dT/dt in S dp/dt = (k / mu) p'' + ..., so
that with Lambda = phi (beta_f - alpha_s) / S and c = k / (mu S)

    p = Lambda theta kappa / (kappa - c) (erfc(x / (2 sqrt(kappa t))) - erfc(x / (2 sqrt(c t)))),

self-similar: its peak, 0.430 Lambda theta at c = kappa / 4, stays where x / sqrt(t) does. On a strip 1 m
long (tests/verification/heat_strip.geo at h = 2 mm, insulated and sealed elsewhere: the far end's image
is erfc(4.5) = 2e-10 of the field at 1e4 s), mechanics off (the frame expands freely), granite-like:
kappa = 1e-6 m2/s, c = kappa / 4 (k = 2.5e-19 m2, S = 1e-9 1/Pa, mu = 1e-3 Pa s), phi = 0.1,
beta_f = 5e-4 1/K, alpha_s = 2.4e-5 1/K, theta = 10 K (Lambda theta = 0.476 MPa). The Darcy flux also
carries heat and makes fluid by beta_f q . grad T; both are 1e-4 of the field here (the heat the fluid
carries over the heat stored: 5e-5).

  - pressure within 2 % of its peak at 2500, 5000 and 1e4 s (beuler, 25 s steps for both the flow and
    the heat), the temperature within 1 % of theta (as verification.heat_conduction);
  - time order 1 within 0.15 at 2500 s over 50, 25, 12.5 s steps: the split hands the flow the expansion
    of the heat's last step (one step behind) and both are backward Euler, each first order;
  - the mass balance with the expansion booked closes to 1e-10.
Errors are the largest nodal difference over the closed form's peak."""
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, strip = sys.argv[1], sys.argv[2]
KAPPA = 2.5 / 2.5e6  # the heat_ defaults: lambda / (rho c), m2/s
PERMEABILITY, STORAGE, VISCOSITY = 2.5e-19, 1e-9, 1e-3
C = PERMEABILITY / (VISCOSITY * STORAGE)
POROSITY, BETA_F, ALPHA_S, T0, THETA = 0.1, 5e-4, 2.4e-5, 400.0, 10.0
LAMBDA = POROSITY * (BETA_F - ALPHA_S) / STORAGE
TIMES = (2500.0, 5000.0, 1e4)
work = tempfile.mkdtemp(prefix="hydrofrac_thermal_pressurisation_")
text = open(strip).read()
assert "h = 0.01;" in text
geo = os.path.join(work, "strip.geo")
open(geo, "w").write(text.replace("h = 0.01;", "h = 0.002;"))


def erfc(values):
    return np.array([math.erfc(v) for v in values])


def exact(x, t):
    amplitude = LAMBDA * THETA * KAPPA / (KAPPA - C)
    return amplitude * (erfc(x / (2 * math.sqrt(KAPPA * t))) - erfc(x / (2 * math.sqrt(C * t))))


PEAK = float(np.max(exact(np.linspace(0, 0.2, 20001), 1e4)))


def run(dt):
    """Frames at TIMES: x, pressure and temperature per time, and the series' last row."""
    out = os.path.join(work, f"dt{dt:g}")
    done = subprocess.run([hydrofrac, "-mesh_file", geo, "-mesh_size", "1", "-effects_mechanics", "none",
                           "-effects_fluid", "lubrication", "-effects_leakoff", "darcy", "-effects_thermal", "on",
                           "-heat_initial_temperature", str(T0), "-heat_bc_left", f"temperature {T0 + THETA}",
                           "-flow_bc_left", "pressure 0", "-flow_permeability", str(PERMEABILITY),
                           "-flow_storage", str(STORAGE), "-flow_viscosity", str(VISCOSITY),
                           "-heat_thermal_expansion", str(ALPHA_S), "-heat_porosity", str(POROSITY),
                           "-heat_fluid_thermal_expansion", str(BETA_F), "-flow_dt", str(dt), "-heat_dt", str(dt),
                           "-time_end", str(TIMES[-1]), "-output_dir", out, "-output_progress_interval", "0",
                           "-output_plots", "0", "-output_fields_interval", "2500"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    frames = {}
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        x = f["mesh/xy"][:, 0]
        for key in (k for k in f if k.startswith("frame")):
            frames[float(f[key].attrs["time"][0])] = (f[key]["pressure"][:], f[key]["temperature"][:])
    lines = open(os.path.join(out, "series.csv")).read().splitlines()
    row = dict(zip(lines[0].split(","), map(float, lines[-1].split(","))))
    return x, frames, row


def pressure_error(x, frames, t):
    return float(np.max(np.abs(frames[t][0] - exact(x, t)))) / PEAK


x, frames, row = run(25.0)
for t in TIMES:
    p_error = pressure_error(x, frames, t)
    t_error = float(np.max(np.abs(frames[t][1] - T0 - THETA * erfc(x / (2 * math.sqrt(KAPPA * t)))))) / THETA
    check(p_error <= 0.02, f"t = {t:g} s: pore pressure peak {np.max(frames[t][0]) / 1e6:.5f} MPa against "
          f"{PEAK / 1e6:.5f} MPa, worst vertex {p_error:.2e} of the peak (2e-2)")
    check(t_error <= 0.01, f"t = {t:g} s: temperature within {t_error:.2e} of theta (1e-2)")
check(row["mass_balance_error"] <= 1e-10, f"mass balance {row['mass_balance_error']:.2e} with "
      f"{row['fluid_expansion_volume']:.4e} m2 made by the expansion (1e-10)")
errors = [pressure_error(*run(dt)[:2], TIMES[0]) if dt != 25.0 else pressure_error(x, frames, TIMES[0])
          for dt in (50.0, 25.0, 12.5)]
for k in range(2):
    order = math.log(errors[k] / errors[k + 1]) / math.log(2)
    check(abs(order - 1) <= 0.15, f"time order at {TIMES[0]:g} s {order:.3f} from {errors[k]:.3e} -> "
          f"{errors[k + 1]:.3e} (1 +- 0.15)")
sys.exit(1 if failures else 0)
