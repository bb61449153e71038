#!/usr/bin/python3
"""cmake --install into a fresh prefix gives bin/hydrofrac, share/hydrofrac/python (plot_run.py,
study.py) and share/hydrofrac/input (the scenes with their .geo files). The installed binary, run from
another working directory, runs an installed scene and draws its PNG plots with the installed
plot_run.py; without that script it still exits 0 and warns where it looked. The installed study.py
finds the installed binary by itself. Usage: installed_tree.py CMAKE BUILD_DIR"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

cmake, build = sys.argv[1], sys.argv[2]
prefix = tempfile.mkdtemp(prefix="hydrofrac_prefix_")
work = tempfile.mkdtemp(prefix="hydrofrac_cwd_")  # neither the source, the build nor the prefix
done = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True, timeout=120)
check(done.returncode == 0, f"cmake --install {build} --prefix {prefix}: exit {done.returncode} {done.stderr[-500:]}")

binary = os.path.join(prefix, "bin", "hydrofrac")
scripts = os.path.join(prefix, "share", "hydrofrac", "python")
inputs = os.path.join(prefix, "share", "hydrofrac", "input")
expected = [binary] + [os.path.join(scripts, s) for s in ("plot_run.py", "study.py")] + \
    [os.path.join(inputs, s) for s in ("ghassemi_leakoff.yaml", "ghassemi_leakoff.geo", "kgd.yaml", "kgd.geo")]
missing = [os.path.relpath(p, prefix) for p in expected if not os.path.isfile(p)]
check(not missing, f"installed: bin/hydrofrac, share/hydrofrac/python/{{plot_run,study}}.py, the scenes; "
      f"missing {missing}")
scene = os.path.join(inputs, "ghassemi_leakoff.yaml")  # flow only: the cheapest scene that has plots
SHORT = ["-scene", scene, "-time_end", "3.1556e6", "-output_progress_interval", "0"]  # two of its steps


def run_installed(out):
    run = subprocess.run([binary, *SHORT, "-output_dir", out], cwd=work, capture_output=True, text=True, timeout=300)
    print(run.stdout[-1500:], run.stderr[-1500:])
    return run


run = run_installed("run")  # relative: the plots go into work/run
pngs = sorted(f for f in os.listdir(os.path.join(work, "run")) if f.endswith(".png")) if run.returncode == 0 else []
check(run.returncode == 0, f"installed binary on the installed scene, from {work}: exit {run.returncode}")
check("plots were not drawn" not in run.stdout, "no warning about the plots")
check("pressure.png" in pngs, f"PNG plots written: {pngs} (pressure.png expected)")
good = all(open(os.path.join(work, "run", f), "rb").read(8) == b"\x89PNG\r\n\x1a\n" for f in pngs)
check(bool(pngs) and good, "each plot is a PNG file")

os.remove(os.path.join(scripts, "plot_run.py"))  # the script gone: the results stay, a warning says where
run = run_installed("run_without_plotter")
warning = [line for line in run.stdout.splitlines() if "plots were not drawn" in line]
bare = os.path.join(work, "run_without_plotter")
check(run.returncode == 0 and not any(f.endswith(".png") for f in os.listdir(bare)),
      f"without plot_run.py: exit {run.returncode}, no PNG")
check(len(warning) == 1 and scripts in warning[0], f"and one warning naming {scripts}: {warning}")

study = subprocess.run(["/usr/bin/python3", os.path.join(scripts, "study.py"), "-scene", scene, "--vary",
                        "flow_viscosity=1e-3", "--jobs", "1", "--out", "study", "--", "-time_end", "1.5778e6",
                        "-output_plots", "0"], cwd=work, capture_output=True, text=True, timeout=300)
print(study.stdout[-1500:], study.stderr[-1500:])
rows = list(csv.DictReader(open(os.path.join(work, "study", "study.csv")))) if study.returncode == 0 else []
check(study.returncode == 0 and binary in study.stdout, f"installed study.py without --hydrofrac: exit "
      f"{study.returncode}, runs {binary}")
check(len(rows) == 1 and rows[0]["status"] == "complete", f"its one run complete: {[r['status'] for r in rows]}")
if not failures:  # the prefix holds a copy of the binary; kept only to look into a failure
    shutil.rmtree(prefix), shutil.rmtree(work)
sys.exit(1 if failures else 0)
