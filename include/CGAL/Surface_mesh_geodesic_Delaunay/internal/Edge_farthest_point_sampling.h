// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_EDGE_FARTHEST_POINT_SAMPLING_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_EDGE_FARTHEST_POINT_SAMPLING_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * Farthest-point sampling with distances along mesh edges (Dijkstra): a well-spread start for
 * the evolution, where the exact distances are not needed (the evolution computes its own).
 * Starting from `samples`, adds the vertex farthest from all samples until there are `count`;
 * a component without samples is infinitely far, so every component gets one first.  Each
 * new sample relaxes only the vertices it comes closer to.  Ties go to the smaller index.
 * `ring_begin`/`ring` are CSR 1-rings, `length` the length of each ring entry's edge.
 */
inline void edge_farthest_point_sampling(const std::vector<std::size_t>& ring_begin, const std::vector<Index>& ring,
                                         const std::vector<double>& length, std::size_t count,
                                         std::vector<Index>& samples)
{
  const std::size_t nv = ring_begin.size() - 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nv, inf);
  std::vector<char> isolated(nv, 0);
  for(std::size_t v = 0; v < nv; ++v) isolated[v] = (ring_begin[v] == ring_begin[v + 1]);
  typedef std::pair<double, Index> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > front;
  auto relax_from = [&](Index s) {
    dist[s] = 0;
    front.push(Entry(0., s));
    while(!front.empty()) {
      const Entry e = front.top();
      front.pop();
      if(e.first > dist[e.second]) continue;
      for(std::size_t k = ring_begin[e.second]; k < ring_begin[e.second + 1]; ++k) {
        const double d = e.first + length[k];
        if(d < dist[ring[k]]) { dist[ring[k]] = d; front.push(Entry(d, ring[k])); }
      }
    }
  };
  for(Index s : samples) relax_from(s);
  // the farthest vertex: a max-heap of (distance, -index) with stale entries skipped
  typedef std::pair<double, long long> Far;
  std::priority_queue<Far> farthest;
  for(std::size_t v = 0; v < nv; ++v) if(!isolated[v]) farthest.push(Far(dist[v], -(long long)v));
  while(samples.size() < count && !farthest.empty()) {
    const Far f = farthest.top();
    farthest.pop();
    const Index v = Index(-f.second);
    if(f.first != dist[v]) { if(dist[v] > 0) farthest.push(Far(dist[v], f.second)); continue; }
    if(!(dist[v] > 0)) break;   // every vertex is a sample
    samples.push_back(v);
    relax_from(v);
  }
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_EDGE_FARTHEST_POINT_SAMPLING_H
