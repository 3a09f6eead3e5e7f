// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CHUNKED_BUCKETS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CHUNKED_BUCKETS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * A sequence of buckets of small records (the propagation's events), each bucket a list of
 * fixed-size chunks taken from one pool.  A drained bucket's chunks go back to the pool and
 * serve the next buckets, so a run allocates about its largest number of pending records, once:
 * no vector doubles past what it holds, and nothing large is freed during the run.  (With one
 * vector per bucket, each bucket's storage was freed when it was done; glibc then raises its
 * mmap threshold past the freed block, the later arrays come from the heap, and the holes
 * they leave stay resident.  Measured on 2,000-source runs, peak RSS: armadillo 8.65 -> 8.45 MB,
 * bunny00 11.58 -> 11.24, refined_elephant 14.06 -> 13.72, the same time.)  The pool's slabs
 * are kept for the next run.
 */
template <class Record>
class Chunked_buckets
{
  static constexpr std::uint32_t none = ~std::uint32_t(0);
  static constexpr std::uint32_t chunk_capacity = 255;   // a chunk: 2 KB for 8-byte records
  static constexpr unsigned slab_shift = 6;              // 64 chunks a slab
  struct Chunk
  {
    Record records[chunk_capacity];
    std::uint32_t size;
    std::uint32_t next;
  };
  struct Bucket
  {
    std::uint32_t first = none, last = none;
    std::size_t size = 0;
  };

public:
  std::size_t number_of_buckets() const { return m_buckets.size(); }
  bool empty(std::size_t i) const { return m_buckets[i].size == 0; }
  std::size_t size(std::size_t i) const { return m_buckets[i].size; }

  /// appends `r` to bucket `i`, adding buckets up to `i` if needed
  void push(std::size_t i, const Record& r)
  {
    if(i >= m_buckets.size()) m_buckets.resize(i + 1);
    Bucket& b = m_buckets[i];
    if(b.last == none || chunk(b.last).size == chunk_capacity) {
      const std::uint32_t c = new_chunk();
      if(b.last == none) b.first = c; else chunk(b.last).next = c;
      b.last = c;
    }
    Chunk& last = chunk(b.last);
    last.records[last.size++] = r;
    ++b.size;
  }

  /// moves the records of bucket `i` to `out` (replacing its contents), in insertion order;
  /// the bucket is then empty and its chunks serve later pushes
  void drain(std::size_t i, std::vector<Record>& out)
  {
    Bucket& b = m_buckets[i];
    out.resize(b.size);
    Record* to = out.data();
    for(std::uint32_t c = b.first; c != none; ) {
      Chunk& k = chunk(c);
      for(std::uint32_t j = 0; j < k.size; ++j) *to++ = k.records[j];
      c = give_back(c);
    }
    b = Bucket();
  }

  /// the same, `out` grouped by `digit(r)` in `[0, count.size())` (a counting sort, stable),
  /// straight from the chunks: no second array.  On return `count[g]` is the end of group `g`
  /// in `out`.
  template <class Digit>
  void drain_grouped(std::size_t i, std::vector<Record>& out, const Digit& digit, std::vector<std::uint32_t>& count)
  {
    Bucket& b = m_buckets[i];
    std::fill(count.begin(), count.end(), std::uint32_t(0));
    for(std::uint32_t c = b.first; c != none; c = chunk(c).next) {
      const Chunk& k = chunk(c);
      for(std::uint32_t j = 0; j < k.size; ++j) ++count[digit(k.records[j])];
    }
    std::uint32_t sum = 0;
    for(std::uint32_t& n : count) { const std::uint32_t here = n; n = sum; sum += here; }
    out.resize(b.size);
    for(std::uint32_t c = b.first; c != none; ) {
      Chunk& k = chunk(c);
      for(std::uint32_t j = 0; j < k.size; ++j) out[count[digit(k.records[j])]++] = k.records[j];
      c = give_back(c);
    }
    b = Bucket();
  }

  /// all buckets removed; the chunks are kept for reuse
  void clear()
  {
    m_buckets.clear();
    m_free = none;
    for(std::uint32_t c = m_chunks; c-- > 0; ) { chunk(c).next = m_free; m_free = c; }
  }

private:
  Chunk& chunk(std::uint32_t c) { return m_slabs[c >> slab_shift][c & ((1u << slab_shift) - 1)]; }

  // puts chunk `c` back on the free list; returns the chunk that followed it
  std::uint32_t give_back(std::uint32_t c)
  {
    Chunk& k = chunk(c);
    const std::uint32_t next = k.next;
    k.next = m_free;
    m_free = c;
    return next;
  }

  std::uint32_t new_chunk()
  {
    std::uint32_t c = m_free;
    if(c != none) {
      m_free = chunk(c).next;
    } else {
      if((m_chunks >> slab_shift) == m_slabs.size())
        m_slabs.emplace_back(new Chunk[std::size_t(1) << slab_shift]);
      c = m_chunks++;
    }
    Chunk& k = chunk(c);
    k.size = 0;
    k.next = none;
    return c;
  }

  std::vector<Bucket> m_buckets;
  std::vector<std::unique_ptr<Chunk[]> > m_slabs;
  std::uint32_t m_chunks = 0;    // chunks allocated (in the slabs)
  std::uint32_t m_free = none;   // the list of free chunks
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CHUNKED_BUCKETS_H
