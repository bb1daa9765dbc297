foreach(t renderer trajectory sequence lighting scenario several_faces)
  cca_add_test(synth_${t}_test SOURCES ${t}_test.cpp LIBS facesynth)
endforeach()
cca_add_test(synth_several_faces_detect_test SOURCES several_faces_detect_test.cpp LIBS facesynth facedetect)
