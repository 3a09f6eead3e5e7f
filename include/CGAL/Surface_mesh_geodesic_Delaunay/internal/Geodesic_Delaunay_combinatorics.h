// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_DELAUNAY_COMBINATORICS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_DELAUNAY_COMBINATORICS_H

#include <CGAL/disable_warnings.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

// The combinatorial part of the geodesic Voronoi diagram -> Delaunay triangulation, on plain
// index arrays (no mesh type, no geometry): the mesh is a list of triangles over vertex indices,
// the Voronoi diagram a label (sample index) per vertex.
//
// Model.  The cell of sample `a` is the union of the barycentric dual regions of the vertices
// labelled `a` (a regular neighbourhood of the subcomplex they induce).  So:
//  - cells `a` and `b` are neighbours iff a mesh edge joins an `a` vertex to a `b` vertex;
//  - cells meet three at a time at the centroid of a face with three labels (a Voronoi vertex);
//    edge-adjacent such faces with the same three labels are one junction, whose signed count
//    (+1 for a face oriented like the sorted triple) gives zero or one dual triangle;
//  - a cell is a topological disk iff the vertices labelled `a` are edge-connected and the
//    subcomplex they induce has Euler characteristic 1;
//  - the boundary between `a` and `b` is the union of the dual segments of the `a`-`b` mesh
//    edges, two of which are consecutive iff they lie in a face with labels {a, b} only.
// Around a point where four or more cells meet without three-label faces (which the rule above
// only leaves after cancelled junctions), the dual has a hole: a cycle of dual half-edges without
// a triangle whose labels all occur in the closed star of one mesh vertex; it is triangulated in
// its cyclic order (a fan).

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

constexpr std::size_t gd_none = std::numeric_limits<std::size_t>::max();

typedef std::array<std::size_t, 3> GD_triangle;

// union-find with path halving
class GD_union_find
{
public:
  explicit GD_union_find(std::size_t n = 0) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), 0); }
  std::size_t find(std::size_t x)
  {
    while(m_parent[x] != x) { m_parent[x] = m_parent[m_parent[x]]; x = m_parent[x]; }
    return x;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a != b) m_parent[std::max(a, b)] = std::min(a, b);
  }
private:
  std::vector<std::size_t> m_parent;
};

// Topology of a set of oriented triangles over vertices [0, nv): manifoldness, border loops,
// components, Euler characteristics and vertex links.  Used for the input mesh and the dual.
struct GD_soup_topology
{
  std::size_t number_of_vertices = 0;
  std::vector<std::array<std::size_t, 2> > edges;  // undirected, sorted (a < b)
  std::vector<std::size_t> edge_incidences;        // triangles per edge
  std::vector<bool> edge_manifold;                 // 1 incidence, or 2 of opposite directions
  std::vector<bool> vertex_used;                   // in some triangle
  // (the next three: empty when the vertex links were not analysed, see gd_analyse_triangles())
  std::vector<bool> vertex_manifold;               // its link is one path or one cycle
  std::vector<std::vector<std::size_t> > rings;    // the link in order (when manifold)
  std::vector<bool> ring_closed;                   // the link is a cycle
  std::vector<std::vector<std::size_t> > border_loops;  // vertex sequences (manifold border only)
  std::size_t non_manifold_border_vertices = 0;    // border halfedges that cannot be chained
  std::vector<std::size_t> component;              // per vertex (gd_none if unused)
  std::size_t number_of_components = 0;

  std::size_t edge_index(std::size_t a, std::size_t b) const
  {
    if(a > b) std::swap(a, b);
    const std::array<std::size_t, 2> key = {{a, b}};
    auto it = std::lower_bound(edges.begin(), edges.end(), key);
    return (it != edges.end() && *it == key) ? std::size_t(it - edges.begin()) : gd_none;
  }
};

