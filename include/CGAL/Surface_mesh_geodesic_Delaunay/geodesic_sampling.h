// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_SAMPLING_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_SAMPLING_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/has_range_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal {

template <class NamedParameters>
CGAL::Random gd_random_from(const NamedParameters& np)
{
  const unsigned int seed =
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::random_seed),
                                       (std::numeric_limits<unsigned int>::max)());
  return seed == (std::numeric_limits<unsigned int>::max)() ? CGAL::Random() : CGAL::Random(seed);
}

// n distinct vertices drawn with probabilities proportional to their areas (a third of the
// areas of their faces), without replacement (Efraimidis-Spirakis keys log(u) / w)
template <class TriangleMesh, class NamedParameters>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
gd_random_vertices(const TriangleMesh& tm, std::size_t n, const NamedParameters& np, CGAL::Random& rnd)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename Get_geom_traits<TriangleMesh, NamedParameters>::type GT;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<vertex_descriptor> by_index(num_vertices(tm));
  for(vertex_descriptor v : vertices(tm)) by_index[std::size_t(get(vim, v))] = v;
  std::vector<double> area(by_index.size(), 0.);
  const auto vector = gt.construct_vector_3_object();
  const auto cross = gt.construct_cross_product_vector_3_object();
  const auto dot = gt.compute_scalar_product_3_object();
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const vertex_descriptor a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    const auto n3 = cross(vector(get(vpm, a), get(vpm, b)), vector(get(vpm, a), get(vpm, c)));
    const double third = std::sqrt(CGAL::to_double(dot(n3, n3))) / 6.;
    for(vertex_descriptor v : {a, b, c}) area[std::size_t(get(vim, v))] += third;
  }
  std::vector<std::pair<double, std::size_t> > keys;
  for(std::size_t i = 0; i < area.size(); ++i) {
    const double u = rnd.get_double(0., 1.);   // drawn for every vertex: reproducible
    if(area[i] > 0) keys.push_back(std::make_pair(std::log((std::max)(u, 1e-300)) / area[i], i));
  }
  n = (std::min)(n, keys.size());
  std::partial_sort(keys.begin(), keys.begin() + std::ptrdiff_t(n), keys.end(),
                    [](const std::pair<double, std::size_t>& x, const std::pair<double, std::size_t>& y) {
                      return x.first > y.first || (x.first == y.first && x.second < y.second);
                    });
  std::vector<vertex_descriptor> out;
  for(std::size_t i = 0; i < n; ++i) out.push_back(by_index[keys[i].second]);
  return out;
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 *
 * \brief draws `number_of_samples` distinct vertices of `tm` at random, each with a probability
 * proportional to its area (a third of the areas of its faces), and writes them to `out`.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam OutputIterator an output iterator accepting `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{random_seed}
 *     \cgalParamDescription{the seed of the random generator: the same seed gives the same samples}
 *     \cgalParamType{`unsigned int`}
 *     \cgalParamDefault{`unsigned int(-1)`: a non-deterministic seed}
 *   \cgalParamNEnd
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
 * \cgalNamedParamsEnd
 *
 * \return the output iterator; fewer samples are written when fewer vertices have a positive area
 */
template <typename TriangleMesh, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator random_vertex_samples(const TriangleMesh& tm, std::size_t number_of_samples, OutputIterator out,
                                     const CGAL_NP_CLASS& np = parameters::default_values())
{
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
  CGAL::Random rnd = internal::gd_random_from(np);
  for(auto v : internal::gd_random_vertices(tm, number_of_samples, np, rnd)) *out++ = v;
  return out;
}

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 *
 * \brief geodesic farthest-point sampling: starting from `initial_samples`, repeatedly adds the
 * vertex of `tm` farthest (exact geodesic distance) from the samples so far, until there are
 * `number_of_samples`; writes the added samples to `out`, in order.
 *
 * A component without samples is served first (its vertices are infinitely far).  Each new
 * sample costs one propagation that stops where older samples are nearer, about the cost of
 * its Voronoi cell (`Geodesic_Delaunay_triangulation_3::add_sample()`).  With no initial sample, the first is a
 * random vertex (by area, see `random_vertex_samples()`).
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexRange a model of `ConstRange` of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
 * \tparam OutputIterator an output iterator accepting `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
 *
 * \param tm the triangle mesh
 * \param initial_samples samples to start from (not written to `out`)
 * \param number_of_samples the total number of samples, initial ones included
 * \param out receives the added samples
 * \param np optional named parameters: `random_seed` (for the first sample), `vertex_point_map`,
 *        `geom_traits`, `vertex_index_map`, `face_index_map`, as for `random_vertex_samples()`
 *        and `Geodesic_Delaunay_triangulation_3`
 */
template <typename TriangleMesh, typename VertexRange, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS
#ifndef DOXYGEN_RUNNING
          , typename = std::enable_if_t<boost::has_range_const_iterator<VertexRange>::value>
#endif
          >
OutputIterator farthest_point_vertex_samples(const TriangleMesh& tm, const VertexRange& initial_samples,
                                             std::size_t number_of_samples, OutputIterator out,
                                             const CGAL_NP_CLASS& np = parameters::default_values())
{
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
  typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS>::Vpm Vpm;
  typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS>::Gt Gt;
  Geodesic_Delaunay_triangulation_3<TriangleMesh, Vpm, Gt> dt(tm, np);
  dt.set_samples(initial_samples);
  if(dt.number_of_samples() == 0 && number_of_samples > 0) {
    CGAL::Random rnd = internal::gd_random_from(np);
    const auto first = internal::gd_random_vertices(tm, 1, np, rnd);
    if(first.empty()) return out;
    dt.add_sample(first.front());
    *out++ = first.front();
  }
  while(dt.number_of_samples() < number_of_samples) {
    const auto far = dt.farthest_vertex();
    if(!(far.second > 0)) break;   // every vertex is a sample
    dt.add_sample(far.first);
    *out++ = far.first;
  }
  return out;
}

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 * \brief geodesic farthest-point sampling from scratch: same as the function above with no initial sample.
 */
template <typename TriangleMesh, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator farthest_point_vertex_samples(const TriangleMesh& tm, std::size_t number_of_samples, OutputIterator out,
                                             const CGAL_NP_CLASS& np = parameters::default_values())
{
  const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> none;
  return farthest_point_vertex_samples(tm, none, number_of_samples, out, np);
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_SAMPLING_H
