tfad_module(tfadCore
  SOURCES src/tfadParallel.cxx
  DEPENDS Threads::Threads)

tfad_module_test(tfadCoreTests
  SOURCES test/tfadParallelTest.cxx test/tfadImageGeometryTest.cxx
  DEPENDS tfadCore)
