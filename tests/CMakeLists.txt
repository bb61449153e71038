add_library(hydrofrac_test_support STATIC support/test_support.cpp support/petsc_gtest_main.cpp)
target_include_directories(hydrofrac_test_support PUBLIC support)
target_link_libraries(hydrofrac_test_support PUBLIC hydrofrac_lib GTest::gtest)

# One executable per test source; label = its folder.
function(hydrofrac_gtest source label)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hydrofrac_test_support hydrofrac_warnings)
  add_test(NAME ${label}.${name} COMMAND ${name})
  set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT 600)
endfunction()

foreach(label unit verification stability)
  file(GLOB sources CONFIGURE_DEPENDS ${label}/test_*.cpp)
  foreach(source ${sources})
    hydrofrac_gtest(${source} ${label})
  endforeach()
endforeach()
