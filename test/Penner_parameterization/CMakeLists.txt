find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # test_tool reads the tool's report back
include(GoogleTest)

# One executable per concern; every TEST becomes its own CTest entry.
function(penner_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Penner_parameterization Penner_parameterization_warnings
                        GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    CGAL_PENNER_TEST_TOOL="$<TARGET_FILE:penner_parameterize>")
  # test_large_*: whole pipelines on CGAL's CAD meshes, run in the Release suite only (label `large`;
  # the sanitizer run of scripts/test.sh leaves them out to stay within the CI budget)
  if(name MATCHES "^test_large_")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS large)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

file(GLOB penner_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${penner_test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(CGAL_PENNER_SANITIZE AND name MATCHES "^test_large_")
    continue() # not run under the sanitizers (see scripts/test.sh): not built there either
  endif()
  penner_add_test(${name})
  add_dependencies(${name} penner_parameterize)
endforeach()

# The installed package used by a downstream project (test/downstream); a whole-pipeline build and
# run, so in the Release suite only (label large)
if(NOT CGAL_PENNER_SANITIZE)
  add_test(NAME Package.Downstream
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/downstream -DDATA_DIR=${CGAL_DATA_DIR}
                   -P ${PROJECT_SOURCE_DIR}/test/downstream/run_downstream.cmake)
  set_tests_properties(Package.Downstream PROPERTIES TIMEOUT 900 LABELS large)
endif()
