add_executable(cca-landmarks main.cpp landmark_agreement.cpp landmark_cache.cpp)
target_link_libraries(cca-landmarks PRIVATE tool_common facedetect nlohmann_json::nlohmann_json cca_warnings)