// the vertex links of gd_analyse_triangles(): `vertex_manifold`, `rings`, `ring_closed`
inline void analyse_vertex_links(std::size_t nv, const std::vector<GD_triangle>& tris, GD_soup_topology& r)
{
  const std::size_t nh = 3 * tris.size();
  // vertex links: in (a, b, c), the link of a has the edge b -> c (flat, in triangle order)
  std::vector<std::size_t> link_begin(nv + 1, 0);
  for(const GD_triangle& t : tris)
    for(int k = 0; k < 3; ++k) ++link_begin[t[k] + 1];
  for(std::size_t v = 0; v < nv; ++v) link_begin[v + 1] += link_begin[v];
  std::vector<std::pair<std::size_t, std::size_t> > link(nh);
  {
    std::vector<std::size_t> cursor(link_begin.begin(), link_begin.end() - 1);
    for(const GD_triangle& t : tris)
      for(int k = 0; k < 3; ++k) link[cursor[t[k]]++] = std::make_pair(t[(k + 1) % 3], t[(k + 2) % 3]);
  }
  r.vertex_manifold.assign(nv, true);
  r.rings.assign(nv, std::vector<std::size_t>());
  r.ring_closed.assign(nv, false);
  std::vector<std::pair<std::size_t, std::size_t> > succ;   // the link edges by their tail
  std::vector<std::size_t> heads;                            // their heads, sorted
  for(std::size_t v = 0; v < nv; ++v) {
    const std::size_t n = link_begin[v + 1] - link_begin[v];
    if(n == 0) continue;
    const auto l_first = link.begin() + std::ptrdiff_t(link_begin[v]), l_last = l_first + std::ptrdiff_t(n);
    succ.assign(l_first, l_last);
    std::sort(succ.begin(), succ.end());
    heads.clear();
    for(const auto& e : succ) heads.push_back(e.second);
    std::sort(heads.begin(), heads.end());
    bool ok = std::adjacent_find(heads.begin(), heads.end()) == heads.end();   // in-degree <= 1
    for(std::size_t q = 1; q < n && ok; ++q)
      if(succ[q].first == succ[q - 1].first) ok = false;                        // out-degree <= 1
    // a path starts at the tail that is no head (the largest one if several: then not a disk)
    std::size_t start = l_first->first, starts = 0;
    for(std::size_t q = 0; q < n; ++q) {
      if(q > 0 && succ[q].first == succ[q - 1].first) continue;
      if(!std::binary_search(heads.begin(), heads.end(), succ[q].first)) { start = succ[q].first; ++starts; }
    }
    if(starts > 1) ok = false;
    std::vector<std::size_t> ring;
    if(ok) {
      std::size_t x = start;
      ring.push_back(x);
      for(std::size_t steps = 0; steps <= n; ++steps) {
        const auto it = std::lower_bound(succ.begin(), succ.end(), std::make_pair(x, std::size_t(0)));
        if(it == succ.end() || it->first != x) break;
        x = it->second;
        if(x == start) break;
        ring.push_back(x);
      }
      const bool closed = (starts == 0);
      // one chain must use every link edge: a cycle has |l| vertices, a path |l| + 1
      if(ring.size() != (closed ? n : n + 1)) ok = false;
      r.ring_closed[v] = closed && ok;
    }
    r.vertex_manifold[v] = ok;
    if(ok) r.rings[v] = std::move(ring);
    else {
      // the neighbours, unordered
      ring.clear();
      for(auto it = l_first; it != l_last; ++it) { ring.push_back(it->first); ring.push_back(it->second); }
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      r.rings[v] = std::move(ring);
    }
  }
}

