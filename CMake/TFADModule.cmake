# Plain CMake stand-ins for ITK's module macros (Debian's ITK ships none).
#
# Each module folder declares itself in tfad-module.cmake, as ITK's itk-module.cmake does:
#   tfad_module_declaration(tfadSidecar
#     DESCRIPTION "..."
#     DEPENDS tfadCommon ...            # the TFAD modules its public headers use
#     PRIVATE_DEPENDS tfadEntropy ...   # those only its sources use
#     TEST_DEPENDS tfadDICOM ...)       # the further TFAD modules its tests use
# INTERNAL marks a module whose headers are no one's public API (its library is exported, for
# the static libraries that link it, but its headers are not installed).
# The top-level CMakeLists.txt adds the modules in the order of the data flow with
# tfad_add_module; Testing/Layering reads the same declarations and that order.
#
# A module's CMakeLists.txt then builds what it declared: tfad_module(SOURCES ...) makes one
# static library with public headers in include/ (installed) and private ones in src/ (not
# installed), exported as TFAD::<Name> (the library name without its "tfad" prefix), and
# tfad_module_test(SOURCES ...) one GoogleTest executable from test/.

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

# The declaration (in a module's tfad-module.cmake): sets TFAD_MODULE_NAME, _INTERNAL,
# _DESCRIPTION, _DEPENDS, _PRIVATE_DEPENDS and _TEST_DEPENDS for the module's CMakeLists.txt.
macro(tfad_module_declaration name)
  cmake_parse_arguments(TFAD_MODULE "INTERNAL" "DESCRIPTION" "DEPENDS;PRIVATE_DEPENDS;TEST_DEPENDS" ${ARGN})
  set(TFAD_MODULE_NAME ${name})
endmacro()

# tfad_add_module(FOLDER): the folder's declaration, then the folder.
function(tfad_add_module folder)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${folder}/tfad-module.cmake)
  add_subdirectory(${folder})
endfunction()

# The usage requirements, install rules and export name of the declared module's library.
function(tfad_module_target name)
  cmake_parse_arguments(M "" "" "LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${TFAD_INSTALL_INCLUDE_DIR}>)
  target_link_libraries(${name} PUBLIC ${TFAD_MODULE_DEPENDS} ${M_LIBRARIES}
                                PRIVATE ${TFAD_MODULE_PRIVATE_DEPENDS} ${M_PRIVATE_LIBRARIES})
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
  string(REGEX REPLACE "^tfad" "" exportName ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${exportName})
  add_library(TFAD::${exportName} ALIAS ${name})
  install(TARGETS ${name} EXPORT TFADTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(NOT TFAD_MODULE_INTERNAL)
    file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h)
    install(FILES ${headers} DESTINATION ${TFAD_INSTALL_INCLUDE_DIR})
  endif()
endfunction()

# tfad_module(SOURCES ... [LIBRARIES ...] [PRIVATE_LIBRARIES ...]): the declared module's
# library; LIBRARIES and PRIVATE_LIBRARIES are third-party targets.
function(tfad_module)
  cmake_parse_arguments(M "" "" "SOURCES;LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  add_library(${TFAD_MODULE_NAME} STATIC ${M_SOURCES})
  tfad_module_target(${TFAD_MODULE_NAME} LIBRARIES ${M_LIBRARIES} PRIVATE_LIBRARIES ${M_PRIVATE_LIBRARIES})
endfunction()

# tfad_test_executable(NAME SOURCES ... DEPENDS ...): a GoogleTest executable whose tests
# ctest discovers; it sees Testing/Support and the private headers (src/) of its folder.
function(tfad_test_executable name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Support ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${TFAD_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TFAD_SHARED_DATA_DIR="${TFAD_SHARED_DATA_DIR}"
    TFAD_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary"
    TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# tfad_module_test(SOURCES ... [LIBRARIES ...]): the declared module's tests, <Name>Tests,
# linking the module, its TEST_DEPENDS and the third-party LIBRARIES.
function(tfad_module_test)
  if(NOT TFAD_BUILD_TESTING)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  tfad_test_executable(${TFAD_MODULE_NAME}Tests SOURCES ${T_SOURCES}
                       DEPENDS ${TFAD_MODULE_NAME} ${TFAD_MODULE_PRIVATE_DEPENDS} ${TFAD_MODULE_TEST_DEPENDS} ${T_LIBRARIES})
endfunction()

# tfad_avx512_sources(SOURCES ...): sources whose functions are built for AVX-512 by a target
# attribute. GCC 12 warns of the undefined vectors its own AVX-512 intrinsics start from (GCC
# bug 105593); those two warnings are off for these files only.
function(tfad_avx512_sources)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "-Wno-uninitialized;-Wno-maybe-uninitialized")
  endif()
endfunction()
