#!/usr/bin/python3
"""Checkpoint and restart through the hydrofrac command. Each scene runs once without a stop (A), and
once stopped part-way (by -time_max_steps, or by SIGTERM) and continued with -restart in the same
folder (B). B must end in A's state to 1e-12 relative: every series.csv column, and every field of
every frame of fields.h5 (mechanics, damage, pressures), with the same frames. The scenes cover each
kind of loop and state:

- kgd: the dynamic coupling (explicit sub-steps, fracture growth, lubrication flow), also by SIGTERM;
- borehole_breakdown: the cavity model (explicit mechanics only, in-situ stress, wet region);
- brazilian_disc with -effects_contact full: contact surfaces of broken elements;
- ghassemi_poroelastic: the quasi-static coupling with fixed-point passes and Biot's coupling;
- ghassemi_leakoff on 2 MPI ranks: flow only, the pressure distributed;
- kgd_leakoff: Carter leak-off, its clocks and the sinks held at the formation pressure;
- granite_disc_lubrication: a borehole well (the hole's volume, its wall's load) and the network of
  grain contacts, broken through;
- shale_multistage: perforation friction (the linearised entry law of each perforation), breakdown;
- granite_disc_grains: conforming grains (-mesh_grains), the OpenCASCADE cut regenerated on restart
  must give the same mesh and grains;
- kgd with -effects_thermal on and cold fluid at the well: the temperature, its balance, the fluid's
  advection, the thermal stress (renewed from the restored temperature), Vogel's viscosity and the fluid's
  thermal expansion (its sources restored, not made again);
- a heated strip with matrix flow and a porosity: the matrix pore fluid's thermal expansion.

A stopped run must leave valid output (summary status, readable fields.h5 and series.csv), exit
130 + 13 for SIGTERM. Checkpoints from another mesh or scene, truncated or incomplete ones, and a
missing file are refused with exit 2 and one line (one from other ranks restarts:
verification.coupled_mpi)."""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

mpiexec, hydrofrac, input_dir = sys.argv[1], sys.argv[2], sys.argv[3]
work = tempfile.mkdtemp(prefix="hydrofrac_restart_")
QUIET = ["-output_progress_interval", "0", "-output_plots", "0"]
TOLERANCE = 1e-12
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")


def command(args, out, ranks):
    prefix = [mpiexec, "-n", str(ranks), "--oversubscribe"] if ranks > 1 else []
    return prefix + [hydrofrac, *args, "-output_dir", out, *QUIET]


def run(args, out, ranks=1):
    done = subprocess.run(command(args, out, ranks), capture_output=True, text=True, timeout=600)
    lines = [l for l in done.stderr.splitlines() if l.strip() and not l.startswith("warning")]
    return done.returncode, lines


def series(out):
    with open(os.path.join(out, "series.csv")) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def frames(out):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        return {k: {d: f[k][d][()] for d in f[k]} | {"time": f[k].attrs["time"]} for k in sorted(f) if k.startswith("frame")}


def relative_difference(a, b):
    scale = max(np.max(np.abs(a)), 1e-300) if a.size else 1.0
    return float(np.max(np.abs(a - b)) / scale) if a.size else 0.0


def compare(name, reference, restarted):
    head_a, rows_a = series(reference)
    head_b, rows_b = series(restarted)
    same_shape = head_a == head_b and rows_a.shape == rows_b.shape
    check(same_shape, f"{name}: series.csv has the same columns and rows ({rows_b.shape[0]} rows)")
    if same_shape:
        worst = max(relative_difference(rows_a[:, j], rows_b[:, j]) for j in range(rows_a.shape[1]))
        check(worst <= TOLERANCE, f"{name}: series.csv, largest relative difference of a column {worst:.2e} "
                                  f"(tolerance {TOLERANCE:g})")
    fa, fb = frames(reference), frames(restarted)
    check(sorted(fa) == sorted(fb), f"{name}: fields.h5 has the same {len(fb)} frames")
    worst, where = 0.0, ""
    for k in fa:
        for d in fa[k]:
            if k in fb and d in fb[k]:
                diff = relative_difference(np.asarray(fa[k][d], float), np.asarray(fb[k][d], float))
                if diff >= worst:
                    worst, where = diff, f"{k}/{d}"
            else:
                worst, where = float("inf"), f"{k}/{d} missing"
    check(worst <= TOLERANCE, f"{name}: fields.h5, largest relative difference {worst:.2e} in {where} "
                              f"(tolerance {TOLERANCE:g})")


