find_package(GDCM REQUIRED CONFIG)

# The plain C++ core (no ITK header): scanning, slice stacks, reading into any buffer, writing.
# The one ITK translation unit, ReadDicomSeries, adapts it; targets that cannot compile ITK
# (the clang fuzz targets: Debian's ITK 5.2 knows only GCC) link the core alone.
add_library(tfadIODICOMCore OBJECT
  src/tfadDicomSeriesWriter.cxx
  src/tfadDicomDirectoryScan.cxx
  src/tfadSliceStack.cxx
  src/tfadDicomVolumeReader.cxx
  src/tfadDicomSourceAttributes.cxx
  src/tfadPhantomSeriesWriter.cxx)
target_include_directories(tfadIODICOMCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(tfadIODICOMCore SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
# GDCM decodes the slices' pixel data (every transfer syntax it knows) straight into int16.
target_link_libraries(tfadIODICOMCore PUBLIC tfadCore tfadPhantoms DCMTK::dcmdata PRIVATE gdcmMSFF gdcmDSED gdcmCommon)
target_compile_options(tfadIODICOMCore PRIVATE ${TFAD_WARNINGS})

tfad_module(tfadIODICOM
  SOURCES src/tfadDicomSeriesReader.cxx $<TARGET_OBJECTS:tfadIODICOMCore>
  DEPENDS tfadCore tfadPhantoms tfadITKBridge DCMTK::dcmdata)
target_link_libraries(tfadIODICOM PRIVATE gdcmMSFF gdcmDSED gdcmCommon)

tfad_module_test(tfadIODICOMTests
  SOURCES
    test/tfadSliceStackTest.cxx
    test/tfadDicomSeriesTest.cxx
    test/tfadSharedDataTest.cxx
    test/tfadDicomToSidecarTest.cxx
  DEPENDS tfadIODICOM)
