# libFuzzer targets for the codec (clang only): -DTFAD_FUZZ=ON. See docs/Fuzzing.md.
foreach(target tfadFuzzDecode tfadFuzzRoundTrip)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE tfadSidecar)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
