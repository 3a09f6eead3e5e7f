// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Geodesic_Delaunay_triangulation_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/Isotropic_simplification_result.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/geodesic_sampling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Best_iterate.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Border_tracks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Edge_farthest_point_sampling.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Deviation_peaks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Fit_to_input.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Projected_relaxation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Sample_evolution.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Spatial_renumbering.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <functional>
#include <future>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <type_traits>
#include <vector>

#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#include <omp.h>
#endif

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunaySimplification
 * \brief how `isotropic_simplification()` chooses its initial samples when none are given.
 */
enum class Sampling_strategy {
  /// vertices drawn at random with probabilities proportional to their areas (seeded), after a
  /// few vertices evenly spaced along every border loop
  RANDOM,
  /// the default: farthest-point sampling with distances along mesh edges, after the same border
  /// vertices (the first one at random when there is no border): an even start, so fewer
  /// iterations; only the start, the evolution uses exact distances
  FARTHEST_POINT
};

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunaySimplification
 * \brief the visitor `isotropic_simplification()` uses when none is given: does nothing.
 *
 * A visitor is any class with the member function below; `isotropic_simplification()` calls it
 * after the initial triangulation (with `result.iterations == 0`) and after every iteration.
 */
struct Default_isotropic_simplification_visitor
{
  /// \return `false` to stop the evolution (the current samples are then output)
  bool iteration_done(const Isotropic_simplification_result& /*result_so_far*/) { return true; }
};

namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 1-rings of the mesh in the order of the vertex index map, with border edge flags; each ring
// sorted by neighbour (then border flag, then length)
template <class TriangleMesh, class VertexIndexMap, class Vpm, class GT>
Vertex_rings build_vertex_rings(const TriangleMesh& tm, const VertexIndexMap& vim, std::size_t nv,
                                const Vpm& vpm, const GT& gt)
{
  Vertex_rings r;
  r.begin.assign(nv + 1, 0);
  r.border_vertex.assign(nv, 0);
  auto sq = gt.compute_squared_distance_3_object();
  // (a CSR filled in place: one vector per vertex cost 20 ms on bunny00, for 37,706 vertices)
  for(auto h : halfedges(tm)) ++r.begin[std::size_t(get(vim, target(h, tm))) + 1];
  for(std::size_t i = 0; i < nv; ++i) r.begin[i + 1] += r.begin[i];
  struct Entry { Index neighbour; char border; double length; };
  std::vector<Entry> entries(r.begin.back());
  std::vector<std::size_t> fill(r.begin.begin(), r.begin.end() - 1);
  for(auto h : halfedges(tm)) {
    const std::size_t i = std::size_t(get(vim, target(h, tm)));
    const bool border = CGAL::is_border_edge(h, tm);
    if(border) r.border_vertex[i] = 1;
    const double l = std::sqrt(CGAL::to_double(sq(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
    entries[fill[i]++] = Entry{Index(get(vim, source(h, tm))), char(border), l};
  }
  r.ring.resize(entries.size());
  r.border_edge.resize(entries.size());
  r.length.resize(entries.size());
  for(std::size_t i = 0; i < nv; ++i) {
    const auto first = entries.begin() + std::ptrdiff_t(r.begin[i]), last = entries.begin() + std::ptrdiff_t(r.begin[i + 1]);
    std::sort(first, last, [](const Entry& a, const Entry& b) {
      return std::tie(a.neighbour, a.border, a.length) < std::tie(b.neighbour, b.border, b.length);
    });
  }
  for(std::size_t k = 0; k < entries.size(); ++k) {
    r.ring[k] = entries[k].neighbour;
    r.border_edge[k] = entries[k].border;
    r.length[k] = entries[k].length;
  }
  return r;
}

// the points of the vertices, x y z by vertex index (Vertex_rings::point: only for geodesics
// on the points' own edge lengths, whose distances they bound from below)
template <class TriangleMesh, class VertexIndexMap, class Vpm>
std::vector<double> vertex_points(const TriangleMesh& tm, const VertexIndexMap& vim, std::size_t nv, const Vpm& vpm)
{
  std::vector<double> point(3 * nv, 0.);
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    const std::size_t i = std::size_t(get(vim, v));
    if(i >= nv) throw std::invalid_argument("vertex index map is not in [0, num_vertices)");
    point[3 * i] = CGAL::to_double(p.x());
    point[3 * i + 1] = CGAL::to_double(p.y());
    point[3 * i + 2] = CGAL::to_double(p.z());
  }
  return point;
}

// the border loops as vertex index sequences, with their lengths
template <class TriangleMesh, class VertexIndexMap, class Vpm, class GT>
std::vector<std::vector<std::size_t> > border_loops(const TriangleMesh& tm, const VertexIndexMap& vim,
                                                    const Vpm& vpm, const GT& gt, std::vector<double>& lengths)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::vector<std::vector<std::size_t> > loops;
  lengths.clear();
  std::vector<char> seen(num_halfedges(tm), 0);
  auto him = CGAL::get_initialized_halfedge_index_map(tm);
  auto sq = gt.compute_squared_distance_3_object();
  for(halfedge_descriptor h0 : halfedges(tm)) {
    if(!is_border(h0, tm) || seen[std::size_t(get(him, h0))]) continue;
    std::vector<std::size_t> loop;
    double len = 0;
    halfedge_descriptor h = h0;
    std::size_t guard = 0;
    do {
      seen[std::size_t(get(him, h))] = 1;
      loop.push_back(std::size_t(get(vim, source(h, tm))));
      len += std::sqrt(CGAL::to_double(sq(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
      h = next(h, tm);
    } while(h != h0 && ++guard < num_halfedges(tm));
    loops.push_back(std::move(loop));
    lengths.push_back(len);
  }
  return loops;
}

// the caller's object when passed with `std::ref()`, else a copy of the pack's, or the default
template <class NamedParameters>
decltype(auto) visitor_of(const NamedParameters& np, Default_isotropic_simplification_visitor& default_visitor)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value)
    return (default_visitor);
  else
    return CGAL::parameters::get_parameter_reference(np, CGAL::internal_np::visitor);
}

// a vertex_to_vertex_map for the extraction that records the (output vertex, input vertex) pairs
template <class OutVertex, class InVertex>
struct Origin_recorder
{
  typedef OutVertex key_type;
  typedef InVertex value_type;
  typedef InVertex reference;
  typedef boost::writable_property_map_tag category;
  std::vector<std::pair<OutVertex, InVertex> >* pairs;
  friend void put(const Origin_recorder& r, OutVertex o, InVertex v) { r.pairs->emplace_back(o, v); }
};

template <class Visitor>
bool call_visitor(Visitor& v, const Isotropic_simplification_result& r) { return v.iteration_done(r); }
template <class Visitor>
bool call_visitor(std::reference_wrapper<Visitor>& v, const Isotropic_simplification_result& r)
{
  return v.get().iteration_done(r);
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunaySimplification
 *
 * \brief simplifies `tm_in` into an isotropic triangle mesh `tm_out` with the requested number of
 * vertices, by evolving the geodesic Delaunay triangulation of samples on `tm_in` (Xin et al.,
 * 2011) and replacing its curved edges with straight segments.
 *
 * The samples are vertices of `tm_in`.  Each iteration labels every vertex with its nearest
 * sample (one exact multi-source propagation), builds the Delaunay structure (neighbour pairs,
 * dual triangles), and moves every sample to the candidate position whose exact geodesic
 * distances to the sample's Delaunay neighbours are most equal (see `Evolution_mode`).  The
 * evolution stops when no sample moves, when the largest deviation (standard deviation over mean
 * of a sample's Delaunay edge lengths) is below `tolerance`, at the iteration cap, or when the
 * visitor says so.  If the final triangulation is not valid (closed-ball property), samples are
 * inserted until it is (reported in the result).  Samples on the border move along it, so every
 * border loop keeps its samples.
 *
 * The output does not depend on the number of threads; with the same seed it is the same on
 * every run.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` (triangles only)
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 *
 * \param tm_in the input triangle mesh
 * \param tm_out receives the simplified mesh (cleared first)
 * \param np_in optional named parameters among the ones below
 * \param np_out optional named parameters: `vertex_point_map` of `tm_out`, and
 *        `vertex_to_vertex_map` (output vertex to the input vertex holding its sample)
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_vertices}
 *     \cgalParamDescription{the number of vertices of the output (repair may add some)}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{a tenth of the input's vertices, at least 4}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the largest number of iterations}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{`10`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_relaxation_steps}
 *     \cgalParamDescription{rounds of output optimisation after the evolution: edge flips towards
 *       valence 6, then every interior vertex moved to the area-weighted centroid of its
 *       triangles and projected onto the input; after the rounds (when there is at least one),
 *       flips that raise the smallest angle of bad triangles, a local search that moves the
 *       vertices of the triangles short of Q 0.6 or 30 degrees on the input to where their
 *       triangles are best (border vertices along the input's border), ten rounds of uniform
 *       tangential relaxation (a move kept only while the vertex's triangles pass within 5 % of
 *       a mean edge of its place on the input) and a projection onto the input, and a sweep of
 *       local searches for the mean shape and even edge lengths (the topology and the vertex
 *       count stay)}
 *     \cgalParamType{`std::size_t`}
 *     \cgalParamDefault{`3`, and `0` with `Evolution_mode::PAPER`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{fit_to_input}
 *     \cgalParamDescription{after the output optimisation (when `number_of_relaxation_steps` is not
 *       0), whether the interior output vertices move off the input surface along their normals
 *       by a least-squares offset to the input's vertices, so that the output crosses the input
 *       instead of lying inside its curved parts, and then the vertices around the largest
 *       distances left between output and input (rims of thin parts, tips) move in 3D (border
 *       vertices along the input's border) to where the largest distance around them is
 *       smallest, within the shape targets (together, the
 *       symmetric Hausdorff distance falls by 40-55 % on three of the benchmark's four meshes,
 *       11 % on the fourth); `false` keeps every output vertex on the input}
 *     \cgalParamType{`bool`}
 *     \cgalParamDefault{`true`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{tolerance}
 *     \cgalParamDescription{stop when the largest deviation of a sample is below this value}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{`0` (run until no sample moves)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{evolution_mode}
 *     \cgalParamDescription{the rule that moves the samples}
 *     \cgalParamType{`Evolution_mode`}
 *     \cgalParamDefault{`Evolution_mode::DEFAULT`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{random_seed}
 *     \cgalParamDescription{the seed of the random initial sampling: the samples that
 *       `Sampling_strategy::RANDOM` draws after the border ones, the first sample of
 *       `Sampling_strategy::FARTHEST_POINT`.  On an input with border loops the farthest-point
 *       sampling starts from the border samples and draws nothing, so there the seed does not
 *       change the output}
 *     \cgalParamType{`unsigned int`}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{initial_samples}
 *     \cgalParamDescription{the vertices to start from, instead of a sampling (their number is
 *       then the number of vertices)}
 *     \cgalParamType{a range of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
 *     \cgalParamDefault{unused}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{sampling_strategy}
 *     \cgalParamDescription{how the initial samples are chosen when none are given}
 *     \cgalParamType{`Sampling_strategy`}
 *     \cgalParamDefault{`Sampling_strategy::FARTHEST_POINT`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{called after every iteration, may stop the evolution; pass
 *       `std::ref(v)` for the calls to reach `v` itself rather than a copy}
 *     \cgalParamType{a class like `Default_isotropic_simplification_visitor`}
 *     \cgalParamDefault{`Default_isotropic_simplification_visitor()`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_threads}
 *     \cgalParamDescription{the number of threads of the parallel parts (the result does not
 *       depend on it)}
 *     \cgalParamType{`unsigned int`}
 *     \cgalParamDefault{OpenMP's default (1 without OpenMP)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the positions of the vertices of `tm_in`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with value type `Point_3` of the traits}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm_in)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of the geometric traits}
 *     \cgalParamType{a \cgal Kernel (a model of `GeodesicTraits_3` that the AABB tree of the
 *       output optimisation accepts)}
 *     \cgalParamDefault{the kernel of the point type}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a map from the vertices of `tm_in` to `[0, num_vertices(tm_in))`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with value type `std::size_t`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a map from the faces of `tm_in` to `[0, num_faces(tm_in))`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with value type `std::size_t`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \return what was done: iterations, deviations, moves, repair, validity, times
 *
 * \pre `tm_in` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh()`) with at least one
 *      face and no non-manifold vertex (`CGAL::Polygon_mesh_processing::non_manifold_vertices()`);
 *      the number of vertices is at least 1 and at most the number of vertices of `tm_in`
 *      (checked: `std::invalid_argument`)
 */
template <typename TriangleMesh, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS_1, typename CGAL_NP_TEMPLATE_PARAMETERS_2>
Isotropic_simplification_result
isotropic_simplification(const TriangleMesh& tm_in, PolygonMesh& tm_out,
                         const CGAL_NP_CLASS_1& np_in = parameters::default_values(),
                         const CGAL_NP_CLASS_2& np_out = parameters::default_values())
{
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_MUTABLE_FACE_GRAPH(PolygonMesh);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  typedef boost::graph_traits<TriangleMesh> GT_graph;
  typedef typename GT_graph::vertex_descriptor vertex_descriptor;
  typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS_1>::Vpm Vpm;
  typedef typename internal::Exact_geodesic_distances_for<TriangleMesh, CGAL_NP_CLASS_1>::Gt Gt;
  typedef Geodesic_Delaunay_triangulation_3<TriangleMesh, Vpm, Gt> Triangulation;

  const auto t_start = std::chrono::steady_clock::now();
  Isotropic_simplification_result result;

  if(faces(tm_in).empty())
    throw std::invalid_argument("isotropic simplification: the input mesh has no face");
  // a broken halfedge structure would fail anywhere later, obscurely (a few ms against seconds)
  if(!CGAL::is_valid_polygon_mesh(tm_in))
    throw std::invalid_argument("isotropic simplification: the input is not a valid polygon mesh "
                                "(CGAL::is_valid_polygon_mesh() fails)");
  // A vertex where several fans of faces meet (a bow tie) has no disk around it: no 2-manifold
  // output can have the input's topology, and the repair would insert samples in vain (measured:
  // two copies of elephant sharing a vertex, 138 samples added, the result still invalid).  The
  // check takes 3 ms on bunny00, 45 ms at 711K vertices.
  {
    std::vector<typename GT_graph::halfedge_descriptor> fans;   // one per fan of each such vertex
    CGAL::Polygon_mesh_processing::non_manifold_vertices(tm_in, std::back_inserter(fans));
    if(!fans.empty())
      throw std::invalid_argument("isotropic simplification: the input has a non-manifold vertex (several fans "
                                  "of faces meet there); split such vertices first, e.g. with "
                                  "CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices()");
  }
  const std::size_t nv = num_vertices(tm_in);
  const std::size_t default_count = (std::max)(std::size_t(4), nv / 10);
  const std::size_t wanted = choose_parameter(get_parameter(np_in, internal_np::number_of_vertices), default_count);
  const std::size_t max_iterations =
    choose_parameter(get_parameter(np_in, CGAL::internal_np::number_of_iterations), std::size_t(10));
  const double tolerance = choose_parameter(get_parameter(np_in, internal_np::tolerance), 0.);
  const Evolution_mode mode = choose_parameter(get_parameter(np_in, internal_np::evolution_mode), Evolution_mode::DEFAULT);
  const Sampling_strategy strategy =
    choose_parameter(get_parameter(np_in, internal_np::sampling_strategy), Sampling_strategy::FARTHEST_POINT);
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
  const unsigned default_threads = unsigned((std::max)(1, omp_get_max_threads()));
#else
  const unsigned default_threads = 1;
#endif
  const unsigned threads = (std::max)(1u, unsigned(choose_parameter(get_parameter(np_in, internal_np::number_of_threads),
                                                                     default_threads)));
  Default_isotropic_simplification_visitor default_visitor;
  auto&& visitor = internal::visitor_of(np_in, default_visitor);
  const std::size_t relaxation_steps =
    choose_parameter(get_parameter(np_in, CGAL::internal_np::number_of_relaxation_steps),
                     std::size_t(mode == Evolution_mode::PAPER ? 0 : 3));
  if(!(tolerance >= 0))
    throw std::invalid_argument("isotropic simplification: the tolerance must be >= 0");
  const bool fit = choose_parameter(get_parameter(np_in, internal_np::fit_to_input), true);

  // The triangulation's construction (the engine's intrinsic mesh and the analysis of the
  // input's combinatorics: 44 ms on bunny00) runs on a second thread beside the vertex rings and
  // the initial sampling (67 ms), which do not need it.  Its error (a face that is not a
  // triangle) is the one reported if both fail, as when they ran one after the other.  The
  // index maps are initialised first, on this thread: for a Polyhedron_3 with ids that writes
  // the ids, which the two threads then only read.
  // The same thread then builds the output optimisation's search trees on the input (the
  // bounding-box hierarchy and the points for distance queries: about 70 ms on bunny00), while
  // this one finishes the sampling and computes the first labelling on one thread; it is
  // joined before the first evaluation, which runs on every thread.
  // Internally, vertices and faces are renumbered along a space-filling curve (see
  // Spatial_renumbering): the evolution's bounded runs then read nearby memory.  Armadillo after
  // one Loop subdivision -> 2,500: iterations -9 %.  Every index below is a renumbered one; the
  // results go out by descriptor.
  const auto input_vim = CGAL::get_initialized_vertex_index_map(tm_in, np_in);
  const auto input_fim = CGAL::get_initialized_face_index_map(tm_in, np_in);
  (void)CGAL::get_initialized_halfedge_index_map(tm_in);
  const Vpm vpm = choose_parameter(get_parameter(np_in, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm_in));
  const Gt gt = choose_parameter<Gt>(get_parameter(np_in, CGAL::internal_np::geom_traits));
  const internal::Spatial_renumbering renumbering =
    internal::spatial_renumbering(tm_in, input_vim, input_fim, internal::vertex_points(tm_in, input_vim, nv, vpm));
  const internal::Renumbered_index_map<std::remove_const_t<decltype(input_vim)> > vim(input_vim, renumbering.vertex_rank);
  const internal::Renumbered_index_map<std::remove_const_t<decltype(input_fim)> > fim(input_fim, renumbering.face_rank);
  const auto np_renumbered = np_in.vertex_index_map(vim).face_index_map(fim);
  std::unique_ptr<Triangulation> triangulation;
  std::exception_ptr triangulation_failure;
  auto build_triangulation = [&]() {
    try { triangulation.reset(new Triangulation(tm_in, np_renumbered)); }   // checks that the mesh is made of triangles
    catch(...) { triangulation_failure = std::current_exception(); }
  };
  typedef internal::Projected_relaxation<TriangleMesh, Vpm, Gt> Relaxation;
  std::unique_ptr<Relaxation> relaxation;
  std::exception_ptr relaxation_failure;
  auto build_relaxation = [&]() { relaxation.reset(new Relaxation(tm_in, vpm)); };
  std::promise<void> triangulation_ready;
  std::future<void> triangulation_built = triangulation_ready.get_future();
  std::atomic<bool> abandoned(false);   // this thread failed: no search trees needed
  std::thread helper;
  if(threads > 1)
    helper = std::thread([&]() {
      build_triangulation();
      triangulation_ready.set_value();
      if(relaxation_steps == 0 || triangulation_failure || abandoned.load()) return;
      try { build_relaxation(); } catch(...) { relaxation_failure = std::current_exception(); }
    });
  else {
    build_triangulation();
    if(triangulation_failure) std::rethrow_exception(triangulation_failure);
  }
  // (on every way out, the helper is joined first: a joinable std::thread must not be destroyed)
  struct Helper_guard
  {
    std::thread& thread;
    std::atomic<bool>& abandoned;
    ~Helper_guard() { abandoned.store(true); if(thread.joinable()) thread.join(); }
  } helper_guard{helper, abandoned};
  auto join_triangulation = [&]() {
    if(helper.joinable()) triangulation_built.wait();   // (after a failure it builds no trees)
    if(triangulation_failure) std::rethrow_exception(triangulation_failure);
  };
  std::vector<internal::Index> samples;
  internal::Vertex_rings rings;
  std::vector<vertex_descriptor> vertex_of(nv);
  try {
    for(vertex_descriptor v : vertices(tm_in)) vertex_of[std::size_t(get(vim, v))] = v;
    rings = internal::build_vertex_rings(tm_in, vim, nv, vpm, gt);
    // (with other edge lengths for the geodesics than the points', straight lines bound nothing)
    if constexpr(CGAL::parameters::is_default_parameter<CGAL_NP_CLASS_1, internal_np::edge_length_map_t>::value)
      rings.point = internal::vertex_points(tm_in, vim, nv, vpm);

    // ---- initial samples
    const auto t_sampling = std::chrono::steady_clock::now();
    {
      std::vector<char> chosen(nv, 0);
      auto take = [&](std::size_t i) { if(!chosen[i]) { chosen[i] = 1; samples.push_back(internal::Index(i)); } };
      if constexpr(!CGAL::parameters::is_default_parameter<CGAL_NP_CLASS_1, internal_np::initial_samples_t>::value) {
        for(vertex_descriptor v : get_parameter_reference(np_in, internal_np::initial_samples)) {
          const std::size_t i = std::size_t(get(vim, v));
          if(i >= nv || vertex_of[i] != v)
            throw std::invalid_argument("isotropic simplification: an initial sample is not a vertex of the mesh");
          take(i);
        }
        if(samples.empty()) throw std::invalid_argument("isotropic simplification: the set of initial samples is empty");
      } else {
        if(wanted < 1 || wanted > nv)
          throw std::invalid_argument("isotropic simplification: the number of vertices must be in [1, " +
                                      std::to_string(nv) + "], got " + std::to_string(wanted));
        // border loops first: vertices about one output edge apart, at least three a loop
        double area = 0;
        for(auto f : faces(tm_in)) {
          const auto h = halfedge(f, tm_in);
          area += std::sqrt(CGAL::to_double(gt.compute_squared_area_3_object()(
            get(vpm, source(h, tm_in)), get(vpm, target(h, tm_in)), get(vpm, target(next(h, tm_in), tm_in)))));
        }
        const double spacing = std::sqrt(2 * area / (std::sqrt(3.) * double(wanted)));
        std::vector<double> loop_lengths;
        const auto loops = internal::border_loops(tm_in, vim, vpm, gt, loop_lengths);
        for(std::size_t l = 0; l < loops.size() && samples.size() < wanted; ++l) {
          const std::size_t n = loops[l].size();
          std::size_t k = std::size_t(std::lround(loop_lengths[l] / (spacing > 0 ? spacing : 1)));
          k = (std::min)(n, (std::max)(k, std::size_t(3)));
          for(std::size_t q = 0; q < k && samples.size() < wanted; ++q) take(loops[l][(q * n) / k]);
        }
        if(strategy == Sampling_strategy::FARTHEST_POINT) {
          if(samples.empty()) {   // a first vertex at random (by area)
            CGAL::Random rnd(choose_parameter(get_parameter(np_in, CGAL::internal_np::random_seed), 0u));
            for(vertex_descriptor v : internal::gd_random_vertices(tm_in, 1, np_in, rnd)) take(std::size_t(get(vim, v)));
          }
          internal::edge_farthest_point_sampling(rings.begin, rings.ring, rings.length, wanted, samples);
        } else {
          CGAL::Random rnd(choose_parameter(get_parameter(np_in, CGAL::internal_np::random_seed), 0u));
          const std::size_t draws = (std::min)(nv, wanted + std::size_t(std::count(rings.border_vertex.begin(),
                                                                                   rings.border_vertex.end(), 1)));
          for(vertex_descriptor v : internal::gd_random_vertices(tm_in, draws, np_in, rnd)) {
            if(samples.size() == wanted) break;
            const std::size_t i = std::size_t(get(vim, v));
            if(!rings.border_vertex[i]) take(i);
          }
        }
      }
    }
    result.seconds_sampling = internal::seconds_since(t_sampling);
  } catch(...) {
    join_triangulation();   // (its error first)
    throw;
  }
  join_triangulation();
  Triangulation& dt = *triangulation;
  result.initial_samples = samples.size();

  // ---- evolution
  internal::Evolution_rule rule;
  if(mode == Evolution_mode::IMPROVED) {
    // measured on bunny00 -> 2000 (see the manual): the pull towards the mean length and the
    // independent moves stop the paper's oscillation; a 2-ring costs more for no gain
    rule.ring_depth = 1;
    rule.length_pull = 1;
    rule.independent_moves = true;
  }
  internal::Sample_evolution evolution(dt.geodesic_distances().engine().mesh(), rings, threads,
                                       internal::Geodesic_Delaunay_labelling_access::vertex_components(dt),
                                       internal::Geodesic_Delaunay_labelling_access::number_of_components(dt));
  std::vector<vertex_descriptor> sample_vertices;
  std::vector<std::pair<std::size_t, std::size_t> > pairs;
  // the labelling, and the Delaunay neighbour pairs straight from it (the dual's validity checks
  // run once, at the end)
  // (after the first, only where samples moved: late iterations move a few percent of them)
  std::vector<std::pair<std::size_t, vertex_descriptor> > moves;
  // the Delaunay neighbour pairs: the labels at the two ends of a mesh edge
  // (vertex i of the rings is the triangulation's vertex i)
  auto pairs_from_labels = [&]() {
    evolution.pairs_from_labels(internal::Geodesic_Delaunay_labelling_access::labels(dt), Triangulation::no_sample(), pairs);
  };
  auto relabel = [&]() {
    const auto t0 = std::chrono::steady_clock::now();
    if(dt.number_of_samples() == samples.size()) {
      moves.clear();
      for(std::size_t i = 0; i < samples.size(); ++i)
        if(dt.samples()[i] != vertex_of[samples[i]]) moves.emplace_back(i, vertex_of[samples[i]]);
      dt.move_samples(moves);
    } else {
      sample_vertices.clear();
      for(internal::Index i : samples) sample_vertices.push_back(vertex_of[i]);
      dt.set_samples(sample_vertices);
    }
    pairs_from_labels();
    result.seconds_labelling += internal::seconds_since(t0);
  };
  // After a move, the labelling straight from the candidate runs when they certify it (see
  // Sample_evolution::label_from_runs(): the same nearest distances as a propagation, exact);
  // otherwise by propagation.  The runs are those the next evaluation needs anyway, planned
  // with the old Delaunay pairs, on every thread.  Once the runs could not certify a labelling,
  // the later ones propagate on one thread while the others start the runs.
  std::vector<double> run_distance;
  std::vector<std::size_t> run_label, run_sample_index;
  bool runs_may_certify = true;
  auto relabel_after_moves = [&]() {
    if(!runs_may_certify) {
      result.seconds_candidates += evolution.prefetch(samples, pairs, rule, relabel);
      return;
    }
    result.seconds_candidates += evolution.prefetch(samples, pairs, rule, []() {});
    const auto t0 = std::chrono::steady_clock::now();
    if(dt.number_of_samples() == samples.size() &&
       evolution.label_from_runs(samples, run_distance, run_label, Triangulation::no_sample())) {
      run_sample_index.assign(samples.begin(), samples.end());
      internal::Geodesic_Delaunay_labelling_access::assign(dt, run_sample_index, run_distance, run_label);
      ++result.labellings_from_runs;
      pairs_from_labels();
      result.seconds_labelling += internal::seconds_since(t0);
    } else {
      runs_may_certify = false;
      relabel();
    }
  };

  auto evaluate = [&]() {
    const auto t0 = std::chrono::steady_clock::now();
    internal::Sample_evolution::Step step = evolution.evaluate(samples, pairs, rule);
    result.seconds_candidates += internal::seconds_since(t0);
    result.propagations += step.runs;
    result.reused_propagations += step.reused;
    result.max_relative_deviation.push_back(step.max_relative_deviation);
    result.mean_relative_deviation.push_back(step.mean_relative_deviation);
    return step;
  };

  const auto t_initial = std::chrono::steady_clock::now();
  relabel();
  if(helper.joinable()) helper.join();   // the search trees are built (or failed)
  if(relaxation_failure) std::rethrow_exception(relaxation_failure);
  internal::Sample_evolution::Step step = evaluate();
  result.seconds_initial_triangulation = internal::seconds_since(t_initial);
  bool go_on = internal::call_visitor(visitor, result);
  // IMPROVED outputs the iterate of smallest mean deviation whose largest deviation is within 5 %
  // of the run's smallest (see Best_iterate: the moves are local, so an iteration can raise the
  // largest deviation somewhere); PAPER the last one
  const bool choose_best = mode != Evolution_mode::PAPER;
  internal::Best_iterate best(1.05);
  if(choose_best)
    best.offer(0, step.max_relative_deviation, step.mean_relative_deviation, samples);
  while(go_on && result.iterations < max_iterations && !(step.max_relative_deviation < tolerance)) {
    const auto t_iteration = std::chrono::steady_clock::now();
    const std::size_t moved = evolution.apply(samples, step, rule.independent_moves);
    if(moved == 0) break;
    relabel_after_moves();
    step = evaluate();
    ++result.iterations;
    result.moved_samples.push_back(moved);
    result.seconds_per_iteration.push_back(internal::seconds_since(t_iteration));
    if(choose_best)
      best.offer(result.iterations, step.max_relative_deviation, step.mean_relative_deviation, samples);
    go_on = internal::call_visitor(visitor, result);
  }
  result.cancelled = !go_on;
  result.output_iteration = result.iterations;
  if(choose_best && best.chosen().iteration != result.iterations) {
    result.output_iteration = best.chosen().iteration;
    samples = best.chosen().samples;
    relabel();
  }

  // An interior sample whose cell reaches the border would become a border vertex of the output
  // off the input's border: it moves to the border vertex of its cell nearest to it (one not held).
  if(!result.cancelled) {
    std::vector<internal::Index> border_target(samples.size(), internal::null_index);
    std::vector<double> best(samples.size(), std::numeric_limits<double>::infinity());
    std::vector<char> held(nv, 0);
    for(internal::Index v : samples) held[v] = 1;
    for(std::size_t v = 0; v < nv; ++v) {
      if(!rings.border_vertex[v] || held[v]) continue;
      const std::size_t l = dt.label(vertex_of[v]);
      if(l >= samples.size() || rings.border_vertex[samples[l]]) continue;
      const double d = CGAL::to_double(dt.distance(vertex_of[v]));
      if(d < best[l]) { best[l] = d; border_target[l] = internal::Index(v); }
    }
    std::size_t snapped = 0;
    for(std::size_t i = 0; i < samples.size(); ++i) {
      const internal::Index t = border_target[i];
      if(t == internal::null_index || held[t] == 2) continue;
      held[t] = 2;
      samples[i] = t;
      ++snapped;
    }
    if(snapped > 0) relabel();
    result.samples_moved_to_the_border = snapped;
  }

  // ---- repair and output
  const auto t_repair = std::chrono::steady_clock::now();
  if(!dt.is_valid()) result.samples_added_by_repair = dt.repair();
  result.valid = dt.is_valid();
  result.seconds_repair = internal::seconds_since(t_repair);

  const auto t_extract = std::chrono::steady_clock::now();
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor out_vertex;
  // (output vertex, input vertex of its sample), for the border's tracks and the fit to the
  // input; a map the caller passed in `np_out` is written from them
  std::vector<std::pair<out_vertex, vertex_descriptor> > origins;
  const bool fitting = fit && relaxation_steps > 0;
  if(relaxation_steps > 0) {
    dt.extract(tm_out, np_out.vertex_to_vertex_map(internal::Origin_recorder<out_vertex, vertex_descriptor>{&origins}));
    if constexpr(!CGAL::parameters::is_default_parameter<CGAL_NP_CLASS_2, CGAL::internal_np::vertex_to_vertex_map_t>::value) {
      auto user_map = get_parameter(np_out, CGAL::internal_np::vertex_to_vertex_map);
      for(const auto& o : origins) put(user_map, o.first, o.second);
    }
  } else {
    dt.extract(tm_out, np_out);
  }
  result.seconds_extraction = internal::seconds_since(t_extract);
  typedef typename CGAL::GetVertexPointMap<PolygonMesh, CGAL_NP_CLASS_2>::type Out_vpm;
  Out_vpm out_vpm = choose_parameter(get_parameter(np_out, CGAL::internal_np::vertex_point),
                                     get_property_map(CGAL::vertex_point, tm_out));
  const auto t_relax = std::chrono::steady_clock::now();
  if(relaxation_steps > 0 && !faces(tm_out).empty()) {
    if(!relaxation) build_relaxation();
    const Relaxation& r = *relaxation;
    // the output's border vertices on the input's border loops, which they may slide along
    internal::Border_tracks<Gt, PolygonMesh> tracks;
    {
      std::vector<double> loop_lengths;
      const auto loops = internal::border_loops(tm_in, vim, vpm, gt, loop_lengths);
      const std::size_t none = std::numeric_limits<std::size_t>::max(), pinched = none - 1;
      std::vector<std::pair<std::size_t, std::size_t> > place_of(nv, {none, 0});
      for(std::size_t l = 0; l < loops.size(); ++l) {
        std::vector<typename Gt::Point_3> points;
        for(std::size_t k = 0; k < loops[l].size(); ++k) {
          const std::size_t i = loops[l][k];
          points.push_back(get(vpm, vertex_of[i]));
          place_of[i] = place_of[i].first == none ? std::make_pair(l, k) : std::make_pair(pinched, k);
        }
        tracks.add_loop(points);
      }
      for(const auto& o : origins) {
        if(!CGAL::is_border(o.first, tm_out)) continue;
        const auto& p = place_of[std::size_t(get(vim, o.second))];
        if(p.first < pinched) tracks.attach(o.first, p.first, p.second);
      }
      tracks.finish(tm_out);
    }
    auto squared_distance_to_input = [&r](const typename Gt::Point_3& p) {
      return r.squared_distance_to_input(p);
    };
    // flips whose new edge passes through another part of the surface are undone (see
    // undo_intersecting_flips(): their guards are local)
    std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> flipped;
    auto keep_flips = [&](std::size_t flips) {
      if(flips > 0) flips -= internal::undo_intersecting_flips(tm_out, out_vpm, Gt(), flipped);
      flipped.clear();
      result.flips += flips;
      return flips;
    };
    for(std::size_t k = 0; k < relaxation_steps; ++k) {
      keep_flips(internal::valence_flips(tm_out, out_vpm, 10, Gt(), squared_distance_to_input, &flipped));
      r.step(tm_out, out_vpm);
    }
    // then the worst triangles alone (measured on bunny00, armadillo, refined_elephant -> 2,000
    // and bunny00 -> 5,000: smallest angle 17-26 degrees before, 31-34 after, the Hausdorff
    // distance unchanged or lower): flips that raise the smallest angle of the two triangles
    // of an edge under 35 degrees, then the vertices of the triangles short of Q 0.6 or 30
    // degrees (with a 10 % margin) moved on the input to where their star is best
    const double degree = std::acos(-1.) / 180;
    keep_flips(internal::angle_flips(tm_out, out_vpm, 10, Gt(), squared_distance_to_input, 35 * degree, 0.5 * degree, &flipped));
    // (8 passes at most, each only after one that moved: with 4, three triangles of armadillo ->
    // 2,000 seed 2 were still climbing at Q 0.58, and Qmin stayed at 0.62-0.64 on three others);
    // first the border vertices along the input's border (see
    // internal::raise_worst_border_triangles(): mech-holes-shark -> 400, smallest angle 18.5 ->
    // 29.3 degrees, stanford-bunny -> 5,000 10.0 -> 21.3), then the interior ones
    auto raise_worst_triangles_border_first = [&]() {
      result.border_slides += internal::raise_worst_border_triangles(tm_out, out_vpm, tracks, 1.1, 8, 0.05, 0.2, 0.25);
      r.raise_worst_triangles(tm_out, out_vpm, 1.1, 8, 0.05, 0.25);
    };
    raise_worst_triangles_border_first();
    // needles the moves could not open (seen at a small hole of stanford-bunny -> 5,000: a
    // border vertex of valence 2 whose one triangle kept Q 0.21 and 10 degrees, its flip
    // refused by the 1 % guard for a new edge 0.04 % of the diagonal from the input): edges of
    // a triangle under 15 degrees flipped with valence_3_flips()' looser 5 % guard, then the
    // worst triangles treated again (mech-holes-shark -> 300: smallest angle 13.4 -> 30.5
    // degrees, blobby_3cc -> 1,000 7.1 -> 29.5; with all edges under 35 degrees instead,
    // Laurana50k -> 2,000 went from 0.486 to 0.56-0.58 % in Hausdorff distance, either guard)
    if(keep_flips(internal::angle_flips(tm_out, out_vpm, 10, Gt(), squared_distance_to_input, 15 * degree, 0.5 * degree, &flipped, 0.05)) > 0)
      raise_worst_triangles_border_first();
    // the mean shape: uniform tangential relaxation within 5 % of a mean edge of the input (see
    // Projected_relaxation::umbrella_relaxation()), then the worst triangles again.  Measured on
    // 13 inputs (bunny00, armadillo, refined_elephant -> 2,000, bunny00 -> 5,000, stanford-bunny
    // -> 5,000 and eight of ../shared/meshes, one thread), with a 2 % guard, one run each: Qavg
    // +0.006 to +0.020 (mean 0.8728 -> 0.8840), the edge-length CV +0.004 on average, the
    // certified Hausdorff distance 0.81 to 1.08 times what it was (0.982 on average; it moves
    // either way with any small change of the shapes), Qmin within 0.007 or higher.  5 % instead
    // of 2 %, over two sets of six runs per input (seeds and vertex counts): mean Qavg +0.0037
    // both times, the Hausdorff distance 0.994 and 0.985 times (geometric mean over the inputs),
    // as many runs of the closed inputs under Qmin 0.6 (0 and 2 of 48); 10 % gave +0.0062 and
    // 0.977, but 2 such runs of 48 where 2 % had none (benchmark/README.md, session 23)
    if(r.umbrella_relaxation(tm_out, out_vpm, 10, 0.05) > 0) raise_worst_triangles_border_first();
    // and a last sweep for the mean shape and even edge lengths, away from creases (measured
    // on the same four: Qavg +0.008 to +0.010, the Hausdorff distance within 0.001 % of the
    // diagonal)
    r.improve_shapes(tm_out, out_vpm, 3., 0.02, 0.25, 1.1, 30 * degree);
    // an interior vertex left with valence 3 in a flat part cannot have a good star (Q <= 0.46
    // there): it gets a fourth edge, and the worst triangles are treated again.  Done last and
    // only where such a star is left (flipping them before the relaxation instead changed the
    // later steps' course: on four seeds of armadillo -> 2,000 once Q 0.38 was left)
    const std::size_t valence_3 = keep_flips(internal::valence_3_flips(tm_out, out_vpm, Gt(), squared_distance_to_input, &flipped));
    if(valence_3 > 0) r.raise_worst_triangles(tm_out, out_vpm, 1.1, 8, 0.05, 0.25);
    // last, the output moved across the input (see internal::fit_to_input()): each input vertex
    // is matched from the output vertex of its cell's sample
    if(fitting) {
      std::vector<out_vertex> out_of_input(nv, boost::graph_traits<PolygonMesh>::null_vertex());
      for(const auto& o : origins) out_of_input[std::size_t(get(vim, o.second))] = o.first;
      std::vector<typename Gt::Point_3> points(nv);
      std::vector<out_vertex> start(nv, boost::graph_traits<PolygonMesh>::null_vertex());
      for(std::size_t i = 0; i < nv; ++i) {
        points[i] = get(vpm, vertex_of[i]);
        const std::size_t l = dt.label(vertex_of[i]);
        if(l < dt.number_of_samples()) start[i] = out_of_input[std::size_t(get(vim, dt.samples()[l]))];
      }
      result.fitted_vertices = internal::fit_to_input(tm_out, out_vpm, Gt(), points, start, threads, 0.7, 0.25, 1.1);
      // then the largest distances left, at rims and tips, lowered by local moves (see
      // internal::lower_deviation_peaks()); it measures the input at its vertices and inside
      // the faces (`triangles`) where the output may be farther than from their corners
      std::vector<std::array<std::size_t, 3> > triangles;
      triangles.reserve(num_faces(tm_in));
      for(auto f : faces(tm_in)) {
        const auto h = halfedge(f, tm_in);
        triangles.push_back({std::size_t(get(vim, source(h, tm_in))), std::size_t(get(vim, target(h, tm_in))),
                             std::size_t(get(vim, target(next(h, tm_in), tm_in)))});
      }
      result.peak_moves = internal::lower_deviation_peaks(tm_out, out_vpm, Gt(), points, start, triangles, r, tracks, threads,
                                                          0.8, 4, 1.1, 0.25, 0.5);
    }
  }
  result.seconds_relaxation = internal::seconds_since(t_relax);
  // the output's own defects, reported (see Isotropic_simplification_result::self_intersecting;
  // bunny00 -> 2,000: 5 ms)
  {
    typedef typename CGAL::Kernel_traits<typename boost::property_traits<Out_vpm>::value_type>::Kernel Out_kernel;
    const auto out_np = CGAL::parameters::vertex_point_map(out_vpm).geom_traits(Out_kernel());
    for(auto f : faces(tm_out))
      if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, tm_out, out_np)) ++result.degenerate_faces;
    result.self_intersecting = CGAL::Polygon_mesh_processing::does_self_intersect(tm_out, out_np);
  }
  result.seconds_total = internal::seconds_since(t_start);
  return result;
}

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_H
