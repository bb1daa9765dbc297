// Error reporting for the Vulkan runtime: every VkResult goes through check(),
// and every failure becomes a vkc::Error whose message names the call, the
// result code and what was being attempted, e.g.
//   "vkAllocateMemory failed with VK_ERROR_OUT_OF_DEVICE_MEMORY while
//    allocating 4000012 bytes for buffer 'sfi pixels'".
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace vkc {

// Coarse classes of failure, so callers can say "device lost" or "out of
// memory" without parsing messages.
enum class ErrorKind {
  kDeviceLost,         // VK_ERROR_DEVICE_LOST: every object of the device is now unusable.
  kOutOfDeviceMemory,  // VK_ERROR_OUT_OF_DEVICE_MEMORY (also injected by vkc::testing).
  kOutOfHostMemory,    // VK_ERROR_OUT_OF_HOST_MEMORY.
  kTimeout,            // A wait gave up; the device may be lost or the work hung.
  kNotFound,           // No such device, layer, extension, memory type or queue.
  kUnsupported,        // The device lacks a feature, format or limit we need.
  kInvalidArgument,    // The caller asked for something inconsistent (checked before Vulkan sees it).
  kOther,              // Any other VkResult.
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, VkResult result, const std::string& message);

  ErrorKind kind() const noexcept { return kind_; }
  // The VkResult behind the error; VK_SUCCESS when vkc raised it itself.
  VkResult result() const noexcept { return result_; }
  bool is_device_lost() const noexcept { return kind_ == ErrorKind::kDeviceLost; }
  bool is_out_of_memory() const noexcept {
    return kind_ == ErrorKind::kOutOfDeviceMemory || kind_ == ErrorKind::kOutOfHostMemory;
  }

 private:
  ErrorKind kind_;
  VkResult result_;
};

// "VK_ERROR_DEVICE_LOST" etc.; "VkResult(<n>)" for codes it does not know.
std::string result_name(VkResult result);
const char* kind_name(ErrorKind kind);
ErrorKind kind_of(VkResult result);

// The message check() would produce, without throwing.
std::string describe_failure(VkResult result, std::string_view call, std::string_view purpose);

// Throws vkc::Error unless result == VK_SUCCESS. `purpose` completes the
// sentence "... while <purpose>", e.g. "creating buffer 'sfi pixels'".
inline void check(VkResult result, std::string_view call, std::string_view purpose) {
  if (result != VK_SUCCESS) {
    throw Error(kind_of(result), result, describe_failure(result, call, purpose));
  }
}

// Raises an error that did not come from a VkResult.
[[noreturn]] void fail(ErrorKind kind, const std::string& message);

}  // namespace vkc
