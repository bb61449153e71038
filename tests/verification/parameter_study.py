#!/usr/bin/python3
"""The parameter-study command (tools/python/study.py) on the kgd scene, shortened to 0.02 s: two injection
rates, run side by side. It must write one row per run and the six plots, and the physics must show:
at twice the rate the toughness-dominated fracture is longer, by about 2^(2/3) = 1.59 (K vertex,
l ~ (Q t)^(2/3)); asserted > 1.3. Bad study input must stop with a one-line message and exit 2."""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

study, hydrofrac, scene = sys.argv[1], sys.argv[2], sys.argv[3]
out = tempfile.mkdtemp(prefix="hydrofrac_study_")


done = subprocess.run(["/usr/bin/python3", study, "-scene", scene, "--vary", "flow_well_well=rate 1e-3;rate 2e-3",
                       "--jobs", "2", "--out", out, "--hydrofrac", hydrofrac, "--", "-time_end", "0.02",
                       "-output_plots", "0"], capture_output=True, text=True, timeout=600)
print(done.stdout[-2000:], done.stderr[-2000:])
check(done.returncode == 0, f"the study exits 0 ({done.returncode})")
rows = list(csv.DictReader(open(os.path.join(out, "study.csv"))))
check(len(rows) == 2 and all(r["status"] == "complete" for r in rows), f"{len(rows)} rows, all complete")
plots = [f for f in os.listdir(out) if f.startswith("study_") and f.endswith(".png")]
check(len(plots) == 6, f"{len(plots)} plots written (6 expected)")
by_rate = {r["flow_well_well"]: r for r in rows}
slow, fast = float(by_rate["rate 1e-3"]["fracture_length_m"]), float(by_rate["rate 2e-3"]["fracture_length_m"])
check(slow > 0 and fast / slow > 1.3, f"fracture length {slow:.3f} m at 1e-3 m2/s, {fast:.3f} m at 2e-3 m2/s: ratio "
      f"{fast / slow:.2f} (K vertex 1.59; required > 1.3)")
tensile = float(by_rate["rate 2e-3"]["broken_length_tensile_m"])
check(tensile > 0, f"broken length by mode in the table: tensile {tensile:.3f} m at 2e-3 m2/s")
for args, words in ((["--vary", "flow_viscosity"], "OPTION=V1;V2"),
                    (["--vary", "a=1", "--vary", "b=2", "--vary", "c=3"], "at most two"),
                    (["--vary", "a=1", "--jobs", "0"], "--jobs")):
    bad = subprocess.run(["/usr/bin/python3", study, "-scene", scene, "--hydrofrac", hydrofrac, "--out", out] + args,
                         capture_output=True, text=True, timeout=60)
    message = bad.stderr.strip().splitlines()[-1] if bad.stderr.strip() else ""
    # Bad input exits 2, as the hydrofrac command does (argparse's code too).
    check(bad.returncode == 2 and words in message, f"bad study input {' '.join(args)}: exit {bad.returncode} "
          f"(expected 2), '{message}'")
sys.exit(1 if failures else 0)
