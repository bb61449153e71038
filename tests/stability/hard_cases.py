#!/usr/bin/python3
"""Hard cases through the hydrofrac command. Each must end with finite series and fields, a bounded
energy and a held mass balance, or, where it cannot be made stable, stop with exit 3 and one line
naming the step, the quantity and a hint, with the output it wrote still finite:

- near-incompressible fluid (Kf = 10 GPa) in the cavity model (the borehole scene, shortened);
- a flow step 1000 x the diffusive time of one element, backward Euler (matrix diffusion);
- sliver triangles (smallest angle under 5 degrees) in the explicit mechanics;
- a crack-element penalty of 1e4 E (100 x the default), explicit;
- the staggered split at 10 x and 100 x the default coupling step: quasi-static (the pressurised
  crack; it must run) and dynamic (the kgd scene; it may stop, but only with the diagnostic);
- injection so fast that breakdown comes within the first coupling steps (kgd at 30 x and 100 x);
- a hydraulic fracture reaching a natural fracture (a frictional joint across its path);
- a 200 K thermal shock at t = 0: a hot granite block whose sides are held 200 K colder from the first
  heat step, the heat step a million times shorter than one element's diffusion time (the shock is not
  resolved), elastic (the explicit mechanics takes the thermal stress at once) and breakable (it cracks);
- thermal + fracturing + flow under the guards: the EGS scene with water 200 K colder than the rock;
- a block torn apart at 2 m/s on two sides at the default step: elements snap from their peak past
  the softening curve within one step, and the energy balance holds."""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, input_dir = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp(prefix="hydrofrac_hard_")


def run(name, *args):
    out = os.path.join(work, name)
    done = subprocess.run([hydrofrac, *args, "-output_dir", out, "-output_progress_interval", "0", "-output_plots", "0"],
                          capture_output=True, text=True, timeout=600)
    lines = [l for l in done.stderr.splitlines() if l.strip() and not l.startswith("warning")]
    return done.returncode, lines, out


def finite_output(out):
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    values = [float(v) for r in rows for v in r.values() if v not in ("", None)]
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        fields = all(np.all(np.isfinite(f[k][name][:])) for k in f if k.startswith("frame") for name in f[k])
    return rows, all(math.isfinite(v) for v in values) and fields


def column(rows, name):
    return [float(r[name]) for r in rows if r.get(name) not in ("", None)]


def outcome(code, out):
    """The series rows and whether series and fields are finite; nothing for a run that did not end."""
    return finite_output(out) if code == 0 else ([], False)


def stopped_with_diagnostic(case, code, lines, out):
    """A coupled run that could not go on: exit 3, one line naming the coupling step and what to try, and
    the output it wrote still finite."""
    named = len(lines) == 1 and re.search(r"coupling step \d+", lines[0]) is not None and "try" in lines[0]
    partial = os.path.exists(os.path.join(out, "series.csv")) and finite_output(out)[1]
    check(code == 3 and named and partial, f"{case}: exit {code}, "
          f"{'one line naming the step, the quantity and a hint' if named else lines}; output finite {partial}")


def worst(rows, name):
    values = [abs(v) for v in column(rows, name)]
    return max(values) if values else math.inf


# Near-incompressible fluid in the cavity model.
code, lines, out = run("cavity_stiff_fluid", "-scene", os.path.join(input_dir, "borehole_breakdown.yaml"),
                       "-cavity_bulk_modulus", "1e10", "-mesh_size", "0.2", "-time_end", "0.004",
                       "-mech_mass_scaling_dt", "2e-7", "-mech_dt_safety", "0.8")
rows, finite = outcome(code, out)
energy = worst(rows, "energy_balance_error")
check(code == 0 and finite and energy < 1e-2,
      f"cavity model, Kf = 10 GPa: exit {code}, finite {finite}, energy balance {energy:.1e} (tolerance 1e-2), "
      f"peak pressure {max(column(rows, 'cavity_pressure')) / 1e6 if rows else math.nan:.2f} MPa")

# A flow step 1000 x the diffusive time of one element: h = 0.1 m, c = 1e-3 m2/s, h^2/c = 10 s.
strip = os.path.join(work, "strip.geo")
open(strip, "w").write("Point(1) = {0, 0, 0}; Point(2) = {10, 0, 0}; Point(3) = {10, 1, 0}; Point(4) = {0, 1, 0};\n"
                       "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                       "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                       "Physical Curve(\"inlet\") = {4}; Physical Curve(\"sides\") = {1, 2, 3};\n"
                       "Physical Surface(\"rock\") = {1};\n")
