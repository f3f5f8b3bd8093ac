tfad_module(tfadMetrics
  SOURCES src/tfadCieLuv.cxx src/tfadImageDifference.cxx)

tfad_module_test(tfadMetricsTests
  SOURCES test/tfadMetricsTest.cxx
  DEPENDS tfadMetrics)
