find_package(ZLIB REQUIRED)

tfad_module(
  SOURCES
    src/tfadBlockMetadata.cxx
    src/tfadByteSource.cxx
    src/tfadBlockCoder.cxx
    src/tfadSidecarFormat.cxx
    src/tfadSidecarWriter.cxx
    src/tfadSidecarReader.cxx
  PRIVATE_LIBRARIES ZLIB::ZLIB)

tfad_module_test(
  SOURCES
    test/tfadBlockMetadataTest.cxx
    test/tfadSidecarRoundTripTest.cxx
    test/tfadSidecarCorruptionTest.cxx
    test/tfadSidecarGoldenTest.cxx
    test/tfadPrecisionLayersTest.cxx)
if(TARGET tfadSidecarTests)
  target_compile_definitions(tfadSidecarTests PRIVATE TFAD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
endif()