code, lines, out = run("flow_long_step", "-mesh_file", strip, "-mesh_size", "0.1", "-effects_mechanics", "none",
                       "-effects_fluid", "lubrication", "-effects_leakoff", "darcy", "-flow_permeability", "1e-15",
                       "-flow_storage", "1e-9", "-flow_viscosity", "1e-3", "-flow_bc_inlet", "pressure 1e6",
                       "-flow_dt", "1e4", "-time_end", "5e4", "-flow_ts_type", "beuler")
rows, finite = outcome(code, out)
balance = worst(rows, "mass_balance_error")
with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
    p = f[sorted(k for k in f if k.startswith("frame"))[-1]]["pressure"][:]
check(code == 0 and finite and balance < 1e-9 and float(np.min(p)) >= -1e-6 * 1e6 and float(np.max(p)) <= 1e6 * (1 + 1e-9),
      f"flow step 1000 x h^2/c (beuler): exit {code}, finite {finite}, mass balance {balance:.1e} (tolerance 1e-9), "
      f"pressure within [0, p1]: {float(np.min(p)):.3e} to {float(np.max(p)):.6e} Pa")

# Sliver triangles: a structured strip 1 m x 4 mm in 20 x 1 cells, each cut into two triangles of 4.6 degrees.
sliver = os.path.join(work, "sliver.geo")
open(sliver, "w").write("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0.004, 0}; Point(4) = {0, 0.004, 0};\n"
                        "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                        "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                        "Transfinite Curve{1, 3} = 21; Transfinite Curve{2, 4} = 2; Transfinite Surface{1};\n"
                        "Physical Curve(\"left\") = {4}; Physical Curve(\"right\") = {2};\n"
                        "Physical Curve(\"sides\") = {1, 3}; Physical Surface(\"rock\") = {1};\n")
code, lines, out = run("slivers", "-mesh_file", sliver, "-mesh_size", "0.05", "-effects_mechanics", "elastic",
                       "-effects_fluid", "none", "-mech_youngs_modulus", "30e9", "-mech_poisson_ratio", "0.25",
                       "-mech_density", "2700", "-mech_bc_left", "fixed", "-mech_bc_right", "velocity 0.01 0",
                       "-mech_damping_critical", "0.02", "-time_end", "2e-3")
rows, finite = outcome(code, out)
energy = worst(rows, "energy_balance_error")
angle = math.degrees(math.atan(0.004 / 0.05))
check(code == 0 and finite and energy < 1e-3,
      f"sliver triangles (smallest angle {angle:.1f} deg): exit {code}, finite {finite}, energy balance {energy:.1e} "
      f"(tolerance 1e-3)")

# A stiff crack-element penalty, explicit: 1e4 E.
code, lines, out = run("stiff_penalty", "-scene", os.path.join(input_dir, "brazilian_disc.yaml"),
                       "-mech_penalty_normal", "3e14", "-mesh_size", "0.004", "-time_end", "2e-4")
rows, finite = outcome(code, out)
energy = worst(rows, "energy_balance_error")
check(code == 0 and finite and energy < 1e-3,
      f"penalty 1e4 E (explicit, the Brazilian disc): exit {code}, finite {finite}, energy balance {energy:.1e} "
      f"(tolerance 1e-3)")

# The staggered split at 10 x and 100 x the coupling step.
for factor in (10, 100):
    code, lines, out = run(f"quasistatic_split_{factor}", "-scene", os.path.join(input_dir, "pressurised_crack.yaml"),
                           "-couple_dt", str(factor), "-time_end", str(2 * factor))
    rows, finite = outcome(code, out)
    balance = worst(rows, "mass_balance_error")
    pressure = column(rows, "injection_pressure")
    check(code == 0 and finite and balance < 1e-9 and min(pressure[1:]) > 0,
          f"quasi-static split at {factor} x the coupling step: exit {code}, finite {finite}, mass balance "
          f"{balance:.1e}, pressure {pressure[-1] if pressure else math.nan:.4e} Pa")
    code, lines, out = run(f"dynamic_split_{factor}", "-scene", os.path.join(input_dir, "kgd.yaml"),
                           "-couple_dt", str(2e-4 * factor), "-time_end", str(min(0.04, 4e-4 * factor)))
    if code == 0:
        rows, finite = finite_output(out)
        balance, energy = worst(rows, "mass_balance_error"), worst(rows, "energy_balance_error")
        # Less accurate, bounded: at 100 x (two coupling steps in the run) the balances are 7e-15 and 1.4e-2.
        check(finite and balance < 1e-5 and energy < 0.2,
              f"dynamic split at {factor} x the coupling step: ran to the end, finite {finite}, mass balance "
              f"{balance:.1e} (1e-5), energy {energy:.1e} (0.2), fracture length {column(rows, 'fracture_length')[-1]:.3f} m")
    else:
        stopped_with_diagnostic(f"dynamic split at {factor} x the coupling step", code, lines, out)
