find_package(ZLIB REQUIRED)

tfad_module(tfadSidecar
  SOURCES
    src/tfadBlockMetadata.cxx
    src/tfadByteSource.cxx
    src/tfadBlockCoder.cxx
    src/tfadSidecarFormat.cxx
    src/tfadSidecarWriter.cxx
    src/tfadSidecarReader.cxx
  DEPENDS tfadCore tfadWavelet tfadEntropy
  PRIVATE_DEPENDS ZLIB::ZLIB)

tfad_module_test(tfadSidecarTests
  SOURCES
    test/tfadBlockMetadataTest.cxx
    test/tfadSidecarRoundTripTest.cxx
    test/tfadSidecarCorruptionTest.cxx
    test/tfadSidecarGoldenTest.cxx
    test/tfadPrecisionLayersTest.cxx
  DEPENDS tfadSidecar)
if(TARGET tfadSidecarTests)
  target_compile_definitions(tfadSidecarTests PRIVATE TFAD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
endif()
