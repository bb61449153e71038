#!/usr/bin/python3
"""The stress shadow of simultaneous fractures (the shale_multistage scene): four clusters
from one wellbore through perforations with entry friction, 20 m and 10 m apart, in the quarter model
(inner cluster at S/2, outer at 3S/2). The scene's claim: the outer fractures grow longer than the inner ones,
and the inner ones stop growing; the tighter spacing gives the shorter inner fractures. Checked at
20 s of the 30 s scene:
  - the outer fracture breaks well past its notch and at least 1.3 times as far as the inner one;
  - the outer perforation takes more than half of the rate at the end, and the rates add up to it;
  - the inner fracture 10 m apart is less than half as long as 20 m apart, and has stopped;
  - the flow's mass balance, the energy balance and the crack volume against the fluid held.
Not checked any more (they were until perforation friction came, 0c5be2a): the outer fracture wider at
the well and the inner one squeezed. With limited entry they do not hold: at 20 s the inner opening at
the well is 34.7 mm against the outer's 32.6 mm (20 m apart) and 32.7 against 28.3 mm (10 m), and it
grows from frame to frame (measured at 4dc8069); they would belong to a frictionless-wellbore run."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene, layouts = sys.argv[1], sys.argv[2], {20.0: sys.argv[3], 10.0: sys.argv[4]}
NOTCH, END = 2.0, 20.0  # m, s


def fractures(out, spacing):
    """Per frame: (time, [(reach beyond the notch m, opening at the well m) for the inner and outer])."""
    with h5py.File(f"{out}/fields.h5", "r") as f:
        xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
        mid = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
        frames = []
        for name in sorted(k for k in f if k.startswith("frame_")):
            state, opening = f[name]["crack_state"][:], f[name]["crack_opening"][:]
            per = []
            for x in (0.5 * spacing, 1.5 * spacing):
                on = np.abs(mid[:, 0] - x) < 1e-6 * spacing
                broken = on & (state == 2) & (mid[:, 1] > NOTCH)
                reach = (mid[broken, 1].max() - NOTCH) if np.any(broken) else 0.0
                per.append((reach, float(opening[on & (mid[:, 1] < 0.5)].max())))
            frames.append((float(f[name].attrs["time"][0]), per))
    return frames


RATE = 0.025  # m2/s into the two clusters of the quarter
inner_reach_at, inner_frames = {}, {}
for spacing, layout in layouts.items():
    out, rows, col = run_scene(hydrofrac, scene, "-mesh_file", layout, "-time_end", str(END),
                               "-output_fields_interval", "5", prefix=f"hydrofrac_shale_{spacing:g}_", tail=600)
    frames = fractures(out, spacing)
    (inner_reach, inner_w), (outer_reach, outer_w) = frames[-1][1]
    print(f"S = {spacing:g} m, per frame (inner reach, opening | outer reach, opening): " +
          "; ".join(f"{i[0]:.1f} m {i[1] * 1e3:.2f} mm | {o[0]:.1f} m {o[1] * 1e3:.2f} mm" for _, (i, o) in frames))
    check(outer_reach > 5.0 and outer_reach > 1.3 * inner_reach,
          f"S = {spacing:g} m, t = {END:g} s: the outer fracture reaches {outer_reach:.1f} m past its notch (> 5), "
          f"the inner {inner_reach:.1f} m (outer > 1.3 x inner)")
    inner_rate, outer_rate = col("perforation_rate_1"), col("perforation_rate_2")
    late = col("time") > END - 2.0
    outer_share = np.mean(outer_rate[late]) / RATE
    check(outer_share > 0.5, f"S = {spacing:g} m: the outer perforation takes {outer_share:.3f} of the rate over the "
          f"last 2 s (> 0.5)")
    added = np.max(np.abs(inner_rate + outer_rate - RATE)) / RATE
    check(added < 1e-9, f"S = {spacing:g} m: the perforation rates add up to the well's: worst {added:.1e} (tolerance 1e-9)")
    inner_reach_at[spacing], inner_frames[spacing] = inner_reach, frames
    # 1e-9, as in every run. It was 1e-6 until the flow took its fracture edges in flux form and its KSP
    # a mass-balance target (issue 16): the assembled rows drifted by eps c p a step (about 1e-11 m2 at
    # 150 MPa), and rtol 1e-10 left 6.5e-8 m2 in the step a broken element joined.
    check_balances(rows, col)
    held = abs(col("crack_volume")[-1] - col("crack_volume")[0] - col("fracture_volume")[-1]) / col("fracture_volume")[-1]
    check(held < 0.05, f"S = {spacing:g} m: crack volume opened against the fluid the fractures hold: {held:.2e} "
          f"(tolerance 5e-2)")
    if spacing == 10.0:
        share = np.mean(np.abs(inner_rate[late])) / RATE
        check(share < 0.05, f"S = 10 m: the inner perforation takes {share:.4f} of the rate at the end (< 0.05)")
check(inner_reach_at[10.0] < 0.5 * inner_reach_at[20.0],
      f"the tighter spacing gives the shorter inner fracture: {inner_reach_at[10.0]:.1f} m at 10 m against "
      f"{inner_reach_at[20.0]:.1f} m at 20 m (< half)")
halfway = [reach for t, ((reach, _), _) in inner_frames[10.0] if abs(t - 0.5 * END) < 0.5]
check(len(halfway) == 1 and inner_reach_at[10.0] == halfway[0],
      f"S = 10 m: the inner fracture has stopped: {halfway[0] if halfway else float('nan'):.1f} m at {0.5 * END:g} s, "
      f"{inner_reach_at[10.0]:.1f} m at {END:g} s")
sys.exit(1 if failures else 0)
