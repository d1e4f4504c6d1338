# libFuzzer harnesses for the parsers of user files (docs/reliability.md,
# "Sanitizers and fuzzing"), built only with -DMONOCLE_FUZZ=ON and clang. The
# parsers come as the libraries a run links (ontology) or, where their role
# would bring the whole host along (eval drives a session; hardware opens
# video), as just their sources.
add_custom_target(fuzzers)

add_library(monocle_fuzz_eval_inputs STATIC
  ${CMAKE_SOURCE_DIR}/tools/eval/src/manifest.cpp ${CMAKE_SOURCE_DIR}/tools/eval/src/labels.cpp)
target_include_directories(monocle_fuzz_eval_inputs PUBLIC ${CMAKE_SOURCE_DIR}/tools/eval/include)
target_link_libraries(monocle_fuzz_eval_inputs PUBLIC monocle_ontology PRIVATE yaml-cpp)

add_library(monocle_fuzz_sidecars STATIC
  ${CMAKE_SOURCE_DIR}/core/hardware/src/time_series_csv.cpp
  ${CMAKE_SOURCE_DIR}/core/hardware/src/orientation_track.cpp
  ${CMAKE_SOURCE_DIR}/core/hardware/src/speed_track.cpp)
target_include_directories(monocle_fuzz_sidecars
  PUBLIC ${CMAKE_SOURCE_DIR}/core/hardware/include PRIVATE ${CMAKE_SOURCE_DIR}/core/hardware/src)
target_link_libraries(monocle_fuzz_sidecars PUBLIC monocle_base opencv_core)

# monocle_add_fuzzer(<name> <library>...): bin/fuzz_<name> from fuzz_<name>.cpp,
# and a test that runs it once over its seed corpus (corpus/<name>/), so every
# input that once crashed stays a regression test.
function(monocle_add_fuzzer name)
  set(_target fuzz_${name})
  add_executable(${_target} fuzz_${name}.cpp)
  target_compile_options(${_target} PRIVATE ${MONOCLE_WARNINGS})
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${_target} PRIVATE ${ARGN})
  add_dependencies(fuzzers ${_target})
  add_test(NAME Fuzz.${name}.SeedCorpus
    COMMAND ${_target} -runs=0 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(Fuzz.${name}.SeedCorpus PROPERTIES LABELS fuzz
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

monocle_add_fuzzer(ontology monocle_ontology)
monocle_add_fuzzer(manifest monocle_fuzz_eval_inputs)
monocle_add_fuzzer(labels monocle_fuzz_eval_inputs)
monocle_add_fuzzer(time_series monocle_fuzz_sidecars)
monocle_add_fuzzer(camera monocle_ontology)
monocle_add_fuzzer(calibration monocle_ontology)
