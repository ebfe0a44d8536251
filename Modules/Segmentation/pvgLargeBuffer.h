// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgLargeBuffer.h
 * @brief Volume-sized working vectors backed by transparent huge pages where the kernel offers
 *        them.
 *
 * A catch at 256^3 allocates several hundred megabytes of fresh working memory (grey values,
 * seeds, pairs, union-find nodes, distance maps). Touching it page by page cost about a second
 * of system time per catch on the 2-core machines (a page fault per 4 KiB; measured by the
 * CatchHead benchmark's `catch_system_ms`). Asking for transparent huge pages
 * (madvise(MADV_HUGEPAGE), Linux; the default "madvise" policy of Debian 12) before the first
 * touch makes that one fault per 2 MiB. Elsewhere, or where the kernel declines, the vector is
 * an ordinary one: the advice changes speed only, never contents.
 */
#ifndef pvgLargeBuffer_h
#define pvgLargeBuffer_h

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pvg
{
/// Advises the kernel to back [data, data + bytes) with huge pages (the 2 MiB-aligned part).
inline void AdviseHugePages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

/// `v` resized to `n` copies of `value` (its old contents dropped), its storage advised to
/// huge pages before it is first written.
template<typename T>
void AssignLarge(std::vector<T>& v, std::size_t n, const T& value = T())
{
  std::vector<T>().swap(v);
  v.reserve(n);
  AdviseHugePages(v.data(), n * sizeof(T));
  v.resize(n, value);
}

/// A vector of `n` copies of `value`, backed as AssignLarge says.
template<typename T>
std::vector<T> LargeVector(std::size_t n, const T& value = T())
{
  std::vector<T> v;
  AssignLarge(v, n, value);
  return v;
}
}

#endif
