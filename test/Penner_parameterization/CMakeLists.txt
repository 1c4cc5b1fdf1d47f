find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per concern; every TEST becomes its own CTest entry.
function(penner_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Penner_parameterization Penner_parameterization_warnings
                        GTest::gtest GTest::gtest_main)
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
