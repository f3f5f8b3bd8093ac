tfad_module(tfadEntropy
  SOURCES src/tfadHuffman.cxx src/tfadCoefficientCoder.cxx)

tfad_module_test(tfadEntropyTests
  SOURCES test/tfadHuffmanTest.cxx test/tfadCoefficientCoderTest.cxx
  DEPENDS tfadEntropy)
