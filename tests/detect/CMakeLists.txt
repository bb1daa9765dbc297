# --init auto: face detectors and the fit of Candide to what they find, on
# synthetic faces (src/synth) and, when ../shared/data is there, the talking face.
add_library(detect_test_support STATIC synthetic_faces.cpp)
target_link_libraries(detect_test_support PUBLIC facesynth PRIVATE cca_warnings)
target_compile_definitions(detect_test_support PRIVATE CCA_SHARED_DATA_DIR="${CCA_SHARED_DATA_DIR}")

cca_add_test(detect_auto_init_test SOURCES auto_init_test.cpp LIBS facedetect detect_test_support)
cca_add_test(detect_face_roster_test SOURCES face_roster_test.cpp LIBS facedetect)
cca_add_test(detect_box_pose_test SOURCES box_pose_test.cpp LIBS facedetect detect_test_support)
cca_add_test(detect_talking_face_test SOURCES talking_face_test.cpp LIBS facedetect detect_test_support)
target_compile_definitions(detect_talking_face_test PRIVATE CCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cca_add_tool_test(detect_auto_init_cli_test SOURCES auto_init_cli_test.cpp LIBS facedetect detect_test_support
                  TOOLS cca-track cca-synth)
cca_add_tool_test(detect_landmarks_cli_test SOURCES landmarks_cli_test.cpp LIBS facedetect nlohmann_json::nlohmann_json
                  TOOLS cca-landmarks cca-synth)
# cca-track --max-faces on cca-synth's two- and three-face sequences.
cca_add_tool_test(detect_multi_face_cli_test SOURCES multi_face_cli_test.cpp LIBS facedetect detect_test_support
                  TOOLS cca-track cca-synth)
# scripts/pitch_by_appearance.py on a cca-synth sequence with a turning head.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
cca_add_tool_test(detect_pitch_by_appearance_test SOURCES pitch_by_appearance_test.cpp
                  LIBS facedetect nlohmann_json::nlohmann_json TOOLS cca-track cca-synth)
if(TARGET detect_pitch_by_appearance_test)
  target_compile_definitions(detect_pitch_by_appearance_test PRIVATE CCA_PYTHON="${Python3_EXECUTABLE}"
    CCA_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/pitch_by_appearance.py")
endif()