# Injection so fast that breakdown comes within the first coupling steps: the kgd scene at 30 x and
# 100 x its rate. At 30 x the notch breaks down in the first step and 20 elements break in the
# second; it must run to the end. At 100 x it may stop, but only with the diagnostic.
for factor in (30, 100):
    code, lines, out = run(f"fast_injection_{factor}", "-scene", os.path.join(input_dir, "kgd.yaml"),
                           "-flow_well_well", f"rate {1e-3 * factor:g}", "-time_end", "0.002")
    if code == 0 or factor == 30:
        rows, finite = outcome(code, out)
        balance, energy = worst(rows, "mass_balance_error"), worst(rows, "energy_balance_error")
        broken = column(rows, "broken_count")
        within = next((i for i, b in enumerate(broken) if b > 0), -1) if rows else -1
        check(code == 0 and finite and balance < 1e-8 and energy < 2e-2 and 0 < within <= 3,
              f"injection at {factor} x the rate: exit {code}, finite {finite}, breakdown in coupling step {within} "
              f"(<= 3), mass balance {balance:.1e} (1e-8), energy balance {energy:.1e} (2e-2)")
    else:
        stopped_with_diagnostic(f"injection at {factor} x the rate", code, lines, out)

# A hydraulic fracture reaching a natural fracture: the kgd block with a cohesionless frictional joint
# (0.6 m, across the path at x = 0.5 m). The fluid enters the joint at about 0.016 s and the right wing
# is arrested there; the joint, dry until then, must not hand the mechanics a suction when it joins, nor
# take the path's pressure within the sub-steps before the flow has filled it (wet_new_breaks once did: the
# loaded joint opened ahead of its fluid, the tip went to suction and its nodes rang at the explicit step's
# limit, energy balance 1.6 when the flow's residual changed by rounding).
code, lines, out = run("natural_fracture", "-scene", os.path.join(input_dir, "kgd.yaml"), "-mesh_file",
                       os.path.join(os.path.dirname(os.path.abspath(__file__)), "kgd_natural_fracture.geo"),
                       "-mesh_refine", "path,notch,natural", "-flow_fractures", "notch,path,natural",
                       "-time_end", "0.025", "-output_fields_interval", "0.025")
rows, finite = outcome(code, out)
balance, energy = worst(rows, "mass_balance_error"), worst(rows, "energy_balance_error")
wet = column(rows, "fracture_length")[-1] if rows else 0.0
held = column(rows, "fracture_volume")[-1] if rows else math.nan
opened = column(rows, "crack_volume")[-1] - column(rows, "crack_volume")[0] if rows else math.nan
with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
    xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
    mid = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
    joint = (np.abs(mid[:, 0] - 0.5) < 1e-6) & (np.abs(mid[:, 1]) < 0.3)
    last = f[sorted(k for k in f if k.startswith("frame"))[-1]]
    joint_pressure = float(np.min(last["fracture_pressure"][:][joint]))
# The joint is filled: the wet length holds at least the notch (0.2 m), the path from the notch to the joint
# (0.1 to 0.5 m: 0.4 m) and the whole joint (0.6 m), 1.2 m from the geometry (kgd_natural_fracture.geo),
# whatever the left wing does.
FILLED = 0.2 + 0.4 + 0.6
check(code == 0 and finite and balance < 1e-8 and energy < 2e-2 and wet >= FILLED - 1e-9 and joint_pressure > 0
      and abs(opened - held) < 0.1 * held,
      f"fracture reaching a natural fracture: exit {code}, finite {finite}, mass balance {balance:.1e} (1e-8), "
      f"energy balance {energy:.1e} (2e-2; 0.41 before dry parts kept their fluid), wet length {wet:.3f} m "
      f"(>= {FILLED:.1f}: notch, path to the joint and the whole joint wet), least joint pressure {joint_pressure:.3g} Pa (> 0), crack volume opened "
      f"{opened:.3e} against the fluid {held:.3e} m2 (10 %)")

