add_executable(cca-synth main.cpp)
target_link_libraries(cca-synth PRIVATE tool_common facesynth facedetect cca_warnings)
