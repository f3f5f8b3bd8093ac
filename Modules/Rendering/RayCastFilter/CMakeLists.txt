tfad_module(tfadRayCastFilter
  SOURCES src/tfadRayCastImageFilter.cxx
  DEPENDS tfadRendering tfadIODICOM tfadITK)

tfad_module_test(tfadRayCastFilterTests
  SOURCES test/tfadRayCastImageFilterTest.cxx
  DEPENDS tfadRayCastFilter)
