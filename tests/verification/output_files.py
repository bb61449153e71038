#!/usr/bin/python3
"""Runs a short Brazilian-disc scene and reads its output with independent readers: the XDMF with
xml.etree, the HDF5 with h5py, the CSV and JSON with the standard library. Checks names, shapes
and one value: the displacement of the top platen equals the integral of its prescribed velocity."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_output_")
t_end, ramp, v0 = 5e-5, 1e-5, 0.01
run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-time_end", str(t_end),
                      "-mesh_size", "0.002", "-output_fields_interval", "1e-5", "-output_progress_interval", "0",
                      "-mech_bc_top_platen", f"velocity 0 {-v0} ramp {ramp}"],
                     capture_output=True, text=True, timeout=300)
print(run.stdout[-2000:], run.stderr[-2000:])
assert run.returncode == 0, f"hydrofrac exited {run.returncode}"


xdmf = ET.parse(os.path.join(out, "fields.xmf")).getroot()
grids = {g.get("Name"): g for g in xdmf.find("Domain").findall("Grid")}
check(set(grids) == {"rock", "cracks"}, f"two temporal grids rock and cracks: {sorted(grids)}")
rock_steps = grids["rock"].findall("Grid")
times = [float(g.find("Time").get("Value")) for g in rock_steps]
check(len(times) >= 5 and abs(times[-1] - t_end) < 1e-6, f"{len(times)} frames, last at t = {times[-1]:.3e} s")

h5 = h5py.File(os.path.join(out, "fields.h5"), "r")
last = rock_steps[-1]
items = {a.get("Name"): a.find("DataItem") for a in last.findall("Attribute")}
check({"displacement", "velocity", "stress", "region", "material"} <= set(items), f"rock attributes {sorted(items)}")
for name, item in items.items():
    path = item.text.split(":", 1)[1]
    dims = tuple(int(d) for d in item.get("Dimensions").split())
    check(h5[path].shape == dims, f"{name}: HDF5 shape {h5[path].shape} matches XDMF {dims}")
crack_items = {a.get("Name") for a in grids["cracks"].findall("Grid")[-1].findall("Attribute")}
check({"crack_state", "crack_damage", "crack_opening", "crack_slip", "crack_aperture", "preexisting"} <= crack_items,
      f"crack attributes {sorted(crack_items)}")

xy = h5["/mesh/xy"][:]
disp = h5[items["displacement"].text.split(":", 1)[1]][:]
top = xy[:, 1] > 0.025 * np.cos(np.radians(5)) - 1e-9  # nodes on the top platen arc
expected = -v0 * (t_end - ramp / 2)
measured = disp[top, 1]
dt = json.load(open(os.path.join(out, "summary.json")))["time_step"]["dt_s"]
errors = np.abs(measured - expected)
exact = np.mean(errors < 2 * v0 * dt)
# Nodes of the platen's edges follow the prescribed velocity exactly; nodes of triangles that only
# touch the arc at a vertex are free and follow through their crack elements.
check(exact > 0.5 and errors.max() < 0.01 * abs(expected),
      f"top platen displacement {measured.mean():.6e} m, expected {expected:.6e} m: {100 * exact:.0f} % of its nodes "
      f"within 2 v0 dt = {2 * v0 * dt:.2e} m, all within {errors.max():.2e} m (tolerance 1 % = {0.01 * abs(expected):.1e} m)")
check(np.all(np.isfinite(h5[items["stress"].text.split(":", 1)[1]][:])), "stress is finite")

rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
check(set(rows[0]) >= {"time", "kinetic_energy", "elastic_energy", "external_work", "damping_dissipation",
                       "max_velocity", "reaction_top_platen_y"}, f"series.csv columns {list(rows[0])}")
balance = max(abs(float(r["energy_balance_error"])) for r in rows[5:])
check(balance < 1e-3, f"energy balance error in series.csv {balance:.2e} (tolerance 1e-3)")
summary = json.load(open(os.path.join(out, "summary.json")))
check(summary["status"] == "complete" and summary["steps"] > 0, f"summary status {summary['status']}")
check(set(summary["wall_time"]) >= {"mesh_s", "setup_s", "mechanics_s", "output_s"}, "summary has wall time per stage")
sys.exit(1 if failures else 0)
