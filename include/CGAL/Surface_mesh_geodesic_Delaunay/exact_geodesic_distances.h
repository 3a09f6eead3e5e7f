// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Exact_geodesic_distances_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/has_range_iterator.hpp>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal {

// the class type the free functions use, with the named parameters' point map and traits
template <class TriangleMesh, class NamedParameters>
struct Exact_geodesic_distances_for
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  typedef typename Get_geom_traits<TriangleMesh, NamedParameters>::type Gt;
  typedef Exact_geodesic_distances_3<TriangleMesh, Vpm, Gt> type;
};

template <class NP, class Tag>
struct Has_parameter : std::integral_constant<bool, !CGAL::parameters::is_default_parameter<NP, Tag>::value> {};

template <class Solver, class NamedParameters>
void apply_run_bounds(Solver& solver, const NamedParameters& np, std::true_type /*radius*/)
{
  solver.set_max_distance(CGAL::parameters::get_parameter(np, internal_np::max_distance));
}
template <class Solver, class NamedParameters>
void apply_run_bounds(Solver&, const NamedParameters&, std::false_type) {}

template <class Solver, class NamedParameters>
void apply_targets(Solver& solver, const NamedParameters& np, std::true_type)
{
  solver.set_target_vertices(CGAL::parameters::get_parameter_reference(np, internal_np::target_vertices));
}
template <class Solver, class NamedParameters>
void apply_targets(Solver&, const NamedParameters&, std::false_type) {}

template <class Solver, class NamedParameters>
void write_nearest_sources(Solver& solver, const NamedParameters& np, std::true_type)
{
  solver.nearest_sources(CGAL::parameters::get_parameter(np, internal_np::nearest_source_map));
}
template <class Solver, class NamedParameters>
void write_nearest_sources(Solver&, const NamedParameters&, std::false_type) {}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDistances
 *
 * \brief computes, for every vertex of `tm`, the exact polyhedral geodesic
 * distance to its nearest source, with the Xin-Wang improvement of the
 * Chen-Han algorithm \cgalCite{xw-icha-09} run from all sources at once.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexDistanceMap a model of `WritablePropertyMap` with key
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and a value type constructible from `double`
 * \tparam SourceRange a model of `ConstRange` whose value type is either
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` or a face location
 *         (`std::pair<face_descriptor, std::array<FT,3> >`, as `CGAL::Polygon_mesh_processing::Face_location`)
 *
 * \param tm the triangle mesh
 * \param vertex_distance_map receives the distances; unreachable vertices get `+infinity`
 * \param sources the sources; the position of a source in the range is its index
 * \param np optional named parameters among those listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the positions of the vertices}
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
 *   \cgalParamNBegin{nearest_source_map}
 *     \cgalParamDescription{receives, for each vertex, the index in `sources` of its nearest source
 *       (`std::size_t(-1)` if unreachable)}
 *     \cgalParamType{a model of `WritablePropertyMap` with key `vertex_descriptor` and value `std::size_t`}
 *     \cgalParamDefault{unused}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{max_distance}
 *     \cgalParamDescription{a stop radius: vertices farther from every source get `+infinity`,
 *       and the run only costs what the radius covers}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{`+infinity`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{target_vertices}
 *     \cgalParamDescription{a range of vertices: the run stops as soon as their distances are final;
 *       vertices whose distance is not final yet get `+infinity`}
 *     \cgalParamType{a model of `ConstRange` of `vertex_descriptor`}
 *     \cgalParamDefault{all vertices}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_length_map}
 *     \cgalParamDescription{the lengths of the edges, replacing the vertex points altogether (intrinsic input)}
 *     \cgalParamType{a model of `ReadablePropertyMap` with key `edge_descriptor` and a number type as value}
 *     \cgalParamDefault{the distances between the vertex points}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `tm` is a triangle mesh, `sources` is not empty, and each source is an element of `tm`
 *      (violations throw `std::invalid_argument` with a message)
 *
 * \sa `Exact_geodesic_distances_3` for repeated queries, point distances and shortest paths
 */
template <typename TriangleMesh, typename VertexDistanceMap, typename SourceRange,
          typename CGAL_NP_TEMPLATE_PARAMETERS
#ifndef DOXYGEN_RUNNING
          , typename = std::enable_if_t<boost::has_range_const_iterator<SourceRange>::value>
#endif
          >
void exact_geodesic_distances(const TriangleMesh& tm, VertexDistanceMap vertex_distance_map,
                              const SourceRange& sources,
                              const CGAL_NP_CLASS& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_FACE_LIST_GRAPH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_HALFEDGE_LIST_GRAPH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexDistanceMap, vertex_descriptor);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_CONSTRUCTIBLE_FROM(VertexDistanceMap, double, "vertex_distance_map");

  typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS>::type Solver;
  Solver solver(tm, np);
  solver.add_sources(sources);
  internal::apply_run_bounds(solver, np, internal::Has_parameter<CGAL_NP_CLASS, internal_np::max_distance_t>());
  internal::apply_targets(solver, np, internal::Has_parameter<CGAL_NP_CLASS, internal_np::target_vertices_t>());
  solver.distances(vertex_distance_map);
  internal::write_nearest_sources(solver, np,
                                  internal::Has_parameter<CGAL_NP_CLASS, internal_np::nearest_source_map_t>());
}

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDistances
 * \brief single-source version of the function above.
 */
template <typename TriangleMesh, typename VertexDistanceMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void exact_geodesic_distances(const TriangleMesh& tm, VertexDistanceMap vertex_distance_map,
                              typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                              const CGAL_NP_CLASS& np = parameters::default_values())
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> sources(1, source);
  exact_geodesic_distances(tm, vertex_distance_map, sources, np);
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_H
