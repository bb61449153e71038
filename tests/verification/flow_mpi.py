#!/usr/bin/python3
"""The flow on two MPI ranks (PT-Scotch partition) gives the answer of one rank within the solver
tolerance: the Ghassemi scene with Darcy leak-off, compared field by field and in series.csv."""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

mpiexec, hydrofrac, scene = sys.argv[1], sys.argv[2], sys.argv[3]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = tempfile.mkdtemp(prefix="hydrofrac_mpi_")
extra = ["-effects_leakoff", "darcy", "-flow_leakoff_rate", "0", "-flow_permeability", "2.5e-16",
         "-flow_storage", "1.136e-5", "-flow_ksp_rtol", "1e-12", "-output_progress_interval", "0"]
results = {}
for ranks in (1, 2):
    out = os.path.join(work, f"ranks{ranks}")
    run = subprocess.run([mpiexec, "-n", str(ranks), "--oversubscribe", hydrofrac, "-scene", scene,
                          "-output_dir", out] + extra, capture_output=True, text=True, timeout=300, env=env)
    print(run.stdout[-800:], run.stderr[-800:])
    assert run.returncode == 0, f"{ranks} rank(s): exit {run.returncode}"
    assert f"on {ranks} rank(s)" in run.stdout
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        last = sorted(k for k in f if k.startswith("frame_"))[-1]
        pressure = f[last]["pressure"][:]
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    results[ranks] = (pressure, rows[-1])
p1, p2 = results[1][0], results[2][0]
field_error = np.abs(p1 - p2).max() / np.abs(p1).max()
series_error = max(abs(float(results[1][1][k]) - float(results[2][1][k])) / max(abs(float(results[1][1][k])), 1e-30)
                   for k in ("injection_pressure", "matrix_volume", "outflow_volume", "leaked_volume"))
print(f"2 ranks against 1: pressure field max difference {field_error:.2e} of max p; series {series_error:.2e} "
      f"(tolerance 1e-8, solver rtol 1e-12)")
print(f"mass balance: 1 rank {results[1][1]['mass_balance_error']}, 2 ranks {results[2][1]['mass_balance_error']}")
sys.exit(0 if field_error < 1e-8 and series_error < 1e-8 else 1)
