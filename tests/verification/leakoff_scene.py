#!/usr/bin/python3
"""The ghassemi_leakoff scene as a user runs it: leak-off lowers the pressure. With the scene's uniform
leak-off (m = 0.5) the well pressure is p0 (1 - m/2) = 0.75 p0; without it (-effects_leakoff none) it is
p0 = 12 mu L q0 / w0^3 = 1.2 MPa; with Darcy leak-off into the matrix it lies in between. The volume
balance closes under backward Euler and under Crank-Nicolson (whose fluxes weigh the step's two
pressures by 1/2)."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
P0 = 12 * 1e-3 * 1000 * 1e-4 / 1e-9


balances = []


def well_pressure(*extra):
    out = tempfile.mkdtemp(prefix="hydrofrac_leakoff_")
    done = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                           "-output_plots", "0", *extra], capture_output=True, text=True, timeout=300)
    print(done.stdout[-400:], done.stderr[-400:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    summary = json.load(open(os.path.join(out, "summary.json")))
    balances.append((extra, summary["flow"]["mass_balance_error"]))
    return summary["peak_pressure_Pa"]


sealed = well_pressure("-effects_leakoff", "none", "-flow_leakoff_rate", "0")
uniform = well_pressure()
darcy = well_pressure("-effects_leakoff", "darcy", "-flow_leakoff_rate", "0", "-flow_permeability", "1e-15",
                      "-flow_storage", "4.5455e-8")
check(abs(sealed / P0 - 1) < 1e-6, f"no leak-off: {sealed / P0:.6f} p0 (1 expected, tolerance 1e-6)")
check(abs(uniform / P0 - 0.75) < 1e-6, f"uniform leak-off m = 0.5: {uniform / P0:.6f} p0 (0.75 expected, tolerance 1e-6)")
check(uniform < sealed and darcy < sealed, f"leak-off lowers the pressure: Darcy leak-off (k = 1e-15 m2) "
      f"{darcy / P0:.4f} p0, below {sealed / P0:.4f}")
darcy_cn = well_pressure("-effects_leakoff", "darcy", "-flow_leakoff_rate", "0", "-flow_permeability", "1e-15",
                         "-flow_storage", "4.5455e-8", "-flow_ts_type", "cn")
print(f"Crank-Nicolson: {darcy_cn / P0:.4f} p0 against backward Euler {darcy / P0:.4f} (ten steps over six months)")
for extra, balance in balances:
    check(balance < 1e-9, f"volume balance {balance:.1e} (tolerance 1e-9) with {' '.join(extra) or 'the scene'}")
sys.exit(1 if failures else 0)
