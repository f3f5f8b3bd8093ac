add_executable(tfad
  tfad.cxx
  tfadProgressBar.cxx
  tfadCommandPhantom.cxx
  tfadCommandInfo.cxx
  tfadCommandConvert.cxx
  tfadCommandCompress.cxx
  tfadCommandDecompress.cxx
  tfadCommandRender.cxx
  tfadCommandDiff.cxx
  tfadCommandSelect.cxx
  tfadCommandExperiment.cxx
  tfadLodOptions.cxx
  tfadViewOptions.cxx
  tfadImageOutput.cxx
  tfadTransferOutput.cxx
  tfadVolumeInput.cxx)
find_package(nlohmann_json 3 REQUIRED CONFIG)
target_link_libraries(tfad PRIVATE nlohmann_json::nlohmann_json tfadITKBridge tfadExperiment tfadSceneDescription tfadImageFiles tfadImageQuality)
install(TARGETS tfad RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_options(tfad PRIVATE ${TFAD_WARNINGS})
target_compile_definitions(tfad PRIVATE TFAD_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/ExampleData"
                                        TFAD_VERSION="${PROJECT_VERSION}" TFAD_BUILD_TYPE="$<CONFIG>")
# CLI11 is header-only; Debian's package may or may not ship its CMake config.
if(TARGET CLI11::CLI11)
  target_link_libraries(tfad PRIVATE CLI11::CLI11)
endif()

if(TFAD_BUILD_TESTING)
  add_subdirectory(test)
endif()