// `face_edges` (optional) receives, per triangle, the index in `edges` of its edge from corner k
// to corner k + 1.  Flat arrays and small sorts instead of maps (bunny00, 75K triangles: 0.1 s
// before, with a std::map per vertex link).  Without `vertex_links`, the vertex links are not
// analysed: `vertex_manifold`, `rings` and `ring_closed` stay empty (the input mesh needs none
// of them: bunny00, 37K vertices, 24 ms less).
inline GD_soup_topology gd_analyse_triangles(std::size_t nv, const std::vector<GD_triangle>& tris,
                                             std::vector<std::array<std::size_t, 3> >* face_edges = nullptr,
                                             bool vertex_links = true)
{
  GD_soup_topology r;
  r.number_of_vertices = nv;
  const std::size_t nh = 3 * tris.size();
  // directed halfedges grouped by their smaller vertex (a counting sort), each group sorted by
  // (larger vertex, backward?, triangle, corner); 12 bytes each, in 32-bit indices
  if((std::max)(nv, tris.size()) > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw std::length_error("geodesic Delaunay combinatorics: more than 2^32 - 1 vertices or triangles");
  struct Half { std::uint32_t hi, t; std::uint8_t backward, k; };
  std::vector<std::size_t> group(nv + 1, 0);
  for(const GD_triangle& t : tris)
    for(int k = 0; k < 3; ++k) ++group[std::min(t[k], t[(k + 1) % 3]) + 1];
  for(std::size_t v = 0; v < nv; ++v) group[v + 1] += group[v];
  std::vector<Half> hs(nh);
  {
    std::vector<std::size_t> cursor(group.begin(), group.end() - 1);
    for(std::size_t t = 0; t < tris.size(); ++t)
      for(std::size_t k = 0; k < 3; ++k) {
        const std::size_t a = tris[t][k], b = tris[t][(k + 1) % 3];
        hs[cursor[std::min(a, b)]++] = Half{std::uint32_t(std::max(a, b)), std::uint32_t(t), std::uint8_t(a > b), std::uint8_t(k)};
      }
  }
  if(face_edges) face_edges->assign(tris.size(), {{gd_none, gd_none, gd_none}});
  std::vector<std::vector<std::size_t> > border_out(nv);  // border halfedges x -> y, by x
  r.edges.reserve(nh / 2 + 1);   // (a closed surface has nh / 2 edges)
  r.edge_incidences.reserve(nh / 2 + 1);
  r.edge_manifold.reserve(nh / 2 + 1);
  for(std::size_t lo = 0; lo < nv; ++lo) {
    const auto first = hs.begin() + std::ptrdiff_t(group[lo]), last = hs.begin() + std::ptrdiff_t(group[lo + 1]);
    std::sort(first, last, [](const Half& x, const Half& y) {
      return std::tie(x.hi, x.backward, x.t, x.k) < std::tie(y.hi, y.backward, y.t, y.k);
    });
    for(std::size_t i = group[lo]; i < group[lo + 1];) {
      std::size_t j = i;
      std::size_t forward = 0, backward = 0;
      while(j < group[lo + 1] && hs[j].hi == hs[i].hi) {
        (hs[j].backward ? backward : forward)++;
        if(face_edges) (*face_edges)[hs[j].t][hs[j].k] = r.edges.size();
        ++j;
      }
      r.edges.push_back({{lo, hs[i].hi}});
      r.edge_incidences.push_back(j - i);
      r.edge_manifold.push_back((j - i == 1) || (forward == 1 && backward == 1));
      if(j - i == 1) {
        // the triangle has a -> b; the border halfedge is b -> a
        const std::size_t a = hs[i].backward ? hs[i].hi : lo;
        const std::size_t b = hs[i].backward ? lo : hs[i].hi;
        border_out[b].push_back(a);
      }
      i = j;
    }
  }

  r.vertex_used.assign(nv, false);
  for(const GD_triangle& t : tris)
    for(int k = 0; k < 3; ++k) r.vertex_used[t[k]] = true;
  if(vertex_links) analyse_vertex_links(nv, tris, r);

  // border loops
  std::vector<std::size_t> used_out(nv, 0);
  for(std::size_t x = 0; x < nv; ++x) {
    if(border_out[x].size() > 1) ++r.non_manifold_border_vertices;
  }
  for(std::size_t x0 = 0; x0 < nv; ++x0) {
    while(used_out[x0] < border_out[x0].size()) {
      std::vector<std::size_t> loop;
      std::size_t x = x0;
      bool closed = false;
      for(std::size_t steps = 0; steps <= nh; ++steps) {
        if(used_out[x] >= border_out[x].size()) break;
        loop.push_back(x);
        const std::size_t y = border_out[x][used_out[x]++];
        if(y == x0) { closed = true; break; }
        x = y;
      }
      if(closed) r.border_loops.push_back(loop);
      else ++r.non_manifold_border_vertices;
    }
  }

  // components
  GD_union_find uf(nv);
  for(const GD_triangle& t : tris) { uf.unite(t[0], t[1]); uf.unite(t[0], t[2]); }
  r.component.assign(nv, gd_none);
  std::vector<std::size_t> id(nv, gd_none);
  for(std::size_t v = 0; v < nv; ++v) {
    if(!r.vertex_used[v]) continue;
    const std::size_t root = uf.find(v);
    if(id[root] == gd_none) id[root] = r.number_of_components++;
    r.component[v] = id[root];
  }
  return r;
}

// The input mesh as index arrays.
struct GD_mesh
{
  std::size_t number_of_vertices = 0;
  std::vector<GD_triangle> faces;                         // corners in Face_location order
  std::vector<std::size_t> ring_begin, ring;              // CSR 1-rings (edge neighbours)
  std::vector<std::array<std::size_t, 2> > edge_faces;    // per edge of `topology.edges` (gd_none: border)
  std::vector<std::array<std::size_t, 3> > face_edges;    // edge of corner k -> k+1
  GD_soup_topology topology;
  std::vector<long> component_euler;                      // per component of `topology`
  std::vector<std::size_t> component_border_loops;
  std::vector<bool> border_vertex;

  void build(std::size_t nv, std::vector<GD_triangle> tris)
  {
    number_of_vertices = nv;
    faces = std::move(tris);
    topology = gd_analyse_triangles(nv, faces, &face_edges, false);   // (no vertex links)
    const std::size_t ne = topology.edges.size();
    edge_faces.assign(ne, {{gd_none, gd_none}});
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t e = face_edges[f][k];
        if(edge_faces[e][0] == gd_none) edge_faces[e][0] = f; else edge_faces[e][1] = f;
      }
    std::vector<std::size_t> degree(nv + 1, 0);
    for(const auto& e : topology.edges) { ++degree[e[0] + 1]; ++degree[e[1] + 1]; }
    ring_begin.assign(nv + 1, 0);
    for(std::size_t v = 0; v < nv; ++v) ring_begin[v + 1] = ring_begin[v] + degree[v + 1];
    ring.assign(ring_begin.back(), 0);
    std::vector<std::size_t> fill(ring_begin.begin(), ring_begin.end() - 1);
    for(const auto& e : topology.edges) { ring[fill[e[0]]++] = e[1]; ring[fill[e[1]]++] = e[0]; }

    const std::size_t nc = topology.number_of_components;
    std::vector<long> v_count(nc, 0), e_count(nc, 0), f_count(nc, 0);
    for(std::size_t v = 0; v < nv; ++v)
      if(topology.component[v] != gd_none) ++v_count[topology.component[v]];
    for(const auto& e : topology.edges) ++e_count[topology.component[e[0]]];
    for(const GD_triangle& t : faces) ++f_count[topology.component[t[0]]];
    component_euler.assign(nc, 0);
    for(std::size_t c = 0; c < nc; ++c) component_euler[c] = v_count[c] - e_count[c] + f_count[c];
    component_border_loops.assign(nc, 0);
    border_vertex.assign(nv, false);
    for(const auto& loop : topology.border_loops) {
      ++component_border_loops[topology.component[loop.front()]];
      for(std::size_t v : loop) border_vertex[v] = true;
    }
  }

  bool is_border_edge(std::size_t e) const { return edge_faces[e][1] == gd_none; }
};

