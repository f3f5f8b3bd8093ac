find_package(nlohmann_json 3 REQUIRED CONFIG)

tfad_module(tfadScene
  SOURCES src/tfadScene.cxx src/tfadSceneValidation.cxx
  DEPENDS tfadLOD tfadRendering tfadRemote
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

tfad_module_test(tfadSceneTests
  SOURCES test/tfadSceneTest.cxx
  DEPENDS tfadScene)
