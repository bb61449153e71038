#!/usr/bin/python3
"""The stress shadow on free paths (issue 17, item 6): the shale_multistage_free scene (the shale quarter
model with no path: the rock breaks anywhere in a band of 0.5 m unstructured triangles round both
clusters, the crack law's shear branch elastic-plastic) with its clusters 10 m apart, to 16 s. Checked:
  - the run completes: no guard stop (with Y-Geo's shear branch it stopped at 8.3 s, its energy
    balance off by half: docs/architecture.md, "Crack law");
  - the shadow, as verification.shale_shadow checks it on the paths: the outer fracture breaks more than
    5 m past its notch and more than 1.3 times as far as the inner one;
  - the outer fracture curves away from the inner one (Xue and Zhao's FDEM study of simultaneous
    fractures): its tip lies more than two elements (1 m, beyond the zig-zag of a path on this mesh)
    from its cluster's line, on the side away from the inner cluster;
  - the flow's mass balance (1e-9), the energy balance (5e-2) and the crack volume against the fluid the
    fractures hold after breakdown (median within 5 %), the path runs' tolerances.
The 20 m spacing and the run to 30 s, beside the path scene: benchmarks/shale_free_shadow.py."""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "support"))
sys.path.insert(0, os.path.join(here, "..", "..", "tools", "python"))
from checks import check, check_balances, failures, run_scene  # noqa: E402
from fracture_paths import cluster_fractures, first_break, split_figures  # noqa: E402

hydrofrac, input_dir = sys.argv[1], sys.argv[2]
SPACING, NOTCH, END, ELEMENT = 10.0, 2.0, 16.0, 0.5  # m, m, s, m (the band's triangles)

out, rows, col = run_scene(hydrofrac, os.path.join(input_dir, "shale_multistage_free.yaml"), "-mesh_file",
                           os.path.join(input_dir, "shale_multistage_free_tight.geo"), "-time_end", str(END),
                           "-output_fields_interval", "4", prefix="hydrofrac_shale_free_", timeout=900)
check(abs(col("time")[-1] - END) < 1e-9, f"the run completes: t = {col('time')[-1]:.2f} s")
shapes = cluster_fractures(out, 0.5 * SPACING, 1.5 * SPACING, NOTCH)
print("per frame (reach m, tip offset away from the other cluster m, lean deg): " + "; ".join(
    f"{t:g} s inner {s['inner'][0]:.2f} {s['inner'][1]:+.2f} {s['inner'][2]:+.1f} | outer {s['outer'][0]:.2f} "
    f"{s['outer'][1]:+.2f} {s['outer'][2]:+.1f}" for t, s in sorted(shapes.items())))
(inner_reach, _, _), (outer_reach, outer_offset, outer_lean) = (shapes[max(shapes)][k] for k in ("inner", "outer"))
check(outer_reach > 5.0 and outer_reach > 1.3 * inner_reach,
      f"t = {END:g} s: the outer fracture reaches {outer_reach:.2f} m past its notch (> 5), the inner {inner_reach:.2f} m "
      f"(outer > 1.3 x inner)")
check(outer_offset > 2 * ELEMENT,
      f"the outer fracture curves away from the inner: its tip {outer_offset:+.2f} m off its cluster's line "
      f"(> {2 * ELEMENT:g} m, two elements), leaning {outer_lean:+.1f} deg")
check_balances(rows, col)
split = split_figures(col, first_break(col))
check(split["mismatch_median_pct"] < 5.0,
      f"crack volume against the fluid held after breakdown: median {split['mismatch_median_pct']:.2f} % (tolerance 5 %), "
      f"worst {split['mismatch_worst_pct']:.1f} %")
sys.exit(1 if failures else 0)
