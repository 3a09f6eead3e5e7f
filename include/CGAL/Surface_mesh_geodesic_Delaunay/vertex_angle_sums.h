// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_VERTEX_ANGLE_SUMS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_VERTEX_ANGLE_SUMS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal {

// The angle between two sides of lengths `a` and `b` of a triangle whose third side has length
// `c`, accurate also for needle-like triangles (W. Kahan, "Miscalculating Area and Angles of a
// Needle-like Triangle", 2014).  Lengths that violate the triangle inequality give 0 (when `c`
// is too short) or pi (when `c` is too long); a zero-length side gives 0.
inline double corner_angle_from_lengths(double a, double b, double c)
{
  if(a < b)
    std::swap(a, b);                        // a >= b
  const double mu = (b >= c) ? c - (a - b) : b - (a - c);
  const double numerator = ((a - b) + c) * mu;
  if(!(numerator > 0.))
    return 0.;
  const double denominator = (a + (b + c)) * ((a - c) + b);
  if(!(denominator > 0.))
    return CGAL_PI;
  return 2. * std::atan(std::sqrt(numerator / denominator));
}

template <typename PropertyMap, typename Value>
struct Has_value_type : std::is_same<Property_map_value_t<PropertyMap>, Value> {};

template <typename PropertyMap>
struct Has_real_embeddable_value : Is_real_embeddable<Property_map_value_t<PropertyMap> > {};

// Where the angles of `vertex_angle_sums()` come from, and whether the named parameters give
// valid maps for it: the edge lengths (intrinsic input) ...
template <typename TriangleMesh, typename NamedParameters,
          bool lengths_given = !parameters::is_default_parameter<NamedParameters,
                                                                 internal_np::edge_length_map_t>::value>
struct Angle_source
{
  static constexpr bool intrinsic = true;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename internal_np::Lookup_named_param_def<internal_np::edge_length_map_t, NamedParameters,
                                                       internal_np::Param_not_found>::type Edge_length_map;
  static constexpr bool valid =
    std::conjunction<Is_readable_property_map<Edge_length_map, edge_descriptor>,
                     Has_real_embeddable_value<Edge_length_map> >::value;
};

// ... or the vertex positions
template <typename TriangleMesh, typename NamedParameters>
struct Angle_source<TriangleMesh, NamedParameters, false>
{
  static constexpr bool intrinsic = false;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename Get_geom_traits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  static constexpr bool valid =
    std::conjunction<Is_readable_property_map<Vertex_point_map, vertex_descriptor>,
                     Has_value_type<Vertex_point_map, typename Geom_traits::Point_3> >::value;
};

