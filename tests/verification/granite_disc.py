#!/usr/bin/python3
"""The granite_disc scene in reduced form (500 grains on a 1.5 mm mesh, 3 ms): a disc of biotite, quartz
and feldspar grains pressurised from its central hole through the cavity model. It must break down (the
pressure falls to under half its peak), the fracture must start at the hole, and more of the broken
length must run along the weak biotite contacts (tensile strength 4-5 MPa against 8-12 MPa) than a
uniform random choice of crack elements would give: their share of the broken length must exceed 1.3
times their share of all crack-element length."""
import collections
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

hydrofrac, scene = sys.argv[1], sys.argv[2]
HOLE, H = 0.003, 0.0015
out = tempfile.mkdtemp(prefix="hydrofrac_granite_")
failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


done = subprocess.run([hydrofrac, "-scene", scene, "-mesh_size", str(H), "-mech_grains", "500", "-time_end", "0.003",
                       "-output_fields_interval", "1e-4", "-output_dir", out, "-output_progress_interval", "0",
                       "-output_plots", "0"], capture_output=True, text=True, timeout=600)
print(done.stdout[-1200:], done.stderr[-600:])
assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
pressure = np.array([float(r["cavity_pressure"]) for r in rows])
energy = max(abs(float(r["energy_balance_error"])) for r in rows)
peak = int(np.argmax(pressure))
check(np.all(np.isfinite(pressure)) and pressure[-1] < 0.5 * pressure[peak],
      f"breakdown at {pressure[peak] / 1e6:.1f} MPa ({float(rows[peak]['time']) * 1e3:.2f} ms), "
      f"{pressure[-1] / 1e6:.2f} MPa at the end (< half)")
check(energy < 5e-2, f"energy balance error {energy:.2e} (tolerance 5e-2)")

with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
    triangles, xy, material = f["mesh/triangles"][:], f["mesh/xy"][:], f["mesh/material"][:]
    cracks = f["mesh/cracks"][:]
    frames = sorted(k for k in f if k.startswith("frame"))
    states = [f[k]["crack_state"][:] for k in frames]
# The two triangles on each crack element, matched by the coordinates of its ends.
key = lambda p: (round(p[0] * 1e8), round(p[1] * 1e8))
edge_triangles = collections.defaultdict(list)
for t, corners in enumerate(triangles):
    for a, b in ((0, 1), (1, 2), (2, 0)):
        edge_triangles[frozenset((key(xy[corners[a]]), key(xy[corners[b]])))].append(t)
sides = [edge_triangles[frozenset((key(xy[a]), key(xy[b])))] for a, b in cracks]
assert all(len(s) == 2 for s in sides), "every crack element has two triangles"
length = np.linalg.norm(xy[cracks[:, 1]] - xy[cracks[:, 0]], axis=1)
middle = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
radius = np.hypot(middle[:, 0], middle[:, 1])

first = next(k for k, s in enumerate(states) if np.any(s == 2))
first_radius = float(np.min(radius[states[first] == 2]))
check(first_radius < HOLE + 2 * H, f"the first broken elements ({np.sum(states[first] == 2)} at "
      f"{frames[first]}) start {1e3 * (first_radius - HOLE):.2f} mm from the hole wall (within 2 h = 3 mm)")

# Biotite is the mineral with the smallest area (10 % against 35 % and 55 %).
corner = xy[triangles]
area = 0.5 * np.abs((corner[:, 1, 0] - corner[:, 0, 0]) * (corner[:, 2, 1] - corner[:, 0, 1]) -
                    (corner[:, 2, 0] - corner[:, 0, 0]) * (corner[:, 1, 1] - corner[:, 0, 1]))
shares = {m: float(np.sum(area[material == m]) / np.sum(area)) for m in np.unique(material)}
biotite = min(shares, key=shares.get)
check(abs(shares[biotite] - 0.10) < 0.03, f"the grains: mineral area shares {', '.join(f'{v:.3f}' for v in shares.values())}"
      f" (biotite 0.10 expected, tolerance 0.03)")
weak = np.array([biotite in (material[s[0]], material[s[1]]) for s in sides])
broken = states[-1] == 2
share_all = float(np.sum(length[weak]) / np.sum(length))
share_broken = float(np.sum(length[weak & broken]) / np.sum(length[broken]))
print(f"{np.sum(broken)} elements broken, {np.sum(length[broken]) * 1e3:.1f} mm; biotite contacts: "
      f"{100 * share_all:.1f} % of all crack-element length, {100 * share_broken:.1f} % of the broken length")
check(share_broken > 1.3 * share_all, f"more fracture along the weak contacts than at random: "
      f"{share_broken / share_all:.2f} times their share (required > 1.3)")
sys.exit(1 if failures else 0)
