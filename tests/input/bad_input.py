#!/usr/bin/python3
"""Bad input: every case exits with code 2 (the README: 2 for input, 3 for an instability, 4 otherwise)
and one clear line on stderr, never crashes, and never leaves an output folder whose summary.json
claims a complete run."""
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

hydrofrac, scene, flow_scene = sys.argv[1], sys.argv[2], sys.argv[3]
work = tempfile.mkdtemp(prefix="hydrofrac_bad_input_")
bad_yaml = os.path.join(work, "bad.yaml")
with open(bad_yaml, "w") as f:
    f.write("mesh:\n  file: [unclosed\n  size: 0.1\n")
not_a_folder = os.path.join(work, "a_file")
open(not_a_folder, "w").close()
bad_msh = os.path.join(work, "bad.msh")
with open(bad_msh, "w") as f:
    f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\ngarbage\n")
empty_group = os.path.join(work, "empty_group.geo")
with open(empty_group, "w") as f:  # the scene's disc with a physical curve that holds nothing
    f.write(open(os.path.join(os.path.dirname(scene), "brazilian_disc.geo")).read() + '\nPhysical Curve("empty") = {};\n')
based_on_nothing = os.path.join(work, "based.yaml")
with open(based_on_nothing, "w") as f:
    f.write("based_on: no_such_scene.yaml\ntime:\n  end: 1\n")
unset_typo = os.path.join(work, "unset_typo.yaml")
with open(unset_typo, "w") as f:  # the scene's own options, one of them misspelt in 'unset'
    f.write(f"based_on: {scene}\nunset: mech_tensile_strenght\n")
unset_alone = os.path.join(work, "unset_alone.yaml")
with open(unset_alone, "w") as f:
    f.write("unset: mech_tensile_strength\ntime:\n  end: 1\n")
grain_geo = os.path.join(os.path.dirname(scene), "granite_disc_grains.geo")  # OpenCASCADE, for -mesh_grains
truncated_checkpoint = os.path.join(work, "truncated.h5")
with open(truncated_checkpoint, "wb") as f:
    f.write(b"\x89HDF\r\n\x1a\n" + bytes(100))  # an HDF5 signature and nothing after it