// the body of `vertex_angle_sums()`, for arguments that passed its gates
template <typename TriangleMesh, typename VertexAngleSumMap, typename NamedParameters>
void vertex_angle_sums_impl(const TriangleMesh& tm,
                            VertexAngleSumMap vertex_angle_sum_map,
                            const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;

  typedef boost::graph_traits<TriangleMesh>                       Graph_traits;
  typedef typename Graph_traits::vertex_descriptor                vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor              halfedge_descriptor;
  typedef typename Graph_traits::edge_descriptor                  edge_descriptor;
  typedef typename Graph_traits::face_descriptor                  face_descriptor;

  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexAngleSumMap, vertex_descriptor);

  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type VIM;
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(VIM, vertex_descriptor);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_INTEGRAL(VIM, "vertex_index_map");
  const VIM vim = CGAL::get_initialized_vertex_index_map(tm, np);

  CGAL_precondition(CGAL::is_triangle_mesh(tm));

  // Corner angles are accumulated in an index-addressed scratch array; the user's map is only
  // written at the end.
  std::vector<double> sums(static_cast<std::size_t>(num_vertices(tm)), 0.);
  auto add = [&](vertex_descriptor v, double angle) {
    sums[static_cast<std::size_t>(get(vim, v))] += angle;
  };

  typedef Angle_source<TriangleMesh, NamedParameters> Source;
  if constexpr(Source::intrinsic)
  {
    typedef typename Source::Edge_length_map ELM;
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(ELM, edge_descriptor);
    const ELM elm = get_parameter(np, internal_np::edge_length_map);

    auto length = [&](halfedge_descriptor h) { return CGAL::to_double(get(elm, edge(h, tm))); };
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h0 = halfedge(f, tm);
      const halfedge_descriptor h1 = next(h0, tm);
      const halfedge_descriptor h2 = next(h1, tm);
      const double l0 = length(h0), l1 = length(h1), l2 = length(h2);
      // the corner at target(h) lies between h and next(h), opposite to prev(h)
      add(target(h0, tm), corner_angle_from_lengths(l0, l1, l2));
      add(target(h1, tm), corner_angle_from_lengths(l1, l2, l0));
      add(target(h2, tm), corner_angle_from_lengths(l2, l0, l1));
    }
  }
  else
  {
    typedef typename Source::Geom_traits GT;
    typedef typename Source::Vertex_point_map VPM;
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(VPM, vertex_descriptor);

    const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
    const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                     get_const_property_map(CGAL::vertex_point, tm));

    typedef typename GT::Point_3  Point_3;
    typedef typename GT::Vector_3 Vector_3;
    const auto vector = gt.construct_vector_3_object();
    const auto scalar_product = gt.compute_scalar_product_3_object();
    const auto cross_product = gt.construct_cross_product_vector_3_object();

    for(halfedge_descriptor h : halfedges(tm))
    {
      if(is_border(h, tm))
        continue;
      // the corner at target(h), between the sides towards source(h) and target(next(h))
      const vertex_descriptor v = target(h, tm);
      const Point_3 p = get(vpm, v);
      const Vector_3 a = vector(p, get(vpm, source(h, tm)));
      const Vector_3 b = vector(p, get(vpm, target(next(h, tm), tm)));
      const Vector_3 n = cross_product(a, b);
      const double sine = CGAL::to_double(CGAL::approximate_sqrt(scalar_product(n, n)));
      const double cosine = CGAL::to_double(scalar_product(a, b));
      add(v, std::atan2(sine, cosine));
    }
  }

  for(vertex_descriptor v : vertices(tm))
    put(vertex_angle_sum_map, v, sums[static_cast<std::size_t>(get(vim, v))]);
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayMeasures
 *
 * \brief computes, for every vertex `v` of `tm`, the sum of the angles at `v` of the faces
 * incident to `v`.
 *
 * The angle sum tells the local geometry of a polyhedral surface: an interior vertex is flat
 * when its angle sum is \f$ 2\pi \f$, spherical when it is smaller and a saddle when it is
 * larger; its discrete Gaussian curvature is \f$ 2\pi \f$ minus its angle sum (\f$ \pi \f$ minus
 * it on the border).  The angles are computed either from the vertex positions or, when the
 * named parameter `edge_length_map` is given, from the edge lengths alone (intrinsic input).
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexAngleSumMap a model of `WritablePropertyMap` with key type
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and a value type constructible
 *         from `double`
 * \tparam NamedParameters a sequence of \ref SMGD_named_parameters "Named Parameters"
 *
 * \param tm the triangle mesh
 * \param vertex_angle_sum_map receives, for every vertex, its angle sum in radians (`0` for an
 *        isolated vertex)
 * \param np an optional sequence of \ref SMGD_named_parameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `tm`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *                    `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
 *                    `GeomTraits::Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
 *     \cgalParamExtra{unused when `edge_length_map` is given}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class}
 *     \cgalParamType{a class model of `GeodesicTraits_3`}
 *     \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *     \cgalParamExtra{unused when `edge_length_map` is given}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index
 *                           between `0` and `num_vertices(tm) - 1`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *                    `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
 *                    `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_length_map}
 *     \cgalParamDescription{a property map giving the length of every edge of `tm`; when given,
 *                           the angles are computed from these lengths only (law of cosines in
 *                           a form that is accurate for needle-like triangles) and the vertex
 *                           positions are not read}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *                    `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and a
 *                    model of `RealEmbeddable` (e.g. `double`) as value type}
 *     \cgalParamDefault{unused: the lengths come from `vertex_point_map`}
 *     \cgalParamExtra{a corner whose lengths violate the triangle inequality gets the angle
 *                     `0` or \f$ \pi \f$ of the nearest degenerate triangle}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `CGAL::is_triangle_mesh(tm)`
 *
 * \note Corners with a zero-length side contribute `0`.  The angles are computed in `double`,
 *       whatever the number type of the traits.
 */
template <typename TriangleMesh, typename VertexAngleSumMap,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
void vertex_angle_sums(const TriangleMesh& tm,
                       VertexAngleSumMap vertex_angle_sum_map,
                       const CGAL_NP_CLASS& np = parameters::default_values())
{
  // Gates (see internal/concept_checks.h): one readable error per wrong argument, and the body
  // is not compiled for wrong arguments.
  constexpr bool valid_mesh = internal::Is_face_list_graph<TriangleMesh>::value;
  static_assert(valid_mesh, "vertex_angle_sums(): " CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TRIANGLE_MESH_REQUIREMENT);
  if constexpr(valid_mesh)
  {
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
    constexpr bool valid_output =
      internal::Is_writable_property_map<VertexAngleSumMap, vertex_descriptor, double>::value;
    static_assert(valid_output,
                  "vertex_angle_sums(): vertex_angle_sum_map must be a model of WritablePropertyMap "
                  "with key type vertex_descriptor and a value type constructible from double");

    typedef internal::Angle_source<TriangleMesh, CGAL_NP_CLASS> Source;
    static_assert(Source::intrinsic || Source::valid,
                  "vertex_angle_sums(): vertex_point_map must be a model of ReadablePropertyMap with "
                  "key type vertex_descriptor and value type GeomTraits::Point_3 (the point type "
                  "of geom_traits)");
    static_assert(!Source::intrinsic || Source::valid,
                  "vertex_angle_sums(): edge_length_map must be a model of ReadablePropertyMap with "
                  "key type edge_descriptor and a number type (a model of RealEmbeddable, e.g. "
                  "double) as value type");

    if constexpr(valid_output && Source::valid)
      internal::vertex_angle_sums_impl(tm, vertex_angle_sum_map, np);
  }
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_VERTEX_ANGLE_SUMS_H
