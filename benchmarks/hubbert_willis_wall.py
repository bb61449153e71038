#!/usr/bin/python3
"""Hubbert-Willis breakdown on a wall refined all round (issue 17, item 4): verification.hubbert_willis
refined its wall to 1.5 mm only where the cracks are expected (on the x axis, along sigma_H) and to 6 mm
elsewhere, which tells the rock where to break. Here the same scene and loading (G = 4 J/m2, R / l_ch =
19.5, mass scaled to 2e-7 s) run on benchmarks/hubbert_willis_axis.geo with the whole wall at 1.5 mm,
beside the test's earlier mesh and its present one (tests/verification/hubbert_willis_polar.geo: a ring of
radial edges at every 0.86 deg all round the wall): the breakdown pressure against p_b = 3 sigma_h -
sigma_H + T = 10 MPa (Hubbert and Willis 1957), the angles from sigma_H of the broken elements at the
wall, and what the mesh alone predicts: the pressure at which its best-placed wall edge opens in the
Kirsch field (fracture_paths.wall_edge_breakdown: an edge theta off the radial opens late under the
wall's radial compression), with that edge's theta.

Writes benchmarks/results/hubbert_willis_wall.csv and prints a markdown table.

    python3 benchmarks/hubbert_willis_wall.py [build/hydrofrac] [--jobs 2]
"""
import os
import subprocess
import sys
import time

import h5py
import numpy as np
from rows_table import benchmark_arguments, run_all, run_row

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tools", "python"))
from fracture_paths import last_frame, series_columns, wall_edge_breakdown  # noqa: E402

R, P_HW, T, SIGMA_H, SIGMA_h = 0.1, 10e6, 5e6, 10e6, 5e6  # input/borehole_breakdown.yaml: 3 x 5 - 10 + 5 MPa


def uniform_wall(folder):
    """The test's earlier mesh with the whole wall at its finest size (hw = hf)."""
    text = open(os.path.join(root, "benchmarks", "hubbert_willis_axis.geo")).read()
    assert "hw = 0.006;" in text
    path = os.path.join(folder, "hubbert_willis_uniform.geo")
    open(path, "w").write(text.replace("hw = 0.006;", "hw = hf;"))
    return path


def run(case, hydrofrac, work):
    name, geo = case
    out = os.path.join(work, name.replace(" ", "_"))
    command = [hydrofrac, "-scene", os.path.join(root, "input", "borehole_breakdown.yaml"), "-mesh_file", geo,
               "-mech_fracture_energy_mode1", "4", "-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.8",
               "-time_end", "0.02", "-output_dir", out, "-output_progress_interval", "0", "-output_plots", "0"]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    return case, out, done, time.time() - start


def summarise(case, out, done, wall):
    row = run_row(case[0], done, wall)
    if done.returncode != 0:
        return row
    pressure = series_columns(out)("cavity_pressure")
    row["breakdown_error"] = round(float(pressure.max() / P_HW - 1), 3)
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        cracks, xy = f["mesh/cracks"][:], f["mesh/xy"][:]
        last = last_frame(f)
        broken = np.where(last["crack_state"][:] == 2)[0]
        row["triangles"] = int(f["mesh/triangles"].shape[0]) if "mesh/triangles" in f else ""
    predicted, theta, _ = wall_edge_breakdown(xy, cracks, R, T, SIGMA_H, SIGMA_h)
    row["best_wall_edge_opens_error"] = round(predicted / P_HW - 1, 3)
    row["best_wall_edge_theta_deg"] = round(theta, 1)
    mid = 0.5 * (xy[cracks[broken, 0]] + xy[cracks[broken, 1]])
    at_wall = np.hypot(mid[:, 0], mid[:, 1]) < R + 0.003
    angle = np.degrees(np.arctan2(np.abs(mid[at_wall, 1]), np.abs(mid[at_wall, 0])))
    row["wall_breaks"] = int(at_wall.sum())
    row["wall_angle_max_deg"] = round(float(angle.max()), 1) if angle.size else ""
    row["wall_angle_mean_deg"] = round(float(angle.mean()), 1) if angle.size else ""
    return row


def main():
    args, work = benchmark_arguments(root, "hydrofrac_hw_wall_")
    tests = os.path.join(root, "tests", "verification")
    axis = os.path.join(root, "benchmarks", "hubbert_willis_axis.geo")
    cases = [("refined on sigma_H (the test's earlier mesh)", axis),
             ("refined all round", uniform_wall(work)),
             ("radial edges all round (the test's mesh)", os.path.join(tests, "hubbert_willis_polar.geo"))]
    run_all(cases, lambda c: run(c, args.hydrofrac, work), summarise, args.jobs,
            os.path.join(root, "benchmarks", "results", "hubbert_willis_wall.csv"))


if __name__ == "__main__":
    main()
