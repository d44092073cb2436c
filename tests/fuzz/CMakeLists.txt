# libFuzzer targets (PCSD_FUZZ=ON, clang): the three readers and the config loader, each with a seed
# corpus in corpus/<name>/. Run them with scripts/fuzz.sh.
foreach(name ply xyz off config)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE pcsd::pipeline)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/modules/core/src)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