// What is wrong with a cell, a pair of cells, or the dual of a component.
enum GD_cell_defect_kind { GD_EMPTY_CELL, GD_DISCONNECTED_CELL, GD_CELL_NOT_A_DISK, GD_CELL_BORDER_NOT_ONE_ARC };

struct GD_cell_defect { std::size_t sample; GD_cell_defect_kind kind; long value; };
struct GD_pair_defect { std::size_t first, second, boundary_components; };

struct GD_component_report
{
  std::size_t samples = 0;
  long input_euler_characteristic = 0;
  std::size_t input_border_loops = 0;
  long dual_euler_characteristic = 0;
  std::size_t dual_border_loops = 0;
  std::size_t dual_components = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t isolated_samples = 0;   // samples in no dual triangle
  std::size_t dangling_edges = 0;     // neighbour pairs in no dual triangle
  bool valid = false;
};

// the whole result for one labelling
struct GD_dual
{
  std::vector<std::array<std::size_t, 2> > pairs;  // neighbour pairs (a < b), sorted
  std::vector<bool> pair_on_border;                 // some border mesh edge joins the two cells
  std::vector<GD_triangle> triangles;               // oriented like the mesh
  std::size_t filled_holes = 0;                     // holes triangulated in their cyclic order
  GD_soup_topology topology;                        // of `triangles` over the samples
  std::vector<GD_cell_defect> cell_defects;
  std::vector<GD_pair_defect> pair_defects;
  std::vector<GD_component_report> components;      // per component of the input
  std::vector<std::size_t> bad_dual_samples;        // at non-manifold or dangling dual elements
  bool valid = false;

