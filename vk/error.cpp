#include "vk/error.h"

namespace vkc {

Error::Error(ErrorKind kind, VkResult result, const std::string& message)
    : std::runtime_error(message), kind_(kind), result_(result) {}

std::string result_name(VkResult result) {
  switch (result) {
#define VKC_RESULT_CASE(code) \
  case code:                  \
    return #code;
    VKC_RESULT_CASE(VK_SUCCESS)
    VKC_RESULT_CASE(VK_NOT_READY)
    VKC_RESULT_CASE(VK_TIMEOUT)
    VKC_RESULT_CASE(VK_EVENT_SET)
    VKC_RESULT_CASE(VK_EVENT_RESET)
    VKC_RESULT_CASE(VK_INCOMPLETE)
    VKC_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VKC_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VKC_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VKC_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    VKC_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VKC_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VKC_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VKC_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VKC_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VKC_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VKC_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VKC_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    VKC_RESULT_CASE(VK_ERROR_UNKNOWN)
    VKC_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VKC_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    VKC_RESULT_CASE(VK_ERROR_FRAGMENTATION)
    VKC_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    VKC_RESULT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    VKC_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef VKC_RESULT_CASE
    default:
      return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
  }
}

const char* kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kDeviceLost: return "device lost";
    case ErrorKind::kOutOfDeviceMemory: return "out of device memory";
    case ErrorKind::kOutOfHostMemory: return "out of host memory";
    case ErrorKind::kTimeout: return "timeout";
    case ErrorKind::kNotFound: return "not found";
    case ErrorKind::kUnsupported: return "unsupported";
    case ErrorKind::kInvalidArgument: return "invalid argument";
    case ErrorKind::kOther: return "other";
  }
  return "other";
}

ErrorKind kind_of(VkResult result) {
  switch (result) {
    case VK_ERROR_DEVICE_LOST: return ErrorKind::kDeviceLost;
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return ErrorKind::kOutOfDeviceMemory;
    case VK_ERROR_OUT_OF_HOST_MEMORY: return ErrorKind::kOutOfHostMemory;
    case VK_TIMEOUT: return ErrorKind::kTimeout;
    case VK_ERROR_LAYER_NOT_PRESENT:
    case VK_ERROR_EXTENSION_NOT_PRESENT:
    case VK_ERROR_INCOMPATIBLE_DRIVER: return ErrorKind::kNotFound;
    case VK_ERROR_FEATURE_NOT_PRESENT:
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return ErrorKind::kUnsupported;
    default: return ErrorKind::kOther;
  }
}

std::string describe_failure(VkResult result, std::string_view call, std::string_view purpose) {
  std::string message;
  message.append(call).append(" failed with ").append(result_name(result));
  message.append(" while ").append(purpose);
  switch (kind_of(result)) {
    case ErrorKind::kDeviceLost:
      message += " (device lost: the driver reset or crashed; the Vulkan device must be recreated)";
      break;
    case ErrorKind::kOutOfDeviceMemory: message += " (out of device memory)"; break;
    case ErrorKind::kOutOfHostMemory: message += " (out of host memory)"; break;
    default: break;
  }
  return message;
}

void fail(ErrorKind kind, const std::string& message) { throw Error(kind, VK_SUCCESS, message); }

}  // namespace vkc
