// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_POLYGON_SOUP_CHECK_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_POLYGON_SOUP_CHECK_H

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * Whether a polygon soup is an oriented 2-manifold polygon mesh, i.e. whether
 * `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` may build it: the answer of
 * `CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()` (CGAL 5.5), which it
 * replaces because it is slow: 250-380 ms on bunny00's 70K triangles (a tree of edges and a
 * set per vertex), where this takes linear time (edges by first vertex, a union-find).  True
 * when every polygon has 3 or more vertices and none twice, no directed edge belongs to two
 * polygons (so an edge has at most two polygons, of opposite orientations), and the polygons
 * around each vertex form one fan: connected through the edges at the vertex that two polygons
 * share.  Isolated points are allowed.  The indices must be below `number_of_points`.
 */
template <class PolygonRange>
bool is_oriented_manifold_soup(const PolygonRange& polygons, std::size_t number_of_points)
{
  // corners numbered polygon by polygon: corner k of polygon j is first_corner[j] + k
  std::vector<std::size_t> first_corner;
  first_corner.reserve(polygons.size() + 1);
  first_corner.push_back(0);
  for(const auto& polygon : polygons) {
    const std::size_t n = polygon.size();
    if(n < 3) return false;
    first_corner.push_back(first_corner.back() + n);
  }
  const std::size_t corners = first_corner.back();
  // per corner, its vertex and the corner after it in its polygon (the edge from the first
  // corner's vertex to the second's)
  std::vector<std::size_t> vertex_of_corner(corners), next_corner(corners);
  std::size_t j = 0;
  for(const auto& polygon : polygons) {
    std::size_t c = first_corner[j];
    for(auto it = polygon.begin(); it != polygon.end(); ++it, ++c) {
      if(std::size_t(*it) >= number_of_points) return false;
      vertex_of_corner[c] = std::size_t(*it);
      next_corner[c] = c + 1 < first_corner[j + 1] ? c + 1 : first_corner[j];
    }
    // a vertex twice in one polygon (small polygons: a quadratic scan)
    for(std::size_t a = first_corner[j]; a < first_corner[j + 1]; ++a)
      for(std::size_t b = a + 1; b < first_corner[j + 1]; ++b)
        if(vertex_of_corner[a] == vertex_of_corner[b]) return false;
    ++j;
  }
  // the directed edges by their first vertex (compressed rows: each corner is the edge from its
  // vertex to the next corner's); a directed edge met twice is a fold or an edge of three or
  // more polygons
  std::vector<std::size_t> out_begin(number_of_points + 1, 0), out_corner(corners);
  for(std::size_t c = 0; c < corners; ++c) ++out_begin[vertex_of_corner[c] + 1];
  std::partial_sum(out_begin.begin(), out_begin.end(), out_begin.begin());
  {
    std::vector<std::size_t> fill(out_begin.begin(), out_begin.end() - 1);
    for(std::size_t c = 0; c < corners; ++c) out_corner[fill[vertex_of_corner[c]]++] = c;
  }
  // each row sorted by the edges' second vertex (O(n log valence), also for a vertex of
  // very high valence), then a repeated edge is two neighbours in its row
  auto head = [&](std::size_t c) { return vertex_of_corner[next_corner[c]]; };
  for(std::size_t v = 0; v < number_of_points; ++v) {
    const auto first = out_corner.begin() + std::ptrdiff_t(out_begin[v]), last = out_corner.begin() + std::ptrdiff_t(out_begin[v + 1]);
    std::sort(first, last, [&](std::size_t a, std::size_t b) { return head(a) < head(b); });
    for(auto it = first; it != last && std::next(it) != last; ++it)
      if(head(*it) == head(*std::next(it))) return false;
  }
  // corners of one vertex joined across the edges their polygons share
  std::vector<std::size_t> parent(corners);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&parent](std::size_t c) {
    while(parent[c] != c) { parent[c] = parent[parent[c]]; c = parent[c]; }
    return c;
  };
  auto join = [&](std::size_t a, std::size_t b) { a = root(a); b = root(b); if(a != b) parent[a] = b; };
  for(std::size_t c = 0; c < corners; ++c) {
    // polygon P runs from -> to through corners c (at `from`) and next(c) (at `to`); the edge
    // is shared when a corner d at `to` starts the edge back to `from`
    const std::size_t from = vertex_of_corner[c], to = vertex_of_corner[next_corner[c]];
    if(from > to) continue;   // each shared edge once
    const auto first = out_corner.begin() + std::ptrdiff_t(out_begin[to]), last = out_corner.begin() + std::ptrdiff_t(out_begin[to + 1]);
    const auto twin = std::lower_bound(first, last, from, [&](std::size_t d, std::size_t v) { return head(d) < v; });
    if(twin == last || head(*twin) != from) continue;   // a border edge
    const std::size_t d = *twin;
    join(c, next_corner[d]);   // the corners at `from`
    join(next_corner[c], d);   // the corners at `to`
  }
  std::vector<std::size_t> fan_of_vertex(number_of_points, corners);   // `corners`: no corner yet
  for(std::size_t c = 0; c < corners; ++c) {
    const std::size_t v = vertex_of_corner[c], r = root(c);
    if(fan_of_vertex[v] == corners) fan_of_vertex[v] = r;
    else if(fan_of_vertex[v] != r) return false;   // a second fan around v
  }
  return true;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_POLYGON_SOUP_CHECK_H
