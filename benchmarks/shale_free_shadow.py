#!/usr/bin/python3
"""The stress shadow on free paths (issue 17, item 6): input/shale_multistage_free.yaml, the
shale_multistage quarter model (four clusters from one wellbore through perforations with entry
friction, sigma_h' = 25.14 MPa along the wellbore, sigma_H' = 34.14 MPa along the fractures, leak-off,
a natural fracture across the outer path at y = 15 m) with no path of weak crack elements: the shale
breaks anywhere in a 50 m x 32 m band of 0.5 m unstructured triangles round both clusters. Clusters 20 m
and 10 m apart (shale_multistage_free.geo, shale_multistage_free_tight.geo), each against the path
scene on the same layout (shale_multistage.geo, shale_multistage_tight.geo).

Per run, at 10, 20 and 30 s, per fracture (inner at S/2, outer at 3S/2; a broken element belongs to the
cluster nearer in x): how far it has broken past its 2 m notch (the farthest broken element from the
wellbore), where its tip lies against its cluster's line (x offset, + away from the quarter's other
cluster: -x for the inner, +x for the outer), and the mean direction of its broken elements from the
wellbore's normal (length-weighted principal axis, + leaning away from the other cluster). Simultaneous fractures repel: in the FDEM study of
Xue and Zhao the outer fractures of four clusters curve away from the inner ones. Also the outer
perforation's share of the rate over the last 2 s, and the split's figures (crack volume against the
fluid held, mass and energy balances) and the wall time.

Writes benchmarks/results/shale_free_shadow.csv and prints a markdown table.

    python3 benchmarks/shale_free_shadow.py [build/hydrofrac] [--jobs 2] [--end 30]
"""
import os
import subprocess
import sys
import time

import numpy as np
from rows_table import benchmark_arguments, run_all, run_row

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tools", "python"))
from fracture_paths import cluster_fractures, first_break, series_columns, split_figures  # noqa: E402

NOTCH, RATE = 2.0, 0.025  # m; m2/s into the quarter's two clusters (input/shale_multistage.yaml)
LAYOUTS = {("free", 20): "shale_multistage_free.geo", ("free", 10): "shale_multistage_free_tight.geo",
           ("path", 20): "shale_multistage.geo", ("path", 10): "shale_multistage_tight.geo"}


def run(case, hydrofrac, work, end):
    paths, spacing = case
    out = os.path.join(work, f"{paths}_{spacing}")
    scene = "shale_multistage_free.yaml" if paths == "free" else "shale_multistage.yaml"
    command = [hydrofrac, "-scene", os.path.join(root, "input", scene),
               "-mesh_file", os.path.join(root, "input", LAYOUTS[case]), "-time_end", str(end),
               "-output_fields_interval", "10", "-output_dir", out, "-output_progress_interval", "0",
               "-output_plots", "0"]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    return case, out, done, time.time() - start


def summarise(case, out, done, wall):
    paths, spacing = case
    row = run_row(f"{paths} S={spacing} m", done, wall, paths=paths, spacing_m=spacing)
    if not os.path.exists(os.path.join(out, "fields.h5")):
        return row
    for when, shapes in sorted(cluster_fractures(out, 0.5 * spacing, 1.5 * spacing, NOTCH).items()):
        if when <= 0:
            continue
        for which in ("inner", "outer"):
            reach, offset, lean = shapes[which]
            row[f"{which}_reach_{when:g}s_m"] = round(reach, 2)
            row[f"{which}_tip_offset_{when:g}s_m"] = round(offset, 2)
            row[f"{which}_lean_{when:g}s_deg"] = round(lean, 1)
    if done.returncode != 0:
        return row
    col = series_columns(out)
    late = col("time") > col("time")[-1] - 2.0
    row["outer_share_end"] = round(float(np.mean(col("perforation_rate_2")[late]) / RATE), 3)
    row.update(split_figures(col, first_break(col)))
    return row


def main():
    args, work = benchmark_arguments(root, "hydrofrac_shale_free_",
                                     lambda p: p.add_argument("--end", type=float, default=30.0))
    cases = [("free", 20), ("free", 10), ("path", 20), ("path", 10)]
    run_all(cases, lambda c: run(c, args.hydrofrac, work, args.end), summarise, args.jobs,
            os.path.join(root, "benchmarks", "results", "shale_free_shadow.csv"))


if __name__ == "__main__":
    main()
