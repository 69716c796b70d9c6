# Every tests/test_<name>.cpp is one GoogleTest executable registered as ctest "<name>".
# A file named test_<name>_mpi.cpp is also registered on 2 MPI ranks as "<name>_np2".
# Tests find their data through FSILAB_SOURCE_DIR and their scratch space through
# FSILAB_TEST_OUTPUT_DIR (one folder per test, under the build tree).
#
# Labels, so that a contributor runs what fits the moment (ctest -L unit before a commit):
#   unit         fast and single-process: the default for a test not listed below
#   convergence  rates over several nested meshes (manufactured and exact solutions)
#   case         runs of real cases (benchmark or verification case files) and of the built
#                binary (cli: each start of fsilab costs about a second of MPI start-up)
#   mpi          every <name>_np2 entry (2 ranks), whatever its single-rank entry is
# A test's label is chosen by its name here; `ctest -L` matches labels as a regular expression,
# so no label may contain another.
set(FSILAB_CASE_TESTS
  cli compare coupling_added_mass_model coupling_fsi1 coupling_fsi1_ranks coupling_pressure_wave
  coupling_restart coupling_plate_3d fluid_cfd1 fsi1_steady run_cases solid_csm unified_fsi1 unified_fsi3_window unified_restart
  unified_step_control interrupt_resume_unified interrupt_resume_partitioned kill_resume_unified
  kill_resume_partitioned run_refusals bad_input_corpus valves_bmhv unified_contact valves_bmhv_3d_geometry
  valves_native valves_bmhv_unified valves_native_partitioned valves_native_3d_geometry valves_bmhv_3d
  rank_agreement_fsi3 rank_agreement_valve diverged_run full_disk valve_contact_restart)
set(FSILAB_CONVERGENCE_TESTS convergence fluid_kovasznay solid_manufactured fluid_pipe_3d)

function(fsilab_test_label name out)
  if(name IN_LIST FSILAB_CASE_TESTS)
    set(${out} case PARENT_SCOPE)
  elseif(name IN_LIST FSILAB_CONVERGENCE_TESTS)
    set(${out} convergence PARENT_SCOPE)
  else()
    set(${out} unit PARENT_SCOPE)
  endif()
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_executable(${stem} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_main.cpp)
  target_compile_options(${stem} PRIVATE ${FSILAB_WARNINGS})
  target_link_libraries(${stem} PRIVATE ${FSILAB_MODULES} GTest::gtest)
  target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(outdir ${CMAKE_CURRENT_BINARY_DIR}/output/${name})
  target_compile_definitions(${stem} PRIVATE
    FSILAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FSILAB_BINARY="$<TARGET_FILE:fsilab>"
    FSILAB_TEST_OUTPUT_DIR="${outdir}"
    MPIEXEC="${MPIEXEC_EXECUTABLE}")
  file(READ ${src} text)
  if(text MATCHES "FSILAB_BINARY")  # only the command-line tests need the app built first
    add_dependencies(${stem} fsilab)
  endif()
  if(name MATCHES "_mpi$")
    string(REGEX REPLACE "_mpi$" "" base ${name})
    fsilab_test_label(${base} label)
    add_test(NAME ${base} COMMAND ${mpirun} -np 1 $<TARGET_FILE:${stem}>)
    add_test(NAME ${base}_np2 COMMAND ${mpirun} -np 2 $<TARGET_FILE:${stem}>)
    set_tests_properties(${base} ${base}_np2 PROPERTIES PROCESSORS 2)
    set_tests_properties(${base} PROPERTIES LABELS ${label})
    set_tests_properties(${base}_np2 PROPERTIES LABELS mpi)
  else()
    fsilab_test_label(${name} label)
    add_test(NAME ${name} COMMAND $<TARGET_FILE:${stem}>)
    set_tests_properties(${name} PROPERTIES LABELS ${label})
  endif()
endforeach()

# The size rules of the solver modules (no file over 500 lines, no function over 80).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME code_sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_sizes.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME code_sizes_scanner COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_sizes.py
         --self-test)
set_tests_properties(code_sizes code_sizes_scanner PROPERTIES LABELS unit)
# The module dependency rules of README "Layout" (unified/ includes nothing from coupling/, ...).
add_test(NAME module_dependencies COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_dependencies.py
         ${PROJECT_SOURCE_DIR})
set_tests_properties(module_dependencies PROPERTIES LABELS unit)
# The valve pictures (benchmarks/charts/valve_history.py, valve_snapshots.py) on synthetic runs,
# under the interpreter the charts are drawn with (Debian's, which has matplotlib and h5py).
add_test(NAME valve_charts COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_valve_charts.py)
set_tests_properties(valve_charts PROPERTIES LABELS unit)
# The cost-growth chart (benchmarks/charts/cost_growth.py) on synthetic compare tables.
add_test(NAME cost_growth_chart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cost_growth_chart.py)
set_tests_properties(cost_growth_chart PROPERTIES LABELS unit)
# The drag-and-lift chart of a periodic run (benchmarks/charts/periodic_forces.py), on a synthetic run.
add_test(NAME periodic_forces_chart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_periodic_forces_chart.py)
set_tests_properties(periodic_forces_chart PROPERTIES LABELS unit)
add_test(NAME soak_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_soak_report.py)
set_tests_properties(soak_report PROPERTIES LABELS unit)
# The 3D valve pictures (benchmarks/charts/plane_slice.py, valve_snapshots_3d.py): a plane's cut of
# a cube's tetrahedra against the cross-section, and a synthetic 3D run drawn.
add_test(NAME valve_snapshots_3d COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_valve_snapshots_3d.py)
set_tests_properties(valve_snapshots_3d PROPERTIES LABELS unit)
