# Plain CMake stand-ins for ITK's module macros (Debian's ITK ships none): one static library
# per module with public headers in include/ (installed) and private ones beside its sources in
# src/ (not installed), exported as TFAD::<Name> (the library name without its "tfad" prefix),
# and one GoogleTest executable per module built from test/.

include(GNUInstallDirs)
set(TFAD_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/tfad)
set(TFAD_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/TFAD)

set(TFAD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# ITK as a system dependency, so its headers' warnings stay out of ours. Debian's ITK 5.2
# targets carry no include directories; TFADConfig.cmake adds ITK's on the consumer's side.
add_library(tfadITK INTERFACE)
target_include_directories(tfadITK SYSTEM INTERFACE "$<BUILD_INTERFACE:${ITK_INCLUDE_DIRS}>")
target_link_libraries(tfadITK INTERFACE ${ITK_LIBRARIES})
set_target_properties(tfadITK PROPERTIES EXPORT_NAME ITK)
install(TARGETS tfadITK EXPORT TFADTargets)

# The usage requirements, install rules and export name of a module's library.
function(tfad_module_target name)
  cmake_parse_arguments(M "" "" "DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${TFAD_INSTALL_INCLUDE_DIR}>)
  target_link_libraries(${name} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS})
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
  string(REGEX REPLACE "^tfad" "" exportName ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${exportName})
  add_library(TFAD::${exportName} ALIAS ${name})
  install(TARGETS ${name} EXPORT TFADTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h)
  install(FILES ${headers} DESTINATION ${TFAD_INSTALL_INCLUDE_DIR})
endfunction()

# tfad_module(NAME SOURCES ... [DEPENDS ...] [PRIVATE_DEPENDS ...])
function(tfad_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} STATIC ${M_SOURCES})
  tfad_module_target(${name} DEPENDS ${M_DEPENDS} PRIVATE_DEPENDS ${M_PRIVATE_DEPENDS})
endfunction()

# tfad_module_test(NAME SOURCES ... DEPENDS ...)
function(tfad_module_test name)
  if(NOT TFAD_BUILD_TESTING)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main)
  # A module's tests see its private headers (src/) as well as its installed ones (include/).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}"
    TFAD_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
