find_package(nlohmann_json 3 REQUIRED CONFIG)

tfad_module(
  SOURCES src/tfadScene.cxx src/tfadSceneValidation.cxx
  PRIVATE_LIBRARIES nlohmann_json::nlohmann_json)

tfad_module_test(SOURCES test/tfadSceneTest.cxx)
