#pragma once
// Address space for the neighbour list's entries, reserved once and
// filled from its start at every build.
#include <cstddef>
#include <cstdint>

namespace foisph::sph {

/// A reserved range of virtual memory for 32-bit entries. Only the pages a
/// build writes become resident, so the resident size is that of the
/// largest list any build made. The blocks of a list used to be vectors
/// reallocated build after build: each kept the largest size it ever had,
/// and the freed buffers of other sizes fragmented the heap, so the
/// resident memory of a long run kept growing (C1 at 2 mm: +67 MB between
/// flight and 0.4 ms).
class EntryArena {
 public:
  EntryArena() = default;
  EntryArena(const EntryArena&) = delete;
  EntryArena& operator=(const EntryArena&) = delete;
  EntryArena(EntryArena&& other) noexcept;
  EntryArena& operator=(EntryArena&& other) noexcept;
  ~EntryArena();

  std::uint32_t* data() const { return data_; }
  std::size_t capacity() const { return capacity_; }

  /// Makes room for at least `entries`; a larger reservation replaces the
  /// current one (its contents are dropped). Throws std::bad_alloc when the
  /// address space cannot be reserved.
  void reserve(std::size_t entries);

 private:
  void release() noexcept;
  std::uint32_t* data_ = nullptr;
  std::size_t capacity_ = 0;
};

}  // namespace foisph::sph
