#include "sph/entry_arena.h"

#include <sys/mman.h>

#include <new>
#include <utility>

namespace foisph::sph {

EntryArena::EntryArena(EntryArena&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), capacity_(std::exchange(other.capacity_, 0)) {}

EntryArena& EntryArena::operator=(EntryArena&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
  }
  return *this;
}

EntryArena::~EntryArena() { release(); }

void EntryArena::release() noexcept {
  if (data_ != nullptr) munmap(data_, capacity_ * sizeof(std::uint32_t));
  data_ = nullptr;
  capacity_ = 0;
}

void EntryArena::reserve(std::size_t entries) {
  if (entries <= capacity_) return;
  release();
  // MAP_NORESERVE: address space only; a page takes memory when written.
  void* p = mmap(nullptr, entries * sizeof(std::uint32_t), PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<std::uint32_t*>(p);
  capacity_ = entries;
}

}  // namespace foisph::sph
