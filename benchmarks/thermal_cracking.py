#!/usr/bin/python3
"""Thermal cracking (issue 18, item 4): a hot granite slab (0.4 m wide, 0.15 m deep, breakable everywhere,
2.5 mm triangles in the top 5 cm) whose top face is held theta colder from t = 0, the rest insulated, the
sides and the bottom on rollers. The cooled skin pulls E alpha_l theta / (1 - nu) of tension (0.32 MPa/K:
the surface cracks above theta_c = ft (1 - nu) / (E alpha_l) = 15.6 K) and breaks into a family of cracks
normal to the face. Thermal time is scaled (rho c = 13.3 J/(m3 K): the cooled depth 2 sqrt(kappa t) reaches
6 cm in the 4 ms of mechanics; the elastic waves cross the slab in 45 us, so the mechanics is
quasi-static against the cooling). The crack elements' shear is plastic (-mech_shear_plastic): with
Y-Geo's published law, whose shear strength moves with the compression without an energy behind it, the
cycling compression of a cooling skin returns more work than it takes, and every run of this study was
stopped by the energy guard (0.5 of the energy put in) between 0.5 and 3.2 ms.

The slab is damped lightly, 1e-3 of element-critical (--damping; as the kgd scenes' path runs): undamped,
a parasitic high-frequency motion of the process zones grows at the default explicit step and the cracks
dissipate what it makes (theta = 100 K: energy balance 0.24 and 134 J/m of fracture energy at 4 ms, against
3.0e-3 and 36 J/m at half the step, which holds it undamped); with the damping the default step balances to
2e-4 (100 K, 2 ms). --dt_safety 0.45 --damping 0 is the undamped half-step study. Measured for
theta = 25, 50, 100, 200, 300 K: the cracks crossing the lines 5 mm and 2 cm below the face (clusters of
broken crack elements cut by the line), their spacing (width over count), the deepest broken element.
No closed form: quench experiments on ceramics (Jiang et al. 2012) and the phase-field study of Bourdin
et al. (2014) find a periodic array whose spacing shrinks as the shock grows, and that coarsens with depth
as only every other crack goes on (Bahr et al. 1986; Bazant et al. 1979).
Writes benchmarks/results/thermal_cracking.csv and prints a markdown table (5 runs, two at a time).

    python3 benchmarks/thermal_cracking.py [build/hydrofrac] [--jobs 2] [--dt_safety 0.45] [--damping 0]
                                           [--thetas 100,200]
(with --dt_safety or another --damping the CSV is thermal_cracking_dt_safety_<value>_damping_<value>.csv)"""
import csv
import os
import subprocess
import time

import h5py
import numpy as np

from rows_table import benchmark_arguments, run_all, run_row

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
args, work = benchmark_arguments(root, "hydrofrac_thermal_cracking_", lambda p: (
    p.add_argument("--dt_safety", type=float, default=0.0, help="-mech_dt_safety (default: the program's)"),
    p.add_argument("--thetas", default="25,50,100,200,300", help="the coolings, K"),
    p.add_argument("--damping", type=float, default=1e-3, help="-mech_damping_critical (the slab's: 1e-3)")))
WIDTH, DEPTH, T0 = 0.4, 0.15, 473.15
GEO = f"""W = {WIDTH}; D = {DEPTH}; h_top = 0.0025; h_far = 0.01; skin = 0.05;
Point(1) = {{0, -D, 0, h_far}}; Point(2) = {{W, -D, 0, h_far}}; Point(3) = {{W, 0, 0, h_top}};
Point(4) = {{0, 0, 0, h_top}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
Field[1] = Distance; Field[1].CurvesList = {{3}}; Field[1].NumPointsPerCurve = 400;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = h_top; Field[2].SizeMax = h_far;
Field[2].DistMin = skin; Field[2].DistMax = skin + 0.05;
Background Field = 2; Mesh.CharacteristicLengthExtendFromBoundary = 0; Mesh.CharacteristicLengthFromPoints = 0;
Physical Curve("bottom") = {{1}}; Physical Curve("right") = {{2}}; Physical Curve("top") = {{3}};
Physical Curve("left") = {{4}}; Physical Surface("rock") = {{1}};
"""
geometry = os.path.join(work, "slab.geo")
open(geometry, "w").write(GEO)
cases = [float(t) for t in args.thetas.split(",")]


