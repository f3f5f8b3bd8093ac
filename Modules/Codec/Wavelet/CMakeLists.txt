tfad_module(SOURCES src/tfadLifting53.cxx)

tfad_module_test(SOURCES test/tfadLifting53Test.cxx)
