# The loadable IO plugin, tried as an unmodified ITK program meets it: tfadPlainItkReader links
# ITK only. With ITK_AUTOLOAD_PATH it reads the pinned golden file in Hounsfield units, as
# GDCMImageIO reads a series: the stored sum pinned by SidecarGolden, 381069, less 1024 for each
# of its 20x18x3 voxels; with TFAD_IMAGEIO_VALUES=stored the stored values. Without the path ITK
# has no IO for `.tfad`.
if(TFAD_BUILD_TESTING)
  add_executable(tfadPlainItkReader tfadPlainItkReader.cxx)
  target_link_libraries(tfadPlainItkReader PRIVATE tfadITK)
  set(golden ${PROJECT_SOURCE_DIR}/Testing/Data/golden-lossless.tfad)
  add_test(NAME Plugin.APlainItkProgramReadsATfadThroughItkAutoloadPath COMMAND tfadPlainItkReader ${golden})
  set_tests_properties(Plugin.APlainItkProgramReadsATfadThroughItkAutoloadPath PROPERTIES
    ENVIRONMENT "ITK_AUTOLOAD_PATH=$<TARGET_FILE_DIR:tfadITKImageIOPlugin>"
    PASS_REGULAR_EXPRESSION "^TFADImageIO 20x18x3 sum -724851\n$")
  add_test(NAME Plugin.APlainItkProgramReadsStoredValuesWhenTheEnvironmentAsks COMMAND tfadPlainItkReader ${golden})
  set_tests_properties(Plugin.APlainItkProgramReadsStoredValuesWhenTheEnvironmentAsks PROPERTIES
    ENVIRONMENT "ITK_AUTOLOAD_PATH=$<TARGET_FILE_DIR:tfadITKImageIOPlugin>;TFAD_IMAGEIO_VALUES=stored"
    PASS_REGULAR_EXPRESSION "^TFADImageIO 20x18x3 sum 381069\n$")
  add_test(NAME Plugin.WithoutThePluginITKCannotReadATfad COMMAND tfadPlainItkReader ${golden})
  set_tests_properties(Plugin.WithoutThePluginITKCannotReadATfad PROPERTIES
    ENVIRONMENT "ITK_AUTOLOAD_PATH="
    PASS_REGULAR_EXPRESSION "Could not create IO object")
endif()
