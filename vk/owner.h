// The one owner of every Vulkan handle vkc creates: a move-only pair of the
// handle and what destroys it (its parent: the device, or the device and the
// pool it came from), destroyed exactly once by `Destroy`. Each wrapper in vk/
// holds one and writes only its create logic; its moves, destructor and the
// unwinding of a constructor that throws half-way all come from here, so a
// handle is owned from the instant the create call returns it.
#pragma once

#include <string_view>
#include <utility>

#include <vulkan/vulkan.h>

#include "vk/error.h"

namespace vkc {

// `Destroy` is an empty function object: Destroy{}(parent, handle).
template <typename Handle, typename Parent, typename Destroy>
class Owner {
 public:
  Owner() = default;
  Owner(Parent parent, Handle handle) noexcept : parent_(parent), handle_(handle) {}
  ~Owner() { reset(); }
  Owner(const Owner&) = delete;
  Owner& operator=(const Owner&) = delete;
  Owner(Owner&& other) noexcept
      : parent_(std::exchange(other.parent_, Parent{})), handle_(std::exchange(other.handle_, Handle{})) {}
  Owner& operator=(Owner&& other) noexcept {
    if (this != &other) {
      reset();
      parent_ = std::exchange(other.parent_, Parent{});
      handle_ = std::exchange(other.handle_, Handle{});
    }
    return *this;
  }

  // The usual create call, vkCreateX(parent, &info, allocator, &handle),
  // owned the instant it returns; on failure throws the vkc::Error of
  // check(result, call, purpose) and owns nothing.
  template <typename CreateFunction, typename Info>
  static Owner create(Parent parent, CreateFunction create_function, const Info& info,
                      std::string_view call, std::string_view purpose) {
    return create_by(
        parent, [&](Handle* out) { return create_function(parent, &info, nullptr, out); }, call,
        purpose);
  }
  // Any other create or allocate call: `create(&handle)` with its other
  // arguments bound.
  template <typename Create>
  static Owner create_by(Parent parent, Create&& create, std::string_view call,
                         std::string_view purpose) {
    Handle handle{};
    check(std::forward<Create>(create)(&handle), call, purpose);
    return Owner(parent, handle);
  }

  Handle get() const noexcept { return handle_; }
  const Parent& parent() const noexcept { return parent_; }
  explicit operator bool() const noexcept { return handle_ != Handle{}; }

  void reset() noexcept {
    if (handle_ == Handle{}) return;
    Destroy{}(parent_, handle_);
    handle_ = Handle{};
  }

 private:
  Parent parent_{};
  Handle handle_{};
};

// The usual destroy call, vkDestroyX(parent, handle, allocator).
template <auto DestroyFunction>
struct DestroyWith {
  template <typename Parent, typename Handle>
  void operator()(Parent parent, Handle handle) const noexcept {
    DestroyFunction(parent, handle, nullptr);
  }
};

// The parent of a handle allocated from a pool (command buffers, descriptor
// sets): both are needed to free it.
template <typename Pool>
struct PoolParent {
  VkDevice device = VK_NULL_HANDLE;
  Pool pool = VK_NULL_HANDLE;
};

// Instances and devices have no parent to destroy them with.
struct NoParent {};

}  // namespace vkc
