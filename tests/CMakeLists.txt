add_library(hydrofrac_test_support STATIC support/test_support.cpp support/petsc_gtest_main.cpp)
target_include_directories(hydrofrac_test_support PUBLIC support)
target_link_libraries(hydrofrac_test_support PUBLIC hydrofrac_lib GTest::gtest)

# One executable per test source; label = its folder.
function(hydrofrac_gtest source label)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hydrofrac_test_support hydrofrac_warnings)
  target_compile_definitions(${name} PRIVATE HF_INPUT_DIR="${PROJECT_SOURCE_DIR}/input")
  add_test(NAME ${label}.${name} COMMAND ${name})
  set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT 600)
endfunction()

foreach(label unit verification stability)
  file(GLOB sources CONFIGURE_DEPENDS ${label}/test_*.cpp)
  foreach(source ${sources})
    hydrofrac_gtest(${source} ${label})
  endforeach()
endforeach()

# Runs of the hydrofrac command (Debian's python3 sees h5py; the PATH one may not).
set(HF_SCENE ${PROJECT_SOURCE_DIR}/input/brazilian_disc.yaml)
set(HF_FLOW_SCENE ${PROJECT_SOURCE_DIR}/input/ghassemi_leakoff.yaml)
# One CTest test per script: label.<name> runs <label>/<name>.py with the arguments, under a timeout (s).
function(hydrofrac_script_test label name timeout)
  add_test(NAME ${label}.${name} COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${label}/${name}.py ${ARGN})
  set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

set(HF_INPUT ${PROJECT_SOURCE_DIR}/input)
find_program(HF_MPIEXEC NAMES mpiexec mpirun REQUIRED)
hydrofrac_script_test(input bad_input 600 $<TARGET_FILE:hydrofrac> ${HF_SCENE} ${HF_FLOW_SCENE})
# docs/options.md is what -help says (tools/python/options_doc.py); fails with the diff and the command to regenerate it.
add_test(NAME input.options_doc COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/options_doc.py
         --hydrofrac $<TARGET_FILE:hydrofrac> --check ${PROJECT_SOURCE_DIR}/docs/options.md)
