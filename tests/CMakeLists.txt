# Test suite. One executable per test_<name>.c, registered with ctest.
# Labels: unit, invariant, regression, restart, threads, cli, slow (left out of `make check`).
add_library(vg_test STATIC vg_test.c)
target_link_libraries(vg_test PUBLIC vibrogas GSL::gsl m PRIVATE vg_flags)
target_compile_definitions(vg_test PRIVATE VG_BINARY_DIR="${CMAKE_BINARY_DIR}")

# vg_add_test(NAME [LABELS l1 l2 ...] [TIMEOUT seconds] [SOURCES extra.c ...])
function(vg_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${name}.c ${T_SOURCES})
  target_link_libraries(${name} PRIVATE vg_test vibrogas vg_flags GSL::gsl m)
  if(VG_OPENMP)
    target_link_libraries(${name} PRIVATE OpenMP::OpenMP_C)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}
    ${RANDOM123_INCLUDE_DIR})
  target_compile_definitions(${name} PRIVATE VG_CLI="$<TARGET_FILE:vibrogas-cli>"
    VG_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${name} vibrogas-cli)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

vg_add_test(test_core LABELS unit)
vg_add_test(test_cli LABELS cli)
vg_add_test(test_rng LABELS unit)
vg_add_test(test_walls LABELS unit)
vg_add_test(test_sample LABELS unit)
vg_add_test(test_transport LABELS unit)
vg_add_test(test_enskog LABELS unit)
vg_add_test(test_order LABELS unit)
vg_add_test(test_checkpoint LABELS unit restart)
vg_add_test(test_refstate LABELS unit)
vg_add_test(test_config LABELS unit cli)
target_link_libraries(test_config PRIVATE vibrogas-clicore)
vg_add_test(test_dsmc LABELS unit invariant threads TIMEOUT 60)
# The same with OpenMP allowed one thread: each thread then runs several ranges of the
# DSMC step in turn, a path the default run (as many threads as ranges) does not take.
add_test(NAME test_dsmc_one_thread COMMAND test_dsmc)
set_tests_properties(test_dsmc_one_thread PROPERTIES LABELS "unit;threads" TIMEOUT 60
  ENVIRONMENT "OMP_THREAD_LIMIT=1")
# And with waiting threads asked to sleep: the step then meets at OpenMP's barrier instead of
# its own spin barrier (which it also leaves to OpenMP with more threads than processors, as
# in the 5-thread runs of test_dsmc on a 2-core machine).
add_test(NAME test_dsmc_passive_wait COMMAND test_dsmc)
set_tests_properties(test_dsmc_passive_wait PROPERTIES LABELS "unit;threads" TIMEOUT 60
  ENVIRONMENT "OMP_WAIT_POLICY=passive")
vg_add_test(test_cli_theory LABELS cli)
vg_add_test(test_sweep_dc LABELS unit)
vg_add_test(test_stability LABELS unit)
vg_add_test(test_stability_cli LABELS cli)
vg_add_test(test_dsmc_enskog LABELS unit)
vg_add_test(test_effective LABELS unit)
vg_add_test(test_effective_cli LABELS cli)
vg_add_test(test_linear LABELS unit)
# One BLAS thread, as the tool sets it (src/cli/main.c): OpenBLAS threads on these small
# matrices only add CPU time while ctest runs tests side by side.
set_tests_properties(test_linear PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
vg_add_test(test_spectrum_cli LABELS cli)
vg_add_test(test_hydro LABELS unit)
vg_add_test(test_hydro_cli LABELS cli)
vg_add_test(test_hydro_enskog LABELS unit)
set_tests_properties(test_hydro_enskog PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
set_tests_properties(test_hydro PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
vg_add_test(test_run LABELS unit restart)
vg_add_test(test_repro LABELS unit)
set_tests_properties(test_repro PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
vg_add_test(test_restart LABELS restart TIMEOUT 300)
vg_add_test(test_dsmc_physics LABELS invariant slow TIMEOUT 300)
vg_add_test(test_dsmc_resolve LABELS invariant restart threads TIMEOUT 120)
vg_add_test(test_calendar LABELS unit)
vg_add_test(test_edmd LABELS invariant TIMEOUT 120)
vg_add_test(test_edmd_hcs LABELS invariant)
vg_add_test(test_dsmc_wall LABELS invariant TIMEOUT 120)
vg_add_test(test_edmd_cli LABELS cli)
vg_add_test(test_dsmc_cli LABELS cli threads TIMEOUT 60)
vg_add_test(test_edmd_driven LABELS slow TIMEOUT 300)
vg_add_test(test_sweep LABELS regression threads cli TIMEOUT 300)
vg_add_test(test_sweep_rates LABELS regression TIMEOUT 300)
vg_add_test(test_edmd_restart LABELS restart)
vg_add_test(test_edmd_simd LABELS invariant)
vg_add_test(test_paper LABELS cli slow TIMEOUT 300)

# Seeded runs of both engines and of two sweeps give the recorded bytes (test_identity.sh).
add_test(NAME test_identity COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_identity.sh
  $<TARGET_FILE:vibrogas-cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/identity.sha256)
set_tests_properties(test_identity PROPERTIES LABELS "regression;cli" TIMEOUT 120)

# Distributed sweeps (VG_MPI with MPI found): 1, 2 and 3 ranks and a SIGTERM/--resume give the
# same bytes (test_mpi.sh).
if(VG_HAVE_MPI)
  add_test(NAME test_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi.sh
    $<TARGET_FILE:vibrogas-cli> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(test_mpi PROPERTIES LABELS "mpi;cli" TIMEOUT 300)
endif()

# Programs of examples/, built and run by the suite; each checks a physical fact itself (exit
# status) or prints values the docs state.
foreach(ex spectrum dsmc_run dsmc_resolved md_run sweep_rates hydro_bifurcation engine_run
    effective_box dsmc_enskog hydro_enskog)
  add_executable(example_${ex} ${CMAKE_SOURCE_DIR}/examples/${ex}.c)
  target_link_libraries(example_${ex} PRIVATE vibrogas vg_flags m)
  if(VG_OPENMP)
    target_link_libraries(example_${ex} PRIVATE OpenMP::OpenMP_C)
  endif()
  add_test(NAME example_${ex} COMMAND example_${ex})
  set_tests_properties(example_${ex} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
set_tests_properties(example_hydro_bifurcation example_hydro_enskog PROPERTIES ENVIRONMENT
  "OPENBLAS_NUM_THREADS=1")
# Delta_lin equals the exact marginal point (2.916043, docs/stability.md) at alpha = 0.95.
set_tests_properties(example_spectrum PROPERTIES
  PASS_REGULAR_EXPRESSION "Delta_lin = 2\\.916043 \\(exact marginal 2\\.916043\\)")

# The installed library, headers, vibrogas.pc and executable work from a fresh prefix
# (not under sanitizers: the example links the instrumented static library without them).
if(NOT VG_SANITIZE)
  add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(test_install PROPERTIES LABELS cli TIMEOUT 120)
endif()
