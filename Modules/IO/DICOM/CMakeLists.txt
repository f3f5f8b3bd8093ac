tfad_module(tfadIODICOM
  SOURCES
    src/tfadDicomSeriesWriter.cxx
    src/tfadDicomDirectoryScan.cxx
    src/tfadSliceStack.cxx
    src/tfadDicomSeriesReader.cxx
    src/tfadPhantomSeriesWriter.cxx
  DEPENDS tfadCore tfadPhantoms tfadITKBridge DCMTK::dcmdata)
# GDCM decodes the slices' pixel data (every transfer syntax it knows) straight into int16.
find_package(GDCM REQUIRED CONFIG)
target_include_directories(tfadIODICOM SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(tfadIODICOM PRIVATE gdcmMSFF gdcmDSED gdcmCommon)

tfad_module_test(tfadIODICOMTests
  SOURCES
    test/tfadSliceStackTest.cxx
    test/tfadDicomSeriesTest.cxx
    test/tfadSharedDataTest.cxx
    test/tfadDicomToSidecarTest.cxx
  DEPENDS tfadIODICOM)
