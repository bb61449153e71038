#!/usr/bin/python3
"""Conforming grains (granite_disc_grains.yaml in reduced form: 60 grains, 3 ms): the Voronoi edges cut
into the disc as straight curves (-mesh_grains). The mesh must give every grain at least 5 elements
across (the requirement of issue 17 item 7) and make every boundary between two grains one straight
line of crack elements; the minerals must take their area shares. With the grains twice as strong as
their contacts (intragranular strengths 2x the same-mineral contact's), as in a grain-based model whose
blocks are stronger than their boundaries (UDEC's are unbreakable; the heterogeneous-granite study), the
disc must break down from the hole and most of the broken length must run along grain boundaries,
which hold under a tenth of the crack-element length (6.6 % here). The breakdown against the per-triangle
grains of granite_disc.yaml on the same disc is benchmarks/granite_grains.py's."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "python"))
from checks import check, failures  # noqa: E402
import grain_cracks  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
HOLE = 0.003
MINERALS, FRACTIONS = ["biotite", "quartz", "feldspar"], [0.10, 0.35, 0.55]
STRONG_GRAINS = {"biotite": (8e6, 24e6), "quartz": (24e6, 72e6), "feldspar": (18e6, 54e6)}  # 2x the contacts'
out = tempfile.mkdtemp(prefix="hydrofrac_grains_")
strengths = []
for mineral, (tensile, cohesion) in STRONG_GRAINS.items():
    strengths += [f"-mech_region_{mineral}_tensile_strength", str(tensile), f"-mech_region_{mineral}_cohesion", str(cohesion)]
done = subprocess.run([hydrofrac, "-scene", scene, "-mesh_grains", "60", "-mesh_size", "0.0015", "-time_end", "0.003",
                       "-mech_mass_scaling_dt", "4e-8", "-output_fields_interval", "1e-4", "-output_dir", out,
                       "-output_progress_interval", "0", "-output_plots", "0", *strengths],
                      capture_output=True, text=True, timeout=600)
print(done.stdout[-900:], done.stderr[-600:])
assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
pressure = np.array([float(r["cavity_pressure"]) for r in rows])
peak = int(np.argmax(pressure))
energy = max(abs(float(r["energy_balance_error"])) for r in rows)

result = grain_cracks.summary(out, MINERALS, FRACTIONS)
across, straight, boundaries = result["across"], result["straight"], result["boundaries"]
check(across.min() >= 5.0, f"elements across a grain: at least {across.min():.2f}, median {np.median(across):.2f} "
      f"over {len(across)} grains (required >= 5)")
check(straight == boundaries, f"{straight} of {boundaries} boundaries between two grains are one straight line")
# No slivers where the edges are cut by the boundary or meet at a short edge: every angle at least 20
# degrees (a usual quality bound; the explicit step scales with the smallest altitude) and no edge under
# a quarter of the grains' element size (an edge cut near the hole's own end point once left 2.4 um
# against 207 um elements; the crossings near a corner now pass through it).
tri, points = result["mesh"]["triangles"], result["mesh"]["xy"]
sides_of = np.stack([np.linalg.norm(points[tri[:, (k + 1) % 3]] - points[tri[:, k]], axis=1) for k in range(3)], 1)
a, b, c = sides_of.T
cosines = np.stack([(b * b + c * c - a * a) / (2 * b * c), (a * a + c * c - b * b) / (2 * a * c),
                    (a * a + b * b - c * c) / (2 * a * b)], 1)
smallest_angle = float(np.degrees(np.arccos(np.clip(cosines, -1, 1))).min())
ELEMENT = 0.7 * np.sqrt(np.pi * (0.0375 ** 2 - HOLE ** 2) / 60) / 5  # src/mesh/grains.cpp: the spacing over 5
check(smallest_angle >= 20.0 and sides_of.min() >= 0.25 * ELEMENT,
      f"no slivers: smallest angle {smallest_angle:.1f} deg (required >= 20), shortest edge {1e3 * sides_of.min():.3f} mm "
      f"= {sides_of.min() / ELEMENT:.2f} of the grains' element size (required >= 0.25)")
shares = result["shares"]
check(all(abs(shares[m] - f) < 0.03 for m, f in zip(MINERALS, FRACTIONS)),
      "mineral area shares " + ", ".join(f"{m} {shares[m]:.3f}" for m in MINERALS) + " (targets 0.10 / 0.35 / 0.55, "
      "tolerance 0.03)")

check(np.all(np.isfinite(pressure)) and pressure[-1] < 0.5 * pressure[peak],
      f"breakdown at {pressure[peak] / 1e6:.1f} MPa ({float(rows[peak]['time']) * 1e3:.2f} ms), "
      f"{pressure[-1] / 1e6:.2f} MPa at the end (< half)")
check(energy < 5e-2, f"energy balance error {energy:.2e} (tolerance 5e-2, as verification.granite_disc)")
mesh, sides = result["mesh"], result["sides"]
xy, cracks = mesh["xy"], mesh["cracks"]
radius = np.hypot(*(0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])).T)
first = next(s for s in mesh["states"] if np.any(s == 2))
h = float(np.median(np.linalg.norm(xy[cracks[:, 1]] - xy[cracks[:, 0]], axis=1)))
check(radius[first == 2].min() < HOLE + 2 * h, f"the first broken elements start {1e3 * (radius[first == 2].min() - HOLE):.2f}"
      f" mm from the hole wall (within 2 h = {2e3 * h:.2f} mm)")

table = result["table"]
inter_all, inter_broken, broken = grain_cracks.inter_share(table)
print(f"{'contact':22s} {'kind':5s} {'length mm':>10s} {'broken mm':>10s}")
for (contact, kind), (total, cracked) in sorted(table.items()):
    print(f"{contact:22s} {kind:5s} {1e3 * total:10.1f} {1e3 * cracked:10.2f}")
check(inter_broken > 0.5, f"grain boundaries: {100 * inter_all:.1f} % of the crack-element length, {100 * inter_broken:.1f} % of "
      f"the {1e3 * broken:.1f} mm broken (required > 50 %: the fracture follows the boundaries of stronger grains)")
sys.exit(1 if failures else 0)