  std::size_t pair_index(std::size_t a, std::size_t b) const
  {
    if(a > b) std::swap(a, b);
    const std::array<std::size_t, 2> key = {{a, b}};
    auto it = std::lower_bound(pairs.begin(), pairs.end(), key);
    return (it != pairs.end() && *it == key) ? std::size_t(it - pairs.begin()) : gd_none;
  }
};

inline int gd_orientation_sign(const GD_triangle& t, GD_triangle& sorted)
{
  sorted = t;
  std::sort(sorted.begin(), sorted.end());
  for(int k = 0; k < 3; ++k)
    if(t[k] == sorted[0]) return t[(k + 1) % 3] == sorted[1] ? 1 : -1;
  return 1;
}

// The sorted label sets of the closed stars (a vertex and its neighbours) that hold at least four
// labels: where four or more cells meet.
inline std::vector<std::vector<std::size_t> > gd_closed_stars_with_four_labels(const GD_mesh& m,
                                                                              const std::vector<std::size_t>& label)
{
  std::vector<std::vector<std::size_t> > stars;
  for(std::size_t v = 0; v < m.number_of_vertices; ++v) {
    if(label[v] == gd_none) continue;
    std::vector<std::size_t> ls(1, label[v]);
    for(std::size_t i = m.ring_begin[v]; i < m.ring_begin[v + 1]; ++i)
      if(label[m.ring[i]] != gd_none) ls.push_back(label[m.ring[i]]);
    std::sort(ls.begin(), ls.end());
    ls.erase(std::unique(ls.begin(), ls.end()), ls.end());
    if(ls.size() >= 4) stars.push_back(std::move(ls));
  }
  return stars;
}

