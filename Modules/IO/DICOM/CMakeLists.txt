find_package(GDCM REQUIRED CONFIG)

# Plain C++ (no ITK header): the ITK series reader is the bridge's. GDCM decodes the slices'
# pixel data (every transfer syntax it knows) straight into int16; DCMTK reads tags and writes.
tfad_module(
  SOURCES
    src/tfadDicomSeriesWriter.cxx
    src/tfadDicomDirectoryScan.cxx
    src/tfadSliceStack.cxx
    src/tfadDicomVolumeReader.cxx
    src/tfadDicomSourceAttributes.cxx
    src/tfadPhantomSeriesWriter.cxx
  LIBRARIES DCMTK::dcmdata
  PRIVATE_LIBRARIES gdcmMSFF gdcmDSED gdcmCommon)
target_include_directories(tfadDICOM SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})

tfad_module_test(
  SOURCES
    test/tfadSliceStackTest.cxx
    test/tfadDicomSeriesTest.cxx
    test/tfadSharedDataTest.cxx
    test/tfadDicomToSidecarTest.cxx)
