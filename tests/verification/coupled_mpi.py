#!/usr/bin/python3
"""The coupled hydro-mechanical scenes of the hydrofrac command on two MPI ranks (issue 19, items 1 and 5):
the mechanics on two pieces, the flow's unknowns spread over the two ranks, the staggered loop reading
the fracture edges' crack elements through a snapshot summed over the ranks and, within the explicit
sub-steps, the wet volume (a carried sum) and the breaks reduced at each.

The flow's linear solve on two ranks is not the one on one rank (its preconditioner and its sums are
split), so the two runs part by the solver's tolerance (-flow_ksp_rtol), not bit for bit; a fracturing
run then meets the issue's requirement for fracturing runs: the same elements break in the same order
(the broken count of every coupling step, and the broken elements of every frame, equal), and the peak
injection pressure, the fracture length and the broken count agree within 1 %. Each run prints its
worst field and series difference too.

- kgd: the K-vertex fracture on its path to 0.01 s (breakdown at the first step, 60 elements broken).
- shale_multistage: fractures behind perforation friction with darcy leak-off, to 6 s (breakdown at
  3.8 s, 6 elements broken by the end).
- egs_stimulation: cold water into hot rock, the heat (solved whole on every rank) with its thermal
  stress on each piece, to 2 ms (8 elements broken).
- Checkpoints: kgd stopped at coupling step 20 on two ranks continues on two (each piece's fluid loads
  are loaded again from the coupling's state) and ends with the uninterrupted run's fields within
  1e-10; continued on one rank instead (the flow stores its per-unknown state in its vertices' order,
  the mechanics in the one-rank layout), it meets the requirement for fracturing runs against the
  one-rank run; so does the flow alone (ghassemi_leakoff with darcy leak-off, as flow_mpi runs it),
  stopped on two ranks and continued on one, within flow_mpi's 1e-8 of the largest pressure.
- The quasi-static coupling (one implicit solve of the mechanics a coupling step, its matrix spread over
  the ranks and factored by MUMPS): pressurised_crack (elastic) and ghassemi_poroelastic (Biot coupling
  with darcy leak-off). The issue asks elastic runs to agree within 1e-10; the penalty springs of the
  crack elements make the stiffness so ill-conditioned that one rank's answer moves by more than that
  when only MUMPS's fill-reducing ordering changes (measured: stress 2.4e-10, displacement 1.3e-9 of
  their largest on the poroelastic scene, slip, a near-zero field, 4e-7), which is the round-off of the
  solve (cond x eps), not an error of either run. So each field of the two-rank run must lie within
  1e-10 or within ten times the spread of two orderings on one rank (AMD and METIS, -mech_mat_mumps_icntl_7
  0 and 5), measured in the same test, whichever is larger.
"""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

mpiexec, hydrofrac, inputs = sys.argv[1], sys.argv[2], sys.argv[3]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = tempfile.mkdtemp(prefix="hydrofrac_coupled_mpi_")
AGREEMENT = 0.01      # the issue's: peak pressure, fracture length, broken count
RESTART = 1e-10       # a restart on the same ranks repeats the run's arithmetic
FLOW_AGREEMENT = 1e-8  # the flow on 2 ranks against 1 (verification.flow_mpi; solver rtol 1e-12)
quiet = ["-output_progress_interval", "0", "-output_plots", "0"]
scenes = {
    "kgd": ["kgd.yaml", "-time_end", "0.01", "-output_fields_interval", "0.0025"],
    "shale_multistage": ["shale_multistage.yaml", "-time_end", "6", "-output_fields_interval", "2"],
    "egs_stimulation": ["egs_stimulation.yaml", "-time_end", "2e-3", "-output_fields_interval", "1e-3"],
}


def run(ranks, out, options, timeout=600):
    return subprocess.run([mpiexec, "-n", str(ranks), "--oversubscribe", hydrofrac, "-scene",
                           os.path.join(inputs, options[0])] + options[1:] + quiet + ["-output_dir", out],
                          capture_output=True, text=True, timeout=timeout, env=env)