// The rule for four or more cells meeting without three-label faces.  A hole of the dual is a
// cycle of half-edges opposite to the only triangle of an interior pair (`d.pairs`, not
// `d.pair_on_border`), of four or more distinct labels that all occur in one of `stars` (the
// label sets of closed stars); it is triangulated as a fan from its first label, oriented like
// the triangles around it.  Returns the number of holes filled (also added to `d.filled_holes`).
//
// When the rule can fire.  In the model of this file, the boundary of an interior pair (a, b) is
// a chain of cut edges through faces with labels {a, b} only, whose ends are three-label faces;
// every junction of such faces gives one dual triangle unless it cancels (two edge-adjacent
// faces with the same labels in opposite orders, e.g. (a, c, b) and (c, a, b) across an a-c
// edge).  So a pair with one triangle needs a cancelled junction, or an arc from a junction back
// to itself (a cell enclosed by two others: a dual vertex of degree 2, invalid).  And the a-c
// edge shared by cancelled faces is a boundary arc of (a, c) from one of them to the other:
// either (a, c) has another arc (a pair defect) or no other junction (a Delaunay edge in no
// triangle, which makes the component invalid).  Hence the rule does not fire on a labelling
// whose dual is valid (in components of more than three samples).  It
// never fired either in scratch searches (not in the repository): 550,000 labellings grown at
// random on subdivided icosahedra (12 to 162 vertices, 5 to 20 cells; 100,000 of them with 6
// vertices then relabelled at random, which breaks the cells), the 4^9 labellings of the 3 x 3
// vertices around a point where four quadrant cells meet on two grid patterns, and four
// symmetric samples on regular grids (the exact ties at the meeting point resolve into
// three-label faces).  It is kept for other labellings; `test_geodesic_Delaunay` checks it on
// a dual with a hole.
inline std::size_t gd_fill_holes(GD_dual& d, std::size_t number_of_samples,
                                 const std::vector<std::vector<std::size_t> >& stars)
{
  GD_soup_topology t = gd_analyse_triangles(number_of_samples, d.triangles);
  // hole half-edges: interior pairs with exactly one triangle, opposite to that triangle's
  std::map<std::size_t, std::vector<std::size_t> > hole_out;
  for(const GD_triangle& tr : d.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = tr[k], b = tr[(k + 1) % 3];
      const std::size_t e = t.edge_index(a, b);
      const std::size_t p = d.pair_index(a, b);
      if(t.edge_incidences[e] == 1 && p != gd_none && !d.pair_on_border[p]) hole_out[b].push_back(a);
    }
  std::map<std::size_t, std::vector<std::size_t> > star_of_label;
  for(std::size_t s = 0; s < stars.size(); ++s)
    for(std::size_t l : stars[s]) star_of_label[l].push_back(s);
  std::map<std::size_t, bool> used;
  std::size_t filled = 0;
  for(const auto& entry : hole_out) {
    if(entry.second.size() != 1 || used[entry.first]) continue;
    std::vector<std::size_t> cycle;
    std::size_t x = entry.first;
    bool ok = false;
    for(std::size_t steps = 0; steps <= hole_out.size(); ++steps) {
      auto it = hole_out.find(x);
      if(it == hole_out.end() || it->second.size() != 1 || used[x]) break;
      cycle.push_back(x);
      x = it->second.front();
      if(x == entry.first) { ok = true; break; }
    }
    if(!ok || cycle.size() < 4) continue;
    std::vector<std::size_t> ls = cycle;
    std::sort(ls.begin(), ls.end());
    if(std::unique(ls.begin(), ls.end()) != ls.end()) continue;
    bool local = false;
    for(std::size_t s : star_of_label[cycle[0]])
      if(std::includes(stars[s].begin(), stars[s].end(), ls.begin(), ls.end())) { local = true; break; }
    if(!local) continue;
    for(std::size_t c : cycle) used[c] = true;
    for(std::size_t i = 1; i + 1 < cycle.size(); ++i)
      d.triangles.push_back(GD_triangle{{cycle[0], cycle[i], cycle[i + 1]}});
    ++filled;
  }
  d.filled_holes += filled;
  return filled;
}

