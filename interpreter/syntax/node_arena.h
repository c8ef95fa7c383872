// The memory of one syntax tree: nodes and unescaped strings bump-allocated in blocks,
// released together. The parser's nodes are plain data that never need destroying.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <string_view>
#include <type_traits>
#include <vector>

namespace teamd::syntax {

class Arena {
 public:
  Arena() = default;
  ~Arena();
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  // A copy of `value` that lives as long as the arena (or until reset).
  template <class T>
  T* make(const T& value) {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
    return ::new (allocate(sizeof(T), alignof(T))) T(value);
  }
  std::string_view keep(std::string_view text);

  // Forgets everything allocated; the blocks are reused for the next tree.
  void reset();

 private:
  void* allocate(std::size_t size, std::size_t align) {
    std::size_t at = (used_ + align - 1) & ~(align - 1);
    if (at + size > capacity_) {
      grow(size + align);
      at = (used_ + align - 1) & ~(align - 1);
    }
    used_ = at + size;
    return current_ + at;
  }
  void grow(std::size_t at_least);

  struct Block {
    std::unique_ptr<std::byte[]> bytes;
    std::size_t size;
  };
  std::vector<Block> blocks_;
  std::size_t block_index_ = 0;  // blocks_[block_index_] is current_ (when there is one)
  std::byte* current_ = nullptr;
  std::size_t used_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace teamd::syntax
