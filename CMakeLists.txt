cmake_minimum_required(VERSION 3.18)
project(hydrofrac VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# --- dependencies (all from Debian 12) ---------------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_package(GTest REQUIRED)
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

add_library(hydrofrac_warnings INTERFACE)
target_compile_options(hydrofrac_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# tests/sanitize.sh builds with this on: address and undefined-behaviour checks in every target.
option(HYDROFRAC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(HYDROFRAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- the library, one folder per module --------------------------------------
# Every module folder of src/ but app/ (main): a new physics adds its folder and nothing here.
file(GLOB HF_SOURCES CONFIGURE_DEPENDS src/*/*.cpp)
list(FILTER HF_SOURCES EXCLUDE REGEX "/src/app/")
add_library(hydrofrac_lib STATIC ${HF_SOURCES})
target_include_directories(hydrofrac_lib PUBLIC include PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(hydrofrac_lib
  PUBLIC PkgConfig::PETSC PkgConfig::HDF5 MPI::MPI_CXX Eigen3::Eigen ${GMSH_LIBRARY}
  PRIVATE hydrofrac_warnings)
target_compile_definitions(hydrofrac_lib PUBLIC HYDROFRAC_VERSION="${PROJECT_VERSION}"
  HYDROFRAC_PYTHON="${DEBIAN_PYTHON}")

add_executable(hydrofrac src/app/main.cpp)
target_link_libraries(hydrofrac PRIVATE hydrofrac_lib hydrofrac_warnings)

# --- the Python scripts, found by the binary relative to itself (src/io/scripts.cpp) -------------
# Copied at build time into build/share/hydrofrac/python (re-copied when one changes) and installed
# into PREFIX/share/hydrofrac/python, beside PREFIX/bin/hydrofrac. Only the shipped ones: the other
# scripts in tools/python are for developers.
set(HF_SCRIPT_SUBDIR share/hydrofrac/python)
set_property(SOURCE src/io/scripts.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HYDROFRAC_SCRIPT_SUBDIR="${HF_SCRIPT_SUBDIR}")
set(HF_SCRIPTS plot_run.py study.py)
set(HF_SCRIPT_COPIES)
foreach(script ${HF_SCRIPTS})
  set(copy ${CMAKE_BINARY_DIR}/${HF_SCRIPT_SUBDIR}/${script})
  add_custom_command(OUTPUT ${copy}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/tools/python/${script} ${copy}
    DEPENDS ${PROJECT_SOURCE_DIR}/tools/python/${script} COMMENT "Copying tools/python/${script}")
  list(APPEND HF_SCRIPT_COPIES ${copy})
endforeach()
add_custom_target(hydrofrac_scripts ALL DEPENDS ${HF_SCRIPT_COPIES})
add_dependencies(hydrofrac hydrofrac_scripts)

# --- cmake --install build --prefix DIR: DIR/bin/hydrofrac, DIR/share/hydrofrac/{python,input} ------
install(TARGETS hydrofrac RUNTIME DESTINATION bin)
install(PROGRAMS ${HF_SCRIPT_COPIES} DESTINATION ${HF_SCRIPT_SUBDIR})
install(DIRECTORY input/ DESTINATION share/hydrofrac/input FILES_MATCHING PATTERN "*.yaml" PATTERN "*.geo")

# --- tests and benchmarks ------------------------------------------------------
enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
