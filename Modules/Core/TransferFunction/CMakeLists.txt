find_package(nlohmann_json 3 REQUIRED CONFIG)

tfad_module(tfadTransferFunction
  SOURCES src/tfadTransferFunction.cxx src/tfadAppearance.cxx
  DEPENDS tfadCore
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

tfad_module_test(tfadTransferFunctionTests
  SOURCES test/tfadTransferFunctionTest.cxx
  DEPENDS tfadTransferFunction)
