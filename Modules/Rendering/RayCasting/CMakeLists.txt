tfad_module(
  SOURCES src/tfadCamera.cxx src/tfadClassification.cxx src/tfadRayCaster.cxx src/tfadRayCasterPacketsAvx2.cxx src/tfadRayCasterPacketsAvx512.cxx src/tfadVolumeRenderer.cxx src/tfadInterblockSampler.cxx)

tfad_module_test(SOURCES test/tfadRayCasterTest.cxx test/tfadInterblockSamplerTest.cxx)
