# libFuzzer targets (clang only): -DTFAD_FUZZ=ON. See docs/Fuzzing.md.
foreach(target tfadFuzzDecode tfadFuzzRoundTrip tfadFuzzSegments tfadFuzzDicomFolder tfadFuzzScene tfadFuzzHttpResponse
               tfadFuzzSidecarHeader)
  add_executable(${target} ${target}.cxx)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
foreach(target tfadFuzzDecode tfadFuzzRoundTrip tfadFuzzSegments tfadFuzzSidecarHeader)
  target_link_libraries(${target} PRIVATE tfadSidecar)
endforeach()
# The HTTP response parsers are the remote reader's own (a private header of Codec/Remote).
target_link_libraries(tfadFuzzHttpResponse PRIVATE tfadRemote)
target_include_directories(tfadFuzzHttpResponse PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Codec/Remote/src)
# The segment decoder is the codec's own (a private header of Codec/Sidecar).
target_link_libraries(tfadFuzzSegments PRIVATE tfadEntropy)
target_include_directories(tfadFuzzSegments PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Codec/Sidecar/src)
target_link_libraries(tfadFuzzDicomFolder PRIVATE tfadDICOM)
target_link_libraries(tfadFuzzScene PRIVATE tfadSceneDescription)
target_compile_definitions(tfadFuzzSegments PRIVATE TFAD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
