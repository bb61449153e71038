#!/usr/bin/python3
"""Wall time and error of verification cases at the test resolution and at a finer one: the KGD
toughness-dominated run (kgd scene) with and without selective mass scaling, and the path refined; the
Hubbert-Willis breakdown of the borehole scene (tests/verification/hubbert_willis.py) on the test's
earlier mesh (benchmarks/hubbert_willis_axis.geo) with and without.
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
E, NU, G = 10e9, 0.25, 2.81  # input/kgd.yaml
e_prime = E / (1 - NU * NU)
k_prime = 4 * math.sqrt(2 / math.pi) * math.sqrt(e_prime * G)

P_HW = 3 * 5e6 - 10e6 + 5e6  # input/borehole_breakdown.yaml: 3 sigma_h - sigma_H + T
hw_geo = os.path.join(root, "benchmarks", "hubbert_willis_axis.geo")
hw_base = ["-mesh_file", hw_geo, "-mech_fracture_energy_mode1", "4", "-time_end", "0.02"]


def kgd_errors(out):
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    worst_l = worst_w = 0.0
    for t in (0.03, 0.035, 0.04):
        r = min(rows, key=lambda r: abs(float(r["time"]) - t))
        v = float(r["injected_volume"])
        l_exact = 0.9324 * (e_prime * v / k_prime) ** (2 / 3)
        w_exact = 0.6828 * (k_prime ** 2 * v / e_prime ** 2) ** (1 / 3)
        worst_l = max(worst_l, abs(0.5 * float(r["fracture_length"]) / l_exact - 1))
        worst_w = max(worst_w, abs(float(r["well_opening"]) / w_exact - 1))
    return f"l {100 * worst_l:.1f} %, w0 {100 * worst_w:.1f} %"


def breakdown_error(out):
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    peak = max(float(r["cavity_pressure"]) for r in rows)
    return f"p_b {100 * (peak / P_HW - 1):+.1f} %"


kgd = os.path.join(root, "input", "kgd.yaml")
borehole = os.path.join(root, "input", "borehole_breakdown.yaml")
rungs = [  # name, scene, extra options, error
    ("kgd, test resolution (path h = 1 cm, mass scaled to a 7e-7 s step)", kgd, [], kgd_errors),
    ("kgd, no mass scaling (h = 1 cm)", kgd, ["-mech_mass_scaling_dt", "0"], kgd_errors),
    ("kgd, finer path (h = 5 mm, mass scaled to a 3.5e-7 s step)", kgd,
     ["-mesh_refine_size", "0.005", "-mech_mass_scaling_dt", "3.5e-7"], kgd_errors),
    ("Hubbert-Willis, test resolution (R / l_ch = 19.5, h = 1.5 mm, mass scaled to a 5e-7 s step)", borehole,
     hw_base + ["-mech_mass_scaling_dt", "5e-7", "-mech_dt_safety", "0.8"], breakdown_error),
    ("Hubbert-Willis, mass scaled to a 2e-7 s step", borehole,
     hw_base + ["-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.8"], breakdown_error),
    ("Hubbert-Willis, no mass scaling", borehole, hw_base, breakdown_error),
]
results = []
for name, scene, extra, error in rungs:
    out = tempfile.mkdtemp(prefix="hydrofrac_bench_")
    start = time.time()
    run = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                          "-output_plots", "0"] + extra, capture_output=True, text=True)
    wall = time.time() - start
    if run.returncode != 0:
        print(f"{name}: failed: {run.stderr.strip()}")
        continue
    steps = next((l.split()[1] for l in run.stdout.splitlines() if l.startswith("done:") and "steps to" in l), "?")
    results.append({"case": name, "wall_s": round(wall, 1), "explicit_steps": steps, "error": error(out)})
    print(results[-1], flush=True)
os.makedirs(os.path.join(root, "benchmarks", "results"), exist_ok=True)
with open(os.path.join(root, "benchmarks", "results", "verification_cases.csv"), "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=["case", "wall_s", "explicit_steps", "error"])
    writer.writeheader()
    writer.writerows(results)
print("| case | wall s | explicit steps | error |\n|---|---:|---:|---|")
for r in results:
    print(f"| {r['case']} | {r['wall_s']} | {r['explicit_steps']} | {r['error']} |")
