#!/usr/bin/python3
"""The Brazilian disc without a mesh line on its loaded diameter (issue 17, item 4): input/brazilian_disc.yaml
loaded as verification.brazilian_strength loads it (platens at 0.025 m/s), but to 5 ms (a disc without the
line may not have split by the test's 2.6 ms), on the scene's mesh
(its diameter a mesh line) and on meshes of the same disc without that line: gmsh's Frontal-Delaunay and
Delaunay at h = 1 mm, Delaunay with its interior nodes jittered by 0.3 of their shortest edge (two seeds),
and, with --fine, 0.7 mm (about 20 min a run). Per run:

  - the tensile strength 2 P / (pi D) at the peak load, against ft, and whether the disc split (the load
    fell below half its peak afterwards; if not, the peak is a lower bound);
  - where the crack went: the broken length within 0.1 R of the loaded diameter over all broken length,
    and the length-weighted mean angle of those broken edges to the diameter;
  - the mesh measure the strength follows: of the interior edges within 0.1 R of the diameter and 0.5 R of
    the centre (where the split starts), the share within 10 degrees of the diameter, a straight way for
    the crack to open in mode I under the test's tension across the diameter.

Writes benchmarks/results/brazilian_mesh.csv and prints a markdown table.

    python3 benchmarks/brazilian_mesh.py [build/hydrofrac] [--jobs 2] [--fine]
"""
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np
from rows_table import benchmark_arguments, run_all, run_row

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tools", "python"))
from fracture_paths import last_frame, series_columns  # noqa: E402

DIAMETER, FT, SPEED = 0.05, 10e6, 0.025  # m, Pa, m/s per platen (verification.brazilian_strength)


def lineless_geometry(folder):
    """input/brazilian_disc.geo without the two lines that make its loaded diameter a mesh line (and
    without the centre point they end at, which would otherwise be a node of no triangle)."""
    text = open(os.path.join(root, "input", "brazilian_disc.geo")).read()
    for line in ("Line(7) = {7, 1};", "Line(8) = {1, 6};", "Curve{7, 8} In Surface{1};", 'Physical Point("centre") = {1};'):
        assert line in text
        text = text.replace(line, "")
    path = os.path.join(folder, "brazilian_disc_no_line.geo")
    open(path, "w").write(text)
    return path


def run(case, hydrofrac, work):
    name, extra = case
    out = os.path.join(work, name.replace(" ", "_").replace("=", ""))
    command = [hydrofrac, "-scene", os.path.join(root, "input", "brazilian_disc.yaml"), "-output_dir", out,
               "-time_end", "5e-3", "-output_fields_interval", "5e-3", "-output_series_interval", "5e-6",
               "-output_progress_interval", "0", "-output_plots", "0",
               "-mech_bc_top_platen", f"velocity 0 {-SPEED} ramp 4e-4",
               "-mech_bc_bottom_platen", f"velocity 0 {SPEED} ramp 4e-4", *extra]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    return case, out, done, time.time() - start


def axis_angle(vectors):
    """Angle (degrees, 0-90) of each edge to the loaded diameter (the y axis)."""
    return np.degrees(np.arctan2(np.abs(vectors[:, 0]), np.abs(vectors[:, 1])))


def summarise(case, out, done, wall):
    row = run_row(case[0], done, wall)
    if done.returncode != 0:
        return row
    load = [abs(v) for v in series_columns(out)("reaction_top_platen_y")]
    peak = max(load)
    row["strength_over_ft"] = round(2 * peak / (math.pi * DIAMETER) / FT, 3)
    # Split: the load falls below half its peak afterwards (verification.brazilian_strength's test); where
    # it has not by the end, the peak is only what the disc carried so far, a lower bound.
    row["split"] = int(min(load[load.index(peak):]) < 0.5 * peak)
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
        last = last_frame(f)
        broken = last["crack_state"][:] >= 2
    a, b = xy[cracks[:, 0]], xy[cracks[:, 1]]
    mid, edge = 0.5 * (a + b), b - a
    length = np.hypot(*edge.T)
    radius = 0.5 * DIAMETER
    near_axis = np.abs(mid[:, 0]) < 0.1 * radius
    row["broken_near_diameter_share"] = round(float(length[broken & near_axis].sum() / length[broken].sum()), 3) \
        if broken.any() else math.nan
    on_axis = broken & near_axis
    row["broken_angle_mean_deg"] = round(float(np.average(axis_angle(edge[on_axis]), weights=length[on_axis])), 1) \
        if on_axis.any() else math.nan
    central = near_axis & (np.abs(mid[:, 1]) < 0.5 * radius)
    row["aligned_edge_share"] = round(float(np.mean(axis_angle(edge[central]) < 10.0)), 3)
    row["h_m"] = round(float(np.median(length)), 5)
    return row


def main():
    args, work = benchmark_arguments(root, "hydrofrac_brazilian_mesh_", lambda p: p.add_argument(
        "--fine", action="store_true", help="also 0.7 mm (about 20 min a run)"))
    no_line = lineless_geometry(work)
    cases = [("mesh line, Frontal-Delaunay, 1 mm", []),
             ("no line, Frontal-Delaunay, 1 mm", ["-mesh_file", no_line]),
             ("no line, Delaunay, 1 mm", ["-mesh_file", no_line, "-mesh_algorithm", "5"])]
    cases += [(f"no line, Delaunay jitter 0.3 seed {seed}, 1 mm",
               ["-mesh_file", no_line, "-mesh_algorithm", "5", "-mesh_jitter", "0.3", "-mesh_jitter_seed", str(seed)])
              for seed in (1, 2)]
    if args.fine:
        cases += [("no line, Frontal-Delaunay, 0.7 mm", ["-mesh_file", no_line, "-mesh_size", "0.0007"]),
                  ("no line, Delaunay jitter 0.3 seed 1, 0.7 mm",
                   ["-mesh_file", no_line, "-mesh_size", "0.0007", "-mesh_algorithm", "5", "-mesh_jitter", "0.3"])]
    run_all(cases, lambda c: run(c, args.hydrofrac, work), summarise, args.jobs,
            os.path.join(root, "benchmarks", "results", "brazilian_mesh.csv"))


if __name__ == "__main__":
    main()
