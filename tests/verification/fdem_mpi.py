#!/usr/bin/python3
"""The FDEM mechanics of the hydrofrac command on two MPI ranks (issue 19, items 1, 4 and 5): the
Brazilian disc, squeezed until it splits, gives on two ranks' pieces the fields and series of one
rank. Each rank books its own triangles' nodes and each crack element once; the Lanczos step sums
in twice the double precision, so the two runs do the same arithmetic: every field of every frame,
the crack states (which elements broke by then) included, within 1e-10 of its largest value (the
issue's requirement for elastic runs; here it holds through the breakage), the series' energies,
reactions and broken counts likewise, and the energy balance error, a ratio of sums whose order
differs, within 1e-10 of the energy put in. Bad input on two ranks gives one message, exit 2."""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

mpiexec, hydrofrac, scene = sys.argv[1], sys.argv[2], sys.argv[3]
kgd_scene = os.path.join(os.path.dirname(scene), "kgd.yaml")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = tempfile.mkdtemp(prefix="hydrofrac_fdem_mpi_")
TOLERANCE = 1e-10
# A coarser disc (2106 triangles) through its first breakages (from 5.7e-4 s) to 42 broken elements.
extra = ["-mesh_size", "0.0015", "-time_end", "1e-3", "-output_fields_interval", "5e-5",
         "-output_progress_interval", "0", "-output_plots", "0"]


def run(ranks, out, options):
    return subprocess.run([mpiexec, "-n", str(ranks), "--oversubscribe", hydrofrac, "-scene"] + options +
                          ["-output_dir", out], capture_output=True, text=True, timeout=300, env=env)


def frames(out):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        return {f"{frame}/{name}": f[frame][name][:] for frame in f if frame.startswith("frame_") for name in f[frame]}


results = {}
for ranks in (1, 2):
    out = os.path.join(work, f"ranks{ranks}")
    done = run(ranks, out, [scene] + extra)
    print(done.stdout[-1500:], done.stderr[-800:])
    assert done.returncode == 0, f"{ranks} rank(s): exit {done.returncode}"
    assert ranks == 1 or "decomposed on 2 ranks" in done.stdout
    results[ranks] = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))

failures = []
fields1, fields2 = results[1][0], results[2][0]
assert fields1.keys() == fields2.keys(), "the two runs wrote different frames or fields"
worst_field, worst_name = 0.0, ""
for name, values in fields1.items():
    scale = np.abs(values).max()
    error = np.abs(values - fields2[name]).max() / scale if scale > 0 else np.abs(fields2[name]).max()
    if error > worst_field:
        worst_field, worst_name = error, name
last = sorted(k for k in fields1 if k.endswith("crack_state"))[-1]
broken = int((fields1[last] == 2).sum())
print(f"fields: {len(fields1)} arrays in {len(fields1) // 8} frames, worst {worst_field:.2e} of its largest value "
      f"({worst_name or 'all equal'}; tolerance {TOLERANCE:g}); {broken} elements broken in the last frame")
if worst_field > TOLERANCE:
    failures.append("fields")
if broken < 10:
    failures.append(f"only {broken} elements broke: the check did not reach the breakage")

rows1, rows2 = results[1][1], results[2][1]
assert len(rows1) == len(rows2) and rows1[0].keys() == rows2[0].keys()
energy_scale = max(abs(float(r["external_work"])) for r in rows1)
worst_series, worst_column = 0.0, ""
for column in rows1[0]:
    a = np.array([float(r[column]) for r in rows1])
    b = np.array([float(r[column]) for r in rows2])
    # the balance error is a ratio to the energy put in; the rest against their own largest value
    scale = 1.0 if column == "energy_balance_error" else np.abs(a).max()
    error = np.abs(a - b).max() / scale if scale > 0 else np.abs(b).max()
    if error > worst_series:
        worst_series, worst_column = error, column
first_break = next((r["time"] for r in rows1 if float(r["broken_count"]) > 0), None)
print(f"series: {len(rows1)} rows, worst {worst_series:.2e} ({worst_column or 'all equal'}; tolerance {TOLERANCE:g}); "
      f"first breakage at t = {first_break} s, broken {rows1[-1]['broken_count']} / {rows2[-1]['broken_count']}, "
      f"external work {energy_scale:.4g} J/m")
if worst_series > TOLERANCE or rows1[-1]["broken_count"] != rows2[-1]["broken_count"]:
    failures.append("series")

# Bad input on two ranks: one message (rank 0's), exit 2.
for what, options in (("a coupled scene", [kgd_scene]),
                      ("a checkpoint", [scene, "-checkpoint_interval", "1e-4"])):
    done = run(2, os.path.join(work, "refused"), options)
    messages = [line for line in done.stderr.splitlines() if line.startswith("hydrofrac: error:")]
    print(f"{what} on 2 ranks: exit {done.returncode}, {len(messages)} message(s): {messages[:1]}")
    if done.returncode != 2 or len(messages) != 1:
        failures.append(what)

print("FAILED: " + ", ".join(failures) if failures else "passed")
sys.exit(1 if failures else 0)
