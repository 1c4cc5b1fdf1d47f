# Fuzz targets for the parsers of the tool's inputs (fuzz_inputs.h). penner_fuzz_corpus runs the
# committed corpus of each target as a ctest entry under any compiler; with CGAL_PENNER_LIBFUZZER=ON
# and clang, penner_fuzz (all targets, chosen by PENNER_FUZZ_TARGET) is linked with libFuzzer and the
# sanitizers (scripts/fuzz.sh runs it).
set(penner_fuzz_targets mesh_reader feature_file cones_file field_file)

add_executable(penner_fuzz_corpus fuzz_corpus_main.cpp)
target_link_libraries(penner_fuzz_corpus PRIVATE ${PENNER_LIBRARY} Penner_parameterization_warnings)
foreach(target ${penner_fuzz_targets})
  add_test(NAME Fuzz_corpus.${target} COMMAND penner_fuzz_corpus ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
endforeach()

if(CGAL_PENNER_LIBFUZZER)
  add_executable(penner_fuzz fuzz_main.cpp)
  # header-only: the readers must be compiled with the fuzzer's coverage instrumentation
  target_link_libraries(penner_fuzz PRIVATE CGAL::Penner_parameterization)
  target_compile_options(penner_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(penner_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
