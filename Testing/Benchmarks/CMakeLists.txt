# Benchmarks (Google Benchmark). The codec benchmark also runs CharLS, OpenJPEG and OpenJPH on
# the same volumes; it is built when those libraries are installed (scripts/setup.sh installs them).
find_package(benchmark CONFIG)
find_package(charls CONFIG QUIET)
find_package(OpenJPEG CONFIG QUIET)
find_library(OPENJPH_LIBRARY openjph) # Debian's openjph.pc names no library
find_path(OPENJPH_INCLUDE_DIR openjph/ojph_codestream.h)
if(benchmark_FOUND AND charls_FOUND AND OpenJPEG_FOUND AND OPENJPH_LIBRARY AND OPENJPH_INCLUDE_DIR)
  add_executable(tfadCodecBenchmark tfadCodecBenchmark.cxx)
  target_link_libraries(tfadCodecBenchmark PRIVATE tfadSidecar tfadITKBridge benchmark::benchmark charls ${OPENJPEG_LIBRARIES}
                                                   ${OPENJPH_LIBRARY})
  target_include_directories(tfadCodecBenchmark SYSTEM PRIVATE ${OPENJPEG_INCLUDE_DIRS})
  target_compile_definitions(tfadCodecBenchmark PRIVATE TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}")
  target_include_directories(tfadCodecBenchmark PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
endif()
if(benchmark_FOUND)
  add_executable(tfadRenderBenchmark tfadRenderBenchmark.cxx)
  target_link_libraries(tfadRenderBenchmark PRIVATE tfadRayCasting tfadITKBridge benchmark::benchmark)
  target_include_directories(tfadRenderBenchmark PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
  target_compile_definitions(tfadRenderBenchmark PRIVATE TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}"
                                                         TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(tfadLodBenchmark tfadLodBenchmark.cxx)
  target_link_libraries(tfadLodBenchmark PRIVATE tfadLevelSelection tfadITKBridge benchmark::benchmark)
  target_compile_definitions(tfadLodBenchmark PRIVATE TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# Remote reading over a 100 Mbit/s link (docs/RemoteReading.md): a measurement with its own nginx.
add_executable(tfadRemoteBenchmark tfadRemoteBenchmark.cxx)
target_link_libraries(tfadRemoteBenchmark PRIVATE tfadRemote tfadLevelSelection tfadRayCasting tfadITKBridge CURL::libcurl)
target_include_directories(tfadRemoteBenchmark PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
target_compile_definitions(tfadRemoteBenchmark PRIVATE TFAD_NGINX="${TFAD_NGINX}" TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The occlusion fit (docs/Lod.md): a measurement, not a benchmark; needs no library beyond ours.
add_executable(tfadOcclusionFit tfadOcclusionFit.cxx)
target_link_libraries(tfadOcclusionFit PRIVATE tfadExperiment)
# What exact occlusion weights could gain over eq. 7's (docs/Lod.md): a measurement too.
add_executable(tfadOcclusionCeiling tfadOcclusionCeiling.cxx)
target_link_libraries(tfadOcclusionCeiling PRIVATE tfadExperiment)
# The calibrations read the selector's per-block products (a private header of the module).
target_include_directories(tfadOcclusionCeiling PRIVATE ${PROJECT_SOURCE_DIR}/Modules/LOD/LevelSelection/src)
# What context modelling could gain on the codec's transform (docs/Codec.md): a measurement too.
add_executable(tfadCodingCeiling tfadCodingCeiling.cxx)
target_link_libraries(tfadCodingCeiling PRIVATE tfadSidecar tfadEntropy tfadITKBridge)
target_include_directories(tfadCodingCeiling PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Codec/Sidecar/src) # the block coder
target_compile_definitions(tfadCodingCeiling PRIVATE TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}")
# Fast's calibration against HQ (docs/Lod.md): a measurement too.
add_executable(tfadFastFit tfadFastFit.cxx)
target_link_libraries(tfadFastFit PRIVATE tfadLevelSelection)
target_include_directories(tfadFastFit PRIVATE ${PROJECT_SOURCE_DIR}/Modules/LOD/LevelSelection/src)
# The selection for MIP and MinIP (docs/Lod.md): a measurement too.
add_executable(tfadProjectionSelection tfadProjectionSelection.cxx)
target_link_libraries(tfadProjectionSelection PRIVATE tfadLevelSelection tfadRayCasting tfadImageQuality)
if(NOT (benchmark_FOUND AND charls_FOUND AND OpenJPEG_FOUND AND OPENJPH_LIBRARY AND OPENJPH_INCLUDE_DIR))
  message(STATUS "tfadCodecBenchmark not built: needs libbenchmark-dev, libcharls-dev, libopenjp2-7-dev and libopenjph-dev")
endif()