def results(out):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        fields = {f"{frame}/{name}": f[frame][name][:] for frame in f if frame.startswith("frame_")
                  for name in f[frame]}
    return fields, list(csv.DictReader(open(os.path.join(out, "series.csv"))))


def worst(reference, other):
    """The worst relative field and series differences, with their names."""
    field = max(((np.abs(v - other[0][k]).max() / max(np.abs(v).max(), 1e-300), k)
                 for k, v in reference[0].items()), default=(0.0, ""))
    series = (0.0, "")
    for column in reference[1][0]:
        if column in ("mass_balance_error", "heat_balance_error", "linear_iterations"):  # round-off, solver counts
            continue
        a = np.array([float(r[column]) for r in reference[1]])
        b = np.array([float(r[column]) for r in other[1]])
        scale = 1.0 if column == "energy_balance_error" else max(np.abs(a).max(), 1e-300)
        series = max(series, (np.abs(a - b).max() / scale, column))
    return field, series


failures = []


def agree(label, one, two):
    rows1, rows2 = one[1], two[1]
    if len(rows1) != len(rows2) or one[0].keys() != two[0].keys():
        failures.append(f"{label}: {len(rows2)} rows against {len(rows1)}, or other frames")
        return
    counts1 = [int(float(r["broken_count"])) for r in rows1]
    counts2 = [int(float(r["broken_count"])) for r in rows2]
    order = next((k for k, (a, b) in enumerate(zip(counts1, counts2)) if a != b), None)
    states = sorted(k for k in one[0] if k.endswith("crack_state"))
    same_elements = all(np.array_equal(one[0][k] == 2, two[0][k] == 2) for k in states)
    measures = {}
    for column, pick in (("injection_pressure", max), ("fracture_length", lambda v: v[-1]),
                         ("broken_count", lambda v: v[-1])):
        a = pick([float(r[column]) for r in rows1])
        b = pick([float(r[column]) for r in rows2])
        measures[column] = (a, b, abs(b - a) / max(abs(a), 1e-300))
    (field, field_name), (series, column) = worst(one, two)
    print(f"{label}: {len(rows1)} coupling steps, broken {counts1[-1]} / {counts2[-1]}, broken counts "
          f"{'equal every step' if order is None else f'part at row {order}'}, broken elements "
          f"{'equal' if same_elements else 'differ'} in {len(states)} frames; " +
          ", ".join(f"{c} {a:.6g} / {b:.6g} ({100 * d:.2e} %)" for c, (a, b, d) in measures.items()) +
          f" (tolerance {100 * AGREEMENT:g} %); worst field {field:.2e} ({field_name}), series {series:.2e} ({column})")
    if counts1[-1] < 5:
        failures.append(f"{label}: only {counts1[-1]} elements broke: the check did not reach the fracturing")
    if order is not None or not same_elements:
        failures.append(f"{label}: the breakages differ")
    failures.extend(f"{label}: {c}" for c, (_, _, d) in measures.items() if not d <= AGREEMENT)


runs = {}
for name, options in scenes.items():
    for ranks in (1, 2):
        out = os.path.join(work, f"{name}_{ranks}")
        done = run(ranks, out, options)
        print(done.stdout[-700:], done.stderr[-700:])
        if done.returncode != 0 or (ranks == 2 and "decomposed on 2 ranks" not in done.stdout):
            failures.append(f"{name} on {ranks} rank(s): exit {done.returncode}")
            break
        runs[(name, ranks)] = results(out)
    if (name, 2) in runs:
        agree(f"{name}, 2 ranks against 1", runs[(name, 1)], runs[(name, 2)])


def stop_and_continue(label, options, steps, first, then):
    """The run stopped after `steps` steps on `first` ranks and continued on `then`: its results, or None."""
    out = os.path.join(work, label)
    done = run(first, out, options + ["-time_max_steps", str(steps)])
    if done.returncode == 0:
        done = run(then, out, options + ["-restart", os.path.join(out, "checkpoint.h5")])
    print(done.stdout[-300:], done.stderr[-700:])
    if done.returncode != 0:
        failures.append(f"{label}: exit {done.returncode}")
        return None
    return results(out)


