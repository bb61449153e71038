#!/usr/bin/python3
"""Monitoring points (-probe_points): a probe reads the state at the mesh vertex nearest its point.
- flow only (ghassemi_leakoff): a probe at the injection well reads the injection pressure, exactly
  (the same vertex: difference 0 within 1e-12 relative); a probe along the fracture reads a pressure
  between the extraction well's (0) and the injection well's, as in any steady injection between two
  wells (the pressure falls monotonically from source to sink);
- coupled (kgd, dynamic): a probe at the well reads the injection pressure exactly, and the probes'
  displacements are the mean of the FDEM nodes of their vertex in the last frame of fields.h5 (a coupled
  row and the last frame hold the same state, after the last coupling step), within 1e-12 of the largest
  displacement (series.csv keeps 12 significant digits).
  (A mechanics-only row carries the time of its energy evaluation, one explicit step before the state
  it is written after, so that run is not the place to compare a row with a frame.)
- bad input: a malformed list, a repeated name and a point outside the mesh exit 2 with one line naming
  -probe_points."""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, input_dir = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp(prefix="hydrofrac_probe_")
QUIET = ["-output_progress_interval", "0", "-output_plots", "0"]


def run(args, out):
    done = subprocess.run([hydrofrac, *args, "-output_dir", out, *QUIET], capture_output=True, text=True, timeout=600)
    print(done.stdout[-600:], done.stderr[-400:])
    return done


def last_row(out):
    with open(os.path.join(out, "series.csv")) as f:
        return list(csv.DictReader(f))[-1]


flow = os.path.join(work, "flow")
done = run(["-scene", os.path.join(input_dir, "ghassemi_leakoff.yaml"), "-time_max_steps", "3",
            "-probe_points", "well 0 0; along 300 0"], flow)
check(done.returncode == 0, f"flow-only run with probes completes (exit {done.returncode})")
if done.returncode == 0:
    row = last_row(flow)
    p_well, p_probe, p_along = (float(row[k]) for k in ("injection_pressure", "probe_well_pressure", "probe_along_pressure"))
    diff = abs(p_probe - p_well) / abs(p_well)
    check(diff <= 1e-12, f"probe at the well reads the injection pressure: {p_probe:.6e} against {p_well:.6e} Pa "
                         f"(relative difference {diff:.1e}, tolerance 1e-12)")
    check(0.0 <= p_along <= p_well, f"probe along the fracture: 0 <= {p_along:.6e} <= {p_well:.6e} Pa")

mech = os.path.join(work, "coupled")
done = run(["-scene", os.path.join(input_dir, "kgd.yaml"), "-time_end", "0.002",
            "-probe_points", "well 0 0; side 0 0.05"], mech)
check(done.returncode == 0, f"coupled run with probes completes (exit {done.returncode})")
if done.returncode == 0:
    row = last_row(mech)
    with h5py.File(os.path.join(mech, "fields.h5"), "r") as f:
        geometry = f["mesh"]["xy"][()]  # reference positions of the FDEM nodes
        displacement = f[sorted(k for k in f if k.startswith("frame_"))[-1]]["displacement"][()]
    diff = abs(float(row["probe_well_pressure"]) - float(row["injection_pressure"])) / abs(float(row["injection_pressure"]))
    check(diff <= 1e-12, f"coupled: probe at the well reads the injection pressure (relative difference {diff:.1e})")
    for name, (x, y) in (("well", (0.0, 0.0)), ("side", (0.0, 0.05))):
        at = np.hypot(geometry[:, 0] - x, geometry[:, 1] - y)
        nodes = np.flatnonzero(at <= at.min() + 1e-12)
        expected = displacement[nodes, :2].mean(axis=0)
        got = np.array([float(row[f"probe_{name}_ux"]), float(row[f"probe_{name}_uy"])])
        scale = max(float(np.max(np.abs(displacement[:, :2]))), 1e-300)
        diff = float(np.max(np.abs(got - expected)) / scale)
        check(diff <= 1e-12, f"probe {name}: displacement {got} against the mean of its {nodes.size} nodes in the last "
                             f"frame {expected} (difference {diff:.1e} of the largest, tolerance 1e-12)")

for case, value in (("malformed", "well 0"), ("repeated name", "a 0 0; a 1 1"), ("outside the mesh", "far 1e6 0")):
    done = run(["-scene", os.path.join(input_dir, "ghassemi_leakoff.yaml"), "-probe_points", value],
               os.path.join(work, "bad"))
    lines = [l for l in done.stderr.splitlines() if l.strip()]
    check(done.returncode == 2 and len(lines) == 1 and "-probe_points" in lines[0],
          f"{case}: exit {done.returncode}, {len(lines)} line(s): {lines[-1] if lines else ''}")

sys.exit(1 if failures else 0)
