tfad_module(tfadAdaptiveDecompression
  SOURCES src/tfadAdaptiveDecompressionImageFilter.cxx
  DEPENDS tfadLOD tfadRendering tfadIODICOM tfadITK)

tfad_module_test(tfadAdaptiveDecompressionTests
  SOURCES test/tfadAdaptiveDecompressionTest.cxx
  DEPENDS tfadAdaptiveDecompression tfadMetrics tfadPhantoms)
if(TARGET tfadAdaptiveDecompressionTests)
  target_compile_definitions(tfadAdaptiveDecompressionTests PRIVATE TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
