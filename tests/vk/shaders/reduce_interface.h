// Interface of reduce_sum.comp, shared by GLSL and C++ (see axpby_interface.h).
#ifndef CCA_TESTS_VK_REDUCE_INTERFACE_H
#define CCA_TESTS_VK_REDUCE_INTERFACE_H

#define REDUCE_BINDING_IN 0   // storage buffer, float[n]
#define REDUCE_BINDING_OUT 1  // storage buffer, float[number of workgroups]
#define REDUCE_SPEC_WORKGROUP_SIZE 0  // must be a power of two

#ifdef __cplusplus
#include <cstdint>
struct ReducePush {
  std::uint32_t n;
};
static_assert(sizeof(ReducePush) == 4);
#else
layout(push_constant) uniform ReducePush {
  uint n;
} pc;
#endif

#endif
