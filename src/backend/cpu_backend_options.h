#pragma once
// How the CPU backend runs: on how many threads, and whether with the AVX2
// kernels of sfi/warp_avx2.h or the scalar reference of sfi/warp.h.

#include <string>
#include <string_view>

namespace face {

enum class CpuSimd {
  kAuto,  // AVX2 where the CPU has it, unless $CCA_CPU_SIMD says otherwise
  kOff,   // the scalar reference
  kOn,    // AVX2, or an error on a CPU without it
};

// "auto", "off", "on"; throws std::invalid_argument on anything else.
CpuSimd parse_cpu_simd(std::string_view text);
std::string_view cpu_simd_name(CpuSimd simd);

struct CpuBackendOptions {
  // Workers per backend call, the calling thread included, each on its own
  // share of the streams: 0 = std::thread::hardware_concurrency(), 1 = the
  // calling thread alone (no pool).
  int threads = 0;
  // kAuto lets $CCA_CPU_SIMD (auto|off|on) force a path, so that a tool can
  // be run scalar without a flag of its own.
  CpuSimd simd = CpuSimd::kAuto;

  void Check() const;  // throws std::invalid_argument
  int resolved_threads() const;
  // Whether the AVX2 path runs; throws std::runtime_error when it is asked
  // for (here or in $CCA_CPU_SIMD) on a CPU without AVX2 and FMA.
  bool resolved_simd() const;
};

}  // namespace face
