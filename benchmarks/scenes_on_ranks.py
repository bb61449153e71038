#!/usr/bin/python3
"""Wall time of whole scenes of the hydrofrac command on 1 and 2 MPI ranks (issue 19, item 6), one run
after the other, 1 2 1 2 ranks, so that both counts see the machine alike: the kgd scene (the flow
coupled to the mechanics, 0.04 s), shale_multistage (30 s) and the Brazilian disc (mechanics alone).
Per run: the wall time of the command, the mechanics' and the flow's share of the steps (summary.json),
and whether the two counts' series end alike (broken count, peak injection pressure).
Writes benchmarks/results/scenes_on_ranks.csv and prints a markdown table.

    python3 benchmarks/scenes_on_ranks.py [build/hydrofrac] [scene ...]
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
hydrofrac = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "hydrofrac")
scenes = sys.argv[2:] or ["kgd", "shale_multistage", "brazilian_disc"]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = tempfile.mkdtemp(prefix="hydrofrac_scenes_on_ranks_")
rows = []
for scene in scenes:
    for repeat in range(2):
        for ranks in (1, 2):
            out = os.path.join(work, f"{scene}_{ranks}_{repeat}")
            start = time.perf_counter()
            done = subprocess.run(["mpiexec", "-n", str(ranks), "--oversubscribe", hydrofrac, "-scene",
                                   os.path.join(root, "input", scene + ".yaml"), "-output_dir", out,
                                   "-output_progress_interval", "0", "-output_plots", "0"],
                                  capture_output=True, text=True, env=env)
            wall = time.perf_counter() - start
            if done.returncode != 0:
                sys.exit(f"{scene} on {ranks} rank(s): exit {done.returncode}\n{done.stderr[-800:]}")
            summary = json.load(open(os.path.join(out, "summary.json")))
            split = summary.get("wall_time", {})
            series = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
            peak = max((float(r["injection_pressure"]) for r in series if "injection_pressure" in r), default=0.0)
            rows.append({"scene": scene, "ranks": ranks, "repeat": repeat, "wall_s": f"{wall:.2f}",
                         "mechanics_s": f"{split.get('mechanics_s', float('nan')):.2f}",
                         "flow_s": f"{split.get('flow_s', float('nan')):.2f}",
                         "broken_count": series[-1].get("broken_count", ""), "peak_injection_pressure": f"{peak:.6g}"})
            print(rows[-1], flush=True)
results = os.path.join(root, "benchmarks", "results", "scenes_on_ranks.csv")
with open(results, "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
print("| scene | 1 rank (s) | 2 ranks (s) | speed-up | mechanics 1 / 2 (s) | flow 1 / 2 (s) | broken 1 / 2 |")
print("|---|---:|---:|---:|---:|---:|---:|")
for scene in scenes:
    one = [r for r in rows if r["scene"] == scene and r["ranks"] == 1]
    two = [r for r in rows if r["scene"] == scene and r["ranks"] == 2]
    speedups = " / ".join("%.2f" % (float(a["wall_s"]) / float(b["wall_s"])) for a, b in zip(one, two))
    print(f"| {scene} | {' / '.join(r['wall_s'] for r in one)} | {' / '.join(r['wall_s'] for r in two)} | "
          f"{speedups} | "
          f"{one[0]['mechanics_s']} / {two[0]['mechanics_s']} | {one[0]['flow_s']} / {two[0]['flow_s']} | "
          f"{one[0]['broken_count']} / {two[0]['broken_count']} |")
