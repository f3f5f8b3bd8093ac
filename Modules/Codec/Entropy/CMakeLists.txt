tfad_module(tfadEntropy
  SOURCES src/tfadRans.cxx src/tfadCoefficientCoder.cxx)

tfad_module_test(tfadEntropyTests
  SOURCES test/tfadRansTest.cxx test/tfadCoefficientCoderTest.cxx
  DEPENDS tfadEntropy)
