tfad_module(SOURCES src/tfadShapes.cxx src/tfadPhantom.cxx src/tfadAnatomy.cxx)

tfad_module_test(SOURCES test/tfadShapesTest.cxx test/tfadPhantomTest.cxx)
