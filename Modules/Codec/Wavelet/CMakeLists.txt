tfad_module(tfadWavelet
  SOURCES src/tfadLifting53.cxx
  DEPENDS tfadCore)

tfad_module_test(tfadWaveletTests
  SOURCES test/tfadLifting53Test.cxx
  DEPENDS tfadWavelet)
