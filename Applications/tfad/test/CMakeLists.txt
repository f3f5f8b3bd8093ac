# Command-line tests: run the real executable and check output, exit codes and messages.
tfad_module_test(tfadCommandLineTests
  SOURCES tfadCommandLineTest.cxx tfadBadInputTest.cxx tfadCommandLineUsageTest.cxx ../tfadProgressBar.cxx
  DEPENDS tfadIODICOM)
if(TARGET tfadCommandLineTests)
  target_compile_definitions(tfadCommandLineTests PRIVATE
    TFAD_EXECUTABLE="$<TARGET_FILE:tfad>"
    TFAD_NGINX="${TFAD_NGINX}"
    TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(tfadCommandLineTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(tfadCommandLineTests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(tfadCommandLineTests tfad)
endif()
