# Command-line tests: run the real executable and check output, exit codes and messages.
tfad_test_executable(tfadCommandLineTests
  SOURCES tfadCommandLineTest.cxx tfadBadInputTest.cxx tfadCommandLineUsageTest.cxx tfadPaperSettingTest.cxx tfadCommandLineOptionsTest.cxx ../tfadProgressBar.cxx
  DEPENDS tfadITKBridge nlohmann_json::nlohmann_json)
target_compile_definitions(tfadCommandLineTests PRIVATE TFAD_EXECUTABLE="$<TARGET_FILE:tfad>" TFAD_NGINX="${TFAD_NGINX}")
target_include_directories(tfadCommandLineTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(tfadCommandLineTests tfad)
if(TFAD_SANITIZE)
  target_compile_definitions(tfadCommandLineTests PRIVATE TFAD_SANITIZED)
endif()
