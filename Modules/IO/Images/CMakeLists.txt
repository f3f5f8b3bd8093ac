find_package(OpenEXR REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

tfad_module(tfadIOImages
  SOURCES src/tfadImageFiles.cxx src/tfadImageFileCompleteness.cxx
  DEPENDS tfadCore
  PRIVATE_DEPENDS OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB)

tfad_module_test(tfadIOImagesTests
  SOURCES test/tfadImageFilesTest.cxx test/tfadImageFileCompletenessTest.cxx
  DEPENDS tfadIOImages)