set_tests_properties(input.options_doc PROPERTIES LABELS input TIMEOUT 120)
hydrofrac_script_test(verification output_files 600 $<TARGET_FILE:hydrofrac> ${HF_SCENE})
hydrofrac_script_test(verification probe_points 300 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(verification brazilian_strength 900 $<TARGET_FILE:hydrofrac> ${HF_SCENE})
hydrofrac_script_test(verification flow_mpi 600 ${HF_MPIEXEC} $<TARGET_FILE:hydrofrac> ${HF_FLOW_SCENE})
set_tests_properties(verification.flow_mpi PROPERTIES LABELS "verification;parallel")
# The FDEM's pieces and halo exchange on two ranks against one piece (test_fdem_halo runs on one rank too).
add_test(NAME verification.fdem_halo_2ranks COMMAND ${HF_MPIEXEC} -n 2 --oversubscribe $<TARGET_FILE:test_fdem_halo>)
set_tests_properties(verification.fdem_halo_2ranks PROPERTIES LABELS "verification;parallel" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The hydrofrac command's FDEM on two ranks against one (the Brazilian disc through its breakage).
hydrofrac_script_test(verification fdem_mpi 600 ${HF_MPIEXEC} $<TARGET_FILE:hydrofrac> ${HF_SCENE})
set_tests_properties(verification.fdem_mpi PROPERTIES LABELS "verification;parallel")
# The coupled scenes (kgd, shale_multistage) on two ranks against one, and a restart on two.
hydrofrac_script_test(verification coupled_mpi 900 ${HF_MPIEXEC} $<TARGET_FILE:hydrofrac> ${HF_INPUT})
set_tests_properties(verification.coupled_mpi PROPERTIES LABELS "verification;parallel")
hydrofrac_script_test(verification coupled_scene 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/pressurised_crack.yaml)
hydrofrac_script_test(verification kgd_toughness 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/kgd.yaml)
hydrofrac_script_test(verification kgd_free_split 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(verification kgd_turning 900 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(verification kgd_crossing 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(verification shale_free 900 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(verification kgd_viscosity 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/kgd_viscous.yaml)
hydrofrac_script_test(verification shale_shadow 900 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/shale_multistage.yaml
                      ${HF_INPUT}/shale_multistage.geo ${HF_INPUT}/shale_multistage_tight.geo)
foreach(regime toughness viscosity)  # one script, the two storage regimes of the leak-off limit
  set(scene ${HF_INPUT}/kgd_leakoff.yaml)
  if(regime STREQUAL "viscosity")
    set(scene ${HF_INPUT}/kgd_leakoff_viscous.yaml)
  endif()
  add_test(NAME verification.kgd_leakoff_${regime}
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/kgd_leakoff.py $<TARGET_FILE:hydrofrac> ${scene} ${regime})
  set_tests_properties(verification.kgd_leakoff_${regime} PROPERTIES LABELS verification TIMEOUT 600)
endforeach()
hydrofrac_script_test(verification hubbert_willis 900 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/borehole_breakdown.yaml)
hydrofrac_script_test(verification accuracy_cost_quick 900 $<TARGET_FILE:hydrofrac>
                      ${PROJECT_SOURCE_DIR}/benchmarks/accuracy_cost.py)
hydrofrac_script_test(verification ghassemi_poroelastic 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/ghassemi_poroelastic.yaml)
hydrofrac_script_test(verification parameter_study 600 ${PROJECT_SOURCE_DIR}/tools/python/study.py $<TARGET_FILE:hydrofrac>
                      ${HF_INPUT}/kgd.yaml)
# cmake --install into a temporary prefix; the installed binary runs a scene and draws its plots from elsewhere.
hydrofrac_script_test(verification installed_tree 300 ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
hydrofrac_script_test(verification leakoff_scene 300 $<TARGET_FILE:hydrofrac> ${HF_FLOW_SCENE})
hydrofrac_script_test(verification granite_disc 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/granite_disc.yaml)
hydrofrac_script_test(verification granite_grains 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/granite_disc_grains.yaml)
hydrofrac_script_test(verification granite_lubrication 600 $<TARGET_FILE:hydrofrac>
                      ${HF_INPUT}/granite_disc_lubrication.yaml)
hydrofrac_script_test(verification heat_conduction 300 $<TARGET_FILE:hydrofrac>
                      ${CMAKE_CURRENT_SOURCE_DIR}/verification/heat_strip.geo)
hydrofrac_script_test(verification thermal_stress 300 $<TARGET_FILE:hydrofrac>
                      ${CMAKE_CURRENT_SOURCE_DIR}/verification/thermal_block.geo)
hydrofrac_script_test(verification thermal_pressurisation 300 $<TARGET_FILE:hydrofrac>
                      ${CMAKE_CURRENT_SOURCE_DIR}/verification/heat_strip.geo)
hydrofrac_script_test(verification lauwerier 300 $<TARGET_FILE:hydrofrac>
                      ${CMAKE_CURRENT_SOURCE_DIR}/verification/lauwerier.geo)
hydrofrac_script_test(verification thermal_borehole 600 $<TARGET_FILE:hydrofrac>
                      ${CMAKE_CURRENT_SOURCE_DIR}/verification/hubbert_willis_polar.geo ${HF_INPUT}/borehole_breakdown.yaml)
hydrofrac_script_test(verification egs_scene 600 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/egs_stimulation.yaml)
hydrofrac_script_test(verification effects_cost 300 $<TARGET_FILE:hydrofrac> ${HF_SCENE} ${HF_INPUT}/kgd.yaml)
hydrofrac_script_test(stability unstable_run 600 $<TARGET_FILE:hydrofrac> ${HF_SCENE})
hydrofrac_script_test(stability coupled_split_failure 300 $<TARGET_FILE:hydrofrac> ${HF_INPUT}/kgd.yaml)
hydrofrac_script_test(stability hard_cases 900 $<TARGET_FILE:hydrofrac> ${HF_INPUT})
hydrofrac_script_test(stability checkpoint_restart 600 ${HF_MPIEXEC} $<TARGET_FILE:hydrofrac> ${HF_INPUT})
# Runs of the command checked by tests/support/expect_exit.py: the exact exit code (0 for a run that
# must succeed; 2 input, 3 instability, 4 otherwise for one that must fail) and a regular expression on
# its output. PASS_REGULAR_EXPRESSION and WILL_FAIL are not used: both ignore which code came back, so a
# crash would pass. hydrofrac_expect(label name code regex [--stderr-line] -- command ...)
set(HF_EXPECT ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_exit.py)
function(hydrofrac_expect label name code regex)
  add_test(NAME ${label}.${name} COMMAND ${HF_EXPECT} ${code} ${regex} ${ARGN})
  set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT 600)
endfunction()
# The quick start's default scene (quickstart.sh), shortened: it breaks down and the fracture grows.
hydrofrac_expect(verification default_scene 0 "fracture: [1-9][0-9]* broken crack elements.*results in .*summary.json"
                 -- $<TARGET_FILE:hydrofrac> -scene ${HF_INPUT}/kgd.yaml -time_end 0.01
                 -output_dir ${CMAKE_BINARY_DIR}/test_output/default_scene -output_progress_interval 0)
hydrofrac_expect(input version 0 "^hydrofrac [0-9]+\\.[0-9]+\\.[0-9]+" -- $<TARGET_FILE:hydrofrac> --version)
hydrofrac_expect(input help 0
  "Explicit FDEM mechanics options:.*-mech_youngs_modulus <3e\\+10 : 0\\.>: Young's modulus \\(Pa\\)"
  -- $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -help)
hydrofrac_expect(input unused_option_is_reported 0 "warning: option -mech_yongs_modulus 3e9 was given but not used"
                 -- $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6 -mech_yongs_modulus 3e9
                 -output_dir ${CMAKE_BINARY_DIR}/test_output/unused -output_progress_interval 0)
# Fatal: bad input, exit 2, one error line naming the option.
hydrofrac_expect(input unused_option_can_be_fatal 2
                 "option -mech_yongs_modulus was given but no module uses it \\(-error_on_unused_options\\)" --stderr-line
                 -- $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6 -mech_yongs_modulus 3e9
                 -error_on_unused_options -output_dir ${CMAKE_BINARY_DIR}/test_output/unused_fatal)
# "residual_friction_angle" also ends in "friction_angle": the region must come out as "rock".
hydrofrac_expect(input region_property_suffix 0 "results in .*summary.json"
                 -- $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6
                 -mech_region_rock_residual_friction_angle 25 -error_on_unused_options
                 -output_dir ${CMAKE_BINARY_DIR}/test_output/region_suffix -output_progress_interval 0)

# A fresh clone has no CTestCostData.txt, so ctest -j starts tests in the order above and can leave a
# long one for last; COST (seconds in one run on a slow machine, 2026-12-21) starts the longest first.
set(HF_TEST_COSTS
    verification.hubbert_willis=370 verification.kgd_crossing=248 stability.checkpoint_restart=234
    verification.kgd_turning=206 verification.kgd_leakoff_toughness=176 verification.kgd_leakoff_viscosity=170
    verification.shale_free=146 verification.shale_shadow=145 verification.brazilian_strength=132
    verification.granite_disc=131 stability.hard_cases=145 verification.thermal_borehole=70 verification.egs_scene=30 verification.granite_lubrication=112
    verification.granite_grains=86 verification.kgd_free_split=81 verification.kgd_toughness=53
    verification.test_sneddon=46 verification.kgd_viscosity=40 verification.parameter_study=40
    input.bad_input=38 verification.accuracy_cost_quick=31 verification.test_borehole_well=20
    verification.test_joint_gap=20 verification.ghassemi_poroelastic=20)
foreach(entry ${HF_TEST_COSTS})
  string(REPLACE "=" ";" name_cost ${entry})
  list(GET name_cost 0 name)
  list(GET name_cost 1 cost)
  set_tests_properties(${name} PROPERTIES COST ${cost})
endforeach()
