find_package(nlohmann_json 3 REQUIRED CONFIG)

tfad_module(tfadRendering
  SOURCES src/tfadCamera.cxx src/tfadClassification.cxx src/tfadRayCaster.cxx src/tfadScene.cxx
  DEPENDS tfadCore tfadTransferFunction
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

tfad_module_test(tfadRenderingTests
  SOURCES test/tfadRayCasterTest.cxx test/tfadSceneTest.cxx
  DEPENDS tfadRendering tfadMetrics)
