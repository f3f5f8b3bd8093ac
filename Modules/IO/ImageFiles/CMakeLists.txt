find_package(OpenEXR REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

tfad_module(
  SOURCES src/tfadImageFiles.cxx src/tfadImageFileCompleteness.cxx
  PRIVATE_LIBRARIES OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB)

tfad_module_test(SOURCES test/tfadImageFilesTest.cxx test/tfadImageFileCompletenessTest.cxx)
