# Command-line tests: run the real executable and check output, exit codes and messages.
tfad_module_test(tfadCommandLineTests
  SOURCES tfadCommandLineTest.cxx tfadBadInputTest.cxx
  DEPENDS tfadIODICOM)
if(TARGET tfadCommandLineTests)
  target_compile_definitions(tfadCommandLineTests PRIVATE
    TFAD_EXECUTABLE="$<TARGET_FILE:tfad>"
    TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(tfadCommandLineTests tfad)
endif()
