# tests/shaders: the C++ binding table against each compiled face shader's
# SPIR-V (no device needed).
cca_add_test(face_bindings_test SOURCES face_bindings_test.cpp spirv_bindings.cpp LIBS face_shaders)
