#!/usr/bin/python3
"""Does a change alter any result? Runs every scene in input/ to a short end time with one hydrofrac
binary, then compares two such runs: series.csv column by column, summary.json's numbers (wall times
and the option string aside) and every dataset of every frame of fields.h5, each as the largest
difference relative to the largest magnitude of the quantity.

    scene_regression.py run HYDROFRAC INPUT_DIR OUT [--only kgd,...] [--mpiexec MPIEXEC]
    scene_regression.py compare OUT_BEFORE OUT_AFTER [--tolerance 1e-12]

`run` also leaves OUT/<scene>/checkpoint.h5 (a run stopped by -time_max_steps), so that a binary of
another version can be asked to restart it: `restart HYDROFRAC INPUT_DIR OUT_BEFORE OUT` continues
each of those checkpoints and reports the exit code and the last line (a refusal must name the
version). Exit 0 when every scene agrees within the tolerance (compare) or ran (run)."""
import argparse
import csv
import json
import os
import subprocess
import sys

import h5py
import numpy as np

QUIET = ["-output_progress_interval", "0", "-output_plots", "0"]
# name: (scene file, extra options, field interval in s, steps before the checkpoint of `run`, ranks)
SCENES = {
    "borehole_breakdown": ("borehole_breakdown", ["-mech_mass_scaling_dt", "1e-6", "-mech_dt_safety", "0.8",
                                                  "-cavity_mass_rate", "100", "-time_end", "0.004"], "0.001", 2000, 1),
    "brazilian_disc": ("brazilian_disc", ["-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.8",
                                          "-time_end", "6e-4"], "2e-4", 2000, 1),
    "brazilian_contact": ("brazilian_disc", ["-effects_contact", "full", "-mech_mass_scaling_dt", "2e-7",
                                             "-mech_dt_safety", "0.8", "-time_end", "6e-4"], "2e-4", 2000, 1),
    "ghassemi_leakoff": ("ghassemi_leakoff", [], "3.1556e6", 4, 1),
    "ghassemi_leakoff_2_ranks": ("ghassemi_leakoff", [], "3.1556e6", 4, 2),
    "ghassemi_poroelastic": ("ghassemi_poroelastic", ["-time_end", "493087.5"], "197235", 2, 1),
    "granite_disc": ("granite_disc", ["-mesh_size", "0.003", "-mech_grains", "100", "-time_end", "6e-4"],
                     "2e-4", 2000, 1),
    "granite_disc_lubrication": ("granite_disc_lubrication", ["-mesh_size", "0.003", "-mech_grains", "100",
                                                              "-mech_mass_scaling_dt", "4e-8", "-time_end", "0.0016"],
                                 "4e-4", 900, 1),
    "kgd": ("kgd", ["-time_end", "0.012"], "0.004", 25, 1),
    "kgd_free": ("kgd_free", ["-mesh_refine_size", "0.02", "-mech_mass_scaling_dt", "1.4e-6", "-time_end", "0.008"],
                 "0.004", 20, 1),
    "kgd_viscous": ("kgd_viscous", ["-time_end", "0.012"], "0.004", 25, 1),
    "kgd_leakoff": ("kgd_leakoff", ["-time_end", "0.02"], "0.005", 50, 1),
    "kgd_leakoff_viscous": ("kgd_leakoff_viscous", ["-time_end", "0.02"], "0.005", 50, 1),
    "pressurised_crack": ("pressurised_crack", ["-time_end", "3"], "1", 2, 1),
    "shale_multistage": ("shale_multistage", ["-time_end", "5"], "1", 80, 1),
}
IGNORED_SUMMARY = {"wall_time", "options", "hydrofrac_version", "restarted_from"}


def command(args, out, ranks, mpiexec):
    prefix = [mpiexec, "-n", str(ranks), "--oversubscribe"] if ranks > 1 else []
    return prefix + args + ["-output_dir", out] + QUIET


def run_all(a):
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    failed = 0
    for name in selected(a.only):
        scene, extra, interval, stop, ranks = SCENES[name]
        base = [a.hydrofrac, "-scene", os.path.join(a.input_dir, scene + ".yaml"), *extra,
                "-output_fields_interval", interval]
        for out, args in ((os.path.join(a.out, name), base),
                          (os.path.join(a.out, name + "_stopped"), base + ["-time_max_steps", str(stop)])):
            done = subprocess.run(command(args, out, ranks, a.mpiexec), capture_output=True, text=True)
            tail = (done.stderr.strip().splitlines() or [""])[-1]
            print(f"{os.path.basename(out):32s} exit {done.returncode} {tail[:120]}", flush=True)
            failed += done.returncode != 0
    return 1 if failed else 0


def restart_all(a):
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    for name in selected(a.only):
        scene, extra, interval, stop, ranks = SCENES[name]
        checkpoint = os.path.join(a.before, name + "_stopped", "checkpoint.h5")
        args = [a.hydrofrac, "-scene", os.path.join(a.input_dir, scene + ".yaml"), *extra,
                "-output_fields_interval", interval, "-restart", checkpoint]
        done = subprocess.run(command(args, os.path.join(a.out, name + "_restarted"), ranks, a.mpiexec),
                              capture_output=True, text=True)
        tail = (done.stderr.strip().splitlines() or [""])[-1]
        print(f"{name:32s} restart exit {done.returncode} {tail[:160]}", flush=True)
    return 0