# A 200 K thermal shock at t = 0 (tests/verification/thermal_block.geo, 0.1 m, h = 5 mm, granite: lambda = 3
# W/(m K), rho c = 2.5e6 J/(m3 K), alpha_s = 2.4e-5 1/K). The sides are held at T_inj from the first heat
# step (1e-5 s, 1e-6 of h^2 / kappa): the boundary rows jump by 200 K, the triangles beside them by up to
# 2/3 of it, up to K alpha_s theta = 96 MPa of stress applied within one explicit step. Lumped capacity and
# backward Euler on a Delaunay mesh keep an M-matrix at any step: no value leaves [T_inj, T0] (1e-6 of the
# difference). A stress s applied at once moves the rock at most 2 s / (rho c_p) (the step's release wave
# doubled at a free face): 19.5 m/s. Elastic, the energy balance holds to 1e-3. Breakable, the surface
# spalls into fragments: each turns freely (the thermal forces are taken on the current geometry: on
# the reference one they spun the fragments up, 617 m/s and the guard's stop at 0.12 ms), and the run must
# end without the guard; its energy balance is printed, not asserted: shattering within a step is the
# crack law's step error with Y-Geo's shear law (0.21 at the default step, 0.072 at half of it; 1.6e-2
# with the plastic shear branch, which breaks 1 element here against Y-Geo's 102 and 42).
SHOCK, T_ROCK, E_ROCK, NU_ROCK, RHO = 200.0, 473.15, 30e9, 0.25, 2700.0
lam, mu = E_ROCK * NU_ROCK / ((1 + NU_ROCK) * (1 - 2 * NU_ROCK)), E_ROCK / (2 * (1 + NU_ROCK))
SPEED_LIMIT = 2 * E_ROCK / (3 * (1 - 2 * NU_ROCK)) * 2.4e-5 * SHOCK / (RHO * math.sqrt((lam + 2 * mu) / RHO))
block = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verification", "thermal_block.geo")
held = [a for side in ("left", "right", "top", "bottom") for a in (f"-heat_bc_{side}", f"temperature {T_ROCK - SHOCK}")]
for mechanics in ("elastic", "fdem"):
    code, lines, out = run(f"thermal_shock_{mechanics}", "-mesh_file", block, "-mesh_size", "0.005",
                           "-effects_mechanics", mechanics, "-effects_thermal", "on",
                           "-mech_youngs_modulus", str(E_ROCK),
                           "-mech_poisson_ratio", str(NU_ROCK), "-mech_density", str(RHO), "-mech_tensile_strength",
                           "5e6", "-mech_cohesion", "30e6", "-mech_fracture_energy_mode1", "40",
                           "-mech_fracture_energy_mode2", "400", "-heat_conductivity", "3", "-heat_heat_capacity",
                           "2.5e6", "-heat_thermal_expansion", "2.4e-5", "-heat_initial_temperature", str(T_ROCK),
                           *held,
                           "-heat_dt", "1e-5", "-time_end", "3e-4", "-output_fields_interval", "1e-4")
    rows, finite = outcome(code, out)
    energy, heat = worst(rows, "energy_balance_error"), worst(rows, "heat_balance_error")
    speed = worst(rows, "max_velocity")
    low = min(column(rows, "temperature_min")) - (T_ROCK - SHOCK) if rows else -math.inf
    high = T_ROCK - max(column(rows, "temperature_max")) if rows else -math.inf
    broken = column(rows, "broken_count")[-1] if mechanics == "fdem" and rows else 0
    energy_ok = energy < 1e-3 if mechanics == "elastic" else True
    check(code == 0 and finite and energy_ok and heat < 1e-10 and min(low, high) >= -1e-6 * SHOCK
          and speed <= SPEED_LIMIT and (mechanics == "elastic" or broken > 0),
          f"200 K shock at t = 0, {mechanics}: exit {code}, finite {finite}, largest speed {speed:.2f} m/s "
          f"(<= {SPEED_LIMIT:.1f}), energy balance {energy:.1e} ({'1e-3' if mechanics == 'elastic' else 'reported'}), "
          f"heat balance {heat:.1e} (1e-10), min - T_inj {low:.2e} K, T0 - max {high:.2e} K (>= -{1e-6 * SHOCK:g} K)"
          + (f", {broken:.0f} elements broken (> 0)" if mechanics == "fdem" else ""))

