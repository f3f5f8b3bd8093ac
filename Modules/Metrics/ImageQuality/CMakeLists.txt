tfad_module(SOURCES src/tfadCieLuv.cxx src/tfadImageDifference.cxx)

tfad_module_test(SOURCES test/tfadMetricsTest.cxx)
