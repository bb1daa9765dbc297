# --backend cpu|vulkan|auto, shared by cca-track and the API.
add_library(face_backend_choice STATIC backend_choice.cpp)
target_link_libraries(face_backend_choice PUBLIC facevk PRIVATE cca_warnings)
