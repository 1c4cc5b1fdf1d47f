# ctest Package.Downstream: cmake --install of the build tree into a fresh prefix, then the downstream
# project of this folder configured against that prefix alone, built, and its README example run on
# CGAL's fandisk, linked with the compiled library and header-only (the same OBJ from both); the
# installed tool runs too; with -DPYTHON=... -DPYTHON_SITE=... (the Python module built), the installed
# module imports from the prefix's site-packages.
# Usage: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DDATA_DIR=... [-DCOMPILED=OFF] [-DPYTHON=... -DPYTHON_SITE=...]
#        -P run_downstream.cmake
foreach(variable BUILD_DIR SOURCE_DIR WORK_DIR DATA_DIR)
  if(NOT ${variable})
    message(FATAL_ERROR "run_downstream.cmake: ${variable} is not set")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "downstream: ${step} failed (${status}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
  message(STATUS "downstream: ${step}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed include/CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h bin/penner_parameterize)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "downstream: the install has no ${installed}")
  endif()
endforeach()
file(GLOB config ${prefix}/lib*/cmake/CGAL_Penner_parameterization/CGAL_Penner_parameterizationConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "downstream: the install has no package configuration")
endif()

if(NOT DEFINED COMPILED)
  set(COMPILED ON)
endif()
run("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/downstream -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DPENNER_README=${SOURCE_DIR}/README.md -DPENNER_EXPECT_COMPILED=${COMPILED})
run("build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
# the compiled library's build when there is one, else the header-only one
set(first_example readme_example)
if(NOT COMPILED)
  set(first_example readme_example_header_only)
endif()
run("README example" ${CMAKE_COMMAND} -E env CGAL_DATA_DIR=${DATA_DIR} ${WORK_DIR}/build/${first_example})
if(NOT last_output MATCHES "hard edges on iso-lines")
  message(FATAL_ERROR "downstream: the README example printed:\n${last_output}")
endif()
file(STRINGS ${WORK_DIR}/fandisk_uv.obj texture_lines REGEX "^vt ")
list(LENGTH texture_lines texture_count)
if(texture_count LESS 1000)
  message(FATAL_ERROR "downstream: the README example wrote ${texture_count} vt lines")
endif()
message(STATUS "downstream: README example: ${last_output}")
# the header-only build computes the same map, byte for byte
if(COMPILED)
  file(RENAME ${WORK_DIR}/fandisk_uv.obj ${WORK_DIR}/fandisk_uv_compiled.obj)
  run("README example, header-only" ${CMAKE_COMMAND} -E env CGAL_DATA_DIR=${DATA_DIR} ${WORK_DIR}/build/readme_example_header_only)
  run("same map header-only" ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/fandisk_uv.obj ${WORK_DIR}/fandisk_uv_compiled.obj)
endif()
run("installed tool" ${prefix}/bin/penner_parameterize --help)
if(PYTHON)
  file(GLOB module ${prefix}/${PYTHON_SITE}/penner_parameterization*.so)
  if(NOT module)
    message(FATAL_ERROR "downstream: the install has no Python module in ${prefix}/${PYTHON_SITE}")
  endif()
  # (a script: CMake would split a -c program at its semicolons)
  file(WRITE ${WORK_DIR}/import_module.py "import penner_parameterization as pp\n"
       "V, F = pp.read_mesh(pp.data_file_path('meshes/cube.off'))\n"
       "print(pp.__file__, len(V), 'vertices', len(F), 'faces')\n")
  run("installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_SITE} CGAL_DATA_DIR=${DATA_DIR}
      ${PYTHON} ${WORK_DIR}/import_module.py)
  if(NOT last_output MATCHES "${prefix}/${PYTHON_SITE}/penner_parameterization.* faces")
    message(FATAL_ERROR "downstream: the installed module printed:\n${last_output}")
  endif()
  message(STATUS "downstream: ${last_output}")
endif()
