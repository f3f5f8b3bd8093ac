# Benchmarks (Google Benchmark). The codec benchmark also runs CharLS and OpenJPEG on the
# same volumes; it is built when those libraries are installed (scripts/setup.sh installs them).
find_package(benchmark CONFIG)
find_package(charls CONFIG QUIET)
find_package(OpenJPEG CONFIG QUIET)
if(benchmark_FOUND AND charls_FOUND AND OpenJPEG_FOUND)
  add_executable(tfadCodecBenchmark tfadCodecBenchmark.cxx)
  target_link_libraries(tfadCodecBenchmark PRIVATE tfadSidecar tfadIODICOM benchmark::benchmark charls ${OPENJPEG_LIBRARIES})
  target_include_directories(tfadCodecBenchmark SYSTEM PRIVATE ${OPENJPEG_INCLUDE_DIRS})
  target_compile_definitions(tfadCodecBenchmark PRIVATE TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}")
else()
  message(STATUS "tfadCodecBenchmark not built: needs libbenchmark-dev, libcharls-dev and libopenjp2-7-dev")
endif()
