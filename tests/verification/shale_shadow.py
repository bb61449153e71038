#!/usr/bin/python3
"""The stress shadow of simultaneous fractures (the shale_multistage scene, seed 002): four clusters
from one wellbore at one pressure, 20 m and 10 m apart, in the quarter model (inner cluster at S/2,
outer at 3S/2). Seed 002: the outer fractures grow longer and wider than the inner ones, the inner
ones stop growing, and more so at the tighter spacing. Checked at 20 s of the 30 s scene:
  - the outer fracture breaks well past its notch, the inner one grows less than half as far;
  - the outer one is wider at the well, and the inner one is squeezed: its opening at the well falls
    after the outer fracture breaks, and is smaller at 10 m than at 20 m;
  - the flow's mass balance, the energy balance and the crack volume against the fluid held."""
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


end_opening = {}
for spacing, layout in layouts.items():
    out, rows, col = run_scene(hydrofrac, scene, "-mesh_file", layout, "-time_end", str(END),
                               "-output_fields_interval", "5", prefix=f"hydrofrac_shale_{spacing:g}_", tail=600)
    frames = fractures(out, spacing)
    (inner_reach, inner_w), (outer_reach, outer_w) = frames[-1][1]
    print(f"S = {spacing:g} m, per frame (inner reach, opening | outer reach, opening): " +
          "; ".join(f"{i[0]:.1f} m {i[1] * 1e3:.2f} mm | {o[0]:.1f} m {o[1] * 1e3:.2f} mm" for _, (i, o) in frames))
    check(outer_reach > 10.0 and inner_reach < 0.5 * outer_reach,
          f"S = {spacing:g} m, t = {END:g} s: the outer fracture reaches {outer_reach:.1f} m past its notch (> 10), "
          f"the inner {inner_reach:.1f} m (< half)")
    check(outer_w > 2.0 * inner_w,
          f"S = {spacing:g} m: opening at the well, outer {outer_w * 1e3:.2f} mm against inner {inner_w * 1e3:.2f} mm "
          f"(> 2x)")
    widest = max(i[1] for _, (i, o) in frames)
    check(inner_w < 0.5 * widest, f"S = {spacing:g} m: the inner fracture is squeezed: {inner_w * 1e3:.3f} mm at the "
          f"end, {widest * 1e3:.2f} mm at its widest (< half)")
    end_opening[spacing] = inner_w
    check_balances(rows, col, mass_tolerance=1e-6)
    held = abs(col("crack_volume")[-1] - col("crack_volume")[0] - col("fracture_volume")[-1]) / col("fracture_volume")[-1]
    check(held < 0.05, f"S = {spacing:g} m: crack volume opened against the fluid the fractures hold: {held:.2e} "
          f"(tolerance 5e-2)")
check(end_opening[10.0] < end_opening[20.0],
      f"the tighter spacing squeezes the inner fracture more: {end_opening[10.0] * 1e3:.3f} mm at 10 m against "
      f"{end_opening[20.0] * 1e3:.3f} mm at 20 m")
sys.exit(1 if failures else 0)
