tfad_module(SOURCES src/tfadRans.cxx src/tfadCoefficientCoder.cxx src/tfadRefinementLanes.cxx)
tfad_avx512_sources(src/tfadRefinementLanes.cxx)

tfad_module_test(SOURCES test/tfadRansTest.cxx test/tfadCoefficientCoderTest.cxx test/tfadRefinementLanesTest.cxx)
