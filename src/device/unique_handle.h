#pragma once
// Owns one Vulkan handle and destroys it when it goes: the wrappers hold their handles in
// these, so a constructor that throws part-way destroys what it had already created
// (members that are fully built are destroyed when a constructor throws; a destructor body
// would not run).
#include <vulkan/vulkan.h>

#include <functional>
#include <utility>

namespace sbn {

template <class Handle>
class UniqueHandle {
 public:
  UniqueHandle() = default;
  // Empty, with the function that will destroy what out() receives.
  explicit UniqueHandle(std::function<void(Handle)> destroy) : destroy_(std::move(destroy)) {}
  ~UniqueHandle() { reset(); }
  UniqueHandle(UniqueHandle&& o) noexcept
      : handle_(std::exchange(o.handle_, Handle(VK_NULL_HANDLE))), destroy_(std::move(o.destroy_)) {}
  UniqueHandle& operator=(UniqueHandle&& o) noexcept {
    if (this != &o) {
      reset();
      handle_ = std::exchange(o.handle_, Handle(VK_NULL_HANDLE));
      destroy_ = std::move(o.destroy_);
    }
    return *this;
  }
  UniqueHandle(const UniqueHandle&) = delete;
  UniqueHandle& operator=(const UniqueHandle&) = delete;

  Handle get() const { return handle_; }
  // Where a vkCreate* call writes the new handle (whatever was held is destroyed first).
  Handle* out() {
    reset();
    return &handle_;
  }
  void reset() {
    if (handle_ != VK_NULL_HANDLE && destroy_) destroy_(handle_);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  Handle handle_ = VK_NULL_HANDLE;
  std::function<void(Handle)> destroy_;
};

// A handle owned by a device, destroyed by the usual vkDestroyX(device, handle, nullptr).
template <class Handle>
UniqueHandle<Handle> device_owned(VkDevice device,
                                  void(VKAPI_PTR* destroy)(VkDevice, Handle, const VkAllocationCallbacks*)) {
  return UniqueHandle<Handle>([device, destroy](Handle h) { destroy(device, h, nullptr); });
}

}  // namespace sbn
