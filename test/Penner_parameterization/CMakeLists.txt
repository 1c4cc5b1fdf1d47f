find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per concern; every TEST becomes its own CTest entry.
function(penner_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Penner_parameterization Penner_parameterization_warnings
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CGAL_PENNER_TEST_TOOL="$<TARGET_FILE:penner_parameterize>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB penner_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${penner_test_sources})
  get_filename_component(name ${source} NAME_WE)
  penner_add_test(${name})
  add_dependencies(${name} penner_parameterize)
endforeach()
