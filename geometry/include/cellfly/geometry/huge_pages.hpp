#pragma once

#include <cstddef>
#include <vector>

namespace cellfly::geometry {

/// Asks the kernel to back [p, p + bytes) with transparent huge pages where the system allows
/// it (Linux, "madvise" mode); elsewhere, or for small ranges, nothing. Building a large network
/// touches hundreds of megabytes of fresh memory, and 4 KiB page faults were a fifth of its time.
void advise_huge_pages(const void* p, std::size_t bytes);

/// v.reserve(n), with the new buffer advised as above (before it is first touched).
template <class T>
void reserve_in_huge_pages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace cellfly::geometry
