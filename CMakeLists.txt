cmake_minimum_required(VERSION 3.18)
project(pcsd VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asked for something else (never override an explicit choice).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PCSD_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PCSD_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
option(PCSD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCSD_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
option(PCSD_WITH_PCL "Build the PCL baselines (pcl_mls; needs libpcl-dev)" OFF)
option(PCSD_WITH_CGAL "Build the CGAL baselines (cgal_jet, cgal_bilateral, cgal_wlop; needs libcgal-dev)" OFF)
option(PCSD_WITH_PYTHON "Build the pcsd Python module (needs pybind11-dev, python3-dev, python3-numpy)" OFF)
option(PCSD_WITH_MPI "mpirun -np N pcsd denoise --tile-size L: ranks share the tiles (needs libopenmpi-dev)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Ceres REQUIRED)
# Debian's Ceres config imports the static libceres.a, which carries weak copies of Eigen's out-of-line
# helpers (aligned_malloc, ...) built for SSE2. Built with wider vectors (-march=native, -mavx2), pcsd then
# took some of its allocations from those copies and freed them with its own inlined AVX code, and crashed
# in its first eigensolve (docs/performance.md). An executable's own definitions bind before a shared
# library's, so link the shared libceres beside it when there is one.
get_target_property(_ceres_configs Ceres::ceres IMPORTED_CONFIGURATIONS)
foreach(_config IN LISTS _ceres_configs)
  get_target_property(_ceres_location Ceres::ceres IMPORTED_LOCATION_${_config})
  string(REGEX REPLACE "\\.a$" "${CMAKE_SHARED_LIBRARY_SUFFIX}" _ceres_shared "${_ceres_location}")
  if(NOT _ceres_shared STREQUAL _ceres_location AND EXISTS "${_ceres_shared}")
    set_target_properties(Ceres::ceres PROPERTIES IMPORTED_LOCATION_${_config} "${_ceres_shared}")
  endif()
endforeach()
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# CHOLMOD (SuiteSparse, already a dependency of Debian's libceres-dev) factors the shifted Laplacians of
# the eigensolver; SuiteSparse 5 ships no CMake config, so it is found by path.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(pcsd_cholmod INTERFACE)
target_include_directories(pcsd_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(pcsd_cholmod INTERFACE ${CHOLMOD_LIBRARY})
add_library(pcsd::cholmod ALIAS pcsd_cholmod)

# CTest must be included before any optional package that may cache BUILD_TESTING (CGAL 5.5 does).
if(PCSD_BUILD_TESTS)
  include(CTest)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PcsdModule)

if(PCSD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PCSD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PCSD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
endif()

# Stages depend on core, the pipeline on the stages, the app on the pipeline.
add_subdirectory(modules/core)
add_subdirectory(modules/metrics)
add_subdirectory(modules/sampling)
add_subdirectory(modules/similarity)
add_subdirectory(modules/laplacian)
add_subdirectory(modules/shrinkage)
add_subdirectory(modules/aggregation)
add_subdirectory(modules/support)
add_subdirectory(modules/baselines)
add_subdirectory(modules/pipeline)
add_subdirectory(experiments)
add_subdirectory(apps)
if(PCSD_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(PCSD_BUILD_TESTS AND BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
if(PCSD_FUZZ)
  # Coverage instrumentation only where the targets' input is parsed: the readers, the config loader and
  # the stage registries. On the numerical code (kd-tree, ICP, eigensolvers) it guided nothing and made
  # the sanitizer suite, which shares this build, 2.5x slower (the sphere end-to-end case: 150 s → 59 s).
  # Only the targets link libFuzzer's main.
  set(pcsd_parser_sources
      modules/core/src/config.cpp modules/core/src/error.cpp modules/core/src/io.cpp modules/core/src/io_off.cpp
      modules/core/src/io_ply.cpp modules/core/src/io_xyz.cpp modules/pipeline/src/builtins.cpp
      modules/pipeline/src/catalog.cpp modules/pipeline/src/collaborative_config.cpp
      modules/pipeline/src/run_config.cpp)
  file(GLOB pcsd_registry_sources RELATIVE ${PROJECT_SOURCE_DIR} modules/*/src/register.cpp)
  foreach(source IN LISTS pcsd_parser_sources pcsd_registry_sources)
    get_filename_component(module_dir ${source} DIRECTORY)
    get_filename_component(module_dir ${module_dir} DIRECTORY)
    set_source_files_properties(${source} DIRECTORY ${module_dir}
                                PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  endforeach()
  add_subdirectory(tests/fuzz)
endif()
if(PCSD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
