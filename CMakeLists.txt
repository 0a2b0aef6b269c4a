cmake_minimum_required(VERSION 3.16)
# ITK's package configuration needs the C language enabled.
project(EMTrust VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(EMTRUST_BUILD_TESTING "Build the GoogleTest suites" ON)
option(EMTRUST_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(EMTRUST_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(EMTrustSlicerExtension)  # only with -DSlicer_DIR=…: the extension's description, Slicer
include(EMTrustCompilerOptions)
include(EMTrustDependencies)

if(EMTRUST_BUILD_TESTING)
  enable_testing()
endif()

add_subdirectory(Logic)
if(EMTRUST_BUILD_HOST)
  add_subdirectory(Widgets)
endif()
add_subdirectory(Module)
if(Slicer_FOUND)
  add_subdirectory(Module/Slicer)
  include(${Slicer_EXTENSION_GENERATE_CONFIG})
  include(${Slicer_EXTENSION_CPACK})
endif()
if(EMTRUST_BUILD_TESTING OR EMTRUST_BUILD_BENCHMARKS)
  add_subdirectory(Testing)
endif()
