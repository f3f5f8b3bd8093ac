
tfad_module(tfadRendering
  SOURCES src/tfadCamera.cxx src/tfadClassification.cxx src/tfadRayCaster.cxx src/tfadRayCasterPackets.cxx src/tfadVolumeRenderer.cxx src/tfadInterblockSampler.cxx
  DEPENDS tfadCore tfadTransferFunction)

tfad_module_test(tfadRenderingTests
  SOURCES test/tfadRayCasterTest.cxx test/tfadInterblockSamplerTest.cxx
  DEPENDS tfadRendering tfadMetrics)
