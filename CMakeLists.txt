cmake_minimum_required(VERSION 3.25)
project(cca_tracker VERSION 0.1.0 LANGUAGES CXX)

# Layers, bottom up: vk/ (Vulkan compute runtime) and cca/ (Eigen statistics)
# know nothing about faces and never include each other; src/ (face model, SFI
# warp, tracker, backends) uses both; tools/ are thin front ends over src/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries end up inside the shared library libcca_tracker and the
# Python module (src/api/), so all code is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# A project that takes this one in with add_subdirectory keeps its own build
# type and compile database; tools, tests and benchmarks are then off unless
# it asks for them.
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(CCA_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(CCA_BUILD_TOOLS "Build the command-line tools (cca-track, cca-synth, ...)" ${PROJECT_IS_TOP_LEVEL})
option(CCA_BUILD_BENCHMARKS "Build cca-bench, cca-microbench and cca-soak (with the tools)" ${PROJECT_IS_TOP_LEVEL})
option(CCA_BUILD_TESTS "Build the GoogleTest and pytest suites" ${PROJECT_IS_TOP_LEVEL})
option(CCA_BUILD_PYTHON "Build the Python module cca_tracker (pybind11)" ${PROJECT_IS_TOP_LEVEL})
set(CCA_BUILD_GSTREAMER AUTO CACHE STRING
    "Build the GStreamer element ccatrack: AUTO (where pkg-config finds GStreamer), ON (required), OFF")
set_property(CACHE CCA_BUILD_GSTREAMER PROPERTY STRINGS AUTO ON OFF)
if(NOT PROJECT_IS_TOP_LEVEL AND CCA_BUILD_GSTREAMER STREQUAL "AUTO")
  set(CCA_BUILD_GSTREAMER OFF)  # a parent project asks for it
endif()
option(CCA_INSTALL "Install the library, headers, tools, Python module and package files" ${PROJECT_IS_TOP_LEVEL})
# Extra compile options for the files that parse arguments and check results
# but do no heavy work: test files and each tool's main.cpp. scripts/sanitize.sh
# passes -O0, which builds them in less than half the time under the
# sanitizers (their time goes into code generation for CLI11 and GoogleTest).
set(CCA_FRONT_END_FLAGS "" CACHE STRING "Compile options for test files and tools' main.cpp (e.g. -O0)")

include(GNUInstallDirs)

add_library(cca_warnings INTERFACE)
target_compile_options(cca_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict errors on std::string concatenation at -O3
# (GCC bug 105651), so that warning is off for it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cca_warnings INTERFACE -Wno-restrict)
endif()
if(CCA_WERROR)
  target_compile_options(cca_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio imgcodecs calib3d objdetect)
find_package(nlohmann_json 3 REQUIRED)
if(CCA_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
endif()
find_package(Threads REQUIRED)
# dlib (Debian libdlib-dev + libdlib-data) gives --init auto its face detector
# and 68 landmarks; without it --init auto falls back to OpenCV's Haar cascade.
set(CCA_WITH_DLIB AUTO CACHE STRING "Build the dlib face detector: AUTO (when found), ON (required), OFF")
set_property(CACHE CCA_WITH_DLIB PROPERTY STRINGS AUTO ON OFF)
if(CCA_WITH_DLIB STREQUAL "ON")
  find_package(dlib CONFIG REQUIRED)
elseif(CCA_WITH_DLIB STREQUAL "AUTO")
  find_package(dlib CONFIG QUIET)
elseif(NOT CCA_WITH_DLIB STREQUAL "OFF")
  message(FATAL_ERROR "CCA_WITH_DLIB must be AUTO, ON or OFF (it is '${CCA_WITH_DLIB}')")
endif()

# Where tests and tools that say so look for ../shared/data (never shipped).
set(CCA_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding candide3.wfm and the talking-face video (tests and tools only)")

add_subdirectory(vk)
add_subdirectory(cca)
add_subdirectory(shaders)
add_subdirectory(src)
if(CCA_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(CCA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CCA_BUILD_GSTREAMER STREQUAL "AUTO" OR CCA_BUILD_GSTREAMER STREQUAL "ON")
  add_subdirectory(gst)
elseif(NOT CCA_BUILD_GSTREAMER STREQUAL "OFF")
  message(FATAL_ERROR "CCA_BUILD_GSTREAMER must be AUTO, ON or OFF (it is '${CCA_BUILD_GSTREAMER}')")
endif()
if(CCA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
