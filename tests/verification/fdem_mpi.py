#!/usr/bin/python3
"""The FDEM mechanics of the hydrofrac command on two MPI ranks (issue 19, items 1, 4 and 5): the
Brazilian disc, squeezed until it splits, gives on two ranks' pieces the fields and series of one
rank (two probes' displacements among the columns: a vertex's nodes may lie on both ranks). Each rank books its own triangles' nodes and each crack element once; the Lanczos step sums
in twice the double precision, so the two runs do the same arithmetic: every field of every frame,
the crack states (which elements broke by then) included, within 1e-10 of its largest value (the
issue's requirement for elastic runs; here it holds through the breakage), the series' energies,
reactions and broken counts likewise, and the energy balance error, a ratio of sums whose order
differs, within 1e-10 of the energy put in. A checkpoint holds the whole mesh's layout whatever the
ranks: stopped after the first breakages on two ranks and continued on one, and the reverse, the run
ends with the uninterrupted one's fields and series, to the same tolerance. So does the disc with
Weibull scatter (drawn by the whole mesh's element numbers), in-situ stress (its boundary tractions
and prestressed crack elements) and gravity (its work), to 7e-4 s; and the borehole_breakdown scene's
cavity (its wet region grows across ranks, its volume is a carried sum), weakened and pumped fast so
that it breaks down by 1.07 ms, through its breakdown on 2 ranks against 1, and stopped at step 20 500
on 2 ranks and continued on 1; and the granite disc's grains (drawn on the whole mesh) with its cavity.
Bad input on two ranks gives one message, exit 2."""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

mpiexec, hydrofrac, scene = sys.argv[1], sys.argv[2], sys.argv[3]
borehole_scene = os.path.join(os.path.dirname(scene), "borehole_breakdown.yaml")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = tempfile.mkdtemp(prefix="hydrofrac_fdem_mpi_")
TOLERANCE = 1e-10
# A coarser disc (2106 triangles) through its first breakages (from 5.7e-4 s) to 42 broken elements.
extra = ["-mesh_size", "0.0015", "-time_end", "1e-3", "-output_fields_interval", "5e-5",
         "-output_progress_interval", "0", "-output_plots", "0", "-probe_points", "centre 0 0; off 0.011 0.004"]


STOP = 45000  # of 67 611 steps: after the first breakages (from step 38 500)


def run(ranks, out, options):
    return subprocess.run([mpiexec, "-n", str(ranks), "--oversubscribe", hydrofrac, "-scene"] + options +
                          ["-output_dir", out], capture_output=True, text=True, timeout=300, env=env)


def frames(out):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        return {f"{frame}/{name}": f[frame][name][:] for frame in f if frame.startswith("frame_") for name in f[frame]}


results = {}
for ranks in (1, 2):
    out = os.path.join(work, f"ranks{ranks}")
    done = run(ranks, out, [scene] + extra)
    print(done.stdout[-1500:], done.stderr[-800:])
    assert done.returncode == 0, f"{ranks} rank(s): exit {done.returncode}"
    assert ranks == 1 or "decomposed on 2 ranks" in done.stdout
    results[ranks] = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))

failures = []


def compare(label, reference, other):
    """The worst field and series differences of `other` against `reference` (each: frames, rows)."""
    fields1, fields2 = reference[0], other[0]
    if fields1.keys() != fields2.keys():
        print(f"{label}: the runs wrote different frames or fields")
        return False
    worst_field, worst_name = 0.0, ""
    for name, values in fields1.items():
        scale = np.abs(values).max()
        error = np.abs(values - fields2[name]).max() / scale if scale > 0 else np.abs(fields2[name]).max()
        if error > worst_field:
            worst_field, worst_name = error, name
    rows1, rows2 = reference[1], other[1]
    if len(rows1) != len(rows2) or rows1[0].keys() != rows2[0].keys():
        print(f"{label}: series.csv has {len(rows2)} rows against {len(rows1)}")
        return False
    worst_series, worst_column = 0.0, ""
    for column in rows1[0]:
        a = np.array([float(r[column]) for r in rows1])
        b = np.array([float(r[column]) for r in rows2])
        # the balance error is a ratio to the energy put in; the rest against their own largest value
        scale = 1.0 if column == "energy_balance_error" else np.abs(a).max()
        error = np.abs(a - b).max() / scale if scale > 0 else np.abs(b).max()
        if error > worst_series:
            worst_series, worst_column = error, column
    print(f"{label}: fields {len(fields1)} arrays, worst {worst_field:.2e} of its largest value "
          f"({worst_name or 'all equal'}); series {len(rows1)} rows, worst {worst_series:.2e} "
          f"({worst_column or 'all equal'}); broken {rows1[-1]['broken_count']} / {rows2[-1]['broken_count']} "
          f"(tolerance {TOLERANCE:g})")
    return worst_field <= TOLERANCE and worst_series <= TOLERANCE and \
        rows1[-1]["broken_count"] == rows2[-1]["broken_count"]


last = sorted(k for k in results[1][0] if k.endswith("crack_state"))[-1]
broken = int((results[1][0][last] == 2).sum())
first_break = next((r["time"] for r in results[1][1] if float(r["broken_count"]) > 0), None)
print(f"one rank: {len(results[1][0]) // 8} frames, first breakage at t = {first_break} s, {broken} elements broken "
      f"in the last frame")
if broken < 10:
    failures.append(f"only {broken} elements broke: the check did not reach the breakage")