def stop_and_restart(name, args, stop_steps, ranks=1):
    reference, restarted = os.path.join(work, name + "_A"), os.path.join(work, name + "_B")
    start = time.time()
    code, lines = run(args, reference, ranks)
    uninterrupted = time.time() - start
    check(code == 0, f"{name}: the uninterrupted run completes (exit {code})")
    code, lines = run(args + ["-time_max_steps", str(stop_steps)], restarted, ranks)
    checkpoint = os.path.join(restarted, "checkpoint.h5")
    check(code == 0 and os.path.exists(checkpoint), f"{name}: the run stopped at step {stop_steps} wrote a checkpoint")
    code, lines = run(args + ["-restart", checkpoint], restarted, ranks)
    print(f"   {name}: {uninterrupted:.1f} s uninterrupted, {time.time() - start - uninterrupted:.1f} s stopped and restarted")
    check(code == 0, f"{name}: the restarted run completes (exit {code}{': ' + lines[-1] if lines else ''})")
    if code == 0:
        compare(name, reference, restarted)
    return reference, restarted


scene = lambda s: os.path.join(input_dir, s + ".yaml")  # noqa: E731
KGD = ["-scene", scene("kgd"), "-time_end", "0.012", "-output_fields_interval", "0.004"]
stop_and_restart("kgd", KGD, 25)
stop_and_restart("borehole", ["-scene", scene("borehole_breakdown"), "-mech_mass_scaling_dt", "1e-6",
                              "-mech_dt_safety", "0.8", "-cavity_mass_rate", "100", "-time_end", "0.004",
                              "-output_fields_interval", "0.001"], 2600)
# Every element mass-scaled to its own limit at 2e-7 s: at -mech_dt_safety 0.8 the fragments' phase
# created 0.76 of the energy put in (the energy-balance guard stops it at 0.5); at 0.5, 0.027.
stop_and_restart("contact", ["-scene", scene("brazilian_disc"), "-effects_contact", "full",
                             "-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.5",
                             "-output_fields_interval", "3e-4"], 4000)
stop_and_restart("poroelastic", ["-scene", scene("ghassemi_poroelastic"), "-time_end", "493087.5"], 2)
FLOW = ["-scene", scene("ghassemi_leakoff"), "-output_fields_interval", "3.1556e6"]
_, flow_stopped = stop_and_restart("flow_2_ranks", FLOW, 4, ranks=2)
stop_and_restart("carter", ["-scene", scene("kgd_leakoff"), "-time_end", "0.02",
                            "-output_fields_interval", "0.005"], 50)
stop_and_restart("borehole_well", ["-scene", scene("granite_disc_lubrication"), "-mesh_size", "0.003",
                                   "-mech_grains", "100", "-mech_mass_scaling_dt", "4e-8", "-time_end", "0.0016",
                                   "-output_fields_interval", "4e-4"], 900)
stop_and_restart("conforming_grains", ["-scene", scene("granite_disc_grains"), "-mesh_grains", "30", "-mesh_size",
                                       "0.002", "-time_end", "7e-4", "-mech_mass_scaling_dt", "4e-8",
                                       "-output_fields_interval", "3.5e-4"], 10000)
stop_and_restart("thermal", KGD + ["-effects_thermal", "on", "-heat_initial_temperature", "400",
                                  "-heat_well_well", "temperature 320", "-heat_viscosity_vogel",
                                  "-heat_fluid_thermal_expansion", "5e-4"], 25)
