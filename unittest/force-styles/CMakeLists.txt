# LAMMPS' force-style tests of pair_style mca and mca/omp: the harness of the LAMMPS source
# (unittest/force-styles: test_pair_style with its YAML reader and writer), compiled from the
# LAMMPS tree in place, runs the YAML files of this folder. Each holds the reference forces,
# stress and energy of a scene (in.mca); the harness checks them with newton on and off, after
# read_restart, after read_data of the data file it wrote, with pair_modify nofdotr, over 4 steps
# of fix nve, with -sf omp (pair_style mca/omp on 4 threads) and for extract(). Why a YAML skips
# a check or prepares its scene as it does is said in its pre_commands (LAMMPS comments, which
# the harness writes back when it regenerates the file).
#
# The plugin is auto-loaded from LAMMPS_PLUGIN_PATH, not by "plugin load" in pre_commands: the
# harness checks the prerequisite styles before it runs pre_commands, and its restart check
# starts with "clear", which unloads the plugins and auto-loads those of LAMMPS_PLUGIN_PATH
# again. The material file is found through LAMMPS_POTENTIALS.
#
# The references are the results of the code they were written with, checked to the epsilon of
# each file (1e-13, relative). Regenerated (after a change of the results that is meant) by
#   TEST_ARGS=-u ctest --test-dir build -R ManybodyPairStyle -E _omp
# which rewrites the YAML files; a change that keeps the results bit for bit changes only their
# date_generated lines (git diff).
set(HARNESS_DIR "${LAMMPS_SOURCE}/unittest/force-styles")
if(NOT EXISTS "${HARNESS_DIR}/test_pair_style.cpp")
  message(FATAL_ERROR "LAMMPS_SOURCE has no unittest/force-styles/test_pair_style.cpp")
endif()
# LAMMPS' own find module for libyaml (Debian: libyaml-dev)
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE}/cmake/Modules")
find_package(YAML REQUIRED)

# the YAML writer and error statistics are in unittest/force-styles (LAMMPS 4 Feb 2025) or in
# unittest (LAMMPS 4 Jul 2026)
set(HARNESS_SOURCES ${HARNESS_DIR}/test_config_reader.cpp ${HARNESS_DIR}/test_main.cpp)
foreach(source yaml_writer.cpp error_stats.cpp)
  if(EXISTS "${HARNESS_DIR}/${source}")
    list(APPEND HARNESS_SOURCES "${HARNESS_DIR}/${source}")
  else()
    list(APPEND HARNESS_SOURCES "${HARNESS_DIR}/../${source}")
  endif()
endforeach()
add_library(force_style_harness STATIC ${HARNESS_SOURCES})
# where the harness finds the input files the YAML files name
target_compile_definitions(force_style_harness PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(force_style_harness PUBLIC "${HARNESS_DIR}" "${HARNESS_DIR}/..")
target_link_libraries(force_style_harness PUBLIC lammps_interface Yaml::Yaml GTest::gmock GTest::gtest)

add_executable(test_pair_style ${HARNESS_DIR}/test_pair_style.cpp)
target_link_libraries(test_pair_style PRIVATE force_style_harness)
add_dependencies(test_pair_style mcaplugin)

set(FORCE_STYLE_ENV LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:mcaplugin>
    LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials OMP_PROC_BIND=false)

# One test per YAML file, and one of its omp check where the plugin has pair_style mca/omp. A
# missing plugin makes the harness skip its checks: here that fails. The checks of a file write
# and read the same restart and data files: they run one at a time.
file(GLOB FORCE_STYLE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/manybody-pair-*.yaml)
foreach(yaml ${FORCE_STYLE_TESTS})
  get_filename_component(name ${yaml} NAME_WE)
  string(REGEX REPLACE "^manybody-pair-" "ManybodyPairStyle:" test ${name})
  add_test(NAME ${test} COMMAND test_pair_style ${yaml} --gtest_filter=-PairStyle.omp)
  set(tests ${test})
  if(MCA_WITH_OPENMP)
    add_test(NAME ${test}_omp COMMAND test_pair_style ${yaml} --gtest_filter=PairStyle.omp)
    list(APPEND tests ${test}_omp)
  endif()
  set_tests_properties(${tests} PROPERTIES ENVIRONMENT "${FORCE_STYLE_ENV}"
                       WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" RESOURCE_LOCK ${name}
                       FAIL_REGULAR_EXPRESSION "prerequisite styles")
endforeach()
