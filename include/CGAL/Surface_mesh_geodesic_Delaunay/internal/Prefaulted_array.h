// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PREFAULTED_ARRAY_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PREFAULTED_ARRAY_H

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

#if defined(__linux__)
// madvise(`advice`) over the whole pages inside [p, p + bytes), if there are 64 KB or more;
// the result is ignored (these are hints)
inline void advise_whole_pages(void* p, std::size_t bytes, int advice)
{
  if(p == nullptr || bytes < (std::size_t(1) << 16)) return;
  static const std::uintptr_t page = [] { const long s = ::sysconf(_SC_PAGESIZE); return s > 0 ? std::uintptr_t(s) : std::uintptr_t(4096); }();
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if(end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, advice);
}
#endif

/*
 * Fresh memory that is about to be written in full (the per-halfedge and per-vertex arrays
 * of a run, a block of windows): its pages are mapped in one system call instead of one page
 * fault per 4 KB page.  A page fault costs microseconds on virtual machines (measured on the
 * project's 2-core VM: 14 MB touched page by page, 33 ms; mapped by MADV_POPULATE_WRITE, then
 * written, 2.5 ms + the writes), and a 2,000-source run on bunny00 writes about 3,400 fresh
 * pages.  Only pages that are written anyway are mapped, so the resident size does not grow.
 * A hint: a no-op off Linux, on kernels before 5.14 (EINVAL) and for small ranges.
 */
inline void prefault_for_writing(void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  advise_whole_pages(p, bytes, MADV_POPULATE_WRITE);
#else
  (void)p; (void)bytes;
#endif
}

/// The pages inside `[p, p + bytes)` are given back to the system (their contents are lost; the
/// memory stays allocated and reads as zeros when touched again).  A no-op off Linux and for
/// small ranges.
inline void release_pages(void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_DONTNEED)
  advise_whole_pages(p, bytes, MADV_DONTNEED);
#else
  (void)p; (void)bytes;
#endif
}

/// gives back the pages of `v`'s whole storage (its capacity); `v` keeps its block and size
template <class T, class A>
void release_pages_of(std::vector<T, A>& v)
{
  release_pages(v.data(), v.capacity() * sizeof(T));
}

/// `v.assign(n, value)`, the storage prefaulted first when it has to be allocated
template <class T, class A>
void assign_prefaulted(std::vector<T, A>& v, std::size_t n, const T& value)
{
  if(v.capacity() < n) {
    std::vector<T, A>().swap(v);
    v.reserve(n);
    prefault_for_writing(v.data(), n * sizeof(T));
  }
  v.assign(n, value);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_PREFAULTED_ARRAY_H
