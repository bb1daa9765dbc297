#pragma once
// Whether the CPU running this has AVX2 and FMA, asked once. The kernels that
// use them are built per function (target attributes), so one binary runs on
// CPUs without them; cca/ and sfi/ both ask here.

namespace cca {

inline bool cpu_has_avx2_fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return available;
#else
  return false;
#endif
}

}  // namespace cca
