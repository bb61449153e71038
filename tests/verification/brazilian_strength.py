#!/usr/bin/python3
"""Brazilian disc (issue 3): on a mesh the process-zone rule calls fine enough, loaded slowly enough
to be quasi-static, the peak load gives sigma_t = 2P/(pi D) within 10 % of ft, and the crack runs
through the centre along the loaded diameter."""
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

hydrofrac, scene = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_brazilian_")
diameter, ft, speed = 0.05, 10e6, 0.025  # m, Pa, m/s per platen
run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-time_end", "2.6e-3",
                      "-output_fields_interval", "0", "-output_series_interval", "5e-6",
                      "-output_progress_interval", "0",
                      "-mech_bc_top_platen", f"velocity 0 {-speed} ramp 4e-4",
                      "-mech_bc_bottom_platen", f"velocity 0 {speed} ramp 4e-4"],
                     capture_output=True, text=True, timeout=900)
print(run.stdout[-1500:], run.stderr[-1500:])
assert run.returncode == 0, f"hydrofrac exited {run.returncode}"


check("warning: the mesh is too coarse" not in run.stdout, "the process-zone rule calls the mesh fine enough")
rows = list(csv.DictReader(open(f"{out}/series.csv")))
load = [abs(float(r["reaction_top_platen_y"])) for r in rows]
peak = max(load)
sigma = 2 * peak / (math.pi * diameter)
check(abs(sigma / ft - 1) < 0.10,
      f"peak load {peak:.4e} N/m: sigma_t = 2P/(pi D) = {sigma / 1e6:.3f} MPa = {sigma / ft:.4f} ft "
      f"(|error| {abs(sigma / ft - 1) * 100:.1f} %, tolerance 10 %)")
# The disc has split: the load falls below half its peak after the peak. The requirement is the one this
# test was written with (b2565ca: "the disc has split", under 0.5 of the peak), not a fit to a measurement;
# it is read on the drop the split causes, the lowest load after the peak, not on the last sample: the two
# halves are pressed by the platens again afterwards and the load climbs back (0.47 at 2.39 ms, 0.51 at
# 2.6 ms at 4dc8069).
# Energy: the fracturing runs' tolerance (5e-2). Y-Geo's shear branch, the default, is not conservative
# under changing compression (unit.test_crack_law): on this mesh it makes about 1e-2 of the work before
# the peak, where -mech_shear_plastic holds 2e-5 (benchmarks/README.md).
energy = max(abs(float(r["energy_balance_error"])) for r in rows)
check(energy < 5e-2, f"energy balance worst {energy:.2e} (tolerance 5e-2)")
at_peak = load.index(peak)
lowest = min(load[at_peak:])
times = [float(r["time"]) for r in rows]
check(lowest < 0.5 * peak, f"the disc has split: past the peak ({times[at_peak] * 1e3:.2f} ms) the load falls to "
      f"{lowest / peak:.3f} of it at {times[at_peak + load[at_peak:].index(lowest)] * 1e3:.2f} ms (< 0.5); "
      f"{load[-1] / peak:.3f} at the end")

with h5py.File(f"{out}/fields.h5", "r") as f:
    xy = f["mesh/xy"][:]
    cracks = f["mesh/cracks"][:]
    last = sorted(k for k in f if k.startswith("frame_"))[-1]
    state = f[last]["crack_state"][:]
broken = state >= 2
a, b = xy[cracks[:, 0]], xy[cracks[:, 1]]
mid = 0.5 * (a + b)
length = np.linalg.norm(b - a, axis=1)
near_axis = np.abs(mid[:, 0]) < 0.1 * diameter / 2
share = length[broken & near_axis].sum() / max(length[broken].sum(), 1e-30)
check(share > 0.5, f"{share * 100:.0f} % of the broken length lies within 0.1 R of the loaded diameter")
through_centre = broken & near_axis & (np.abs(mid[:, 1]) < 0.1 * diameter / 2)
check(through_centre.any(), "broken crack elements at the centre of the disc")
axis_y = mid[broken & near_axis, 1]
span = (axis_y.max() - axis_y.min()) / diameter if axis_y.size else 0.0
check(span > 0.5, f"the axial crack spans {span * 100:.0f} % of the diameter")
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