def selected(only):
    return only.split(",") if only else list(SCENES)


def relative(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return float("inf")
    if a.size == 0:
        return 0.0
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    scale = max(float(np.nanmax(np.abs(a))), 1e-300)
    return 0.0 if same.all() else float(np.nanmax(np.where(same, 0.0, np.abs(a - b))) / scale)


IGNORED_COLUMNS = set()  # --ignore: columns a change alters on purpose


def series_difference(da, db):
    def read(d):
        with open(os.path.join(d, "series.csv")) as f:
            rows = list(csv.reader(f))
        keep = [j for j, name in enumerate(rows[0]) if name not in IGNORED_COLUMNS]
        return [[r[j] for j in keep] for r in rows]
    ra, rb = read(da), read(db)
    if ra[0] != rb[0]:
        return float("inf"), "columns differ: " + " ".join(set(ra[0]) ^ set(rb[0]))
    if len(ra) != len(rb):
        return float("inf"), f"{len(ra) - 1} rows against {len(rb) - 1}"
    a = np.array([[float(v) for v in r] for r in ra[1:]])
    b = np.array([[float(v) for v in r] for r in rb[1:]])
    worst = max(((relative(a[:, j], b[:, j]), ra[0][j]) for j in range(a.shape[1])), default=(0.0, ""))
    return worst


def numbers(tree, prefix=""):
    if isinstance(tree, dict):
        for key, value in tree.items():
            if prefix == "" and key in IGNORED_SUMMARY:
                continue
            yield from numbers(value, prefix + "/" + key)
    elif isinstance(tree, (int, float)) and not isinstance(tree, bool):
        yield prefix, float(tree)
    else:
        yield prefix, str(tree)


def summary_difference(da, db):
    na = dict(numbers(json.load(open(os.path.join(da, "summary.json")))))
    nb = dict(numbers(json.load(open(os.path.join(db, "summary.json")))))
    if set(na) != set(nb):
        return float("inf"), "entries differ: " + " ".join(sorted(set(na) ^ set(nb)))
    worst = (0.0, "")
    for key, value in na.items():
        if isinstance(value, str):
            diff = 0.0 if value == nb[key] else float("inf")
        else:
            diff = relative([value], [nb[key]])
        worst = max(worst, (diff, key))
    return worst


def fields_difference(da, db):
    with h5py.File(os.path.join(da, "fields.h5"), "r") as fa, h5py.File(os.path.join(db, "fields.h5"), "r") as fb:
        if sorted(fa) != sorted(fb):
            return float("inf"), "groups differ: " + " ".join(set(fa) ^ set(fb))
        worst = (0.0, "")
        for group in fa:
            items_a = fa[group] if isinstance(fa[group], h5py.Group) else {group: fa[group]}
            items_b = fb[group] if isinstance(fb[group], h5py.Group) else {group: fb[group]}
            if sorted(items_a) != sorted(items_b):
                return float("inf"), f"{group}: datasets differ: " + " ".join(set(items_a) ^ set(items_b))
            for name in items_a:
                worst = max(worst, (relative(items_a[name][()], items_b[name][()]), f"{group}/{name}"))
            for key in fa[group].attrs:
                if np.issubdtype(np.asarray(fa[group].attrs[key]).dtype, np.number):
                    worst = max(worst, (relative(fa[group].attrs[key], fb[group].attrs.get(key, np.nan)),
                                        f"{group}@{key}"))
        return worst


def compare_all(a):
    failed = 0
    for name in sorted(os.listdir(a.before)):
        da, db = os.path.join(a.before, name), os.path.join(a.after, name)
        if not os.path.isdir(da) or name.endswith("_restarted"):
            continue
        if not os.path.isdir(db):
            print(f"{name:32s} missing in {a.after}")
            failed += 1
            continue
        parts = []
        for label, function in (("series", series_difference), ("summary", summary_difference),
                                ("fields", fields_difference)):
            try:
                diff, where = function(da, db)
            except (OSError, KeyError, ValueError) as e:
                diff, where = float("inf"), str(e)
            failed += diff > a.tolerance
            parts.append(f"{label} {diff:.1e}" + (f" ({where})" if diff > a.tolerance else ""))
        print(f"{name:32s} " + ", ".join(parts))
    print(f"{'all agree' if not failed else f'{failed} differences'} within {a.tolerance:g} relative")
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="what", required=True)
    for what, places in (("run", ["hydrofrac", "input_dir", "out"]),
                         ("restart", ["hydrofrac", "input_dir", "before", "out"])):
        r = sub.add_parser(what)
        for name in places:
            r.add_argument(name)
        r.add_argument("--only", default="", help="comma-separated scene names (default: all)")
        r.add_argument("--mpiexec", default="mpiexec")
    c = sub.add_parser("compare")
    c.add_argument("before")
    c.add_argument("after")
    c.add_argument("--tolerance", type=float, default=1e-12)
    c.add_argument("--ignore", default="", help="comma-separated series columns to leave out (changed on purpose)")
    a = parser.parse_args()
    IGNORED_COLUMNS.update(x for x in getattr(a, "ignore", "").split(",") if x)
    return {"run": run_all, "restart": restart_all, "compare": compare_all}[a.what](a)


if __name__ == "__main__":
    sys.exit(main())
