tfad_module(
  SOURCES src/tfadParallel.cxx src/tfadAtomicFile.cxx src/tfadImageGeometry.cxx src/tfadMemoryLimit.cxx src/tfadCrc32c.cxx src/tfadBlockGrid.cxx src/tfadStoredValueEncoding.cxx src/tfadDisplayColor.cxx src/tfadMultiresolutionVolume.cxx src/tfadReadableText.cxx src/tfadTextFile.cxx
  LIBRARIES Threads::Threads glm::glm)

tfad_module_test(
  SOURCES test/tfadParallelTest.cxx test/tfadImageGeometryTest.cxx test/tfadAtomicFileTest.cxx test/tfadCrc32cTest.cxx test/tfadBlockGridTest.cxx test/tfadMemoryLimitTest.cxx
          test/tfadLargeBufferAllocatorTest.cxx test/tfadReadableTextTest.cxx test/tfadRayGeometryTest.cxx test/tfadPrerequisiteTest.cxx test/tfadMultiresolutionVolumeTest.cxx)
