# shaders: filled in below.
