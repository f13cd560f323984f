# Builds the MCA package as a LAMMPS plugin (mcaplugin.so) against an existing LAMMPS build,
# plus its unit tests. scripts/lammps.sh provides LAMMPS; scripts/test.sh drives the whole.
#   cmake -S . -B build -DLAMMPS_SOURCE=<lammps tree> -DLAMMPS_BUILD=<lammps cmake build>
cmake_minimum_required(VERSION 3.16)
project(mca VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Use a separate build folder: cmake -S . -B build ...")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(LAMMPS_SOURCE "" CACHE PATH "LAMMPS source tree (holding src/ and cmake/)")
set(LAMMPS_BUILD "" CACHE PATH "LAMMPS cmake build folder (holding liblammps.so and lmp)")
if(NOT EXISTS "${LAMMPS_SOURCE}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE='${LAMMPS_SOURCE}' has no src/lammps.h (run scripts/lammps.sh)")
endif()
find_library(LAMMPS_LIBRARY NAMES lammps PATHS "${LAMMPS_BUILD}" NO_DEFAULT_PATH REQUIRED)
find_program(LAMMPS_EXECUTABLE NAMES lmp PATHS "${LAMMPS_BUILD}" NO_DEFAULT_PATH REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 REQUIRED NO_MODULE)
find_path(VORO_INCLUDE_DIR voro++/voro++.hh REQUIRED)
find_library(VORO_LIBRARY NAMES voro++ REQUIRED)

# The LAMMPS interface a plugin compiles against: its headers, its integer sizes, its MPI.
add_library(lammps_interface INTERFACE)
target_include_directories(lammps_interface INTERFACE "${LAMMPS_SOURCE}/src")
target_compile_definitions(lammps_interface INTERFACE LAMMPS_SMALLBIG)
target_link_libraries(lammps_interface INTERFACE "${LAMMPS_LIBRARY}" MPI::MPI_CXX)

set(MCA_WARNINGS -Wall -Wextra -Wno-unused-parameter)

file(GLOB MCA_STYLE_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/MCA/*.cpp")
list(FILTER MCA_STYLE_SOURCES EXCLUDE REGEX ".*(mcaplugin|_omp)\\.cpp$")

# The OpenMP styles (pair_style mca/omp) build on the OPENMP package of LAMMPS (ThrOMP, fix
# omp): they are part of the plugin when the LAMMPS build has that package.
set(MCA_OPENMP AUTO CACHE STRING "Build pair_style mca/omp: AUTO (if LAMMPS has OPENMP), ON, OFF")
set(LAMMPS_HAS_OPENMP OFF)
if(EXISTS "${LAMMPS_BUILD}/CMakeCache.txt")
  file(STRINGS "${LAMMPS_BUILD}/CMakeCache.txt" lammps_openmp REGEX "^PKG_OPENMP:BOOL=(ON|on|On|1|YES|yes)$")
  if(lammps_openmp AND EXISTS "${LAMMPS_SOURCE}/src/OPENMP/thr_omp.h")
    set(LAMMPS_HAS_OPENMP ON)
  endif()
endif()
if(MCA_OPENMP STREQUAL "ON" AND NOT LAMMPS_HAS_OPENMP)
  message(FATAL_ERROR "MCA_OPENMP=ON needs a LAMMPS build with -D PKG_OPENMP=on")
endif()
set(MCA_WITH_OPENMP OFF)
if(LAMMPS_HAS_OPENMP AND NOT MCA_OPENMP STREQUAL "OFF")
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  set(MCA_WITH_OPENMP ON)
  list(APPEND MCA_STYLE_SOURCES "${PROJECT_SOURCE_DIR}/src/MCA/pair_mca_omp.cpp")
endif()
message(STATUS "pair_style mca/omp: ${MCA_WITH_OPENMP}")

# The styles, once, for the plugin and the tests.
add_library(mca_styles OBJECT ${MCA_STYLE_SOURCES})
target_include_directories(mca_styles PUBLIC "${PROJECT_SOURCE_DIR}/src/MCA")
target_include_directories(mca_styles SYSTEM PUBLIC "${VORO_INCLUDE_DIR}")
target_link_libraries(mca_styles PUBLIC lammps_interface Eigen3::Eigen "${VORO_LIBRARY}")
target_compile_options(mca_styles PRIVATE ${MCA_WARNINGS})
if(MCA_WITH_OPENMP)
  target_include_directories(mca_styles PUBLIC "${LAMMPS_SOURCE}/src/OPENMP")
  target_link_libraries(mca_styles PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(mca_styles PUBLIC MCA_WITH_OPENMP)
endif()

add_library(mcaplugin MODULE src/MCA/mcaplugin.cpp $<TARGET_OBJECTS:mca_styles>)
target_link_libraries(mcaplugin PRIVATE mca_styles)
target_compile_options(mcaplugin PRIVATE ${MCA_WARNINGS})
set_target_properties(mcaplugin PROPERTIES PREFIX "" SUFFIX ".so" LINK_FLAGS "-rdynamic")

# build/lmp: the matching LAMMPS with the plugin folder on LAMMPS_PLUGIN_PATH (auto-loaded).
configure_file(scripts/lmp.in "${CMAKE_BINARY_DIR}/lmp" @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)

# build/mca-python: python3 with the LAMMPS Python module, for scripts that load the plugin.
configure_file(scripts/mca-python.in "${CMAKE_BINARY_DIR}/mca-python" @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)

option(MCA_BUILD_TESTS "Build the unit tests" ON)
if(MCA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
