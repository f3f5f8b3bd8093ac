# Plain CMake stand-ins for ITK's module macros (Debian's ITK ships none):
# one static library per module with public headers in include/, and one
# GoogleTest executable per module built from test/.

set(TFAD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# ITK as a system dependency, so its headers' warnings stay out of ours.
add_library(tfadITK INTERFACE)
target_include_directories(tfadITK SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
target_link_libraries(tfadITK INTERFACE ${ITK_LIBRARIES})

# tfad_module(NAME SOURCES ... [DEPENDS ...] [PRIVATE_DEPENDS ...])
function(tfad_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} STATIC ${M_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS})
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
endfunction()

# tfad_module_test(NAME SOURCES ... DEPENDS ...)
function(tfad_module_test name)
  if(NOT TFAD_BUILD_TESTING)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support)
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}"
    TFAD_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
