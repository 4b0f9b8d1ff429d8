#pragma once
// An allocator for std::vector that leaves the elements that resize() adds uninitialized, for buffers
// whose every new element is written before it is read: an image's pixels (so that a large canvas's pages
// are first touched by the threads that write them, not by a clearing pass) and a flattened outline's
// points (so that a curve's vertices are one size check and then plain stores, not a push_back each).
#include <memory>
#include <type_traits>
#include <utility>

namespace glyphscan {

template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  // Trivially copyable and destructible types (bytes, Vec2) are implicit-lifetime: the storage from
  // allocate() already holds such objects, of unspecified value, so nothing runs, not even their default
  // member initializers. Other types are default-initialized.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    if constexpr (!(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>)) ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace glyphscan
