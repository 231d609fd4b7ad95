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
vg_add_test(test_order LABELS unit)
vg_add_test(test_checkpoint LABELS unit restart)
