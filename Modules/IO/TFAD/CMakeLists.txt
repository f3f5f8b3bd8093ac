tfad_module(tfadIOTFAD
  SOURCES
    src/tfadTFADImageIO.cxx
    src/tfadTFADImageIOFactory.cxx
    src/tfadImageIOFactories.cxx
  DEPENDS tfadSidecar tfadITK)

tfad_module_test(tfadIOTFADTests
  SOURCES test/tfadTFADImageIOTest.cxx test/tfadDicomToSidecarTest.cxx
  DEPENDS tfadIOTFAD tfadIODICOM)
