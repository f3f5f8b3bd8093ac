cmake_minimum_required(VERSION 3.18)
# C is enabled because ITK's config probes HDF5 in C.
project(TFAD VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TFAD_BUILD_TESTING "Build the GoogleTest suites" ON)
option(TFAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TFAD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(TFAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TFAD_FUZZ needs clang: configure with CXX=clang++ CC=clang")
  endif()
  # Coverage for everything the targets link; the fuzzer's main only in the targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TFAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every library is linked into the loadable ITK IO plugin too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(TFAD_ITK_COMPONENTS ITKCommon ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIOMeta ITKIONIFTI)
find_package(ITK 5.2 REQUIRED COMPONENTS ${TFAD_ITK_COMPONENTS})
string(REPLACE ";" " " TFAD_ITK_COMPONENTS "${TFAD_ITK_COMPONENTS}")
find_package(DCMTK REQUIRED CONFIG)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)
find_package(glm REQUIRED CONFIG)
find_package(CURL REQUIRED)

# The data shipped beside the checkout (read-only); tests skip when it is absent.
set(TFAD_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real CT test data")

include(CMake/TFADModule.cmake)

if(TFAD_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The modules, in the direction of the data flow (DICOM series -> IO -> Codec -> LOD ->
# Rendering -> Metrics): each depends only on those above it. Each folder's tfad-module.cmake
# declares its dependencies; Testing/Layering checks them, this order and the includes.
tfad_add_module(Modules/Core/Common)
tfad_add_module(Modules/Core/Phantoms)
tfad_add_module(Modules/Core/TransferFunction)
tfad_add_module(Modules/IO/DICOM)
tfad_add_module(Modules/IO/ImageFiles)
tfad_add_module(Modules/Codec/Wavelet)
tfad_add_module(Modules/Codec/Entropy)
tfad_add_module(Modules/Codec/Sidecar)
tfad_add_module(Modules/Codec/Remote)
tfad_add_module(Modules/Rendering/RayCasting)
tfad_add_module(Modules/Metrics/ImageQuality)
tfad_add_module(Modules/LOD/LevelSelection)
tfad_add_module(Modules/Scene/SceneDescription)
tfad_add_module(Modules/Bridge/ITKBridge)
tfad_add_module(Applications/Experiment)
add_subdirectory(Applications/tfad)
add_subdirectory(Testing/Benchmarks)
add_subdirectory(Testing/Layering)
add_subdirectory(Testing/Style)
add_subdirectory(Testing/Plugin)
add_subdirectory(Testing/Figures)
# The package test builds a consumer against an install, as a user does: in the plain build
# only (a sanitized install would need the sanitizer's runtime in the consumer too).
if(TFAD_BUILD_TESTING AND NOT TFAD_SANITIZE AND NOT TFAD_FUZZ)
  add_subdirectory(Examples)
endif()
add_subdirectory(Testing/Fuzz)

# The package: find_package(TFAD) with exported TFAD:: targets.
include(CMakePackageConfigHelpers)
install(EXPORT TFADTargets NAMESPACE TFAD:: DESTINATION ${TFAD_INSTALL_CMAKE_DIR})
configure_package_config_file(CMake/TFADConfig.cmake.in ${CMAKE_BINARY_DIR}/TFADConfig.cmake
                              INSTALL_DESTINATION ${TFAD_INSTALL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/TFADConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/TFADConfig.cmake ${CMAKE_BINARY_DIR}/TFADConfigVersion.cmake
        DESTINATION ${TFAD_INSTALL_CMAKE_DIR})
