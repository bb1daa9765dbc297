# A project of its own that uses only the installed cca-tracker package:
#   cmake -S examples/track_video -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example && build-example/track_video VIDEO [INIT.json|auto] [candide3.wfm]
cmake_minimum_required(VERSION 3.25)
project(track_video LANGUAGES CXX)

find_package(CcaTracker CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS videoio)  # this example decodes the video itself

add_executable(track_video main.cpp)
target_link_libraries(track_video PRIVATE CcaTracker::tracker opencv_videoio)
