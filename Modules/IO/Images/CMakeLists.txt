find_package(OpenEXR REQUIRED CONFIG)
find_package(PNG REQUIRED)

tfad_module(tfadIOImages
  SOURCES src/tfadImageFiles.cxx
  DEPENDS tfadCore
  PRIVATE_DEPENDS OpenEXR::OpenEXR PNG::PNG)

tfad_module_test(tfadIOImagesTests
  SOURCES test/tfadImageFilesTest.cxx
  DEPENDS tfadIOImages)
