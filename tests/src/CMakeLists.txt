cca_add_test(model_test SOURCES model_test.cpp LIBS facetrack)
cca_add_test(geometry_test SOURCES geometry_test.cpp LIBS facetrack)
cca_add_test(sfi_test SOURCES sfi_test.cpp LIBS facetrack)
cca_add_test(tracker_test SOURCES tracker_test.cpp LIBS facetrack facesynth)
