cmake_minimum_required(VERSION 3.16)
project(CGAL_Penner_parameterization VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGAL_PENNER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CGAL_PENNER_BUILD_EXAMPLES "Build the example programs" ON)
option(CGAL_PENNER_BUILD_BENCHMARK "Build the benchmarks" OFF)
option(CGAL_PENNER_WITH_MPFR "Use MPFR for the high-precision layout fallback" ON)
option(CGAL_PENNER_WITH_CHOLMOD "Use SuiteSparse CHOLMOD for the Newton systems" ON)
option(CGAL_PENNER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CGAL_PENNER_LIBFUZZER "Build the libFuzzer targets of test/fuzz (needs clang)" OFF)

# CGAL's data set (Debian's libcgal-demo) is unpacked into data/ by scripts/setup.sh.
# CGAL only guesses CGAL_DATA_DIR when it is unset, and the guess is empty on Debian,
# so it must be set before find_package(CGAL).
if(NOT CGAL_DATA_DIR)
  set(CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
include(CGAL_Eigen3_support)

add_library(Penner_parameterization INTERFACE)
add_library(CGAL::Penner_parameterization ALIAS Penner_parameterization)
target_include_directories(Penner_parameterization INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(Penner_parameterization INTERFACE
  CGAL::CGAL CGAL::Eigen3_support CGAL::Data Boost::graph)

if(CGAL_PENNER_WITH_MPFR)
  find_path(CGAL_PENNER_MPFR_INCLUDE_DIR mpfr.h)
  find_library(CGAL_PENNER_MPFR_LIBRARY mpfr)
  find_library(CGAL_PENNER_GMP_LIBRARY gmp)
  if(CGAL_PENNER_MPFR_INCLUDE_DIR AND CGAL_PENNER_MPFR_LIBRARY AND CGAL_PENNER_GMP_LIBRARY)
    target_link_libraries(Penner_parameterization INTERFACE
      ${CGAL_PENNER_MPFR_LIBRARY} ${CGAL_PENNER_GMP_LIBRARY})
    target_compile_definitions(Penner_parameterization INTERFACE CGAL_PENNER_HAS_MPFR)
    message(STATUS "Penner_parameterization: MPFR high-precision layout enabled")
  else()
    message(WARNING "MPFR not found: the high-precision layout fallback is unavailable")
  endif()
endif()

if(CGAL_PENNER_WITH_CHOLMOD)
  find_path(CGAL_PENNER_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CGAL_PENNER_CHOLMOD_LIBRARY cholmod)
  if(CGAL_PENNER_CHOLMOD_INCLUDE_DIR AND CGAL_PENNER_CHOLMOD_LIBRARY)
    target_include_directories(Penner_parameterization SYSTEM INTERFACE ${CGAL_PENNER_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(Penner_parameterization INTERFACE ${CGAL_PENNER_CHOLMOD_LIBRARY})
    target_compile_definitions(Penner_parameterization INTERFACE CGAL_PENNER_HAS_CHOLMOD)
    message(STATUS "Penner_parameterization: CHOLMOD enabled")
  else()
    message(WARNING "CHOLMOD not found: Eigen's SimplicialLDLT is used instead")
  endif()
endif()

# Warnings and sanitizers go on our own targets only.
add_library(Penner_parameterization_warnings INTERFACE)
target_compile_options(Penner_parameterization_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror=switch -Wno-unused-parameter)
if(CGAL_PENNER_SANITIZE)
  target_compile_options(Penner_parameterization_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(Penner_parameterization_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(CGAL_PENNER_BUILD_EXAMPLES)
  add_subdirectory(examples/Penner_parameterization)
endif()
if(CGAL_PENNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Penner_parameterization)
  add_subdirectory(test/fuzz)
  add_subdirectory(test/scripts)
endif()
if(CGAL_PENNER_BUILD_BENCHMARK)
  add_subdirectory(benchmark/Penner_parameterization)
endif()
