tfad_module(tfadPhantoms
  SOURCES src/tfadShapes.cxx src/tfadPhantom.cxx src/tfadAnatomy.cxx
  DEPENDS tfadCore)

tfad_module_test(tfadPhantomsTests
  SOURCES test/tfadShapesTest.cxx test/tfadPhantomTest.cxx
  DEPENDS tfadPhantoms)
