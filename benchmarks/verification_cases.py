#!/usr/bin/python3
"""Wall time and error of verification cases at the test resolution and at a finer one: the KGD
toughness-dominated run (kgd scene) with and without selective mass scaling, and the path refined.
Writes benchmarks/results/verification_cases.csv and prints a markdown table.

    python3 benchmarks/verification_cases.py [build/hydrofrac]
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
hydrofrac = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "hydrofrac")
scene = os.path.join(root, "input", "kgd.yaml")
E, NU, G = 10e9, 0.25, 2.81  # input/kgd.yaml
e_prime = E / (1 - NU * NU)
k_prime = 4 * math.sqrt(2 / math.pi) * math.sqrt(e_prime * G)

rungs = [  # name, extra options
    ("kgd, test resolution (path h = 1 cm, mass scaled to a 7e-7 s step)", []),
    ("kgd, no mass scaling (h = 1 cm)", ["-mech_mass_scaling_dt", "0"]),
    ("kgd, finer path (h = 5 mm, mass scaled to a 3.5e-7 s step)", ["-mesh_refine_size", "0.005", "-mech_mass_scaling_dt", "3.5e-7"]),
]
results = []
for name, extra in rungs:
    out = tempfile.mkdtemp(prefix="hydrofrac_bench_")
    start = time.time()
    run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                          "-output_plots", "0"] + extra, capture_output=True, text=True)
    wall = time.time() - start
    if run.returncode != 0:
        print(f"{name}: failed: {run.stderr.strip()}")
        continue
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    worst_l = worst_w = 0.0
    for t in (0.03, 0.035, 0.04):
        r = min(rows, key=lambda r: abs(float(r["time"]) - t))
        v = float(r["injected_volume"])
        l_exact = 0.9324 * (e_prime * v / k_prime) ** (2 / 3)
        w_exact = 0.6828 * (k_prime ** 2 * v / e_prime ** 2) ** (1 / 3)
        worst_l = max(worst_l, abs(0.5 * float(r["fracture_length"]) / l_exact - 1))
        worst_w = max(worst_w, abs(float(r["well_opening"]) / w_exact - 1))
    steps = next((l.split()[1] for l in run.stdout.splitlines() if l.startswith("done:") and "steps to" in l), "?")
    results.append({"case": name, "wall_s": round(wall, 1), "explicit_steps": steps,
                    "length_error": round(worst_l, 4), "opening_error": round(worst_w, 4)})
    print(results[-1], flush=True)
os.makedirs(os.path.join(root, "benchmarks", "results"), exist_ok=True)
with open(os.path.join(root, "benchmarks", "results", "verification_cases.csv"), "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=["case", "wall_s", "explicit_steps", "length_error", "opening_error"])
    writer.writeheader()
    writer.writerows(results)
print("| case | wall s | explicit steps | worst l error | worst w0 error |\n|---|---:|---:|---:|---:|")
for r in results:
    print(f"| {r['case']} | {r['wall_s']} | {r['explicit_steps']} | {100 * r['length_error']:.1f} % | "
          f"{100 * r['opening_error']:.1f} % |")
