#!/usr/bin/python3
"""The coupled scene from the command line (pressurised_crack): it runs, the pressure at the well is
positive, the flow's mass balance holds at every coupling step, the crack volume the mechanics
opened differs from what the flow stored only by the split's one-step lag (which halves with the
coupling step), and the fields carry the fluid pressure on the crack elements."""
import csv
import os
import subprocess
import sys
import tempfile

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_coupled_")


def run(dt):
    out = tempfile.mkdtemp(prefix="hydrofrac_coupled_")
    done = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                           "-couple_dt", str(dt)], capture_output=True, text=True, timeout=600)
    print(done.stdout[-1200:], done.stderr[-1200:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    return out, list(csv.DictReader(open(f"{out}/series.csv")))


mismatch = {}
for dt in (1.0, 0.5):
    out, rows = run(dt)
    pressure = [float(r["injection_pressure"]) for r in rows[1:]]
    balance = max(float(r["mass_balance_error"]) for r in rows)
    stored = float(rows[-1]["fracture_volume"])
    opened = float(rows[-1]["crack_volume"]) - float(rows[0]["crack_volume"])
    mismatch[dt] = opened / stored - 1
    check(len(rows) == round(10 / dt) + 1, f"dt = {dt} s: {len(rows) - 1} coupling steps")
    check(all(p > 0 for p in pressure), f"dt = {dt} s: well pressure positive, {min(pressure):.4e} to {max(pressure):.4e} Pa")
    check(balance < 1e-9, f"dt = {dt} s: mass balance at every step, worst {balance:.2e} (tolerance 1e-9)")
    print(f"dt = {dt} s: crack volume opened by the mechanics {opened:.5e} m2, stored by the flow {stored:.5e} m2 "
          f"({mismatch[dt] * 100:+.2f} %: the split lags the mechanics' response by one step)")
check(abs(mismatch[0.5]) < 0.6 * abs(mismatch[1.0]),
      f"the lag falls with the coupling step: {mismatch[1.0] * 100:+.2f} % -> {mismatch[0.5] * 100:+.2f} % "
      f"(first order: ratio {mismatch[1.0] / mismatch[0.5]:.2f}, required > 1/0.6)")
with h5py.File(f"{out}/fields.h5", "r") as f:
    last = sorted(k for k in f if k.startswith("frame_"))[-1]
    fracture = f[last]["fracture_pressure"][:]
check(fracture.max() > 0, f"fracture_pressure on the crack grid, up to {fracture.max():.4e} Pa")
for png in ("pressure.png", "fracture_map.png"):
    path = f"{out}/{png}"
    ok = os.path.exists(path) and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    check(ok, f"{png} drawn with the run ({os.path.getsize(path) if os.path.exists(path) else 0} bytes)")
if failures:
    sys.exit(f"{len(failures)} check(s) failed")
