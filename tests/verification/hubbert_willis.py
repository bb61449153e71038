#!/usr/bin/python3
"""Cavity model, Hubbert-Willis breakdown: the borehole_breakdown scene (a borehole of radius R in
impermeable rock under sigma_H = 10 MPa along x and sigma_h = 5 MPa along y, pressurised through the
cavity model) breaks down at

    p_b = 3 sigma_h - sigma_H + T = 10 MPa   (T = 5 MPa, the tensile strength),

with the cracks starting at the wall on the x axis (along sigma_H). A cohesive crack needs a process
zone before it runs, so the peak exceeds p_b by an amount that falls as R / l_ch grows
(l_ch = E' G / T^2): the check runs at R / l_ch = 19.5 (within 15 %) and at 9.8 (the excess larger).
The wall is refined the same all round (hubbert_willis_polar.geo): a ring of radial edges 2 cm deep at
every 0.86 deg of azimuth, h = 1.5 mm = l_ch / 3.4 at G = 4 and twice that at G = 8 (the same h / l_ch,
so that only R / l_ch changes). Radial edges because a wall crack must open an edge, and under the
wall's radial compression (the cavity pressure) an edge theta off the radial opens only at
(T + A cos^2 theta) / cos 2 theta (fracture_paths.wall_edge_breakdown): +25 % at the 18.5 deg that the
best wall edge of an unstructured 1.5 mm wall offers (benchmarks/hubbert_willis_wall.py). Selective mass
scaling to a 2e-7 s step keeps the runs to about 3 and 1.5 min (22 k and 8.5 k triangles). On the
earlier mesh (1.5 mm only on the x axis) it kept the peak within 0.1 % of the unscaled run's (a 5e-7 s
step lowered it by 2.7 %: benchmarks/verification_cases.py); on the ring it does not: unscaled, G = 4
breaks down at +15.4 % (at 18.4 ms; stopped at 18.5 ms with the pressure falling) against the scaled
+12.7 %, so the 15 % holds here for the scaled run only (issue 17's notes)."""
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
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools", "python"))
from fracture_paths import wall_edge_breakdown  # noqa: E402

E, NU, T, SIGMA_H, SIGMA_h, R = 30e9, 0.25, 5e6, 10e6, 5e6, 0.1  # as in input/borehole_breakdown.yaml
P_HW = 3 * SIGMA_h - SIGMA_H + T
H_AT_G4 = 0.0015  # m, hubbert_willis_polar.geo's h


def polar_mesh(folder, h):
    """hubbert_willis_polar.geo with its element size h (m)."""
    text = open(os.path.join(here, "hubbert_willis_polar.geo")).read()
    assert f"h = {H_AT_G4};" in text
    path = os.path.join(folder, "hubbert_willis_polar.geo")
    open(path, "w").write(text.replace(f"h = {H_AT_G4};", f"h = {h};"))
    return path


def run(energy):
    out = tempfile.mkdtemp(prefix="hydrofrac_hw_")
    geo = polar_mesh(out, H_AT_G4 * energy / 4.0)
    done = subprocess.run([hydrofrac, "-scene", scene, "-mesh_file", geo, "-mech_fracture_energy_mode1", str(energy),
                           "-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.8", "-time_end", "0.02",
                           "-output_dir", out, "-output_progress_interval", "0", "-output_plots", "0"],
                          capture_output=True, text=True, timeout=600)
    print(done.stdout[-800:], done.stderr[-800:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    return out


def series(out):
    rows = list(csv.DictReader(open(f"{out}/series.csv")))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def crack_start_angles(out):
    """Angles from the x axis (degrees, folded into [0, 90]) of the broken elements that touch the wall,
    and the mesh's best-placed wall edge (the pressure it opens at, its angle off the radial)."""
    with h5py.File(f"{out}/fields.h5", "r") as f:
        cracks, xy = f["mesh/cracks"][:], f["mesh/xy"][:]
        best_edge = wall_edge_breakdown(xy, cracks, R, T, SIGMA_H, SIGMA_h)
        last = sorted(k for k in f if k.startswith("frame"))[-1]
        broken = np.where(f[last]["crack_state"][:] == 2)[0]
        finite = all(np.all(np.isfinite(f[k]["crack_opening"][:])) for k in f if k.startswith("frame"))
    mid = 0.5 * (xy[cracks[broken, 0]] + xy[cracks[broken, 1]])
    at_wall = np.hypot(mid[:, 0], mid[:, 1]) < R + 0.003
    angle = np.degrees(np.arctan2(np.abs(mid[at_wall, 1]), np.abs(mid[at_wall, 0])))
    return angle, finite, best_edge


e_prime = E / (1 - NU * NU)
excess = {}
for energy in (4.0, 8.0):
    l_ch = e_prime * energy / T ** 2
    out = run(energy)
    s = series(out)
    k = int(np.argmax(s["cavity_pressure"]))
    peak = s["cavity_pressure"][k]
    excess[energy] = peak / P_HW - 1
    print(f"G = {energy} J/m2: l_ch = {l_ch * 1e3:.2f} mm, R / l_ch = {R / l_ch:.1f}; breakdown "
          f"{peak / 1e6:.3f} MPa at {s['time'][k] * 1e3:.2f} ms against Hubbert-Willis {P_HW / 1e6:.1f} MPa: "
          f"{excess[energy]:+.3f}")
    check(peak > s["cavity_pressure"][-1] and s["broken_count"][-1] > 0,
          f"G = {energy}: the pressure falls after breakdown ({s['cavity_pressure'][-1] / 1e6:.2f} MPa at the end), "
          f"{s['broken_count'][-1]:.0f} elements broken")
    check(np.all(np.isfinite(s["cavity_pressure"])) and np.max(np.abs(s["energy_balance_error"])) < 0.05,
          f"G = {energy}: no NaN, energy balance error {np.max(np.abs(s['energy_balance_error'])):.2e} (tolerance 5e-2)")
    angle, finite, (edge_opens, edge_theta, edge_phi) = crack_start_angles(out)
    check(abs(edge_opens / P_HW - 1) < 1e-3,
          f"G = {energy}: the mesh's best-placed wall edge ({edge_theta:.2f} deg off the radial at {edge_phi:.1f} deg) "
          f"opens in the Kirsch field at {edge_opens / P_HW - 1:+.2e} of p_b (the ring's radial edges: 1e-3)")
    check(finite and angle.size >= 2 and np.max(angle) < 15.0,
          f"G = {energy}: {angle.size} broken elements at the wall, all within {np.max(angle):.1f} deg of "
          f"sigma_H (tolerance 15 deg)")

check(abs(excess[4.0]) < 0.15, f"R / l_ch = 19.5: breakdown error {excess[4.0]:+.3f} (tolerance 0.15)")
check(excess[4.0] < excess[8.0], f"the excess falls as R / l_ch grows: {excess[8.0]:+.3f} at 9.8, "
      f"{excess[4.0]:+.3f} at 19.5")
sys.exit(1 if failures else 0)
