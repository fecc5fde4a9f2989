#pragma once
// Large arrays filled once (a million-face read): asking for 2 MB pages before the first
// write costs one page fault per 2 MB instead of one per 4 KB. The faults were a quarter
// of the time of reading and building such a mesh. Only advice: the kernel may ignore it.
// A 2 MB page needs 2 MB of the mapping at a 2 MB boundary, so reserve_huge sizes malloc's
// mapping to whole 2 MB pages (the kernel aligns those) and advises it from its first page.

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace dgp::detail {

// An allocator whose resize() leaves new elements of a trivial type unset: for the
// builder's per-corner arrays, which are written in full before they are read (filling
// them first cost a pass over tens of MB, and faulted their pages in early).
template <class T>
struct UnsetAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UnsetAllocator<U>;
  };
  UnsetAllocator() = default;
  template <class U>
  UnsetAllocator(const UnsetAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <class T>
using UnsetArray = std::vector<T, UnsetAllocator<T>>;

// madvise(MADV_HUGEPAGE) on the pages holding [data, data + bytes), for 1 MB or more, but
// for a last partial 2 MB the array uses less than three quarters of (a huge page there
// would be resident in full). The first 2 MB is collapsed into a huge page at once when
// the mapping starts there (malloc's header write has already faulted it in small pages).
void advise_huge_pages(const void* data, std::size_t bytes);

// The capacity in bytes to ask malloc for, at least `bytes`: from 1 MB up, what makes its
// mapping a whole number of 2 MB pages (inside a MappedLargeBlocks scope, malloc maps it).
std::size_t huge_capacity_bytes(std::size_t bytes);

// While one is alive, malloc maps every block of 1 MB or more on its own. Otherwise it
// serves blocks below its mmap threshold from the heap, at no 2 MB alignment, and raises
// the threshold (up to 32 MB) whenever a mapped block is freed, so a builder that frees a
// soup array would get its later arrays from the heap, faulted in 4 KB pages. The last
// scope to close leaves the threshold where glibc's own would be after freeing the largest
// block asked for (a fixed 1 MB would map, and fault in, every later large temporary).
class MappedLargeBlocks {
 public:
  MappedLargeBlocks();
  ~MappedLargeBlocks();
  MappedLargeBlocks(const MappedLargeBlocks&) = delete;
  MappedLargeBlocks& operator=(const MappedLargeBlocks&) = delete;
};

// The bytes to mmap for a buffer of at least `bytes`: from 1 MB up, whole 2 MB pages.
std::size_t huge_mapping_bytes(std::size_t bytes);

// reserve(n) (a little more, see huge_capacity_bytes), with the advice for the new
// storage; no-op when the capacity is enough.
template <class T, class A>
void reserve_huge(std::vector<T, A>& array, std::size_t n) {
  if (n <= array.capacity()) return;
  if (n > array.max_size()) array.reserve(n);  // throws std::length_error
  const std::size_t capacity = huge_capacity_bytes(n * sizeof(T)) / sizeof(T);
  array.reserve(capacity);
  advise_huge_pages(array.data(), n * sizeof(T));
}

// assign(n, value) into storage reserved by reserve_huge.
template <class T, class A>
void assign_huge(std::vector<T, A>& array, std::size_t n, const T& value) {
  array.clear();
  reserve_huge(array, n);
  array.assign(n, value);
}

// Gives back the whole pages inside [data, data + bytes) (madvise(MADV_DONTNEED)): for an
// array whose front has been read for the last time while later arrays are being filled.
// The pages read as zeros afterwards; the block stays allocated until freed.
void release_pages(const void* data, std::size_t bytes);

// Releases array[0, end) page by page as a loop consumes it: call with the loop's position;
// it releases once a further 1 MB has been passed.
template <class T, class A = std::allocator<T>>
class ConsumedFront {
 public:
  explicit ConsumedFront(const std::vector<T, A>& array) : array_(array) {}
  void passed(std::size_t end) {
    if ((end - released_) * sizeof(T) < (std::size_t(1) << 20)) return;
    release_pages(array_.data(), end * sizeof(T));  // from the front: no page left between
    released_ = end;
  }

 private:
  const std::vector<T, A>& array_;
  std::size_t released_ = 0;
};

// Frees the storage now (v = {} would only clear it, keeping the capacity).
template <class T, class A>
void free_array(std::vector<T, A>& array) {
  std::vector<T, A>().swap(array);
}

}  // namespace dgp::detail
