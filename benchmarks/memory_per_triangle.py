#!/usr/bin/env python3
"""Peak resident memory of the explicit FDEM per triangle (issue 19 item 9).

Each size runs in a process of its own (the peak of a process only grows), on the unit square of
bench_explicit_throughput, with the crack law on every element (-fracturing). Two ways in:
  msh  the square meshed beforehand by the gmsh command line, read with -mesh_file: the run's own memory
  geo  meshed inside the run, as a scene with a .geo does: gmsh's mesher sets the peak
The marginal bytes per triangle between two sizes take out what does not grow with the mesh (PETSc,
the libraries). Written to benchmarks/results/memory_per_triangle.csv.

    python3 benchmarks/memory_per_triangle.py [--bench build/benchmarks/bench_explicit_throughput]
                                              [--sizes 5e4,2e5,1e6]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rows_table import write_rows  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SQUARE = """Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\nPoint(4) = {0, 1, 0};
Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};
Physical Curve("bottom") = {1};\nPhysical Curve("right") = {2};
Physical Curve("top") = {3};\nPhysical Curve("left") = {4};
Physical Surface("rock") = {1};
"""
TRIANGLES_TIMES_SIZE_SQUARED = 2.31  # bench_explicit_throughput's calibration (Frontal-Delaunay)


def run_bench(bench, folder, arguments):
    out = os.path.join(folder, "row.csv")
    subprocess.run([bench, *arguments, "-fracturing", "-steps", "10", "-repeats", "1", "-output", out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return next(csv.DictReader(f))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", default=os.path.join(ROOT, "build/benchmarks/bench_explicit_throughput"))
    parser.add_argument("--sizes", default="5e4,2e5,1e6")
    parser.add_argument("--output", default=os.path.join(ROOT, "benchmarks/results/memory_per_triangle.csv"))
    args = parser.parse_args()
    sizes = [float(s) for s in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory(prefix="hydrofrac_memory_") as folder:
        geo = os.path.join(folder, "square.geo")
        with open(geo, "w") as f:
            f.write(SQUARE)
        for way in ("msh", "geo"):
            previous = None
            for target in sizes:
                if way == "msh":
                    msh = os.path.join(folder, f"square_{target:g}.msh")
                    size = (TRIANGLES_TIMES_SIZE_SQUARED / target) ** 0.5
                    subprocess.run(["gmsh", geo, "-2", "-clmax", str(size), "-format", "msh4", "-o", msh],
                                   check=True, stdout=subprocess.DEVNULL)
                    row = run_bench(args.bench, folder, ["-mesh_file", msh])
                else:
                    row = run_bench(args.bench, folder, ["-sizes", f"{target:g}"])
                triangles, peak = int(row["triangles"]), int(row["peak_resident_bytes"])
                result = {"mesh": way, "triangles": triangles, "state_bytes_per_triangle": row["bytes_per_triangle"],
                          "peak_resident_MB": round(peak / 1e6, 1),
                          "resident_after_mesh_MB": round(int(row["resident_after_mesh_bytes"]) / 1e6, 1)}
                if previous:
                    marginal = (peak - previous[1]) / (triangles - previous[0])
                    result["marginal_peak_bytes_per_triangle"] = round(marginal)
                    result["marginal_over_state"] = round(marginal / float(row["bytes_per_triangle"]), 3)
                rows.append(result)
                previous = (triangles, peak)
                print(result, flush=True)
    write_rows(args.output, rows)


if __name__ == "__main__":
    main()
