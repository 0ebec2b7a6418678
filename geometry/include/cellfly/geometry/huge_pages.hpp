#pragma once

#include <cstddef>
#include <vector>

namespace cellfly::geometry {

/// Asks the kernel to back [p, p + bytes) with transparent huge pages where the system allows
/// it (Linux, "madvise" mode); elsewhere, or for small ranges, nothing. Building a large network
/// touches hundreds of megabytes of fresh memory, and with 4 KiB pages a large part of that time
/// goes to page faults.
void advise_huge_pages(const void* p, std::size_t bytes);

/// Restarts the running program once, with the same arguments, with glibc's malloc asked to
/// back all its memory with transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which
/// glibc reads only at start-up), so that building a large network takes fewer page faults.
/// Does nothing when GLIBC_TUNABLES is already set (by the user, or by the restart), off
/// Linux/glibc, or when the restart fails (the program then goes on as it is). Call it first in
/// main, before any other thread or output.
void restart_with_huge_page_malloc(char** argv);

/// v.reserve(n), with the new buffer advised as above (before it is first touched).
template <class T>
void reserve_in_huge_pages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace cellfly::geometry
