tfad_module(SOURCES src/tfadLifting53.cxx src/tfadLifting53SideBySide.cxx)
tfad_avx512_sources(src/tfadLifting53SideBySide.cxx)

tfad_module_test(SOURCES test/tfadLifting53Test.cxx test/tfadLifting53SideBySideTest.cxx)
