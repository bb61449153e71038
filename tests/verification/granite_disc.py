#!/usr/bin/python3
"""The granite_disc scene in reduced form (500 grains on a 1.5 mm mesh, 3 ms): a disc of biotite, quartz
and feldspar grains pressurised from its central hole through the cavity model. It must break down (the
pressure falls to under half its peak), the fracture must start at the hole, and more of the broken
length must run along the weak biotite contacts (tensile strength 4-5 MPa against 8-12 MPa) than a
uniform random choice of crack elements would give: their share of the broken length must exceed 1.3
times their share of all crack-element length. Two variants, as a user runs them: a 10 mm pre-existing
crack at the hole (granite_disc_precrack.geo) must lower the breakdown pressure below 0.6 of the
intact disc's; a weak layer through the hole (granite_disc_layer.geo, ft 2 MPa, G 2 J/m2) must carry
more than half of the broken length and lower it too."""
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "python"))
from checks import check, failures  # noqa: E402
import grain_cracks  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
HOLE, H = 0.003, 0.0015
out = tempfile.mkdtemp(prefix="hydrofrac_granite_")


def run(out, *extra):
    done = subprocess.run([hydrofrac, "-scene", scene, "-mesh_size", str(H), "-mech_grains", "500", "-time_end",
                           "0.003", "-mech_mass_scaling_dt", "4e-8",  # on this mesh the balance holds to 2e-2
                           "-output_fields_interval", "1e-4", "-output_dir", out, "-output_progress_interval", "0",
                           "-output_plots", "0", *extra], capture_output=True, text=True, timeout=600)
    print(done.stdout[-700:], done.stderr[-600:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    return list(csv.DictReader(open(os.path.join(out, "series.csv"))))


rows = run(out)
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
sides = grain_cracks.crack_sides(triangles, xy, cracks)  # the two triangles on each crack element
length = np.linalg.norm(xy[cracks[:, 1]] - xy[cracks[:, 0]], axis=1)
middle = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
radius = np.hypot(middle[:, 0], middle[:, 1])

first = next(k for k, s in enumerate(states) if np.any(s == 2))
first_radius = float(np.min(radius[states[first] == 2]))
check(first_radius < HOLE + 2 * H, f"the first broken elements ({np.sum(states[first] == 2)} at "
      f"{frames[first]}) start {1e3 * (first_radius - HOLE):.2f} mm from the hole wall (within 2 h = 3 mm)")

# Biotite is the mineral with the smallest area (10 % against 35 % and 55 %).
area = grain_cracks.triangle_areas(triangles, xy)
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

# The variants: a pre-existing crack at the hole, a weak layer through it.
folder = os.path.dirname(os.path.abspath(scene))
intact_peak = pressure[peak]
precrack = run(os.path.join(out, "precrack"), "-mesh_file", os.path.join(folder, "granite_disc_precrack.geo"))
precrack_peak = max(float(r["cavity_pressure"]) for r in precrack)
check(precrack_peak < 0.6 * intact_peak, f"a 10 mm pre-existing crack lowers the breakdown: {precrack_peak / 1e6:.1f} MPa "
      f"against {intact_peak / 1e6:.1f} MPa intact (< 0.6)")
layer_out = os.path.join(out, "layer")
layer = run(layer_out, "-mesh_file", os.path.join(folder, "granite_disc_layer.geo"), "-mech_curve_layer_tensile_strength",
            "2e6", "-mech_curve_layer_cohesion", "6e6", "-mech_curve_layer_fracture_energy_mode1", "2",
            "-mech_curve_layer_fracture_energy_mode2", "20")
layer_peak = max(float(r["cavity_pressure"]) for r in layer)
with h5py.File(os.path.join(layer_out, "fields.h5"), "r") as f:
    ends, points, on_layer = f["mesh/cracks"][:], f["mesh/xy"][:], f["mesh/crack_preexisting"][:] == 1
    broken = f[sorted(k for k in f if k.startswith("frame"))[-1]]["crack_state"][:] == 2
lengths = np.linalg.norm(points[ends[:, 1]] - points[ends[:, 0]], axis=1)
layer_share = float(np.sum(lengths[broken & on_layer]) / np.sum(lengths[broken]))
check(layer_share > 0.5 and layer_peak < intact_peak, f"a weak layer through the hole carries {100 * layer_share:.0f} % "
      f"of the broken length (> 50 %); breakdown {layer_peak / 1e6:.1f} MPa (< {intact_peak / 1e6:.1f})")
sys.exit(1 if failures else 0)
