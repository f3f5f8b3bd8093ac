# The fuzz targets. With -DTFAD_FUZZ=ON (clang) each is a libFuzzer executable (docs/Fuzzing.md);
# in every other build with tests each is linked to a plain driver that replays its corpus
# (Testing/Data/Fuzz/<target>, with the inputs that once found bugs) as a ctest test, under the
# sanitizers in the sanitizer build.
set(fuzzTargets tfadFuzzDecode tfadFuzzRoundTrip tfadFuzzSegments tfadFuzzDicomFolder tfadFuzzScene tfadFuzzHttpResponse
                tfadFuzzSidecarHeader)
if(NOT TFAD_FUZZ AND NOT TFAD_BUILD_TESTING)
  return()
endif()
set(corpus ${PROJECT_SOURCE_DIR}/Testing/Data/Fuzz)
file(GLOB extraCorpus_Decode ${PROJECT_SOURCE_DIR}/Testing/Data/*.tfad) # the golden files seed the decoder
foreach(name ${fuzzTargets})
  if(TFAD_FUZZ)
    set(target ${name})
    add_executable(${target} ${name}.cxx)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target ${name}Replay)
    add_executable(${target} ${name}.cxx tfadFuzzReplay.cxx)
    string(REGEX REPLACE "^tfadFuzz" "" short ${name})
    add_test(NAME Fuzz.${short}ReplaysItsCorpus COMMAND ${target} ${corpus}/${short} ${extraCorpus_${short}})
  endif()
  set(${name}Target ${target})
endforeach()
foreach(name tfadFuzzDecode tfadFuzzRoundTrip tfadFuzzSegments tfadFuzzSidecarHeader)
  target_link_libraries(${${name}Target} PRIVATE tfadSidecar)
endforeach()
# The HTTP response parsers are the remote reader's own (a private header of Codec/Remote).
target_link_libraries(${tfadFuzzHttpResponseTarget} PRIVATE tfadRemote)
target_include_directories(${tfadFuzzHttpResponseTarget} PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Codec/Remote/src)
# The segment decoder is the codec's own (a private header of Codec/Sidecar).
target_link_libraries(${tfadFuzzSegmentsTarget} PRIVATE tfadEntropy)
target_include_directories(${tfadFuzzSegmentsTarget} PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Codec/Sidecar/src)
target_link_libraries(${tfadFuzzDicomFolderTarget} PRIVATE tfadDICOM)
target_link_libraries(${tfadFuzzSceneTarget} PRIVATE tfadSceneDescription)
target_compile_definitions(${tfadFuzzSegmentsTarget} PRIVATE TFAD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
