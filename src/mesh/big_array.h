#pragma once
// Large arrays filled once (a million-face read): asking for 2 MB pages before the first
// write costs one page fault per 2 MB instead of one per 4 KB. The faults were a quarter
// of the time of reading and building such a mesh. Only advice: the kernel may ignore it.

#include <cstddef>
#include <vector>

namespace dgp::detail {

// madvise(MADV_HUGEPAGE) on the whole pages inside [data, data + bytes), for 4 MB or more.
void advise_huge_pages(const void* data, std::size_t bytes);

// reserve(n), with the advice for the new storage; no-op when the capacity is enough.
template <class T>
void reserve_huge(std::vector<T>& array, std::size_t n) {
  if (n <= array.capacity()) return;
  array.reserve(n);
  advise_huge_pages(array.data(), n * sizeof(T));
}

// Gives back the whole pages inside [data, data + bytes) (madvise(MADV_DONTNEED)): for an
// array whose front has been read for the last time while later arrays are being filled.
// The pages read as zeros afterwards; the block stays allocated until freed.
void release_pages(const void* data, std::size_t bytes);

// Releases array[0, end) page by page as a loop consumes it: call with the loop's position;
// it releases once a further 1 MB has been passed.
template <class T>
class ConsumedFront {
 public:
  explicit ConsumedFront(const std::vector<T>& array) : array_(array) {}
  void passed(std::size_t end) {
    if ((end - released_) * sizeof(T) < (std::size_t(1) << 20)) return;
    release_pages(array_.data(), end * sizeof(T));  // from the front: no page left between
    released_ = end;
  }

 private:
  const std::vector<T>& array_;
  std::size_t released_ = 0;
};

// Frees the storage now (v = {} would only clear it, keeping the capacity).
template <class T>
void free_array(std::vector<T>& array) {
  std::vector<T>().swap(array);
}

}  // namespace dgp::detail
