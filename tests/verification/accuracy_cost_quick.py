#!/usr/bin/python3
"""The reduced accuracy-cost study (benchmarks/accuracy_cost.py --quick): two rungs of each knob of the
fast problems (diffusion, Ghassemi with the closing aperture, Sneddon). For every knob that limits the
error at the problem's base setting, the finer (costlier) rung must have the smaller error. The study
must write its CSV, one PNG per problem and the markdown table. Wall times are printed, not asserted."""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, benchmark = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp(prefix="hydrofrac_accuracy_quick_")
done = subprocess.run(["/usr/bin/python3", benchmark, "--quick", "--out", out, hydrofrac],
                      capture_output=True, text=True, timeout=900)
print(done.stdout[-4000:], done.stderr[-2000:])
assert done.returncode == 0, f"the study exited {done.returncode}"


rows = list(csv.DictReader(open(os.path.join(out, "accuracy_cost.csv"))))
stopped = [f"{r['problem']} {r['knob']} {r['rung']}" for r in rows if r["note"]]
check(not stopped, f"every rung finished ({', '.join(stopped) or 'none stopped'})")
problems = sorted({r["problem"] for r in rows})
check(problems == ["diffusion", "ghassemi", "sneddon"], f"problems studied: {', '.join(problems)}")
for problem in problems:
    check(os.path.getsize(os.path.join(out, f"accuracy_cost_{problem}.png")) > 10000, f"{problem}: plot written")
    for knob in dict.fromkeys(r["knob"] for r in rows if r["problem"] == problem):
        coarse, fine = [r for r in rows if r["problem"] == problem and r["knob"] == knob]
        e0, e1 = float(coarse["error"]), float(fine["error"])
        text = (f"{problem}, {knob}: {coarse['rung']} -> {fine['rung']}: error {e0:.3e} -> {e1:.3e} "
                f"(wall {float(coarse['wall_s']):.3f} -> {float(fine['wall_s']):.3f} s)")
        if coarse["limiting"] == "True":
            check(e1 < 0.8 * e0, text + ", falls by at least 20 %")
        else:
            print("info " + text + " (not limiting at the base setting)")
table = open(os.path.join(out, "accuracy_cost.md")).read()
check(table.count("Cheapest accuracy") == 3, "markdown table names the cheapest knob of each problem")
sys.exit(1 if failures else 0)
