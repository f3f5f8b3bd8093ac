# An ITK application that uses TFAD from an install: find_package(TFAD) and TFAD::ITKBridge.
cmake_minimum_required(VERSION 3.18)
project(ReadSelectRender LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(TFAD REQUIRED)
# ITK's own IO factories (PNG here) register through ITK's use file, as in any ITK program.
find_package(ITK REQUIRED COMPONENTS ITKIOPNG ITKIOImageBase)
include(${ITK_USE_FILE})

add_executable(ReadSelectRender ReadSelectRender.cxx)
target_link_libraries(ReadSelectRender PRIVATE TFAD::ITKBridge ${ITK_LIBRARIES})
