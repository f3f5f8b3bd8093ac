# The ITK bridge: everything of TFAD that speaks ITK, above the plain C++ cores it adapts.
# One set of objects makes the static library TFAD::ITKBridge and the loadable IO plugin.
add_library(tfadITKBridgeObjects OBJECT
  src/tfadItkImageAdapters.cxx
  src/tfadItkMetaData.cxx
  src/tfadItkThreads.cxx
  src/tfadItkProgress.cxx
  src/tfadTFADImageIO.cxx
  src/tfadTFADImageIOFactory.cxx
  src/tfadImageIOFactories.cxx
  src/tfadRayCastImageFilter.cxx
  src/tfadAdaptiveDecompressionImageFilter.cxx
  src/tfadRgbaToSrgbImageFilter.cxx)
set(bridgeDepends ${TFAD_MODULE_DEPENDS} tfadITK)
target_include_directories(tfadITKBridgeObjects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tfadITKBridgeObjects PUBLIC ${bridgeDepends})
target_compile_options(tfadITKBridgeObjects PRIVATE ${TFAD_WARNINGS})

# The DICOM series reader is the library's only: the plugin reads sidecars, not DICOM.
add_library(tfadITKBridge STATIC $<TARGET_OBJECTS:tfadITKBridgeObjects> src/tfadDicomSeriesReader.cxx)
tfad_module_target(tfadITKBridge LIBRARIES tfadITK)
# Every target that links the bridge compiles the registration of TFADImageIO into itself.
set(registration tfadImageIOAutoRegistration.cxx)
target_sources(tfadITKBridge INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/${registration}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/tfad/${registration}>)
install(FILES src/${registration} DESTINATION ${CMAKE_INSTALL_DATADIR}/tfad)

# ITK_AUTOLOAD_PATH plugin: ITK loads it into programs that know nothing of TFAD.
add_library(tfadITKImageIOPlugin MODULE src/tfadImageIOPlugin.cxx $<TARGET_OBJECTS:tfadITKBridgeObjects>)
target_link_libraries(tfadITKImageIOPlugin PRIVATE ${bridgeDepends})
target_include_directories(tfadITKImageIOPlugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(tfadITKImageIOPlugin PRIVATE ${TFAD_WARNINGS})
set_target_properties(tfadITKImageIOPlugin PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS tfadITKImageIOPlugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tfad/ITKIOPlugins)

tfad_module_test(
  SOURCES test/tfadTFADImageIOTest.cxx test/tfadRayCastImageFilterTest.cxx test/tfadAdaptiveDecompressionTest.cxx
          test/tfadRgbaToSrgbImageFilterTest.cxx)