if not compare("2 ranks against 1", results[1], results[2]):
    failures.append("2 ranks")

# Checkpoints across rank counts: stopped at step STOP on one count, continued on the other.
for first, then in ((2, 1), (1, 2)):
    out = os.path.join(work, f"restart_{first}_{then}")
    stopped = run(first, out, [scene] + extra + ["-time_max_steps", str(STOP)])
    resumed = run(then, out, [scene] + extra + ["-restart", os.path.join(out, "checkpoint.h5")])
    print(resumed.stdout[-300:], resumed.stderr[-600:])
    if stopped.returncode != 0 or resumed.returncode != 0:
        failures.append(f"restart {first} -> {then}: exit {stopped.returncode} / {resumed.returncode}")
        continue
    restarted = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))
    if not compare(f"stopped at step {STOP} on {first} rank(s), continued on {then}", results[1], restarted):
        failures.append(f"restart {first} -> {then}")

# Per-element scatter, prestress and gravity: each is set up or booked per rank.
loaded = ["-mech_weibull_modulus", "6", "-mech_insitu_stress", "-2e6,-1e6,0.5e6", "-mech_gravity", "0,-9.81",
          "-time_end", "7e-4"]
variant = {}
for ranks in (1, 2):
    out = os.path.join(work, f"loaded_ranks{ranks}")
    done = run(ranks, out, [scene] + extra + loaded)
    if done.returncode != 0:
        print(done.stdout[-800:], done.stderr[-800:])
        failures.append(f"scatter, prestress and gravity on {ranks} rank(s): exit {done.returncode}")
        break
    variant[ranks] = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))
if len(variant) == 2 and not compare("scatter, prestress and gravity, 2 ranks against 1", variant[1], variant[2]):
    failures.append("scatter, prestress and gravity")

# The cavity: breakdown at 9.6 MPa with T = 1 MPa, G = 2 J/m2 and 150 kg/s per m, no in-situ stress.
cavity = [borehole_scene, "-mech_insitu_stress", "0,0,0", "-mech_tensile_strength", "1e6",
          "-mech_fracture_energy_mode1", "2", "-mech_fracture_energy_mode2", "200", "-cavity_mass_rate", "150", "-time_end", "1.2e-3",
          "-output_fields_interval", "3e-4", "-output_progress_interval", "0", "-output_plots", "0"]
pumped = {}
for ranks, stop in ((1, None), (2, None), (2, 20500)):
    out = os.path.join(work, f"cavity_{ranks}_{stop}")
    if stop:
        done = run(ranks, out, cavity + ["-time_max_steps", str(stop)])
        done = run(1, out, cavity + ["-restart", os.path.join(out, "checkpoint.h5")]) if done.returncode == 0 else done
    else:
        done = run(ranks, out, cavity)
    if done.returncode != 0:
        print(done.stdout[-800:], done.stderr[-800:])
        failures.append(f"cavity on {ranks} rank(s): exit {done.returncode}")
        break
    print(done.stdout[-400:])
    pumped[(ranks, stop)] = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))
if len(pumped) == 3:
    wet = pumped[(1, None)][1][-1]["wet_crack_count"]
    print(f"cavity: peak {max(float(r['cavity_pressure']) for r in pumped[(1, None)][1]) / 1e6:.3f} MPa, "
          f"{wet} wet elements at the end")
    if float(wet) < 10:
        failures.append("the cavity did not break down")
    if not compare("cavity, 2 ranks against 1", pumped[(1, None)], pumped[(2, None)]):
        failures.append("cavity on 2 ranks")
    if not compare("cavity, stopped at step 20500 on 2 ranks (after the breakdown), continued on 1",
                   pumped[(1, None)], pumped[(2, 20500)]):
        failures.append("cavity restart 2 -> 1")

# Grains: the granite disc's 2000 Voronoi grains of three minerals, drawn on the whole mesh whatever the
# ranks (their seeds fill its box, the minerals go by the grains' areas), with its cavity, to 2e-4 s
# (its peak, 6.6 MPa at 1.8e-4 s).
granite = [os.path.join(os.path.dirname(scene), "granite_disc.yaml"), "-time_end", "2e-4",
           "-output_progress_interval", "0", "-output_plots", "0"]
grained = {}
for ranks in (1, 2):
    out = os.path.join(work, f"granite_{ranks}")
    done = run(ranks, out, granite)
    if done.returncode != 0:
        print(done.stdout[-800:], done.stderr[-800:])
        failures.append(f"granite disc on {ranks} rank(s): exit {done.returncode}")
        break
    grained[ranks] = (frames(out), list(csv.DictReader(open(os.path.join(out, "series.csv")))))
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        grained[ranks][0]["mesh/grain"] = f["mesh"]["grain"][:]
if len(grained) == 2 and not compare("granite disc (grains, cavity), 2 ranks against 1", grained[1], grained[2]):
    failures.append("granite disc on 2 ranks")

# Bad input on two ranks: one message (rank 0's), exit 2.
for what, options in (("contact", [scene, "-effects_contact", "full"]),):
    done = run(2, os.path.join(work, "refused"), options)
    messages = [line for line in done.stderr.splitlines() if line.startswith("hydrofrac: error:")]
    print(f"{what} on 2 ranks: exit {done.returncode}, {len(messages)} message(s): {messages[:1]}")
    if done.returncode != 2 or len(messages) != 1:
        failures.append(what)

print("FAILED: " + ", ".join(failures) if failures else "passed")
sys.exit(1 if failures else 0)