# (name, extra arguments, words the message must contain)
cases = [
    ("missing scene", ["-scene", os.path.join(work, "none.yaml")], ["-scene", "none.yaml", "not found"]),
    ("missing .geo", ["-mesh_file", os.path.join(work, "none.geo")], ["-mesh_file", "none.geo"]),
    ("malformed YAML", ["-scene", bad_yaml], ["bad.yaml", "YAML"]),
    ("missing base scene", ["-scene", based_on_nothing], ["based.yaml", "based_on = no_such_scene.yaml", "not found"]),
    ("unset of an option the base lacks", ["-scene", unset_typo], ["unset_typo.yaml", "mech_tensile_strenght",
                                                                    "does not set"]),
    ("unset without a base", ["-scene", unset_alone], ["unset_alone.yaml", "needs based_on"]),
    ("negative E", ["-mech_youngs_modulus", "-3e9"], ["-mech_youngs_modulus", "-3000000000", "> 0"]),
    ("nu = 0.5", ["-mech_poisson_ratio", "0.5"], ["-mech_poisson_ratio", "0.5", "(-1, 0.5)"]),
    ("zero density", ["-mech_density", "0"], ["-mech_density", "> 0"]),
    ("unknown boundary name", ["-mech_bc_lft", "fixed"], ["-mech_bc_lft", "'lft'", "rim"]),
    ("zero mesh size", ["-mesh_size", "0"], ["-mesh_size", "> 0"]),
    ("unwritable output folder", ["-output_dir", os.path.join(not_a_folder, "out")], ["-output_dir", "cannot"]),
    ("not a number", ["-mech_density", "heavy"], ["-mech_density", "heavy", "not a number"]),
    ("unknown effect", ["-effects_fluid", "magma"], ["-effects_fluid", "magma", "unknown"]),
    ("bad boundary kind", ["-mech_bc_rim", "glued"], ["-mech_bc_rim", "glued", "allowed"]),
    ("unstable safety factor", ["-mech_dt_safety", "1.5"], ["-mech_dt_safety", "-mech_dt_allow_unstable"]),
    ("negative end time", ["-time_end", "-1"], ["-time_end", "> 0"]),
    ("grain fractions sum", ["-mech_grains", "50", "-mech_grain_minerals", "quartz,feldspar",
                             "-mech_grain_fractions", "0.5,0.6"], ["-mech_grain_fractions", "sum to 1.1"]),
    ("Weibull modulus", ["-mech_weibull_modulus", "0.5"], ["-mech_weibull_modulus", "[1, 100]"]),
    ("negative tensile strength", ["-mech_tensile_strength", "-1e6"], ["-mech_tensile_strength", "> 0"]),
    ("cavitation above the start", ["-effects_fluid", "cavity", "-cavity_borehole", "rim", "-cavity_cavitation_pressure",
                                    "1e6"], ["-cavity_cavitation_pressure", "-cavity_initial_pressure"]),
    ("negative joint aperture", ["-mech_joint_aperture", "-1e-3"], ["-mech_joint_aperture", ">= 0"]),
    ("open joints under in-situ stress", ["-mech_joint_aperture", "1e-3", "-mech_insitu_stress", "-1e6,-1e6,0"],
     ["-mech_joint_aperture", "-mech_insitu_stress", "equilibrium"]),
    ("DFN does not fit", ["-mesh_dfn_count", "500", "-mesh_dfn_length_mean", "0.04"], ["-mesh_dfn_count", "fit"]),
    ("strength on a boundary curve", ["-mech_curve_rim_tensile_strength", "1e6"], ["-mech_curve_rim_", "boundary"]),
    ("unknown pair material", ["-mech_pair_quartz_mica_cohesion", "1e6"], ["-mech_pair_quartz_mica_cohesion"]),
    ("leak-off without a fluid", ["-effects_leakoff", "darcy"], ["-effects_leakoff", "lubrication"]),
    ("poroelastic without the matrix flow", ["-effects_poroelastic", "on"], ["-effects_poroelastic", "darcy"]),
    ("unknown poroelastic choice", ["-effects_poroelastic", "yes"], ["-effects_poroelastic", "yes", "off, on"]),
    ("negative conductivity", ["-effects_thermal", "on", "-heat_conductivity", "-1"],
     ["-heat_conductivity", "-1", "> 0"]),
    ("zero heat capacity", ["-effects_thermal", "on", "-heat_region_rock_heat_capacity", "0"],
     ["-heat_region_rock_heat_capacity", "> 0"]),
    ("negative thermal expansion", ["-effects_thermal", "on", "-heat_thermal_expansion", "-1e-5"],
     ["-heat_thermal_expansion", ">= 0"]),
    ("well temperature without the effect", ["-heat_well_rim", "temperature 300"],
     ["-heat_well_rim", "-effects_thermal on"]),
    ("bad well temperature", ["-effects_thermal", "on", "-heat_well_rim", "hot"], ["-heat_well_rim", "hot",
                                                                                  "temperature EXPR"]),
    ("zero fluid heat capacity", ["-effects_thermal", "on", "-heat_fluid_heat_capacity", "0"],
     ["-heat_fluid_heat_capacity", "> 0"]),
    ("Vogel's C", ["-effects_thermal", "on", "-heat_vogel_c", "-5"], ["-heat_vogel_c", ">= 0"]),
    ("fluid thermal expansion", ["-effects_thermal", "on", "-heat_fluid_thermal_expansion", "0.5"],
     ["-heat_fluid_thermal_expansion", "0.5", "[0, 0.01)"]),
    ("porosity of one", ["-effects_thermal", "on", "-heat_region_rock_porosity", "1"],
     ["-heat_region_rock_porosity", "[0, 1)"]),
    ("bad heat condition", ["-effects_thermal", "on", "-heat_bc_rim", "cold"], ["-heat_bc_rim", "cold", "allowed"]),
    ("unknown heat curve", ["-effects_thermal", "on", "-heat_bc_lft", "insulated"], ["-heat_bc_lft", "'lft'", "rim"]),
    ("heat scheme", ["-effects_thermal", "on", "-heat_ts_type", "bdf"], ["-heat_ts_type", "bdf", "beuler", "cn"]),
    ("timed initial temperature", ["-effects_thermal", "on", "-heat_initial_temperature", "300 + t"],
     ["-heat_initial_temperature", "x and y only"]),
    ("malformed .msh", ["-mesh_file", bad_msh], ["bad.msh", "gmsh failed", "Could not read"]),
    ("empty physical group", ["-mesh_file", empty_group, "-mech_bc_empty", "fixed"], ["-mech_bc_empty", "'empty'", "rim"]),
    ("DFN segments cannot fit", ["-mesh_dfn_count", "3", "-mesh_dfn_length_mean", "0.2"],
     ["-mesh_dfn_count", "only 0 segments fit"]),
    ("grains in a built-in geometry", ["-mesh_grains", "50"], ["-mesh_grains", "OpenCASCADE"]),
    ("grains without minerals", ["-mesh_file", grain_geo, "-mesh_grains", "20"], ["-mesh_grains", "-mech_grain_minerals"]),
    ("grains from mesh and mech", ["-mesh_file", grain_geo, "-mesh_grains", "20", "-mech_grains", "10",
                                   "-mech_grain_minerals", "quartz", "-mech_grain_fractions", "1",
                                   "-mech_region_quartz_youngs_modulus", "5e10"], ["-mech_grains = 10", "-mesh_grains"]),
    ("under one element a grain", ["-mesh_file", grain_geo, "-mesh_grains", "20", "-mesh_grain_elements_across", "0.5"],
     ["-mesh_grain_elements_across", "0.5", "at least 1"]),
    ("truncated checkpoint", ["-restart", truncated_checkpoint], ["-restart", "truncated.h5", "truncated or corrupt"]),
    ("missing checkpoint", ["-restart", os.path.join(work, "none.h5")], ["-restart", "none.h5", "not found"]),
    ("negative checkpoint interval", ["-checkpoint_interval", "-1"], ["-checkpoint_interval", "-1"]),
]
darcy = ["-effects_leakoff", "darcy", "-flow_leakoff_rate", "0"]
flow_cases = [
    ("negative viscosity", ["-flow_viscosity", "-1e-3"], ["-flow_viscosity", "> 0"]),
    ("negative permeability", darcy + ["-flow_permeability", "-1e-15"], ["-flow_permeability", ">= 0"]),
    ("unknown leak-off", ["-effects_leakoff", "magic"], ["-effects_leakoff", "magic", "unknown"]),
    ("coupling without a step", ["-effects_mechanics", "elastic", "-mech_youngs_modulus", "1e10",
                                 "-mech_poisson_ratio", "0.25", "-mech_density", "2700"], ["-couple_dt", "> 0"]),
    ("Biot coefficient above 1", ["-effects_mechanics", "elastic", "-mech_youngs_modulus", "1e10",
                                  "-mech_poisson_ratio", "0.25", "-mech_density", "2700", "-couple_dt", "1",
                                  "-couple_biot_coefficient", "1.5"], ["-couple_biot_coefficient", "1.5"]),
    ("unknown coupling mode", ["-effects_mechanics", "elastic", "-mech_youngs_modulus", "1e10", "-mech_poisson_ratio",
                               "0.25", "-mech_density", "2700", "-couple_dt", "1", "-couple_mode", "implicit"],
     ["-couple_mode", "implicit", "quasistatic, dynamic"]),
    ("well outside the domain", ["-flow_well_injection", "rate 1e-4 at 5000 0"], ["-flow_well_injection", "outside"]),
    ("unknown well", ["-flow_well_nowhere", "rate 1e-4"], ["-flow_well_nowhere", "no physical point"]),
    ("bad well kind", ["-flow_well_injection", "flow 1e-4"], ["-flow_well_injection", "allowed"]),
    ("negative perforation friction", ["-flow_well_injection", "rate 1e-4 shared friction -1"],
     ["-flow_well_injection", "'-1'", "> 0", "Pa s2/m4"]),
    ("friction without a value", ["-flow_well_injection", "rate 1e-4 shared friction"],
     ["-flow_well_injection", "'friction' needs a value"]),
    ("bad expression", ["-flow_aperture", "1e-3*(1-x"], ["-flow_aperture", "missing ')'"]),
    ("unknown fracture curve", ["-flow_fractures", "crack"], ["-flow_fractures", "crack"]),
    ("uniform leak-off without rate", ["-flow_leakoff_rate", "0"], ["-flow_leakoff_rate"]),
    ("closed incompressible fracture", ["-flow_well_extraction", "rate 0"], ["closed region", "-flow_fluid_compressibility"]),
    ("storage given twice", darcy + ["-flow_storage", "1e-9", "-flow_biot_modulus", "1e9"], ["-flow_storage", "-flow_biot_modulus"]),
    ("flow condition on unknown curve", ["-flow_bc_top", "pressure 0"], ["-flow_bc_top"]),
    ("negative minimum aperture", ["-flow_min_aperture", "-1e-6"], ["-flow_min_aperture", ">= 0"]),
]
coupled_scene = os.path.join(os.path.dirname(flow_scene), "pressurised_crack.yaml")
coupled_cases = [
    ("fixed-point passes with bdf", ["-couple_iterations", "3", "-flow_ts_type", "bdf"],
     ["-couple_iterations", "bdf", "beuler"]),
]
cases = ([(n, e, w, scene) for n, e, w in cases] + [(n, e, w, flow_scene) for n, e, w in flow_cases] +
         [(n, e, w, coupled_scene) for n, e, w in coupled_cases])



