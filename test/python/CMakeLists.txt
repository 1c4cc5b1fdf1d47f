# The Python module's tests (pytest, Debian's python3-pytest) on the module of this build, against the
# tool of this build and CGAL's data set; the README's Python example runs among them.
add_test(NAME Python.Module
         COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Python.Module PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:penner_parameterization>;PENNER_TOOL=$<TARGET_FILE:penner_parameterize>;CGAL_DATA_DIR=${CGAL_DATA_DIR};PENNER_README=${PROJECT_SOURCE_DIR}/README.md")
