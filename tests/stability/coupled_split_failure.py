#!/usr/bin/python3
"""A coupled run whose staggered split fails (the kgd scene with a viscous fluid pumped 100x faster and
no damping: the crack runs far beyond the fluid in it) must stop at the coupling step where the crack
volume and the fluid volume part, with one line naming the step, both volumes and what to try first
(the damping, which is the user's here), exit 3, mark summary.json failed and keep series.csv and the
fields readable with finite values. At 20x it failed until edges joining the fluid got the split's
dw/dp in the step they join; it now runs through (volumes 17 % apart, median). The same scene with the
damping the coupling derives runs through at 100x too (3.7 %, median)."""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_split_")
run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                      "-output_plots", "0", "-mesh_refine_size", "0.02", "-mech_mass_scaling_dt", "2e-6",
                      "-flow_viscosity", "0.05", "-flow_well_well", "rate 0.1", "-mech_damping_critical", "0",
                      "-time_end", "0.01"], capture_output=True, text=True, timeout=300)
lines = [l for l in run.stderr.splitlines() if l.strip()]
print(f"exit {run.returncode}: {lines}")


check(run.returncode == 3, f"exit code 3 (instability), got {run.returncode}")
line = lines[0] if len(lines) == 1 else ""
check(re.search(r"coupling step \d+ at t = ", line) is not None, "one line naming the coupling step")
check("crack volume" in line and "-couple_dt" in line and line.find("damping") < line.find("-couple_dt"),
      "names both volumes and what to try, the damping first")
summary = json.load(open(os.path.join(out, "summary.json")))
check(summary["status"] == "failed", f"summary status {summary['status']}")
rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
finite = all(np.isfinite(float(v)) for r in rows for v in r.values())
check(len(rows) >= 2 and finite, f"series.csv kept: {len(rows)} rows, all finite")
with h5py.File(os.path.join(out, "fields.h5"), "r") as h5:
    frames = sorted(k for k in h5 if k.startswith("frame_"))
    ok = all(np.all(np.isfinite(h5[k][name][:])) for k in frames for name in h5[k])
check(len(frames) >= 1 and ok, f"{len(frames)} frames kept, all finite")
sys.exit(1 if failures else 0)
