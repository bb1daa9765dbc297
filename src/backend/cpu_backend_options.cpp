#include "backend/cpu_backend_options.h"

#include "sfi/warp_avx2.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace face {
namespace {

// More would only add wake-up latency: a call covers at most a few hundred streams.
constexpr int kMaxThreads = 256;

}  // namespace

CpuSimd parse_cpu_simd(std::string_view text) {
  if (text == "auto") return CpuSimd::kAuto;
  if (text == "off") return CpuSimd::kOff;
  if (text == "on") return CpuSimd::kOn;
  throw std::invalid_argument("CPU SIMD must be auto, off or on, got '" + std::string(text) + "'");
}

std::string_view cpu_simd_name(CpuSimd simd) {
  switch (simd) {
    case CpuSimd::kAuto: return "auto";
    case CpuSimd::kOff: return "off";
    case CpuSimd::kOn: return "on";
  }
  return "?";
}

void CpuBackendOptions::Check() const {
  if (threads < 0 || threads > kMaxThreads)
    throw std::invalid_argument("CPU backend threads must be 0 (one per core) to " + std::to_string(kMaxThreads) +
                                ", got " + std::to_string(threads));
}

int CpuBackendOptions::resolved_threads() const {
  Check();
  if (threads > 0) return threads;
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxThreads);
}

bool CpuBackendOptions::resolved_simd() const {
  CpuSimd wanted = simd;
  if (wanted == CpuSimd::kAuto) {
    const char* env = std::getenv("CCA_CPU_SIMD");
    if (env && *env) {
      try {
        wanted = parse_cpu_simd(env);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("$CCA_CPU_SIMD: ") + e.what());
      }
    }
  }
  if (wanted == CpuSimd::kOff) return false;
  if (wanted == CpuSimd::kOn && !avx2_warp_available())
    throw std::runtime_error("the CPU backend was asked for AVX2 (CCA_CPU_SIMD or its options), but this CPU lacks AVX2 or FMA");
  return avx2_warp_available();
}

}  // namespace face
