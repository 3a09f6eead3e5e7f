// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_VORONOI_LABELLING_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_VORONOI_LABELLING_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 *
 * \brief computes the exact geodesic Voronoi diagram of the vertex samples `samples` on `tm`, as a
 * label per vertex: the position in `samples` of its nearest sample (`std::size_t(-1)` for
 * vertices no sample reaches).  Same as `exact_geodesic_distances()` with a `nearest_source_map`.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexRange a model of `ConstRange` of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
 * \tparam VertexLabelMap a model of `WritablePropertyMap` with key
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value `std::size_t`
 *
 * \param tm the triangle mesh
 * \param samples the samples
 * \param vertex_label_map receives the labels
 * \param np optional named parameters: `vertex_point_map`, `geom_traits`, `vertex_index_map`,
 *        `face_index_map`, as for `exact_geodesic_distances()`
 *
 * \pre `tm` is a triangle mesh, `samples` is not empty
 */
template <typename TriangleMesh, typename VertexRange, typename VertexLabelMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void geodesic_Voronoi_labelling(const TriangleMesh& tm, const VertexRange& samples, VertexLabelMap vertex_label_map,
                                const CGAL_NP_CLASS& np = parameters::default_values())
{
  constexpr bool valid_mesh = internal::Is_face_list_graph<TriangleMesh>::value;
  static_assert(valid_mesh, "geodesic_Voronoi_labelling(): " CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TRIANGLE_MESH_REQUIREMENT);
  if constexpr(valid_mesh)
  {
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
    constexpr bool valid_output = internal::Is_writable_property_map<VertexLabelMap, vertex_descriptor, std::size_t>::value;
    static_assert(valid_output, "geodesic_Voronoi_labelling(): vertex_label_map must be a model of WritablePropertyMap "
                                "with key type vertex_descriptor and value type std::size_t");
    if constexpr(valid_output)
    {
      CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
      CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexLabelMap, vertex_descriptor);
      typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS>::type Solver;
      Solver solver(tm, np);
      solver.add_sources(samples);
      solver.nearest_sources(vertex_label_map);
    }
  }
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_VORONOI_LABELLING_H
