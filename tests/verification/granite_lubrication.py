#!/usr/bin/python3
"""The granite disc with flowing fluid (granite_disc_lubrication.yaml, seed 001's viscosity factor) in the
reduced form of granite_disc.py (500 grains, h = 1.5 mm, 3 ms): water, then a fluid 1000 times as
viscous, pumped into the central hole (a borehole well: the hole stores V c_f, its wall takes the
pressure) and on along cubic-law fractures. Checked:
  - water breaks the disc down (the pressure falls under half its peak), starting at the hole;
  - the viscous fluid breaks down later and at a higher pressure (it lags in the new cracks, whose
    void holds vapour at the cavitation pressure);
  - the fluid does no more work on the rock than the pump did on the fluid (the cavitation limit:
    an uncapped suction on opening faces pumped 8 times as much in), and never pulls below it;
  - the flow's mass balance and the energy balance at every step."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, check_balances, failures, run_scene  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
HOLE, H = 0.003, 0.0015  # m
REDUCED = ["-mesh_size", str(H), "-mech_grains", "500", "-time_end", "0.003", "-mech_mass_scaling_dt", "4e-8",
           "-output_fields_interval", "1e-4"]


def first_break_radius(out):
    with h5py.File(f"{out}/fields.h5", "r") as f:
        xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
        middle = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
        for name in sorted(k for k in f if k.startswith("frame_")):
            broken = f[name]["crack_state"][:] == 2
            if np.any(broken):
                return float(np.min(np.hypot(middle[broken, 0], middle[broken, 1])))
    return float("inf")


peaks = {}
for viscosity in (1e-3, 1.0):
    out, rows, col = run_scene(hydrofrac, scene, *REDUCED, "-flow_viscosity", str(viscosity),
                               prefix=f"hydrofrac_granite_flow_{viscosity:g}_", tail=700)
    pressure, time = col("injection_pressure"), col("time")
    peak = int(np.argmax(pressure))
    peaks[viscosity] = (pressure[peak], time[peak])
    print(f"viscosity {viscosity:g} Pa s: peak {pressure[peak] / 1e6:.2f} MPa at {time[peak] * 1e3:.3f} ms, "
          f"{pressure[-1] / 1e6:.2f} MPa at the end, {col('broken_count')[-1]:.0f} elements broken")
    pump = float(np.sum(pressure[1:] * np.diff(col("injected_volume"))))
    fluid = col("fluid_work")[-1]
    check(fluid < pump, f"viscosity {viscosity:g} Pa s: the fluid's work on the rock {fluid:.2f} J/m is less than the "
          f"pump's on the fluid {pump:.2f} J/m")
    check_balances(rows, col)
    with h5py.File(f"{out}/fields.h5", "r") as f:
        lowest = min(float(np.min(f[k]["fracture_pressure"][:])) for k in f if k.startswith("frame_"))
    check(lowest > -1.01e5, f"viscosity {viscosity:g} Pa s: no fracture pressure in any frame falls below the "
          f"cavitation pressure -0.1 MPa: lowest {lowest / 1e6:.4f} MPa (> -0.101)")
    if viscosity == 1e-3:
        check(pressure[-1] < 0.5 * pressure[peak], f"water breaks the disc down: {pressure[-1] / 1e6:.2f} MPa at the "
              f"end against {pressure[peak] / 1e6:.2f} MPa at the peak (< half)")
        radius = first_break_radius(out)
        check(radius < HOLE + 2 * H, f"the first broken elements start {1e3 * (radius - HOLE):.2f} mm from the hole "
              f"wall (within 2 h = 3 mm)")
    if viscosity == 1.0:
        check(pressure[-1] < 0.9 * pressure[peak], f"the viscous fluid breaks the disc down too: "
              f"{pressure[-1] / 1e6:.2f} MPa at the end against {pressure[peak] / 1e6:.2f} MPa at the peak (< 0.9)")
        vapour = col("vapour_volume")
        check(np.max(vapour) > 0.0 and np.all(vapour >= -1e-12 * np.max(vapour)),
              f"the viscous fluid lags: the new cracks held up to {np.max(vapour):.3e} m2 of vapour (> 0), never "
              f"less than none")
(water, water_time), (viscous, viscous_time) = peaks[1e-3], peaks[1.0]
check(viscous > 1.05 * water and viscous_time > water_time,
      f"the viscous fluid breaks down later and higher: {viscous / 1e6:.2f} MPa at {viscous_time * 1e3:.3f} ms against "
      f"{water / 1e6:.2f} MPa at {water_time * 1e3:.3f} ms (> 1.05 x)")
sys.exit(1 if failures else 0)
