// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/has_range_iterator.hpp>

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal {

// the Delaunay class the free functions use, with the named parameters' point map and traits
template <class TriangleMesh, class NamedParameters>
struct Geodesic_Delaunay_triangulation_for
{
  typedef typename Exact_geodesic_distances_for<TriangleMesh, NamedParameters>::Vpm Vpm;
  typedef typename Exact_geodesic_distances_for<TriangleMesh, NamedParameters>::Gt Gt;
  typedef Geodesic_Delaunay_triangulation_3<TriangleMesh, Vpm, Gt> type;
};

template <class DT, class NamedParameters>
void write_vertex_sites(DT& dt, const NamedParameters& np, std::true_type)
{
  dt.labels(CGAL::parameters::get_parameter(np, internal_np::vertex_site_map));
}
template <class DT, class NamedParameters>
void write_vertex_sites(DT&, const NamedParameters&, std::false_type) {}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 *
 * \brief builds in `out` the geodesic Delaunay triangulation of the vertex samples `samples` on
 * `tm`, the dual of their exact geodesic Voronoi diagram, with straight edges, and tells whether
 * it is valid (the closed-ball property: see `Geodesic_Delaunay_triangulation_3`).
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexRange a model of `ConstRange` of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
 * \tparam PolygonMesh a model of `MutableFaceGraph` (cleared first) whose point type is constructible
 *         from the point type of `tm`
 *
 * \param tm the triangle mesh
 * \param samples the samples; the position of a sample in the range is its label
 * \param out receives the dual: one vertex per sample (at its position), one face per dual triangle
 * \param np_in optional named parameters for `tm`, among those listed below
 * \param np_out optional named parameters for `out`, among those listed below
 *
 * \cgalNamedParamsBegin{Input Named Parameters}
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the positions of the vertices of `tm`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with key `vertex_descriptor` and value `GeomTraits::Point_3`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class}
 *     \cgalParamType{a model of `GeodesicTraits_3`}
 *     \cgalParamDefault{the kernel of the point type}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a map from the vertices to `[0, num_vertices(tm))`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with key `vertex_descriptor` and value `std::size_t`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a map from the faces to `[0, num_faces(tm))`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with key `face_descriptor` and value `std::size_t`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the maximum number of repair rounds (`Geodesic_Delaunay_triangulation_3::repair()`);
 *       `0` builds the dual of `samples` as it is}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{`0`}
 *     \cgalParamExtra{samples added by the repair follow those of `samples` (labels `samples.size()`, ...)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_site_map}
 *     \cgalParamDescription{receives the Voronoi label of every vertex of `tm` (after the repair)}
 *     \cgalParamType{a model of `WritablePropertyMap` with key `vertex_descriptor` and value `std::size_t`}
 *     \cgalParamDefault{unused}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \cgalNamedParamsBegin{Output Named Parameters}
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the positions of the vertices of `out`}
 *     \cgalParamType{a model of `WritablePropertyMap` with key `boost::graph_traits<PolygonMesh>::%vertex_descriptor`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_to_vertex_map}
 *     \cgalParamDescription{receives, for every vertex of `out`, the sample (vertex of `tm`) it comes from}
 *     \cgalParamType{a model of `WritablePropertyMap` with key `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *       and value `boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
 *     \cgalParamDefault{unused}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \return `true` iff the dual is valid
 * \pre `tm` is a triangle mesh and every sample is a vertex of `tm` (violations throw `std::invalid_argument`)
 */
template <typename TriangleMesh, typename VertexRange, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS_1, typename CGAL_NP_TEMPLATE_PARAMETERS_2>
bool geodesic_Delaunay_triangulation(const TriangleMesh& tm, const VertexRange& samples, PolygonMesh& out,
                                     const CGAL_NP_CLASS_1& np_in = parameters::default_values(),
                                     const CGAL_NP_CLASS_2& np_out = parameters::default_values())
{
  constexpr bool valid_mesh = internal::Is_face_list_graph<TriangleMesh>::value;
  static_assert(valid_mesh, "geodesic_Delaunay_triangulation(): " CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TRIANGLE_MESH_REQUIREMENT);
  if constexpr(valid_mesh)
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_MUTABLE_FACE_GRAPH(PolygonMesh);
    typedef typename internal::Geodesic_Delaunay_triangulation_for<TriangleMesh, CGAL_NP_CLASS_1>::type DT;
    DT dt(tm, np_in);
    dt.set_samples(samples);
    const std::size_t rounds =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np_in, CGAL::internal_np::number_of_iterations),
                                         std::size_t(0));
    if(rounds > 0) dt.repair(rounds);
    internal::write_vertex_sites(dt, np_in, internal::Has_parameter<CGAL_NP_CLASS_1, internal_np::vertex_site_map_t>());
    return dt.extract(out, np_out);
  }
  else
    return false;
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_H
