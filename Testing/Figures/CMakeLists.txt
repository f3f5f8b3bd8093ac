# The figures README.md and docs/Results.md quote that do not depend on timing, each computed on
# the data it names and expected in the document's text (tfadDocumentedFigures.h). CharLS,
# OpenJPEG and OpenJPH give the ratios the codec is compared with (scripts/setup.sh installs them).
if(NOT TFAD_BUILD_TESTING)
  return()
endif()
find_package(charls CONFIG REQUIRED)
find_package(OpenJPEG CONFIG REQUIRED)
find_library(OPENJPH_LIBRARY openjph REQUIRED) # Debian's openjph.pc names no library
tfad_test_executable(tfadDocumentedFiguresTests
  SOURCES tfadMainJobFiguresTest.cxx tfadCodecFiguresTest.cxx tfadSelectionFiguresTest.cxx tfadFrameFiguresTest.cxx
  DEPENDS tfadSidecar tfadITKBridge charls ${OPENJPEG_LIBRARIES} ${OPENJPH_LIBRARY})
target_include_directories(tfadDocumentedFiguresTests PRIVATE
  ${PROJECT_SOURCE_DIR}/Testing/Benchmarks ${PROJECT_SOURCE_DIR}/Applications/tfad/test)
target_include_directories(tfadDocumentedFiguresTests SYSTEM PRIVATE ${OPENJPEG_INCLUDE_DIRS})
target_compile_definitions(tfadDocumentedFiguresTests PRIVATE
  TFAD_EXECUTABLE="$<TARGET_FILE:tfad>" TFAD_CODING_CEILING="$<TARGET_FILE:tfadCodingCeiling>")
add_dependencies(tfadDocumentedFiguresTests tfad tfadCodingCeiling)
if(TFAD_SANITIZE)
  target_compile_definitions(tfadDocumentedFiguresTests PRIVATE TFAD_SANITIZED)
endif()
