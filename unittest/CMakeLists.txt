find_package(GTest REQUIRED)

file(GLOB MCA_LINE_CHECKED_FILES ${PROJECT_SOURCE_DIR}/src/MCA/*.cpp ${PROJECT_SOURCE_DIR}/src/MCA/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

# mpirun as root (CI and these machines) needs Open MPI's explicit consent.
set(MCA_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

add_library(mca_testing STATIC mca_testing.cpp mca_scenes.cpp)
target_include_directories(mca_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mca_testing PUBLIC lammps_interface GTest::gmock GTest::gtest)
target_compile_definitions(mca_testing PUBLIC
  MCA_PLUGIN_FILE="$<TARGET_FILE:mcaplugin>"
  MCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(mca_testing PRIVATE ${MCA_WARNINGS})
add_dependencies(mca_testing mcaplugin)

# mca_add_test(NAME source [RANKS n ...] [LINK_STYLES]): one gtest binary, run on each rank count.
function(mca_add_test name source)
  cmake_parse_arguments(T "LINK_STYLES" "" "RANKS" ${ARGN})
  if(NOT T_RANKS)
    set(T_RANKS 1)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE mca_testing)
  if(T_LINK_STYLES)
    target_link_libraries(${name} PRIVATE mca_styles)
  endif()
  target_compile_options(${name} PRIVATE ${MCA_WARNINGS})
  foreach(n ${T_RANKS})
    if(n EQUAL 1)
      add_test(NAME ${name} COMMAND ${name})
    else()
      add_test(NAME ${name}_np${n}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} ${MPIEXEC_PREFLAGS}
                       $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
      set_tests_properties(${name}_np${n} PROPERTIES PROCESSORS ${n})
    endif()
  endforeach()
  get_property(tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${tests} PROPERTIES ENVIRONMENT "${MCA_TEST_ENV}"
                       WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

# pure functions: linked with the styles' objects, no LAMMPS instance
add_executable(test_mca_physics test_mca_physics.cpp)
target_link_libraries(test_mca_physics PRIVATE mca_styles GTest::gmock GTest::gtest)
target_compile_options(test_mca_physics PRIVATE ${MCA_WARNINGS})
add_test(NAME test_mca_physics COMMAND test_mca_physics)
add_executable(test_mca_cell test_mca_cell.cpp)
target_link_libraries(test_mca_cell PRIVATE mca_styles GTest::gmock GTest::gtest_main)
target_compile_options(test_mca_cell PRIVATE ${MCA_WARNINGS})
add_test(NAME test_mca_cell COMMAND test_mca_cell)

mca_add_test(test_plugin test_plugin.cpp)
mca_add_test(test_atom_vec_mca test_atom_vec_mca.cpp RANKS 1 2)
mca_add_test(test_pair_mca_elastic test_pair_mca_elastic.cpp)
mca_add_test(test_pair_mca_mpi test_pair_mca_mpi.cpp RANKS 1 2 4)
mca_add_test(test_pair_mca_plastic test_pair_mca_plastic.cpp)
mca_add_test(test_pair_mca_fracture test_pair_mca_fracture.cpp)
mca_add_test(test_pair_mca_stability test_pair_mca_stability.cpp)
mca_add_test(test_pair_mca_cells test_pair_mca_cells.cpp RANKS 1 2)
mca_add_test(test_pair_mca_workflows test_pair_mca_workflows.cpp RANKS 1 2)
mca_add_test(test_pair_mca_removal test_pair_mca_removal.cpp RANKS 1 2)
mca_add_test(test_fix_mca_pressure test_fix_mca_pressure.cpp RANKS 1 2)
mca_add_test(test_pair_mca_inputs test_pair_mca_inputs.cpp RANKS 1 2)
if(MCA_WITH_OPENMP)
  # 2 threads per rank
  mca_add_test(test_pair_mca_omp test_pair_mca_omp.cpp RANKS 1 2)
endif()

# build/lmp runs the matching LAMMPS with the plugin auto-loaded, under mpirun too.
add_test(NAME lmp_autoload_np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${CMAKE_BINARY_DIR}/lmp
                 -log none -in ${CMAKE_CURRENT_SOURCE_DIR}/in.plugin_autoload)
set_tests_properties(lmp_autoload_np2 PROPERTIES ENVIRONMENT "${MCA_TEST_ENV}" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "atoms: 64" FAIL_REGULAR_EXPRESSION "ERROR")

# the LAMMPS Python module drives the plugin (examples/python)
add_test(NAME python_module_example
         COMMAND ${CMAKE_BINARY_DIR}/mca-python ${PROJECT_SOURCE_DIR}/examples/python/bulk_modulus.py)
set_tests_properties(python_module_example PROPERTIES ENVIRONMENT "${MCA_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "ratio (0\\.999[89]|1\\.000[01])" FAIL_REGULAR_EXPRESSION "Error|ERROR")

# LAMMPS' clang-format settings (scripts/format.sh) allow 100 columns; comments are not reflowed
# by them, so the length is checked here
add_test(NAME line_length
         COMMAND awk "length > 100 { print FILENAME \":\" FNR \": \" length \" columns\"; bad = 1 } END { exit bad }"
                 ${MCA_LINE_CHECKED_FILES})

# no circle of includes between the files of the package (a style's header included by a file
# whose header it includes): the fixes and computes reach the pair style through
# mca_interaction.h only
add_test(NAME include_cycles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_include_cycles.py
                 ${PROJECT_SOURCE_DIR}/src/MCA)

# the README's minimal input, as printed, run from a folder of its own
add_test(NAME readme_minimal_input
         COMMAND sh -c "mkdir -p readme_minimal && cd readme_minimal && awk '/^A minimal input/ {on = 1; next} on && /^    / {sub(/^    /, \"\"); print; block = 1; next} block && NF {exit}' ${PROJECT_SOURCE_DIR}/README.md > in.minimal && ${CMAKE_BINARY_DIR}/lmp -log none -in in.minimal")
set_tests_properties(readme_minimal_input PROPERTIES PASS_REGULAR_EXPRESSION "Loop time of .* 200 steps"
                     FAIL_REGULAR_EXPRESSION "ERROR")

# ---- examples/restart: a run continued from its restart file and from its data file ----------
# The three inputs of examples/restart run in a folder of their own; the runs continued from the
# restart file and from the data file (read_data ... fix MCA_PAIRS "mca pairs" "MCA Pairs") must
# print the thermo output of the uninterrupted run (check_restart_example.sh). Serial, and on 2
# MPI ranks.
add_test(NAME example_restart
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_restart_example.sh ${CMAKE_BINARY_DIR}/lmp
                 ${PROJECT_SOURCE_DIR}/examples/restart ${CMAKE_CURRENT_BINARY_DIR}/example_restart)
add_test(NAME example_restart_np2
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_restart_example.sh ${CMAKE_BINARY_DIR}/lmp
                 ${PROJECT_SOURCE_DIR}/examples/restart ${CMAKE_CURRENT_BINARY_DIR}/example_restart_np2
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
set_tests_properties(example_restart example_restart_np2 PROPERTIES
                     ENVIRONMENT "${MCA_TEST_ENV}"
                     FAIL_REGULAR_EXPRESSION "differs from the uninterrupted run")
set_tests_properties(example_restart_np2 PROPERTIES PROCESSORS 2)

# LAMMPS' force-style tests (test_pair_style of the LAMMPS source) of pair_style mca and mca/omp
add_subdirectory(force-styles)