# Stopped after the breakdown on two ranks, continued on two, and on one.
restarted = stop_and_continue("kgd_restart_2_2", scenes["kgd"], 20, 2, 2)
if restarted and ("kgd", 2) in runs:
    (field, field_name), (series, column) = worst(runs[("kgd", 2)], restarted)
    print(f"kgd stopped at coupling step 20 on 2 ranks, continued on 2: worst field {field:.2e} ({field_name}), "
          f"series {series:.2e} ({column}) (tolerance {RESTART:g})")
    if not (field <= RESTART and series <= RESTART):
        failures.append("kgd restart on 2 ranks")
restarted = stop_and_continue("kgd_restart_2_1", scenes["kgd"], 20, 2, 1)
if restarted and ("kgd", 1) in runs:
    agree("kgd stopped at coupling step 20 on 2 ranks, continued on 1, against 1 rank", runs[("kgd", 1)], restarted)
flow = ["ghassemi_leakoff.yaml", "-output_fields_interval", "3.1556e6", "-effects_leakoff", "darcy",  # as flow_mpi
        "-flow_leakoff_rate", "0", "-flow_permeability", "2.5e-16", "-flow_storage", "1.136e-5", "-flow_ksp_rtol",
        "1e-12"]
reference = os.path.join(work, "flow_1")
done = run(1, reference, flow)
if done.returncode != 0:
    failures.append(f"ghassemi_leakoff on 1 rank: exit {done.returncode}")
restarted = stop_and_continue("flow_restart_2_1", flow, 4, 2, 1) if done.returncode == 0 else None
if restarted:
    one = results(reference)
    pressure = max(np.abs(one[0][k]).max() for k in one[0] if k.endswith("/pressure"))
    error = max(np.abs(v - restarted[0][k]).max() for k, v in one[0].items() if k.endswith("/pressure")) / pressure
    print(f"ghassemi_leakoff stopped at step 4 on 2 ranks, continued on 1: pressure {error:.2e} of its largest "
          f"(tolerance {FLOW_AGREEMENT:g}, as verification.flow_mpi)")
    if not error <= FLOW_AGREEMENT:
        failures.append("ghassemi_leakoff restart 2 -> 1")

# The quasi-static coupling: two ranks against one, within the round-off of the solve.
for name, options in (("pressurised_crack", ["pressurised_crack.yaml"]),
                      ("ghassemi_poroelastic", ["ghassemi_poroelastic.yaml"])):
    out = {}
    for label, ranks, ordering in (("amd", 1, "0"), ("metis", 1, "5"), ("ranks2", 2, "0")):
        out[label] = os.path.join(work, f"{name}_{label}")
        done = run(ranks, out[label], options + ["-mech_mat_mumps_icntl_7", ordering])
        if done.returncode != 0:
            print(done.stdout[-700:], done.stderr[-700:])
            failures.append(f"{name} ({label}): exit {done.returncode}")
            break
    else:
        one, other, two = (results(out[k]) for k in ("amd", "metis", "ranks2"))
        worst_ratio, worst_name, line = 0.0, "", []
        for key, values in one[0].items():
            scale = max(np.abs(values).max(), 1e-300)
            spread = np.abs(values - other[0][key]).max() / scale
            error = np.abs(values - two[0][key]).max() / scale
            allowed = max(1e-10, 10 * spread)
            if error / allowed > worst_ratio:
                worst_ratio, worst_name = error / allowed, f"{key}: {error:.2e} (orderings {spread:.2e})"
        pressure = [max(float(r["injection_pressure"]) for r in x[1]) for x in (one, two)]
        print(f"{name}, 2 ranks against 1 (quasi-static): peak pressure {pressure[0]:.8g} / {pressure[1]:.8g} Pa, "
              f"worst field against its allowance {worst_ratio:.2f} ({worst_name}; allowed max(1e-10, 10 x the "
              f"orderings' spread))")
        if not worst_ratio <= 1.0:
            failures.append(f"{name}: 2 ranks against 1")


print("FAILED: " + "; ".join(failures) if failures else "passed")
sys.exit(1 if failures else 0)