// Builds the dual of `label` (per vertex, a sample index in [0, ns) or gd_none) and checks it.
// `sample_vertex[i]` is the vertex of sample i.
inline GD_dual gd_build_dual(const GD_mesh& m, const std::vector<std::size_t>& label,
                             const std::vector<std::size_t>& sample_vertex)
{
  const std::size_t ns = sample_vertex.size();
  const std::size_t nv = m.number_of_vertices;
  const std::size_t ne = m.topology.edges.size();
  GD_dual d;

  // --- cells: counts, connectivity, Euler characteristic, border arcs -------------------------
  std::vector<long> cv(ns, 0), ce(ns, 0), cf(ns, 0);
  GD_union_find cell_uf(nv);
  for(std::size_t v = 0; v < nv; ++v)
    if(label[v] != gd_none && m.topology.vertex_used[v]) ++cv[label[v]];
  std::vector<std::array<std::size_t, 2> > cut_pairs(ne, {{gd_none, gd_none}});
  for(std::size_t e = 0; e < ne; ++e) {
    const std::size_t a = label[m.topology.edges[e][0]], b = label[m.topology.edges[e][1]];
    if(a == gd_none || b == gd_none) continue;
    if(a == b) { ++ce[a]; cell_uf.unite(m.topology.edges[e][0], m.topology.edges[e][1]); }
    else {
      cut_pairs[e] = {{std::min(a, b), std::max(a, b)}};
      d.pairs.push_back(cut_pairs[e]);
    }
  }
  for(const GD_triangle& t : m.faces)
    if(label[t[0]] != gd_none && label[t[0]] == label[t[1]] && label[t[1]] == label[t[2]]) ++cf[label[t[0]]];
  std::sort(d.pairs.begin(), d.pairs.end());
  d.pairs.erase(std::unique(d.pairs.begin(), d.pairs.end()), d.pairs.end());
  d.pair_on_border.assign(d.pairs.size(), false);
  for(std::size_t e = 0; e < ne; ++e)
    if(cut_pairs[e][0] != gd_none && m.is_border_edge(e))
      d.pair_on_border[d.pair_index(cut_pairs[e][0], cut_pairs[e][1])] = true;

  std::vector<std::size_t> pieces(ns, 0);
  {
    std::vector<bool> seen_root(nv, false);
    for(std::size_t v = 0; v < nv; ++v) {
      if(label[v] == gd_none || !m.topology.vertex_used[v]) continue;
      const std::size_t r = cell_uf.find(v);
      if(!seen_root[r]) { seen_root[r] = true; ++pieces[label[v]]; }
    }
  }
  std::vector<std::size_t> arcs(ns, 0), whole_loops(ns, 0);
  for(const auto& loop : m.topology.border_loops) {
    std::size_t changes = 0;
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const std::size_t a = label[loop[i]], p = label[loop[(i + loop.size() - 1) % loop.size()]];
      if(a != p) { ++changes; if(a != gd_none) ++arcs[a]; }
    }
    if(changes == 0 && label[loop[0]] != gd_none) ++whole_loops[label[loop[0]]];
  }
  for(std::size_t s = 0; s < ns; ++s) {
    if(cv[s] == 0 || label[sample_vertex[s]] != s) {
      d.cell_defects.push_back(GD_cell_defect{s, GD_EMPTY_CELL, 0});
      continue;
    }
    if(pieces[s] != 1) d.cell_defects.push_back(GD_cell_defect{s, GD_DISCONNECTED_CELL, long(pieces[s])});
    else if(cv[s] - ce[s] + cf[s] != 1)
      d.cell_defects.push_back(GD_cell_defect{s, GD_CELL_NOT_A_DISK, cv[s] - ce[s] + cf[s]});
    if(arcs[s] > 1 || whole_loops[s] > 0)
      d.cell_defects.push_back(GD_cell_defect{s, GD_CELL_BORDER_NOT_ONE_ARC, long(arcs[s] + whole_loops[s])});
  }

  // --- pairs: the shared boundary is one connected piece ---------------------------------------
  {
    GD_union_find uf(ne);
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      std::size_t cut[3], n = 0;
      for(int k = 0; k < 3; ++k)
        if(cut_pairs[m.face_edges[f][k]][0] != gd_none) cut[n++] = m.face_edges[f][k];
      if(n == 2) uf.unite(cut[0], cut[1]);   // a face with two labels: the boundary goes on
    }
    std::vector<std::size_t> comps(d.pairs.size(), 0);
    std::vector<bool> seen(ne, false);
    for(std::size_t e = 0; e < ne; ++e) {
      if(cut_pairs[e][0] == gd_none) continue;
      const std::size_t r = uf.find(e);
      if(!seen[r]) { seen[r] = true; ++comps[d.pair_index(cut_pairs[e][0], cut_pairs[e][1])]; }
    }
    for(std::size_t p = 0; p < d.pairs.size(); ++p)
      if(comps[p] != 1) d.pair_defects.push_back(GD_pair_defect{d.pairs[p][0], d.pairs[p][1], comps[p]});
  }

  // --- dual triangles from the junctions of three-label faces ----------------------------------
  {
    const std::size_t nf = m.faces.size();
    std::vector<GD_triangle> sorted(nf);
    std::vector<int> sign(nf, 0);
    for(std::size_t f = 0; f < nf; ++f) {
      const GD_triangle t = {{label[m.faces[f][0]], label[m.faces[f][1]], label[m.faces[f][2]]}};
      if(t[0] == gd_none || t[1] == gd_none || t[2] == gd_none) continue;
      if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      sign[f] = gd_orientation_sign(t, sorted[f]);
    }
    GD_union_find uf(nf);
    for(std::size_t e = 0; e < ne; ++e) {
      const std::size_t f = m.edge_faces[e][0], g = m.edge_faces[e][1];
      if(g == gd_none || sign[f] == 0 || sign[g] == 0) continue;
      if(sorted[f] == sorted[g]) uf.unite(f, g);
    }
    std::vector<long> net(nf, 0);
    for(std::size_t f = 0; f < nf; ++f) if(sign[f] != 0) net[uf.find(f)] += sign[f];
    for(std::size_t f = 0; f < nf; ++f) {
      if(sign[f] == 0 || uf.find(f) != f || net[f] == 0) continue;
      const GD_triangle& s = sorted[f];
      d.triangles.push_back(net[f] > 0 ? s : GD_triangle{{s[0], s[2], s[1]}});
    }
  }

  // --- holes where four or more cells meet: triangulate the cyclic order -----------------------
  gd_fill_holes(d, ns, gd_closed_stars_with_four_labels(m, label));

  // --- the dual's topology, per component of the input -----------------------------------------
  d.topology = gd_analyse_triangles(ns, d.triangles);
  const GD_soup_topology& t = d.topology;
  const std::size_t nc = m.topology.number_of_components;
  d.components.assign(nc, GD_component_report());
  std::vector<std::size_t> sample_component(ns, gd_none);
  for(std::size_t s = 0; s < ns; ++s) sample_component[s] = m.topology.component[sample_vertex[s]];
  std::vector<std::vector<std::size_t> > dual_comps(nc);
  std::vector<bool> bad(ns, false);
  for(std::size_t c = 0; c < nc; ++c) {
    d.components[c].input_euler_characteristic = m.component_euler[c];
    d.components[c].input_border_loops = m.component_border_loops[c];
  }
  for(std::size_t s = 0; s < ns; ++s) {
    const std::size_t c = sample_component[s];
    if(c == gd_none) continue;
    GD_component_report& r = d.components[c];
    ++r.samples;
    if(label[sample_vertex[s]] != s) continue;   // empty cell: not a dual vertex
    ++r.dual_euler_characteristic;
    if(!t.vertex_used[s]) { ++r.isolated_samples; bad[s] = true; continue; }
    if(!t.vertex_manifold[s]) { ++r.non_manifold_vertices; bad[s] = true; }
    dual_comps[c].push_back(t.component[s]);
  }
  for(std::size_t e = 0; e < t.edges.size(); ++e) {
    GD_component_report& r = d.components[sample_component[t.edges[e][0]]];
    --r.dual_euler_characteristic;
    const std::size_t p = d.pair_index(t.edges[e][0], t.edges[e][1]);
    const std::size_t expected = (p != gd_none && d.pair_on_border[p]) ? 1 : 2;
    if(!t.edge_manifold[e] || t.edge_incidences[e] != expected) {
      ++r.non_manifold_edges;
      bad[t.edges[e][0]] = bad[t.edges[e][1]] = true;
    }
  }
  for(const GD_triangle& tr : d.triangles) ++d.components[sample_component[tr[0]]].dual_euler_characteristic;
  for(const auto& loop : t.border_loops) ++d.components[sample_component[loop.front()]].dual_border_loops;
  for(std::size_t p = 0; p < d.pairs.size(); ++p)
    if(t.edge_index(d.pairs[p][0], d.pairs[p][1]) == gd_none) {
      GD_component_report& r = d.components[sample_component[d.pairs[p][0]]];
      ++r.dangling_edges;
      --r.dual_euler_characteristic;   // the edge is part of the dual complex
      bad[d.pairs[p][0]] = bad[d.pairs[p][1]] = true;
    }
  d.valid = d.cell_defects.empty() && d.pair_defects.empty() && t.non_manifold_border_vertices == 0;
  for(std::size_t c = 0; c < nc; ++c) {
    GD_component_report& r = d.components[c];
    std::sort(dual_comps[c].begin(), dual_comps[c].end());
    r.dual_components = std::size_t(std::unique(dual_comps[c].begin(), dual_comps[c].end()) - dual_comps[c].begin());
    r.valid = r.samples > 0 && r.dual_components == 1 && r.non_manifold_edges == 0 &&
              r.non_manifold_vertices == 0 && r.isolated_samples == 0 && r.dangling_edges == 0 &&
              r.dual_euler_characteristic == r.input_euler_characteristic &&
              r.dual_border_loops == r.input_border_loops;
    d.valid = d.valid && r.valid;
  }
  for(std::size_t s = 0; s < ns; ++s) if(bad[s]) d.bad_dual_samples.push_back(s);
  return d;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_DELAUNAY_COMBINATORICS_H
