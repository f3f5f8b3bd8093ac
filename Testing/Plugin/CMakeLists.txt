# The loadable IO plugin, tried as an unmodified ITK program meets it: tfadPlainItkReader links
# ITK only. With ITK_AUTOLOAD_PATH it reads the pinned golden file (the sum of its volume is
# pinned by SidecarGolden); without it ITK has no IO for `.tfad`.
if(TFAD_BUILD_TESTING)
  add_executable(tfadPlainItkReader tfadPlainItkReader.cxx)
  target_link_libraries(tfadPlainItkReader PRIVATE tfadITK)
  set(golden ${PROJECT_SOURCE_DIR}/Testing/Data/golden-lossless.tfad)
  add_test(NAME Plugin.APlainItkProgramReadsATfadThroughItkAutoloadPath COMMAND tfadPlainItkReader ${golden})
  set_tests_properties(Plugin.APlainItkProgramReadsATfadThroughItkAutoloadPath PROPERTIES
    ENVIRONMENT "ITK_AUTOLOAD_PATH=$<TARGET_FILE_DIR:tfadITKImageIOPlugin>"
    PASS_REGULAR_EXPRESSION "^TFADImageIO 20x18x3 sum 381069\n$")
  add_test(NAME Plugin.WithoutThePluginITKCannotReadATfad COMMAND tfadPlainItkReader ${golden})
  set_tests_properties(Plugin.WithoutThePluginITKCannotReadATfad PROPERTIES
    ENVIRONMENT "ITK_AUTOLOAD_PATH="
    PASS_REGULAR_EXPRESSION "Could not create IO object")
endif()