STRIP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verification", "heat_strip.geo")
stop_and_restart("thermal_matrix", ["-mesh_file", STRIP, "-mesh_size", "1", "-effects_mechanics", "none",
                                    "-effects_fluid", "lubrication", "-effects_leakoff", "darcy", "-effects_thermal",
                                    "on", "-heat_initial_temperature", "400", "-heat_bc_left", "temperature 410",
                                    "-flow_bc_left", "pressure 0", "-flow_permeability", "2.5e-19", "-flow_storage",
                                    "1e-9", "-heat_porosity", "0.1", "-heat_fluid_thermal_expansion", "5e-4",
                                    "-flow_dt", "25", "-time_end", "5000", "-output_fields_interval", "1000"], 75)
stop_and_restart("perforation_friction", ["-scene", scene("shale_multistage"), "-time_end", "5",
                                          "-output_fields_interval", "1"], 80)

# SIGTERM part-way through the kgd run: valid output, exit 143, and the restart ends as the full run.
stopped = os.path.join(work, "kgd_signal")
process = subprocess.Popen(command(KGD, stopped, 1), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
series_file = os.path.join(stopped, "series.csv")
deadline = time.time() + 120
while time.time() < deadline and (not os.path.exists(series_file) or sum(1 for _ in open(series_file)) < 10):
    time.sleep(0.05)
process.send_signal(signal.SIGTERM)
_, error = process.communicate(timeout=120)
check(process.returncode == 128 + signal.SIGTERM, f"kgd: SIGTERM ends the run with exit {process.returncode} "
                                                  f"(expected {128 + signal.SIGTERM}): {error.strip()[-160:]}")
summary = open(os.path.join(stopped, "summary.json")).read()
check('"status": "interrupted"' in summary and "-restart" in summary, "kgd: summary.json says interrupted, and how to go on")
try:
    head, rows = series(stopped)
    last = frames(stopped)
    readable = rows.size > 0 and bool(np.all(np.isfinite(rows))) and len(last) >= 1
except Exception as e:  # a broken file is the failure this checks for
    readable = False
    print("  ", e)
check(readable, "kgd: after SIGTERM, series.csv and fields.h5 are readable and finite")
code, lines = run(KGD + ["-restart", os.path.join(stopped, "checkpoint.h5")], stopped)
check(code == 0, f"kgd: the run restarted after SIGTERM completes (exit {code})")
if code == 0:
    compare("kgd after SIGTERM", os.path.join(work, "kgd_A"), stopped)

# Refused checkpoints: exit 2 and one line that names the option and says why.
kgd_checkpoint = os.path.join(work, "kgd_B", "checkpoint.h5")
truncated = os.path.join(work, "truncated.h5")
with open(kgd_checkpoint, "rb") as f:
    data = f.read()
open(truncated, "wb").write(data[: len(data) // 2])
incomplete = os.path.join(work, "incomplete.h5")
shutil.copy(kgd_checkpoint, incomplete)
with h5py.File(incomplete, "a") as f:
    del f["checkpoint_complete"]  # as if its writer had been stopped before the end
refusals = [
    ("another mesh", KGD + ["-mesh_refine_size", "0.02", "-restart", kgd_checkpoint], 1, "another mesh"),
    ("another scene", ["-scene", scene("borehole_breakdown"), "-restart", kgd_checkpoint], 1, "another scene"),
    ("other effects", KGD + ["-effects_leakoff", "uniform", "-flow_leakoff_rate", "1e-6", "-restart", kgd_checkpoint],
     1, "another set of effects"),
    ("truncated", KGD + ["-restart", truncated], 1, "truncated or corrupt"),
    ("incomplete", KGD + ["-restart", incomplete], 1, "incomplete"),
    ("missing", KGD + ["-restart", os.path.join(work, "none.h5")], 1, "not found"),
]
for name, args, ranks, expected in refusals:
    code, lines = run(args, os.path.join(work, "refused_" + name.replace(" ", "_")), ranks)
    message = lines[-1] if lines else ""
    check(code == 2 and len(lines) == 1 and "-restart" in message and expected in message,
          f"refused ({name}): exit {code}, {len(lines)} line(s): {message}")

if not failures:
    shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failures else 0)
