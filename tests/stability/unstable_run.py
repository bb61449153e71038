#!/usr/bin/python3
"""A run forced above the stable step (-mech_dt_safety 1.1 with the override) must stop with a
message naming the step and the quantity, exit non-zero, mark summary.json failed, and leave
fields.h5/xmf readable with only finite values (the last good frames). Then a slow instability
(-mech_dt_safety 1.02: the highest mode gains about 1.5 x a step from rounding): the energy-balance guard
(-mech_max_energy_error, default 0.5 of the energy put in) must stop it, naming the balance, before the
energy blow-up guard (100 x the energy put in) would, which it does when the balance guard is off."""
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_unstable_")
run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-mesh_size", "0.002", "-time_end", "2e-4",
                      "-mech_damping_critical", "0", "-mech_dt_safety", "1.1", "-mech_dt_allow_unstable",
                      "-output_fields_interval", "1e-6", "-output_progress_interval", "0"],
                     capture_output=True, text=True, timeout=300)
lines = [l for l in run.stderr.splitlines() if l.strip()]
print(f"exit {run.returncode}: {lines}")


check(run.returncode == 3, f"exit code 3 (instability), got {run.returncode}")
check(len(lines) == 1 and re.search(r"unstable at step \d+", lines[0]) is not None, "one line naming the step")
check(len(lines) == 1 and "energy" in lines[0] and "-mech_dt_safety" in lines[0], "names the quantity and a hint")
summary = json.load(open(os.path.join(out, "summary.json")))
check(summary["status"] == "failed" and "unstable" in summary.get("message", ""), f"summary status {summary['status']}")
frames = ET.parse(os.path.join(out, "fields.xmf")).getroot().find("Domain").find("Grid").findall("Grid")
with h5py.File(os.path.join(out, "fields.h5"), "r") as h5:
    finite = True
    for frame in frames:
        for attribute in frame.findall("Attribute"):
            path = attribute.find("DataItem").text.split(":", 1)[1]
            finite &= bool(np.all(np.isfinite(h5[path][:])))
check(len(frames) >= 1 and finite, f"{len(frames)} frames kept, all finite")


def slow_run(*extra):
    folder = tempfile.mkdtemp(prefix="hydrofrac_slow_")
    done = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", folder, "-mesh_size", "0.002", "-time_end", "2e-4",
                           "-mech_damping_critical", "0", "-mech_dt_safety", "1.02", "-mech_dt_allow_unstable",
                           "-output_progress_interval", "0", *extra], capture_output=True, text=True, timeout=300)
    message = [l for l in done.stderr.splitlines() if l.strip()]
    step = re.search(r"unstable at step (\d+)", message[0]) if len(message) == 1 else None
    print(f"dt_safety 1.02 {' '.join(extra)}: exit {done.returncode}: {message}")
    return done.returncode, message[0] if message else "", int(step.group(1)) if step else -1


code, message, balance_step = slow_run()
check(code == 3 and "energy balance is off" in message and "-mech_dt_safety" in message,
      f"slow instability: exit {code}, stopped by the energy balance at step {balance_step}, the hint names -mech_dt_safety")
code, message, blowup_step = slow_run("-mech_max_energy_error", "0")
check(code == 3 and "energy blow-up" in message and 0 < balance_step < blowup_step,
      f"without the balance guard the blow-up guard stops it later: step {blowup_step} against {balance_step}")
sys.exit(1 if failures else 0)
