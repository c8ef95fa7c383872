// Block management of the syntax tree arena (see arena.h).
#include "syntax/node_arena.h"

#include <algorithm>
#include <cstring>
#include <mutex>

namespace teamd::syntax {

namespace {

constexpr std::size_t arena_block_bytes = std::size_t{32} << 10;
constexpr std::size_t arena_pool_limit = 8;

// Blocks of finished arenas, handed to the next ones: a parse then makes no large
// allocation, which in glibc first consolidates the free lists (after a program was
// freed that cost more than the whole parse of a small file).
struct ArenaBlockPool {
  std::mutex mutex;
  std::vector<std::unique_ptr<std::byte[]>> blocks;
};
ArenaBlockPool& arena_block_pool() {
  static ArenaBlockPool pool;
  return pool;
}

std::unique_ptr<std::byte[]> new_arena_block(std::size_t size) {
  if (size == arena_block_bytes) {
    ArenaBlockPool& pool = arena_block_pool();
    const std::lock_guard lock(pool.mutex);
    if (!pool.blocks.empty()) {
      auto block = std::move(pool.blocks.back());
      pool.blocks.pop_back();
      return block;
    }
  }
  return std::make_unique_for_overwrite<std::byte[]>(size);
}

}  // namespace

Arena::~Arena() {
  if (blocks_.empty()) return;
  ArenaBlockPool& pool = arena_block_pool();
  const std::lock_guard lock(pool.mutex);
  for (Block& block : blocks_)
    if (block.size == arena_block_bytes && pool.blocks.size() < arena_pool_limit)
      pool.blocks.push_back(std::move(block.bytes));
}

std::string_view Arena::keep(std::string_view text) {
  if (text.empty()) return {};
  auto* chars = static_cast<char*>(allocate(text.size(), 1));
  std::memcpy(chars, text.data(), text.size());
  return {chars, text.size()};
}

void Arena::reset() {
  block_index_ = 0;
  used_ = 0;
  current_ = blocks_.empty() ? nullptr : blocks_.front().bytes.get();
  capacity_ = blocks_.empty() ? 0 : blocks_.front().size;
}

// Moves to the next block that can hold `at_least` bytes, reusing the blocks of earlier
// trees before allocating a new one.
void Arena::grow(std::size_t at_least) {
  std::size_t next = current_ ? block_index_ + 1 : 0;
  while (next < blocks_.size() && blocks_[next].size < at_least) ++next;
  if (next >= blocks_.size()) {
    const std::size_t size = std::max(arena_block_bytes, at_least);
    blocks_.push_back(Block{new_arena_block(size), size});
    next = blocks_.size() - 1;
  }
  block_index_ = next;
  current_ = blocks_[next].bytes.get();
  capacity_ = blocks_[next].size;
  used_ = 0;
}

}  // namespace teamd::syntax
