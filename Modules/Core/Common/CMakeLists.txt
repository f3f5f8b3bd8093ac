tfad_module(tfadCore
  SOURCES src/tfadParallel.cxx src/tfadAtomicFile.cxx
  DEPENDS Threads::Threads)

tfad_module_test(tfadCoreTests
  SOURCES test/tfadParallelTest.cxx test/tfadImageGeometryTest.cxx test/tfadAtomicFileTest.cxx
  DEPENDS tfadCore)
