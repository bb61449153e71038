#!/usr/bin/python3
"""Parameter study: run a scene over the values of one or two options, on the available cores, and
compare the runs in a CSV table and in plots (breakdown pressure, fracture length, broken length by
mode, leaked volume).

    python3 tools/python/study.py -scene input/kgd.yaml --vary "flow_well_well=rate 1e-3;rate 2e-3" \\
        [--vary "mech_damping_critical=1e-3;2e-3"] [--jobs N] [--out DIR] [--hydrofrac build/hydrofrac] \\
        [-- extra hydrofrac options]

Each --vary is OPTION=V1;V2;... (the option without its leading dash; values separated by ';', so a
value may hold spaces and commas, e.g. "mech_insitu_stress=-10e6,-5e6,0;-20e6,-5e6,0"). With two, every
pair is run. Writes DIR/study.csv and DIR/study_<metric>.png; each run keeps its own folder DIR/run_<k>.
Without --hydrofrac, the binary beside this script is used: PREFIX/bin/hydrofrac when installed
(PREFIX/share/hydrofrac/python/study.py), build/hydrofrac from the build tree's copy or from
tools/python, else hydrofrac on the PATH."""
import argparse
import concurrent.futures
import csv
import itertools
import json
import math
import os
import shutil
import subprocess
import sys
import time

METRICS = [  # column, axis label
    ("breakdown_pressure_Pa", "breakdown (peak) pressure (Pa)"),
    ("fracture_length_m", "fracture length at the end (m)"),
    ("broken_length_tensile_m", "broken length, tensile (m)"),
    ("broken_length_shear_m", "broken length, shear (m)"),
    ("broken_length_mixed_m", "broken length, mixed (m)"),
    ("leaked_volume_m2", "leaked volume (m2 per m)"),
]


def bad_input(message):
    """Bad study input: one line naming what is wrong, and exit 2 (as the hydrofrac command does)."""
    print(f"study: error: {message}", file=sys.stderr)
    sys.exit(2)


def parse_vary(text):
    if "=" not in text:
        bad_input(f"--vary '{text}': expected OPTION=V1;V2;...")
    name, values = text.split("=", 1)
    values = [v.strip() for v in values.split(";") if v.strip()]
    if not name.strip() or not values:
        bad_input(f"--vary '{text}': expected OPTION=V1;V2;... with at least one value")
    return name.strip().lstrip("-"), values


def final_series(path):
    """The last row of series.csv, as floats where they parse."""
    rows = list(csv.DictReader(open(path)))
    if not rows:
        return {}
    out = {}
    for key, value in rows[-1].items():
        try:
            out[key] = float(value)
        except (TypeError, ValueError):
            pass
    return out


def metrics(out_dir):
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    last = final_series(os.path.join(out_dir, "series.csv")) if os.path.exists(os.path.join(out_dir, "series.csv")) else {}
    broken = summary.get("broken_length_m", {})
    length = last.get("fracture_length", last.get("wet_length", sum(broken.values()) if broken else math.nan))
    flow = summary.get("flow", {})
    return {
        "status": summary.get("status", "?"),
        "breakdown_pressure_Pa": summary.get("peak_pressure_Pa", math.nan),
        "breakdown_time_s": summary.get("peak_pressure_time_s", math.nan),
        "fracture_length_m": length,
        "broken_length_tensile_m": broken.get("tensile", math.nan),
        "broken_length_shear_m": broken.get("shear", math.nan),
        "broken_length_mixed_m": broken.get("mixed", math.nan),
        "leaked_volume_m2": flow.get("leaked_volume_m2", 0.0 if "flow" in summary else math.nan),
        "injected_volume_m2": flow.get("injected_volume_m2", math.nan),
        "wall_s": sum(summary.get("wall_time", {}).get(k, 0.0) for k in ("mesh_s", "setup_s", "mechanics_s", "flow_s",
                                                                          "output_s")),
    }