def run(theta):
    out = os.path.join(work, f"theta_{theta:g}")
    command = [args.hydrofrac, "-mesh_file", geometry, "-mesh_size", "0.01", "-effects_mechanics", "fdem",
               "-effects_thermal", "on", "-mech_youngs_modulus", "30e9", "-mech_poisson_ratio", "0.25",
               "-mech_density", "2700", "-mech_tensile_strength", "5e6", "-mech_cohesion", "30e6",
               "-mech_friction_angle", "30", "-mech_fracture_energy_mode1", "40", "-mech_fracture_energy_mode2",
               "400", "-mech_shear_plastic", "-mech_damping_critical", str(args.damping), "-mech_bc_left", "fixed_x",
               "-mech_bc_right", "fixed_x", "-mech_bc_bottom", "fixed_y",
               "-heat_conductivity", "3", "-heat_heat_capacity", "13.3", "-heat_thermal_expansion", "2.4e-5",
               "-heat_initial_temperature", str(T0), "-heat_bc_top", f"temperature {T0 - theta}",
               "-heat_dt", "2e-5", "-time_end", "4e-3", "-output_fields_interval", "1e-3", "-output_dir", out,
               "-output_progress_interval", "0", "-output_plots", "0"]
    if args.dt_safety:
        command += ["-mech_dt_safety", str(args.dt_safety)]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    return theta, out, done, time.time() - start


def cracks_crossing(xy, cracks, broken, depth):
    """Broken crack elements cut by the line y = -depth, grouped into cracks (neighbours within 2 elements)."""
    a, b = xy[cracks[broken, 0]], xy[cracks[broken, 1]]
    cut = (np.minimum(a[:, 1], b[:, 1]) <= -depth) & (np.maximum(a[:, 1], b[:, 1]) >= -depth)
    if not cut.any():
        return 0
    xs = np.sort(0.5 * (a[cut, 0] + b[cut, 0]))
    return int(1 + np.sum(np.diff(xs) > 0.005))


def summarise(theta, out, done, wall):
    row = run_row(f"theta = {theta:g} K", done, wall, theta_K=theta,
                  surface_stress_over_ft=round(30e9 * 8e-6 * theta / 0.75 / 5e6, 2))
    if done.returncode != 0:
        return row
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
        last = f[max((k for k in f if k.startswith("frame")), key=lambda k: f[k].attrs["time"][0])]
        broken = last["crack_state"][:] == 2
    for depth in (0.005, 0.02):
        count = cracks_crossing(xy, cracks, broken, depth)
        row[f"cracks_at_{depth * 1e3:g}mm"] = count
        row[f"spacing_at_{depth * 1e3:g}mm_m"] = round(WIDTH / count, 4) if count else ""
    ends = xy[cracks[broken]].reshape(-1, 2)
    row["deepest_m"] = round(float(-ends[:, 1].min()), 4) if broken.any() else 0.0
    row["broken"] = int(broken.sum())
    last_row = list(csv.DictReader(open(os.path.join(out, "series.csv"))))[-1]
    row["energy_balance_error"] = round(float(last_row["energy_balance_error"]), 4)
    row["fracture_energy_J_per_m"] = round(float(last_row["fracture_energy"]), 1)
    return row


name = "thermal_cracking" + (f"_dt_safety_{args.dt_safety:g}" if args.dt_safety else "") + \
    (f"_damping_{args.damping:g}" if args.damping != 1e-3 else "") + ".csv"
run_all(cases, run, summarise, args.jobs, os.path.join(root, "benchmarks", "results", name))
