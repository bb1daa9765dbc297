add_executable(cca-track main.cpp device_list.cpp stop_request.cpp track_loop.cpp video_job.cpp)
target_link_libraries(cca-track PRIVATE tool_common facefaces tool_profile facesynth face_backend_choice cca_warnings)
