# The batch, summary and picture scripts of scripts/ (Python standard library; the PNG tests need
# Debian's python3-numpy and python3-matplotlib and are skipped without them), run against the tool.
# PENNER_PYTHON3: Debian's /usr/bin/python3 first (the top-level CMakeLists.txt).
if(PENNER_PYTHON3)
  foreach(suite Batch Summary Pictures)
    add_test(NAME Scripts.${suite}
             COMMAND ${PENNER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_scripts.py ${suite}
                     --tool $<TARGET_FILE:penner_parameterize> --data ${CGAL_DATA_DIR})
    set_tests_properties(Scripts.${suite} PROPERTIES TIMEOUT 300 ENVIRONMENT "CGAL_PENNER_SANITIZE=${CGAL_PENNER_SANITIZE}")
  endforeach()
endif()

# The regression net over CGAL's data set (label `sweep`, issue 34): scripts/sweep.py --check runs the
# tool on every mesh up to a face budget with --features auto and fails on any run that is not a valid
# map or a reported invalid input (a signal, exit 3 or 4, a timeout), on an exit 2 of a mesh not listed
# as invalid (a map lost), and when the maps with symmetric Dirichlet p99 <= 10 fall below the floor
# recorded here. Release: the 109 meshes up to 5,000 faces (about 45 s on 2 cores). Under the
# sanitizers the tool is 10 to 30 times slower: the meshes up to 500 faces. Raise a floor when a change
# brings more maps below 10 (the test prints the count).
if(PENNER_PYTHON3)
  if(CGAL_PENNER_SANITIZE)
    set(penner_sweep_faces 500)
    set(penner_sweep_floor 65)
    set(penner_sweep_invalid b9.ply,degtri_sliding.off)
    set(penner_sweep_memory 0) # ASan reserves terabytes of address space
  else()
    set(penner_sweep_faces 5000)
    set(penner_sweep_floor 106)
    set(penner_sweep_invalid b9.ply,degtri_sliding.off)
    set(penner_sweep_memory 8192)
  endif()
  add_test(NAME Sweep.CgalDataSet
           COMMAND ${PENNER_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/sweep.py --tool $<TARGET_FILE:penner_parameterize>
                   --data ${CGAL_DATA_DIR}/meshes --modes auto --max-faces ${penner_sweep_faces} --jobs 2
                   --timeout 600 --memory ${penner_sweep_memory} --out ${CMAKE_CURRENT_BINARY_DIR}/sweep/sweep.jsonl --fresh
                   --summary ${CMAKE_CURRENT_BINARY_DIR}/sweep/summary --check
                   --min-good-maps auto=${penner_sweep_floor} --invalid ${penner_sweep_invalid})
  set_tests_properties(Sweep.CgalDataSet PROPERTIES TIMEOUT 1800 LABELS sweep COST 2000 RUN_SERIAL FALSE)
endif()
