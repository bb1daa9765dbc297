cca_add_test(synth_renderer_test SOURCES renderer_test.cpp LIBS facesynth)
cca_add_test(synth_trajectory_test SOURCES trajectory_test.cpp LIBS facesynth)
cca_add_test(synth_sequence_test SOURCES sequence_test.cpp LIBS facesynth)
cca_add_test(synth_lighting_test SOURCES lighting_test.cpp LIBS facesynth)
