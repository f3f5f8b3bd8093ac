# Command-line tests: run the real executable and check output, exit codes and messages.
add_executable(tfadCommandLineTests tfadCommandLineTest.cxx)
target_link_libraries(tfadCommandLineTests PRIVATE tfadIODICOM tfadIOTFAD GTest::gtest GTest::gtest_main)
target_compile_options(tfadCommandLineTests PRIVATE ${TFAD_WARNINGS})
target_compile_definitions(tfadCommandLineTests PRIVATE
  TFAD_EXECUTABLE="$<TARGET_FILE:tfad>"
  TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}"
  TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TFAD_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(tfadCommandLineTests tfad)
gtest_discover_tests(tfadCommandLineTests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
