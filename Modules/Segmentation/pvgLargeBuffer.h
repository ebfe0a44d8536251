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

#include <vtkSMPTools.h>

#include <algorithm>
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

/**
 * Faults [data, data + bytes) in before its first write, the threads of vtkSMPTools each
 * taking a share of the 2 MiB blocks (madvise(MADV_POPULATE_WRITE), Linux 5.14 and later).
 * The kernel zeroes every fresh page when it is first touched; done by std::vector's serial
 * fill, that zeroing ran on one thread (a tenth of the catch's samples at 256^3 under perf).
 * Where the call is not supported it does nothing, and the pages fault in when written.
 */
inline void PopulateInParallel(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end <= begin || end - begin < 4 * huge)
  {
    return; // small: not worth the threads
  }
  const vtkIdType blocks = static_cast<vtkIdType>((end - begin) / huge);
  vtkSMPTools::For(0, blocks, [&](vtkIdType b0, vtkIdType b1) {
    ::madvise(reinterpret_cast<void*>(begin + std::uintptr_t(b0) * huge),
              std::size_t(b1 - b0) * huge, MADV_POPULATE_WRITE);
  });
#else
  (void)data;
  (void)bytes;
#endif
}

/// `v` resized to `n` copies of `value` (its old contents dropped), its storage advised to
/// huge pages and faulted in by all threads before it is first written.
template<typename T>
void AssignLarge(std::vector<T>& v, std::size_t n, const T& value = T())
{
  std::vector<T>().swap(v);
  v.reserve(n);
  AdviseHugePages(v.data(), n * sizeof(T));
  PopulateInParallel(v.data(), n * sizeof(T));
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
