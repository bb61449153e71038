#!/usr/bin/python3
"""Grains whose boundaries are real against grains drawn on the triangles (issue 17, item 7), on the
same 75 mm granite disc pressurised from its 6 mm hole (input/granite_disc.yaml's minerals, strengths
and pump): 150 grains (about 5.5 mm) on the same element size, three grain seeds each.

- conforming: input/granite_disc_grains.yaml, the Voronoi edges cut into the geometry (-mesh_grains),
  the mineral-pair strengths on the grain boundaries, a grain's inside as strong as its same-mineral
  contact, so every crack element is as strong as in the per-triangle model and only the grain
  boundaries' shape differs;
- per-triangle: input/granite_disc.yaml with -mech_grains 150 at the same element size, each triangle
  the grain of the seed nearest its centroid (zig-zag boundaries of mesh edges);
- conforming, strong grains: as conforming with the grains' insides twice as strong as their contacts
  (the grain-based models' stronger blocks; UDEC's are unbreakable).

Per run: the breakdown (peak) pressure and its time, the broken length, the intergranular share of
the crack-element length and of the broken length, and the broken length by contact (mineral pair,
inside a grain or between two). Writes benchmarks/results/granite_grains.csv and prints a markdown table.

    python3 benchmarks/granite_grains.py [build/hydrofrac] [--jobs 2] [--grains 150] [--seeds 1,2,3]
"""
import csv
import os
import subprocess
import sys
import time

import numpy as np
from rows_table import benchmark_arguments, run_all, run_row

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tools", "python"))
import grain_cracks  # noqa: E402

MINERALS, FRACTIONS = ["biotite", "quartz", "feldspar"], [0.10, 0.35, 0.55]
SAME_MINERAL = {"biotite": (4e6, 12e6), "quartz": (12e6, 36e6), "feldspar": (9e6, 27e6)}  # input/granite_disc.yaml
AREA = np.pi * (0.0375 ** 2 - 0.003 ** 2)


def element_size(grains):
    """The conforming grains' element size (src/mesh/grains.cpp: 0.7 of the mean spacing over 5), or the
    scene's 0.8 mm where that is finer."""
    return min(0.0008, 0.7 * np.sqrt(AREA / grains) / 5.0)


def run(case, hydrofrac, work, grains):
    kind, seed = case
    out = os.path.join(work, f"{kind}_{seed}")
    common = ["-time_end", "0.003", "-output_fields_interval", "1e-4", "-output_dir", out,
              "-output_progress_interval", "0", "-output_plots", "0"]
    if kind == "per-triangle":
        command = [hydrofrac, "-scene", os.path.join(root, "input", "granite_disc.yaml"), "-mech_grains", str(grains),
                   "-mech_grain_seed", str(seed), "-mesh_size", f"{element_size(grains):.6g}"]
    else:
        command = [hydrofrac, "-scene", os.path.join(root, "input", "granite_disc_grains.yaml"), "-mesh_grains",
                   str(grains), "-mesh_grain_seed", str(seed), "-mech_grain_seed", str(seed)]
        if kind == "strong grains":
            for mineral, (tensile, cohesion) in SAME_MINERAL.items():
                command += [f"-mech_region_{mineral}_tensile_strength", str(2 * tensile),
                            f"-mech_region_{mineral}_cohesion", str(2 * cohesion)]
    start = time.time()
    done = subprocess.run(command + common, capture_output=True, text=True)
    return case, out, done, time.time() - start


def summarise(case, out, done, wall):
    kind, seed = case
    row = run_row(f"{kind} seed {seed}", done, wall, kind=kind, seed=seed)
    if done.returncode != 0:
        return row
    series = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    pressure = np.array([float(r["cavity_pressure"]) for r in series])
    peak = int(np.argmax(pressure))
    result = grain_cracks.summary(out, MINERALS, FRACTIONS)
    inter_all, inter_broken, broken = grain_cracks.inter_share(result["table"])
    row.update(breakdown_MPa=round(pressure[peak] / 1e6, 2), breakdown_ms=round(float(series[peak]["time"]) * 1e3, 3),
               end_MPa=round(pressure[-1] / 1e6, 2), triangles=len(result["mesh"]["triangles"]),
               broken_mm=round(1e3 * broken, 1), inter_length_share=round(inter_all, 4),
               inter_broken_share=round(inter_broken, 3))
    if "across" in result:
        row.update(min_elements_across=round(float(result["across"].min()), 2),
                   straight_boundaries=f"{result['straight']}/{result['boundaries']}")
    for (contact, where), (_, cracked) in sorted(result["table"].items()):
        row[f"broken_{contact}_{where}_mm"] = round(1e3 * cracked, 2)
    return row


def main():
    def extra(parser):
        parser.add_argument("--grains", type=int, default=150)
        parser.add_argument("--seeds", default="1,2,3")
    args, work = benchmark_arguments(root, "hydrofrac_granite_grains_", extra)
    seeds = [int(s) for s in args.seeds.split(",")]
    cases = [(kind, s) for s in seeds for kind in ("conforming", "per-triangle", "strong grains")]
    run_all(cases, lambda c: run(c, args.hydrofrac, work, args.grains), summarise, args.jobs,
            os.path.join(root, "benchmarks", "results", "granite_grains.csv"))


if __name__ == "__main__":
    main()
