
tfad_module(tfadRendering
  SOURCES src/tfadCamera.cxx src/tfadClassification.cxx src/tfadRayCaster.cxx src/tfadVolumeRenderer.cxx
  DEPENDS tfadCore tfadTransferFunction)

tfad_module_test(tfadRenderingTests
  SOURCES test/tfadRayCasterTest.cxx
  DEPENDS tfadRendering tfadMetrics)
