cmake_minimum_required(VERSION 3.20)
project(vibrogas VERSION 0.1.0 LANGUAGES C)

option(VG_OPENMP "Build with OpenMP" ON)
option(VG_WERROR "Treat warnings as errors" OFF)
option(VG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VG_SHARED "Build libvibrogas as a shared library" OFF)
option(VG_BUILD_TESTS "Build the test suite" ON)
option(VG_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2 -g -DNDEBUG")
set(CMAKE_C_FLAGS_DEBUG "-O1 -g")

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
# LAPACK's dgeev (through LAPACKE) for the dense nonsymmetric eigenproblems of the linearized
# hydrodynamics; Debian's lapacke.pc pulls in the LAPACK/BLAS that the alternatives select
# (OpenBLAS when installed).
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
# UMFPACK (SuiteSparse) for the sparse Newton systems of the 2D hydrostatic states. Debian's
# libsuitesparse-dev ships no CMake or pkg-config files for it.
find_path(UMFPACK_INCLUDE_DIR suitesparse/umfpack.h REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
if(VG_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
endif()

# Git hash at configure time (for --version and run.json).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE VG_GITHASH
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR VG_GITHASH STREQUAL "")
  set(VG_GITHASH "unknown")
endif()
configure_file(include/vibrogas/version.h.in ${CMAKE_BINARY_DIR}/include/vibrogas/version.h @ONLY)

set(VG_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
  -Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla -Wformat=2 -Wundef)
add_library(vg_flags INTERFACE)
target_compile_options(vg_flags INTERFACE ${VG_WARNINGS} -ffp-contract=off)
target_compile_definitions(vg_flags INTERFACE _POSIX_C_SOURCE=200809L)
if(VG_WERROR)
  target_compile_options(vg_flags INTERFACE -Werror)
endif()
if(NOT VG_OPENMP)
  # Without OpenMP the parallel loops run serially; their pragmas are expected to be ignored.
  target_compile_options(vg_flags INTERFACE -Wno-unknown-pragmas)
endif()
if(VG_SANITIZE)
  target_compile_options(vg_flags INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(vg_flags INTERFACE -fsanitize=address,undefined)
endif()

# The library: every .c under src/<module>/, except the CLI.
file(GLOB VG_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.c)
list(FILTER VG_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
if(VG_SHARED)
  add_library(vibrogas SHARED ${VG_LIB_SOURCES})
else()
  add_library(vibrogas STATIC ${VG_LIB_SOURCES})
endif()
set_target_properties(vibrogas PROPERTIES C_VISIBILITY_PRESET hidden
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
target_include_directories(vibrogas
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${RANDOM123_INCLUDE_DIR})
target_compile_definitions(vibrogas PRIVATE VG_GITHASH="${VG_GITHASH}")
target_include_directories(vibrogas SYSTEM PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(vibrogas PRIVATE vg_flags GSL::gsl ZLIB::ZLIB PkgConfig::INIH
  PkgConfig::LAPACKE ${UMFPACK_LIBRARY} m)
if(VG_OPENMP)
  target_link_libraries(vibrogas PRIVATE OpenMP::OpenMP_C)
endif()
# A static library must carry its private dependencies to whoever links it.
if(NOT VG_SHARED)
  target_link_libraries(vibrogas INTERFACE GSL::gsl ZLIB::ZLIB PkgConfig::INIH
    PkgConfig::LAPACKE ${UMFPACK_LIBRARY} m)
  if(VG_OPENMP)
    target_link_libraries(vibrogas INTERFACE OpenMP::OpenMP_C)
  endif()
endif()

# The command-line tool, built as build/vibrogas: its core (option tables, config files, output
# directories, signals, run control and the run driver's hooks) is an internal static library
# that the tests link; the commands (src/cli/cmd_*.c) and main.c make the executable.
set(VG_CLI_CORE_SOURCES opts.c config.c outdir.c signals.c runctl.c runout.c)
list(TRANSFORM VG_CLI_CORE_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/cli/)
add_library(vibrogas-clicore STATIC ${VG_CLI_CORE_SOURCES})
target_include_directories(vibrogas-clicore PUBLIC ${CMAKE_SOURCE_DIR}/src/cli)
target_link_libraries(vibrogas-clicore PUBLIC vibrogas PkgConfig::INIH m PRIVATE vg_flags)
file(GLOB VG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/cmd_*.c)
add_executable(vibrogas-cli ${CMAKE_SOURCE_DIR}/src/cli/main.c ${CMAKE_SOURCE_DIR}/src/cli/mpi.c
  ${VG_CLI_SOURCES})
set_target_properties(vibrogas-cli PROPERTIES OUTPUT_NAME vibrogas
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(vibrogas-cli PRIVATE ${CMAKE_SOURCE_DIR}/src/cli ${RANDOM123_INCLUDE_DIR})
target_link_libraries(vibrogas-cli PRIVATE vibrogas-clicore vibrogas vg_flags GSL::gsl
  PkgConfig::INIH m)
# Where `vibrogas paper` finds its gnuplot scripts without --figures: ./figures, then the
# source tree's, then the installed copy.
target_compile_definitions(vibrogas-cli PRIVATE
  VG_FIGURES_SOURCE="${CMAKE_SOURCE_DIR}/figures"
  VG_FIGURES_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/vibrogas/figures")
if(VG_OPENMP)
  target_link_libraries(vibrogas-cli PRIVATE OpenMP::OpenMP_C)
endif()

# Distributed sweeps (src/cli/mpi.c): Open MPI from Debian (libopenmpi-dev, openmpi-bin). Off,
# or MPI not found: the tool runs as one process, as always.
option(VG_MPI "Distribute sweeps over MPI ranks (vibrogas sweep / paper under mpirun)" OFF)
set(VG_HAVE_MPI OFF)
if(VG_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(VG_HAVE_MPI ON)
    target_link_libraries(vibrogas-cli PRIVATE MPI::MPI_C)
    target_compile_definitions(vibrogas-cli PRIVATE VG_HAVE_MPI)
  else()
    message(WARNING "VG_MPI=ON but no MPI found: building without MPI")
  endif()
endif()

if(VG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VG_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Installation: library, headers, pkg-config file and the executable.
install(TARGETS vibrogas vibrogas-cli
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/vibrogas DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/include/vibrogas/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vibrogas)
# The .pc file finds its prefix from where it is installed (LIBDIR/pkgconfig), so that
# `cmake --install --prefix P` gives a working file for any P.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(VG_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  set(VG_PC_PREFIX "\${pcfiledir}/..")
  string(REPLACE "/" ";" _libdir_parts "${CMAKE_INSTALL_LIBDIR}")
  foreach(_part ${_libdir_parts})
    string(APPEND VG_PC_PREFIX "/..")
  endforeach()
endif()
configure_file(cmake/vibrogas.pc.in ${CMAKE_BINARY_DIR}/vibrogas.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vibrogas.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY figures/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vibrogas/figures
  FILES_MATCHING PATTERN "*.gp")