# Thermal + fracturing + flow under the guards: the EGS scene (input/egs_stimulation.yaml) with the rock at
# 220 C and the water at 20 C, 4 ms (the wall cracks from the cooling before the hole's pressure reaches
# Hubbert-Willis, verification.egs_scene). It must run with its balances (mass 1e-9, heat 1e-10, energy
# 5e-2, in bounds) or stop with the one-line diagnostic.
code, lines, out = run("egs_shock", "-scene", os.path.join(input_dir, "egs_stimulation.yaml"),
                       "-heat_initial_temperature", str(T_ROCK + 20), "-heat_well_wall",
                       f"temperature {T_ROCK + 20 - SHOCK}", "-time_end", "0.004", "-output_fields_interval", "0.004")
if code == 0:
    rows, finite = finite_output(out)
    mass, heat = worst(rows, "mass_balance_error"), worst(rows, "heat_balance_error")
    energy = worst(rows, "energy_balance_error")
    low = min(column(rows, "temperature_min")) - (T_ROCK + 20 - SHOCK)
    high = T_ROCK + 20 - max(column(rows, "temperature_max"))
    check(finite and mass < 1e-9 and heat < 1e-10 and energy < 5e-2 and min(low, high) >= -1e-6 * SHOCK,
          f"EGS scene, 200 K colder water: ran to the end, finite {finite}, mass balance {mass:.1e} (1e-9), heat "
          f"{heat:.1e} (1e-10), energy {energy:.1e} (5e-2), min - T_inj {low:.2e} K, T0 - max {high:.2e} K, "
          f"{column(rows, 'broken_count')[-1]:.0f} broken")
else:
    stopped_with_diagnostic("EGS scene, 200 K colder water", code, lines, out)

# A block torn apart (the 0.1 m granite block, h = 5 mm, its left and right sides pulled at 2 m/s, 0.2 ms,
# the default step): 43 elements break within a few steps, most from their peak past the whole softening
# curve in one. Each step of a point whose state moves books what the central differences made it take,
# the trapezoid of its traction vectors over its gap's change less what it stores (crack_law.hpp,
# step_dissipation); booked as the stored drop at the new opening, the balance read 8.9e-2 here (twice the
# work for a snap). With the plastic shear branch it must hold the fracturing runs' 5e-2; the balance falls
# with the step as central differences do (3.0e-3 / 7.3e-4 at 0.45 / 0.225 of it). With Y-Geo's shear law
# (its strength moves with the compression, with no energy behind it) the balance is printed, not asserted.
for law, extra in (("plastic shear", ["-mech_shear_plastic"]), ("Y-Geo shear", [])):
    code, lines, out = run(f"torn_{law.split()[0]}", "-mesh_file", block, "-mesh_size", "0.005",
                           "-effects_mechanics", "fdem", "-mech_youngs_modulus", str(E_ROCK),
                           "-mech_poisson_ratio", str(NU_ROCK), "-mech_density", str(RHO), "-mech_tensile_strength",
                           "5e6", "-mech_cohesion", "30e6", "-mech_fracture_energy_mode1", "40",
                           "-mech_fracture_energy_mode2", "400", "-mech_bc_left", "velocity_x -2", "-mech_bc_right",
                           "velocity_x 2", "-time_end", "2e-4", "-output_fields_interval", "1e-4", *extra)
    rows, finite = outcome(code, out)
    energy = worst(rows, "energy_balance_error")
    broken = column(rows, "broken_count")[-1] if rows else 0
    asserted = law == "plastic shear"
    check(code == 0 and finite and broken > 0 and (energy < 5e-2 or not asserted),
          f"block torn apart at 2 m/s, {law}: exit {code}, finite {finite}, {broken:.0f} elements broken, energy "
          f"balance {energy:.1e} ({'5e-2' if asserted else 'reported'})")
sys.exit(1 if failures else 0)
