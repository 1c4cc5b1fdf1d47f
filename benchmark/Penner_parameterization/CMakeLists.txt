# Benchmarks are built on request (-DCGAL_PENNER_BUILD_BENCHMARK=ON) and never run by ctest.
file(GLOB penner_benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
foreach(source ${penner_benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${PENNER_LIBRARY} Penner_parameterization_warnings)
endforeach()
