// The one source of truth for axpby.comp's interface, read by both GLSL
// (through glslang's -I) and C++: bindings, specialization constant ids and
// the push-constant block with its mirrored C++ struct.
#ifndef CCA_TESTS_VK_AXPBY_INTERFACE_H
#define CCA_TESTS_VK_AXPBY_INTERFACE_H

#define AXPBY_BINDING_X 0  // uniform texel buffer, R32_SFLOAT
#define AXPBY_BINDING_Z 1  // storage buffer, float[]
#define AXPBY_BINDING_Y 2  // storage buffer, float[] (output)
#define AXPBY_SPEC_WORKGROUP_SIZE 0

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
struct AxpbyPush {
  float a;
  float b;
  std::uint32_t n;
};
static_assert(sizeof(AxpbyPush) == 12);
static_assert(offsetof(AxpbyPush, a) == 0 && offsetof(AxpbyPush, b) == 4 &&
              offsetof(AxpbyPush, n) == 8);
#else
layout(push_constant) uniform AxpbyPush {
  float a;
  float b;
  uint n;
} pc;
#endif

#endif
