# libFuzzer targets for the codec (clang only): -DTFAD_FUZZ=ON. See docs/Fuzzing.md.
foreach(target tfadFuzzDecode tfadFuzzRoundTrip tfadFuzzSegments)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE tfadSidecar)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(tfadFuzzSegments PRIVATE TFAD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
