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
# before configure_package_config_file() below, which writes its value into the package configuration
option(CGAL_PENNER_COMPILED_LIBRARY "Compile the entry points for Surface_mesh<Epick::Point_3> once, in CGAL::Penner_parameterization_compiled" ON)
option(CGAL_PENNER_LIBFUZZER "Build the libFuzzer targets of test/fuzz (needs clang)" OFF)

# Debian's python3-numpy, python3-matplotlib and python3-pytest import in /usr/bin/python3, which may
# not be the python3 first on PATH (a pyenv one, say): the scripts' tests and the Python module use it
find_program(PENNER_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PENNER_PYTHON3)
  find_program(PENNER_PYTHON3 python3)
endif()
# The Python module (python/; Debian's pybind11-dev), on when pybind11 is found. Not under the
# sanitizers: an instrumented module cannot be loaded into Debian's uninstrumented interpreter.
if(PENNER_PYTHON3 AND NOT CGAL_PENNER_SANITIZE)
  set(PYTHON_EXECUTABLE ${PENNER_PYTHON3} CACHE FILEPATH "the Python the module is built for")
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(penner_python_default ON)
else()
  set(penner_python_default OFF)
endif()
option(CGAL_PENNER_PYTHON "Build the Python module penner_parameterization (needs pybind11, Debian's pybind11-dev)"
       ${penner_python_default})

# CGAL's data set (Debian's libcgal-demo) is unpacked into data/ by scripts/setup.sh.
# CGAL only guesses CGAL_DATA_DIR when it is unset, and the guess is empty on Debian,
# so it must be set before find_package(CGAL).
if(NOT CGAL_DATA_DIR)
  set(CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
endif()

include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/CGAL_Penner_parameterizationDependencies.cmake)
# The quad stage's quantization (include/CGAL/Penner_parameterization/quads/internal/quantize_tmesh*.h)
# needs LEMON; without it the package builds as before, without those headers and the quads tests.
penner_parameterization_find_lemon()
option(CGAL_PENNER_WITH_QUADS "Build the quad stage (T-mesh quantization; needs LEMON, Debian's liblemon-dev)"
       ${CGAL_PENNER_LEMON_FOUND})

add_library(Penner_parameterization INTERFACE)
add_library(CGAL::Penner_parameterization ALIAS Penner_parameterization)
target_include_directories(Penner_parameterization INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Penner_parameterization INTERFACE cxx_std_17)
penner_parameterization_link_dependencies(Penner_parameterization)
# CGAL::data_file_path() of the package's own programs resolves in the source tree's data/
target_link_libraries(Penner_parameterization INTERFACE CGAL::Data)

# cmake --install: the headers, the tool (src/) and a package configuration for
# find_package(CGAL_Penner_parameterization), which defines CGAL::Penner_parameterization
include(CMakePackageConfigHelpers)
set(penner_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Penner_parameterization)
if(CGAL_PENNER_WITH_QUADS)
  install(DIRECTORY include/CGAL/Penner_parameterization DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/CGAL)
else() # only the headers that include LEMON stay out
  install(DIRECTORY include/CGAL/Penner_parameterization DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/CGAL
          PATTERN quantize_tmesh* EXCLUDE PATTERN write_quad_report_json.h EXCLUDE)
endif()
configure_package_config_file(cmake/CGAL_Penner_parameterizationConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CGAL_Penner_parameterizationConfig.cmake
  INSTALL_DESTINATION ${penner_config_dir} PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CGAL_Penner_parameterizationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/CGAL_Penner_parameterizationConfig.cmake
  ${PROJECT_BINARY_DIR}/CGAL_Penner_parameterizationConfigVersion.cmake
  cmake/CGAL_Penner_parameterizationDependencies.cmake
  DESTINATION ${penner_config_dir})

# Warnings and sanitizers go on our own targets only.
add_library(Penner_parameterization_warnings INTERFACE)
target_compile_options(Penner_parameterization_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror=switch -Wno-unused-parameter)
if(CGAL_PENNER_SANITIZE)
  target_compile_options(Penner_parameterization_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(Penner_parameterization_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The common case compiled once: the package's entry points for CGAL::Surface_mesh<Epick::Point_3>
# (include/CGAL/Penner_parameterization/internal/compiled_library.h) in a static library that the
# tool, the tests, the examples and the benchmarks link, so that each of them does not compile the
# pipeline again; the headers stay header-only for everyone else (manual, section PennerBuild)
if(CGAL_PENNER_COMPILED_LIBRARY)
  set(penner_compiled_sources src/library/input.cpp src/library/pipeline.cpp src/library/optimize_parameterization.cpp
                              src/library/validate_parameterization.cpp src/library/layout.cpp
                              src/library/feature_aligned_metric.cpp)
  if(CGAL_PENNER_WITH_QUADS)
    list(APPEND penner_compiled_sources src/library/compute_integer_grid_map.cpp src/library/extract_quad_mesh.cpp
                                        src/library/tmesh.cpp)
  endif()
  add_library(Penner_parameterization_compiled STATIC ${penner_compiled_sources})
  add_library(CGAL::Penner_parameterization_compiled ALIAS Penner_parameterization_compiled)
  target_link_libraries(Penner_parameterization_compiled PUBLIC Penner_parameterization PRIVATE Penner_parameterization_warnings)
  target_compile_definitions(Penner_parameterization_compiled PUBLIC CGAL_PENNER_PARAMETERIZATION_COMPILED)
  # the Python module, a shared object, links it too
  set_target_properties(Penner_parameterization_compiled PROPERTIES POSITION_INDEPENDENT_CODE ON)
  install(TARGETS Penner_parameterization_compiled ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(PENNER_LIBRARY CGAL::Penner_parameterization_compiled) # what the package's own programs link
else()
  set(PENNER_LIBRARY CGAL::Penner_parameterization)
endif()

# The manual and the reference as HTML: `make doc` (Debian's doxygen) writes build/doc/html/index.html
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(PENNER_DOC_OUTPUT ${PROJECT_BINARY_DIR}/doc)
  set(PENNER_DOC_WARN_AS_ERROR FAIL_ON_WARNINGS)
  configure_file(doc/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E make_directory ${PENNER_DOC_OUTPUT}
                    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
                    COMMENT "doxygen: the manual in ${PENNER_DOC_OUTPUT}/html" VERBATIM)
endif()

add_subdirectory(src)
if(CGAL_PENNER_PYTHON)
  add_subdirectory(python)
endif()
if(CGAL_PENNER_BUILD_EXAMPLES)
  add_subdirectory(examples/Penner_parameterization)
endif()
if(CGAL_PENNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Penner_parameterization)
  add_subdirectory(test/fuzz)
  add_subdirectory(test/scripts)
  if(DOXYGEN_FOUND AND NOT CGAL_PENNER_SANITIZE)
    # the manual builds without a warning (a broken \ref, an undocumented parameter of a documented call)
    add_test(NAME Manual.Doxygen COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doc)
    set_tests_properties(Manual.Doxygen PROPERTIES TIMEOUT 300)
  endif()
  if(CGAL_PENNER_PYTHON)
    add_subdirectory(test/python)
  endif()
endif()
if(CGAL_PENNER_BUILD_BENCHMARK)
  add_subdirectory(benchmark/Penner_parameterization)
endif()
