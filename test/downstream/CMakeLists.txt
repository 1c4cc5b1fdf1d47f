# A downstream project, as a CGAL user writes one: it finds the installed package and builds the
# C++ example of the package's README (its first ```cpp block, extracted here so that the README
# cannot go stale) twice: linked with the compiled library CGAL::Penner_parameterization_compiled,
# and header-only with CGAL::Penner_parameterization. Driven by run_downstream.cmake (ctest
# Package.Downstream).
cmake_minimum_required(VERSION 3.16)
project(Penner_parameterization_downstream LANGUAGES CXX)

find_package(CGAL_Penner_parameterization 0.1 REQUIRED)

if(NOT PENNER_README)
  message(FATAL_ERROR "set PENNER_README to the package's README.md")
endif()
file(READ ${PENNER_README} readme)
string(FIND "${readme}" "```cpp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "${PENNER_README} has no ```cpp block")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme}" ${begin} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} example)
file(WRITE ${PROJECT_BINARY_DIR}/readme_example.cpp "${example}")

add_executable(readme_example_header_only ${PROJECT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(readme_example_header_only PRIVATE CGAL::Penner_parameterization)
# PENNER_EXPECT_COMPILED: the package was built with CGAL_PENNER_COMPILED_LIBRARY (the default); a
# package built without it is used header-only alone
if(PENNER_EXPECT_COMPILED AND NOT TARGET CGAL::Penner_parameterization_compiled)
  message(FATAL_ERROR "the installed package has no CGAL::Penner_parameterization_compiled")
endif()
if(TARGET CGAL::Penner_parameterization_compiled)
  add_executable(readme_example ${PROJECT_BINARY_DIR}/readme_example.cpp)
  target_link_libraries(readme_example PRIVATE CGAL::Penner_parameterization_compiled)
endif()