def run_one(job):
    k, hydrofrac, scene, settings, extra, out_root = job
    out_dir = os.path.join(out_root, f"run_{k}")
    command = [hydrofrac, "-scene", scene]
    for name, value in settings:
        command += [f"-{name}", value]
    command += list(extra) + ["-output_dir", out_dir, "-output_progress_interval", "0"]
    start = time.time()
    done = subprocess.run(command, capture_output=True, text=True)
    row = {"run": k, **{name: value for name, value in settings}}
    if os.path.exists(os.path.join(out_dir, "summary.json")):
        row.update(metrics(out_dir))
    else:
        row["status"] = "failed"
    if done.returncode != 0:
        row["status"] = f"stopped (exit {done.returncode}): {done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ''}"
    row["elapsed_s"] = round(time.time() - start, 2)
    return row


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def plot(rows, varies, out_root):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    (name1, values1) = varies[0]
    numeric = all(number(v) is not None for v in values1)
    xs = [number(v) for v in values1] if numeric else list(range(len(values1)))
    groups = varies[1][1] if len(varies) > 1 else [None]
    written = []
    for column, label in METRICS:
        fig, ax = plt.subplots(figsize=(6, 4))
        for g in groups:
            ys = []
            for v in values1:
                match = [r for r in rows if r[name1] == v and (g is None or r[varies[1][0]] == g)]
                value = match[0].get(column, math.nan) if match and match[0]["status"] == "complete" else math.nan
                ys.append(value)
            ax.plot(xs, ys, "o-", label=(f"{varies[1][0]} = {g}" if g is not None else None))
        if numeric and min(xs) > 0 and max(xs) / min(xs) >= 10:
            ax.set_xscale("log")
        if not numeric:
            ax.set_xticks(xs)
            ax.set_xticklabels(values1, rotation=20, fontsize=8)
        ax.set_xlabel(name1)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        if groups != [None]:
            ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(out_root, f"study_{column}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def hydrofrac_candidates():
    """Where the binary lies relative to this script: installed, the build tree's copy, the source tree."""
    here = os.path.dirname(os.path.realpath(__file__))
    return [os.path.normpath(os.path.join(here, *parts)) for parts in
            ((os.pardir,) * 3 + ("bin", "hydrofrac"),  # PREFIX/share/hydrofrac/python -> PREFIX/bin
             (os.pardir,) * 3 + ("hydrofrac",),  # build/share/hydrofrac/python -> build
             (os.pardir,) * 2 + ("build", "hydrofrac"))]  # tools/python -> build


def default_hydrofrac():
    """The first executable candidate, else hydrofrac on the PATH; None when there is none."""
    for path in hydrofrac_candidates():
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    return shutil.which("hydrofrac")


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-scene", required=True, help="the scene (YAML)")
    parser.add_argument("--vary", action="append", required=True, help="OPTION=V1;V2;... (at most two)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at once (default: the cores)")
    parser.add_argument("--out", default="study", help="folder for the runs, study.csv and the plots")
    parser.add_argument("--hydrofrac", help="the hydrofrac binary (default: the one beside this script, else PATH)")
    args = parser.parse_args(argv)
    if len(args.vary) > 2:
        parser.error(f"--vary given {len(args.vary)} times: at most two options are varied together")
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs}: must be >= 1")
    if not os.path.exists(args.scene):
        parser.error(f"-scene {args.scene}: file not found")
    if args.hydrofrac is None:
        args.hydrofrac = default_hydrofrac()
        if args.hydrofrac is None:
            parser.error("no hydrofrac binary found in " + ", ".join(hydrofrac_candidates()) +
                         " or on the PATH (build first, or give --hydrofrac PATH)")
    if not os.access(args.hydrofrac, os.X_OK):
        parser.error(f"--hydrofrac {args.hydrofrac}: not an executable (build first, or give its path)")
    varies = [parse_vary(v) for v in args.vary]
    os.makedirs(args.out, exist_ok=True)
    combos = list(itertools.product(*[[(name, v) for v in values] for name, values in varies]))
    jobs = [(k, args.hydrofrac, args.scene, combo, extra, args.out) for k, combo in enumerate(combos)]
    print(f"study: {len(jobs)} runs of {args.scene} by {args.hydrofrac}, {args.jobs} at once, in {args.out}",
          flush=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = []
        for row in pool.map(run_one, jobs):
            rows.append(row)
            shown = ", ".join(f"{n} = {row[n]}" for n, _ in varies)
            print(f"  run {row['run']}: {shown}: {row['status']} ({row['elapsed_s']} s)", flush=True)
    columns = ["run"] + [n for n, _ in varies] + ["status"] + [c for c, _ in METRICS] + [
        "breakdown_time_s", "injected_volume_m2", "wall_s", "elapsed_s"]
    with open(os.path.join(args.out, "study.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    try:
        plots = plot(rows, varies, args.out)
    except ImportError as missing:
        sys.exit(f"study: {os.path.join(args.out, 'study.csv')} written, but the plots need matplotlib ({missing}; "
                 f"Debian: apt-get install python3-matplotlib, and run it with /usr/bin/python3)")
    print(f"study: {os.path.join(args.out, 'study.csv')}, {len(plots)} plots (study_*.png)")
    sys.exit(0 if all(r["status"] == "complete" for r in rows) else 1)


if __name__ == "__main__":
    main()
