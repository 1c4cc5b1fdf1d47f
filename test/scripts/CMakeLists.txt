# The batch, summary and picture scripts of scripts/ (Python standard library; the PNG tests need
# Debian's python3-numpy and python3-matplotlib and are skipped without them), run against the tool.
# Debian's python3-numpy and python3-matplotlib import in /usr/bin/python3, which comes first here.
find_program(PENNER_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PENNER_PYTHON3)
  find_program(PENNER_PYTHON3 python3)
endif()
if(PENNER_PYTHON3)
  foreach(suite Batch Summary Pictures)
    add_test(NAME Scripts.${suite}
             COMMAND ${PENNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_scripts.py ${suite}
                     --tool $<TARGET_FILE:penner_parameterize> --data ${CGAL_DATA_DIR})
    set_tests_properties(Scripts.${suite} PROPERTIES TIMEOUT 300 ENVIRONMENT "CGAL_PENNER_SANITIZE=${CGAL_PENNER_SANITIZE}")
  endforeach()
endif()
