// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_LABEL_PAIR_COUNTS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_LABEL_PAIR_COUNTS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// The pairs of labels {a, c} (a != c, neither `no_label`) found at the two ends of a mesh edge,
// for a labelling of the vertices that changes a little at a time: each pair counts its edges,
// and a new labelling only recounts the edges at the vertices whose label changed.  The
// evolution's labellings move a few percent of the vertices to another cell, while reading every
// edge costs a pass over the rings with random reads of the labels (armadillo +1 Loop, 104K
// vertices: 3.5 ms an iteration on two threads).  The answer is that of a full pass; a first
// labelling, another mesh size, or one that changes over a quarter of the vertices is counted
// from scratch.
class Label_pair_counts
{
public:
  // `begin`, `ring`: the vertex rings in CSR form; each edge must be in the rings of both its
  // ends.  `pairs` receives the pairs (a < c), sorted.
  template <class BeginRange, class RingRange>
  void update(const std::vector<std::size_t>& label, std::size_t no_label, const BeginRange& begin,
              const RingRange& ring, std::vector<std::pair<std::size_t, std::size_t> >& pairs)
  {
    const std::size_t nv = label.size();
    bool full = m_label.size() != nv || no_label != m_no_label;
    m_changed.clear();
    if(!full) {
      for(std::size_t v = 0; v < nv; ++v)
        if(label[v] != m_label[v]) m_changed.push_back(v);
      full = 4 * m_changed.size() > nv;
    }
    m_no_label = no_label;
    if(full) {
      clear_table(1024);
      for(std::size_t v = 0; v < nv; ++v)
        for(std::size_t k = begin[v]; k < begin[v + 1]; ++k)
          if(v < std::size_t(ring[k])) add(label[v], label[ring[k]], +1);
      m_label = label;
    } else {
      m_is_changed.resize(nv, 0);
      for(std::size_t v : m_changed) m_is_changed[v] = 1;
      for(std::size_t v : m_changed)
        for(std::size_t k = begin[v]; k < begin[v + 1]; ++k) {
          const std::size_t w = ring[k];
          if(m_is_changed[w] && w < v) continue;   // (counted from w)
          add(m_label[v], m_label[w], -1);
          add(label[v], label[w], +1);
        }
      for(std::size_t v : m_changed) { m_label[v] = label[v]; m_is_changed[v] = 0; }
    }
    std::vector<std::uint64_t> keys;
    for(std::size_t s = 0; s < m_key.size(); ++s)
      if(m_key[s] != empty_key && m_count[s] > 0) keys.push_back(m_key[s]);
    std::sort(keys.begin(), keys.end());
    pairs.clear();
    pairs.reserve(keys.size());
    for(std::uint64_t key : keys) pairs.emplace_back(std::size_t(key >> 32), std::size_t(key & 0xffffffffu));
  }

private:
  static constexpr std::uint64_t empty_key = ~std::uint64_t(0);

  void clear_table(std::size_t capacity)
  {
    m_key.assign(capacity, empty_key);
    m_count.assign(capacity, 0);
    m_used = 0;
  }

  std::size_t slot_of(std::uint64_t key) const
  {
    std::size_t s = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & (m_key.size() - 1);
    while(m_key[s] != empty_key && m_key[s] != key) s = (s + 1) & (m_key.size() - 1);
    return s;
  }

  void add(std::size_t a, std::size_t c, int delta)
  {
    if(a == c || a == m_no_label || c == m_no_label) return;
    if(a > c) std::swap(a, c);
    if(c >= std::size_t(0xffffffffu)) throw std::length_error("geodesic Delaunay pairs: 2^32 - 1 samples or more");
    const std::uint64_t key = (std::uint64_t(a) << 32) | std::uint64_t(c);
    std::size_t s = slot_of(key);
    if(m_key[s] == empty_key) {
      CGAL_assertion(delta > 0);   // a pair leaves only as often as it came
      if(2 * (m_used + 1) > m_key.size()) { grow(); s = slot_of(key); }
      m_key[s] = key;
      ++m_used;
    }
    m_count[s] = std::uint32_t(std::int64_t(m_count[s]) + delta);
  }

  // twice the capacity; pairs whose count fell to 0 are dropped
  void grow()
  {
    std::vector<std::uint64_t> keys;
    std::vector<std::uint32_t> counts;
    keys.swap(m_key);
    counts.swap(m_count);
    std::size_t live = 0;
    for(std::size_t s = 0; s < keys.size(); ++s) live += std::size_t(keys[s] != empty_key && counts[s] > 0);
    std::size_t capacity = 1024;
    while(capacity < 4 * (live + 1)) capacity *= 2;
    clear_table(capacity);
    for(std::size_t s = 0; s < keys.size(); ++s)
      if(keys[s] != empty_key && counts[s] > 0) {
        const std::size_t t = slot_of(keys[s]);
        m_key[t] = keys[s];
        m_count[t] = counts[s];
        ++m_used;
      }
  }

  std::vector<std::size_t> m_label;         // the labelling last counted
  std::size_t m_no_label = 0;
  std::vector<std::uint64_t> m_key;         // open addressing, linear probing: (a << 32) | c
  std::vector<std::uint32_t> m_count;       // edges with the labels {a, c}
  std::size_t m_used = 0;                   // occupied slots (some may count 0)
  std::vector<std::size_t> m_changed;       // the vertices whose label changed
  std::vector<char> m_is_changed;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_LABEL_PAIR_COUNTS_H