def run_case(case):
    """One case: its report lines and whether it failed."""
    name, extra, words, case_scene = case
    out = os.path.join(work, name.replace(" ", "_"))
    args = [hydrofrac, "-scene", case_scene, "-output_dir", out, "-output_progress_interval", "0"] + extra
    run = subprocess.run(args, capture_output=True, text=True, timeout=120)
    lines = [l for l in run.stderr.splitlines() if l.strip()]
    problems = []
    if run.returncode != 2:  # the README: 2 for input, 3 for an instability, 4 otherwise
        problems.append(f"exit {run.returncode}" + (f" (killed by signal {-run.returncode})" if run.returncode < 0 else "")
                        + ", not 2 (bad input)")
    if len(lines) != 1 or not lines[0].startswith("hydrofrac: error: "):
        problems.append(f"stderr is not one 'hydrofrac: error:' line: {lines!r}")
    for w in words:
        if lines and w not in lines[0]:
            problems.append(f"message lacks {w!r}")
    summary = os.path.join(out, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("status") == "complete":
        problems.append("summary.json claims a complete run")
    report = [f"{name:26s} exit {run.returncode}: {lines[0] if lines else '(no message)'}"]
    return report + [f"    FAIL: {p}" for p in problems], bool(problems)


# Each case is a short start-up that mostly waits (MPI and the options): three at a time, reported in order.
failures = 0
with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
    for report, failed in pool.map(run_case, cases):
        print("\n".join(report))
        failures += failed

print(f"{len(cases) - failures} of {len(cases)} bad-input cases exit 2 with one clear line (required: all)")
sys.exit(1 if failures else 0)
