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
add_test(NAME input.bad_input COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/input/bad_input.py
         $<TARGET_FILE:hydrofrac> ${HF_SCENE} ${HF_FLOW_SCENE})
add_test(NAME verification.output_files COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/output_files.py
         $<TARGET_FILE:hydrofrac> ${HF_SCENE})
add_test(NAME verification.brazilian_strength COMMAND ${DEBIAN_PYTHON}
         ${CMAKE_CURRENT_SOURCE_DIR}/verification/brazilian_strength.py $<TARGET_FILE:hydrofrac> ${HF_SCENE})
set_tests_properties(verification.brazilian_strength PROPERTIES LABELS verification TIMEOUT 900)
find_program(HF_MPIEXEC NAMES mpiexec mpirun REQUIRED)
add_test(NAME verification.flow_mpi COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/flow_mpi.py
         ${HF_MPIEXEC} $<TARGET_FILE:hydrofrac> ${HF_FLOW_SCENE})
set_tests_properties(verification.flow_mpi PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.coupled_scene COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/coupled_scene.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input/pressurised_crack.yaml)
set_tests_properties(verification.coupled_scene PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.kgd_toughness COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/kgd_toughness.py
         $<TARGET_FILE:hydrofrac> ${CMAKE_SOURCE_DIR}/input/kgd.yaml)
set_tests_properties(verification.kgd_toughness PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.hubbert_willis COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/hubbert_willis.py
         $<TARGET_FILE:hydrofrac> ${CMAKE_SOURCE_DIR}/input/borehole_breakdown.yaml)
set_tests_properties(verification.hubbert_willis PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.accuracy_cost_quick COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/accuracy_cost_quick.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/benchmarks/accuracy_cost.py)
set_tests_properties(verification.accuracy_cost_quick PROPERTIES LABELS verification TIMEOUT 900)
add_test(NAME verification.ghassemi_poroelastic COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/ghassemi_poroelastic.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input/ghassemi_poroelastic.yaml)
set_tests_properties(verification.ghassemi_poroelastic PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.parameter_study COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/parameter_study.py
         ${PROJECT_SOURCE_DIR}/src/io/study.py $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input/kgd.yaml)
set_tests_properties(verification.parameter_study PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.leakoff_scene COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/leakoff_scene.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input/ghassemi_leakoff.yaml)
set_tests_properties(verification.leakoff_scene PROPERTIES LABELS verification TIMEOUT 300)
add_test(NAME verification.granite_disc COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/granite_disc.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input/granite_disc.yaml)
set_tests_properties(verification.granite_disc PROPERTIES LABELS verification TIMEOUT 600)
add_test(NAME verification.effects_cost COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/verification/effects_cost.py
         $<TARGET_FILE:hydrofrac> ${HF_SCENE} ${PROJECT_SOURCE_DIR}/input/kgd.yaml)
set_tests_properties(verification.effects_cost PROPERTIES LABELS verification TIMEOUT 300)
# The quick start's default scene (quickstart.sh), shortened: it breaks down and the fracture grows.
add_test(NAME verification.default_scene COMMAND $<TARGET_FILE:hydrofrac> -scene ${PROJECT_SOURCE_DIR}/input/kgd.yaml
         -time_end 0.01 -output_dir ${CMAKE_BINARY_DIR}/test_output/default_scene -output_progress_interval 0)
set_tests_properties(input.bad_input PROPERTIES LABELS input TIMEOUT 600)
set_tests_properties(verification.output_files verification.default_scene PROPERTIES LABELS verification TIMEOUT 600)
set_tests_properties(verification.default_scene PROPERTIES
  PASS_REGULAR_EXPRESSION "fracture: [1-9][0-9]* broken crack elements.*results in .*summary.json")
add_test(NAME stability.unstable_run COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stability/unstable_run.py
         $<TARGET_FILE:hydrofrac> ${HF_SCENE})
set_tests_properties(stability.unstable_run PROPERTIES LABELS stability TIMEOUT 600)
add_test(NAME stability.coupled_split_failure COMMAND ${DEBIAN_PYTHON}
         ${CMAKE_CURRENT_SOURCE_DIR}/stability/coupled_split_failure.py $<TARGET_FILE:hydrofrac> ${CMAKE_SOURCE_DIR}/input/kgd.yaml)
set_tests_properties(stability.coupled_split_failure PROPERTIES LABELS stability TIMEOUT 300)
add_test(NAME stability.hard_cases COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/stability/hard_cases.py
         $<TARGET_FILE:hydrofrac> ${PROJECT_SOURCE_DIR}/input)
set_tests_properties(stability.hard_cases PROPERTIES LABELS stability TIMEOUT 900)
add_test(NAME input.version COMMAND $<TARGET_FILE:hydrofrac> --version)
set_tests_properties(input.version PROPERTIES LABELS input PASS_REGULAR_EXPRESSION "^hydrofrac [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME input.help COMMAND $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -help)
set_tests_properties(input.help PROPERTIES LABELS input
  PASS_REGULAR_EXPRESSION "Explicit FDEM mechanics options:.*-mech_youngs_modulus <3e\\+10 : 0\\.>: Young's modulus \\(Pa\\)")
add_test(NAME input.unused_option_is_reported COMMAND $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6
         -mech_yongs_modulus 3e9 -output_dir ${CMAKE_BINARY_DIR}/test_output/unused -output_progress_interval 0)
set_tests_properties(input.unused_option_is_reported PROPERTIES LABELS input
  PASS_REGULAR_EXPRESSION "warning: option -mech_yongs_modulus 3e9 was given but not used")
add_test(NAME input.unused_option_can_be_fatal COMMAND $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6
         -mech_yongs_modulus 3e9 -error_on_unused_options -output_dir ${CMAKE_BINARY_DIR}/test_output/unused_fatal)
set_tests_properties(input.unused_option_can_be_fatal PROPERTIES LABELS input WILL_FAIL TRUE)
# "residual_friction_angle" also ends in "friction_angle": the region must come out as "rock".
add_test(NAME input.region_property_suffix COMMAND $<TARGET_FILE:hydrofrac> -scene ${HF_SCENE} -time_end 1e-6
         -mech_region_rock_residual_friction_angle 25 -error_on_unused_options
         -output_dir ${CMAKE_BINARY_DIR}/test_output/region_suffix -output_progress_interval 0)
set_tests_properties(input.region_property_suffix PROPERTIES LABELS input PASS_REGULAR_EXPRESSION "results in .*summary.json")
