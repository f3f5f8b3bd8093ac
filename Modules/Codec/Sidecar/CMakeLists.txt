find_package(ZLIB REQUIRED)

tfad_module(tfadSidecar
  SOURCES
    src/tfadBlockMetadata.cxx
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
  DEPENDS tfadSidecar)
