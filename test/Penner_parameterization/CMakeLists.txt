find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # test_tool reads the tool's report back
include(GoogleTest)

# One executable per stage (test_<stage>*.cpp), its files compiled as one translation unit (CMake's
# unity build): the files of a stage instantiate mostly the same templates, which are then compiled
# once instead of once per file; that halves the suite's build (manual: section PennerTests). Every TEST
# is still its own CTest entry.
set(penner_test_stages features field input intrinsic layout loops solver validation tool large)
if(CGAL_PENNER_WITH_QUADS)
  list(APPEND penner_test_stages quads) # test_quads*: the quad stage; LEMON comes with the package target
endif()
foreach(stage ${penner_test_stages})
  if(CGAL_PENNER_SANITIZE AND stage STREQUAL "large")
    continue() # whole pipelines on CGAL's CAD meshes: not run under the sanitizers (scripts/test.sh)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_${stage}*.cpp)
  set(name test_${stage})
  add_executable(${name} ${sources})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${name} PRIVATE ${PENNER_LIBRARY} Penner_parameterization_warnings
                        GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  if(stage STREQUAL "tool" OR stage STREQUAL "large")
    # these run the tool; the others do not wait for it to build (the Makefile generator would hold
    # back every object of a dependent target until then)
    target_compile_definitions(${name} PRIVATE CGAL_PENNER_TEST_TOOL="$<TARGET_FILE:penner_parameterize>")
    add_dependencies(${name} penner_parameterize)
  endif()
  # test_large*: whole pipelines on CGAL's CAD meshes, run in the Release suite only (label `large`);
  # marked to start first, since the longest of them (cheese, three minutes) would otherwise end the run alone
  if(stage STREQUAL "large")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS large COST 1500)
  elseif(stage STREQUAL "solver")
    # the longest tests (minutes under the sanitizers): a fresh build tree has no timings for ctest
    # to schedule by, so they are marked to start first
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST 1000)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The installed package used by a downstream project (test/downstream); a whole-pipeline build and
# run, so in the Release suite only (label large)
if(NOT CGAL_PENNER_SANITIZE)
  set(penner_downstream_python)
  if(CGAL_PENNER_PYTHON)
    set(penner_downstream_python -DPYTHON=${PYTHON_EXECUTABLE} -DPYTHON_SITE=${CGAL_PENNER_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME Package.Downstream
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/downstream -DDATA_DIR=${CGAL_DATA_DIR} -DCOMPILED=${CGAL_PENNER_COMPILED_LIBRARY}
                   ${penner_downstream_python}
                   -P ${PROJECT_SOURCE_DIR}/test/downstream/run_downstream.cmake)
  set_tests_properties(Package.Downstream PROPERTIES TIMEOUT 900 LABELS large)
endif()
