// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology a simplification must keep, per connected component: the tests
// and the corpus checker compare it between input and output.

#ifndef SMGD_SUPPORT_TOPOLOGY_H
#define SMGD_SUPPORT_TOPOLOGY_H

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace smgd_support {

/// (Euler characteristic, number of border loops) of every connected component
/// of faces, sorted; vertices on no face are not counted.  The mesh needs
/// `CGAL::vertex_index` and `CGAL::face_index` maps in [0, n).
template <class Mesh>
std::vector<std::pair<long, std::size_t> > component_topology(const Mesh& m)
{
  const auto vim = get(CGAL::vertex_index, m);
  const auto fim = get(CGAL::face_index, m);
  std::vector<std::size_t> fcc(num_faces(m));
  const std::size_t nc = CGAL::Polygon_mesh_processing::connected_components(
    m, CGAL::make_property_map(fcc), CGAL::parameters::face_index_map(fim));
  std::vector<long> v(nc, 0), e(nc, 0), f(nc, 0);
  std::vector<std::size_t> loops(nc, 0);
  std::vector<std::size_t> vc(num_vertices(m), nc);  // component of each vertex; nc: on no face
  for(auto fd : faces(m)) {
    ++f[fcc[get(fim, fd)]];
    for(auto vd : CGAL::vertices_around_face(halfedge(fd, m), m)) vc[get(vim, vd)] = fcc[get(fim, fd)];
  }
  for(auto vd : vertices(m)) if(vc[get(vim, vd)] < nc) ++v[vc[get(vim, vd)]];
  for(auto ed : edges(m)) ++e[vc[get(vim, source(halfedge(ed, m), m))]];
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(cycles));
  for(auto h : cycles) ++loops[vc[get(vim, source(h, m))]];
  std::vector<std::pair<long, std::size_t> > out;
  for(std::size_t c = 0; c < nc; ++c) out.emplace_back(v[c] - e[c] + f[c], loops[c]);
  std::sort(out.begin(), out.end());
  return out;
}

/// "N components (chi, border loops): (2,0) ..." (the first six)
inline std::string describe_topology(const std::vector<std::pair<long, std::size_t> >& t)
{
  std::ostringstream s;
  s << t.size() << " components (chi, border loops):";
  for(std::size_t i = 0; i < t.size() && i < 6; ++i) s << " (" << t[i].first << "," << t[i].second << ")";
  if(t.size() > 6) s << " ...";
  return s.str();
}

} // namespace smgd_support

#endif // SMGD_SUPPORT_TOPOLOGY_H
