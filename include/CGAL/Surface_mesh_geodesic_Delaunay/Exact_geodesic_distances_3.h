// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_3_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_3_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh_from_face_graph.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Xin_Wang_propagation.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/range/has_range_iterator.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDistances
 *
 * \brief computes exact polyhedral geodesic distances on a triangle mesh from a
 * set of sources (vertices or points in faces), with the Xin-Wang improvement
 * of the Chen-Han algorithm run from all sources at once.
 *
 * Every vertex learns its distance to, and the index of, its nearest source:
 * the geodesic Voronoi labelling of the vertices.  The class keeps the mesh's
 * intrinsic data and the propagation, so that sources can be changed and
 * point distances and shortest paths queried repeatedly.  The propagation runs
 * lazily, at the first query after a change.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexPointMap a model of `ReadablePropertyMap` with key
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value `GeomTraits::Point_3`;
 *         `CGAL::Default` selects the internal point map of `TriangleMesh`
 * \tparam GeomTraits a model of `GeodesicTraits_3`; `CGAL::Default` selects the
 *         kernel of the point type
 *
 * Sources get consecutive indices in the order they are added, starting at 0;
 * `nearest_source()` reports these indices.  Distances of unreachable vertices
 * (another connected component, or beyond the stop radius) are `+infinity` and
 * their nearest source is `no_source()`.
 */
template <class TriangleMesh, class VertexPointMap = Default, class GeomTraits = Default>
class Exact_geodesic_distances_3
{
  // one assertion a line: Boost names them by line number
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_FACE_LIST_GRAPH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_HALFEDGE_LIST_GRAPH(TriangleMesh);

  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  /// \name Types
  /// @{

  /// vertex descriptor of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// halfedge descriptor of the mesh
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  /// face descriptor of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;

  /// the vertex point map
  typedef typename Default::Get<
    VertexPointMap,
    typename boost::property_map<TriangleMesh, vertex_point_t>::const_type>::type Vertex_point_map;
  /// the geometric traits
  typedef typename Default::Get<
    GeomTraits,
    typename Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type
    Geom_traits;
  /// number type of the traits (distances are computed in `double`)
  typedef typename Geom_traits::FT FT;
  /// point type of the traits
  typedef typename Geom_traits::Point_3 Point_3;

  /// a point of the surface: a face and the barycentric weights of its vertices
  /// `source(halfedge(f))`, `target(halfedge(f))`, `target(next(halfedge(f)))`
  /// (the convention of `CGAL::Polygon_mesh_processing::Face_location`)
  typedef std::pair<face_descriptor, std::array<FT, 3> > Face_location;

  /// @}

#ifndef DOXYGEN_RUNNING
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(Vertex_point_map, vertex_descriptor);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_TYPE(Vertex_point_map, Point_3, "vertex_point_map");
#endif

  /// the index reported for vertices that no source reaches
  static constexpr std::size_t no_source() { return std::numeric_limits<std::size_t>::max(); }

  /*!
   * builds the intrinsic data of `tm` (edge lengths, corner angles, saddle flags).
   * `tm` must stay unchanged while the object is used.
   *
   * \cgalNamedParamsBegin
   *   \cgalParamNBegin{vertex_point_map}
   *     \cgalParamDescription{the positions of the vertices}
   *     \cgalParamType{`Vertex_point_map`}
   *     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
   *   \cgalParamNEnd
   *   \cgalParamNBegin{geom_traits}
   *     \cgalParamDescription{an instance of the geometric traits}
   *     \cgalParamType{`Geom_traits`}
   *     \cgalParamDefault{`Geom_traits()`}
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
   *   \cgalParamNBegin{edge_length_map}
   *     \cgalParamDescription{the lengths of the edges, replacing the vertex points
   *       altogether (intrinsic input); `shortest_path_points()` still needs points}
   *     \cgalParamType{a model of `ReadablePropertyMap` with key `edge_descriptor` and a number type as value}
   *     \cgalParamDefault{the distances between the vertex points}
   *   \cgalParamNEnd
   * \cgalNamedParamsEnd
   *
   * \pre `tm` is a triangle mesh (checked: `std::invalid_argument` otherwise)
   */
  template <typename CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Exact_geodesic_distances_3(const TriangleMesh& tm,
                                      const CGAL_NP_CLASS& np = parameters::default_values())
    : m_tm(tm)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;

    m_gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
    m_vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm));
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    auto fim = CGAL::get_initialized_face_index_map(tm, np);

    // (that every face is a triangle is checked while building: std::invalid_argument)
    m_vertices.resize(num_vertices(tm));
    for(vertex_descriptor v : vertices(tm)) {
      const std::size_t i = get(vim, v);
      if(i >= m_vertices.size())
        throw std::invalid_argument("exact geodesics: vertex index map is not in [0, num_vertices)");
      m_vertices[i] = v;
    }
    // (the face index map's range is checked while building; the table of faces by index is
    // built at the first query that needs it)
    m_vertex_index = [vim](vertex_descriptor v) { return std::size_t(get(vim, v)); };
    m_face_index = [fim](face_descriptor f) { return std::size_t(get(fim, f)); };

    build(tm, vim, fim, np, std::integral_constant<bool, !is_default_parameter<CGAL_NP_CLASS,
                                                         internal_np::edge_length_map_t>::value>());
    m_engine.reset(new internal::Xin_Wang_propagation(m_mesh));
  }

  /// \name Sources
  /// @{

  /// adds a vertex source and returns its index
  std::size_t add_source(vertex_descriptor v)
  {
    const std::size_t i = m_number_of_sources;
    m_engine->add_vertex_source(internal::Index(checked_vertex_index(v)), internal::Index(i));
    ++m_number_of_sources;
    return i;
  }

  /// adds a source at a point of a face (also on an edge or at a vertex) and returns its index
  /// \pre the weights are non-negative and sum to 1 (within 1e-9)
  std::size_t add_source(const Face_location& loc)
  {
    const std::size_t i = m_number_of_sources;
    m_engine->add_face_source(internal::Index(checked_face_index(loc.first)),
                              CGAL::to_double(loc.second[0]), CGAL::to_double(loc.second[1]),
                              CGAL::to_double(loc.second[2]), internal::Index(i));
    ++m_number_of_sources;
    return i;
  }

  /// adds a range of sources (vertices or `Face_location`s) and returns the index of the first
  template <class SourceRange>
  std::size_t add_sources(const SourceRange& sources)
  {
    const std::size_t first = m_number_of_sources;
    for(const auto& s : sources) add_source(s);
    return first;
  }

  /// removes all sources (and the stop radius and targets)
  void clear_sources()
  {
    m_engine->clear();
    m_number_of_sources = 0;
  }

  /// the number of sources added since construction or the last `clear_sources()`
  std::size_t number_of_sources() const { return m_number_of_sources; }

  /// stops the propagation at distance `r`: farther vertices get `+infinity`
  void set_max_distance(FT r) { m_engine->set_max_distance(CGAL::to_double(r)); }

  /// stops the propagation as soon as the distances of these vertices are final;
  /// the distances of other vertices not yet final are reported as `+infinity`
  template <class VertexRange>
  void set_target_vertices(const VertexRange& targets)
  {
    std::vector<internal::Index> t;
    for(vertex_descriptor v : targets) t.push_back(internal::Index(checked_vertex_index(v)));
    m_engine->set_target_vertices(std::move(t));
  }

  /// @}

  /// \name Queries
  /// @{

  /// runs the propagation if sources or bounds changed since the last run
  /// \pre at least one source was added
  void propagate() { run(false); }

  /// the geodesic distance from `v` to its nearest source
  FT distance(vertex_descriptor v)
  {
    propagate();
    return FT(m_engine->distance(internal::Index(checked_vertex_index(v))));
  }

  /// the index of the nearest source of `v`, or `no_source()`
  std::size_t nearest_source(vertex_descriptor v)
  {
    propagate();
    return as_source(m_engine->nearest_source(internal::Index(checked_vertex_index(v))));
  }

  /// the distance from `v` to its nearest source, and that source's index (or `no_source()`)
  std::pair<FT, std::size_t> distance_and_nearest_source(vertex_descriptor v)
  {
    return std::make_pair(distance(v), nearest_source(v));
  }

  /// the distance of a point of a face to its nearest source, and that source
  std::pair<FT, std::size_t> distance_and_nearest_source(const Face_location& loc)
  {
    run(true);
    double w[3];
    const internal::Index f = location_weights(loc, w);
    const auto r = m_engine->point_distance(f, w);
    return std::make_pair(FT(r.first), as_source(r.second));
  }

  /// writes the distance of every vertex in `vertex_distance_map`
  template <class VertexDistanceMap>
  void distances(VertexDistanceMap vertex_distance_map)
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexDistanceMap, vertex_descriptor);
    propagate();
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      put(vertex_distance_map, m_vertices[i], FT(m_engine->distance(internal::Index(i))));
  }

  /// writes the nearest source of every vertex in `nearest_source_map`
  template <class NearestSourceMap>
  void nearest_sources(NearestSourceMap nearest_source_map)
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(NearestSourceMap, vertex_descriptor);
    propagate();
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      put(nearest_source_map, m_vertices[i], as_source(m_engine->nearest_source(internal::Index(i))));
  }

  /*!
   * writes the shortest path from `v` back to its nearest source to `out`, as
   * `Face_location`s: first `v`, then each crossed edge and passed vertex, last
   * the source.  Nothing is written for an unreachable vertex.
   */
  template <class OutputIterator>
  OutputIterator shortest_path_locations(vertex_descriptor v, OutputIterator out)
  {
    run(true);
    return to_locations(m_engine->trace_back_from_vertex(internal::Index(checked_vertex_index(v))), out);
  }

  /// same as above, from a point of a face
  template <class OutputIterator>
  OutputIterator shortest_path_locations(const Face_location& loc, OutputIterator out)
  {
    run(true);
    double w[3];
    const internal::Index f = location_weights(loc, w);
    return to_locations(m_engine->trace_back(f, w), out);
  }

  /// the same paths as 3D points (`Point_3`), through the vertex point map
  template <class Query, class OutputIterator>
  OutputIterator shortest_path_points(const Query& q, OutputIterator out)
  {
    std::vector<Face_location> locs;
    shortest_path_locations(q, std::back_inserter(locs));
    for(const Face_location& l : locs) *out++ = point(l);
    return out;
  }

  /// the 3D point of a face location
  Point_3 point(const Face_location& loc) const
  {
    const halfedge_descriptor h = halfedge(loc.first, m_tm);
    return m_gt.construct_barycenter_3_object()(get(m_vpm, source(h, m_tm)), loc.second[0],
                                                get(m_vpm, target(h, m_tm)), loc.second[1],
                                                get(m_vpm, target(next(h, m_tm), m_tm)), loc.second[2]);
  }

  /// @}

#ifndef DOXYGEN_RUNNING
  // not documented: the internal propagation and its counters, for tests and benchmarks
  const internal::Xin_Wang_propagation& engine() const { return *m_engine; }
  // the engine's index of face f; `prepare_point_queries()` runs the propagation with windows
  internal::Index face_index(face_descriptor f) { return internal::Index(checked_face_index(f)); }
  void prepare_point_queries() { run(true); }
  const internal::Xin_Wang_propagation::Statistics& statistics() const { return m_engine->statistics(); }
#endif

private:
  // Windows are kept only once a point query or a path needs them.
  void run(bool need_windows)
  {
    if(m_number_of_sources == 0)
      throw std::invalid_argument("exact geodesics: no source was given");
    if(need_windows && !m_engine->windows_kept()) m_engine->set_keep_windows(true);
    if(m_engine->is_up_to_date()) return;
    m_engine->propagate();
  }

  template <class VIM, class FIM, class NP>
  void build(const TriangleMesh& tm, VIM vim, FIM fim, const NP&, std::false_type /*points*/)
  {
    auto sq = m_gt.compute_squared_distance_3_object();
    const Vertex_point_map vpm = m_vpm;
    internal::build_intrinsic_mesh(tm, vim, fim, [&](halfedge_descriptor h) {
      const double l2 = CGAL::to_double(sq(get(vpm, source(h, tm)), get(vpm, target(h, tm))));
      return std::sqrt(l2);
    }, m_mesh);
  }

  template <class VIM, class FIM, class NP>
  void build(const TriangleMesh& tm, VIM vim, FIM fim, const NP& np, std::true_type /*lengths*/)
  {
    auto elm = CGAL::parameters::get_parameter(np, internal_np::edge_length_map);
    typedef decltype(elm) Edge_length_map;
    typedef typename Graph_traits::edge_descriptor edge_descriptor;
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(Edge_length_map, edge_descriptor);
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_REAL_EMBEDDABLE(Edge_length_map, "edge_length_map");
    internal::build_intrinsic_mesh(tm, vim, fim, [&](halfedge_descriptor h) {
      return CGAL::to_double(get(elm, edge(h, tm)));
    }, m_mesh);
  }

  std::size_t checked_vertex_index(vertex_descriptor v) const
  {
    const std::size_t i = m_vertex_index(v);
    if(i >= m_vertices.size() || m_vertices[i] != v)
      throw std::invalid_argument("exact geodesics: the vertex is not a vertex of the mesh");
    return i;
  }

  // the faces by index, built at the first face query or face source (4 to 8 bytes a face
  // that runs from vertex sources do not need)
  const std::vector<face_descriptor>& faces_by_index()
  {
    if(m_faces.size() != num_faces(m_tm)) {
      m_faces.assign(num_faces(m_tm), face_descriptor());
      for(face_descriptor f : faces(m_tm)) {
        const std::size_t i = m_face_index(f);   // (in range: checked at build)
        if(i < m_faces.size()) m_faces[i] = f;
      }
    }
    return m_faces;
  }

  std::size_t checked_face_index(face_descriptor f)
  {
    const std::size_t i = m_face_index(f);
    const std::vector<face_descriptor>& faces = faces_by_index();
    if(i >= faces.size() || faces[i] != f)
      throw std::invalid_argument("exact geodesics: the face is not a face of the mesh");
    return i;
  }

  internal::Index location_weights(const Face_location& loc, double w[3])
  {
    const internal::Index f = internal::Index(checked_face_index(loc.first));
    double s = 0;
    for(int i = 0; i < 3; ++i) { w[i] = CGAL::to_double(loc.second[i]); s += w[i]; }
    if(!(std::abs(s - 1) <= 1e-9) || w[0] < -1e-9 || w[1] < -1e-9 || w[2] < -1e-9)
      throw std::invalid_argument("exact geodesics: barycentric coordinates must be non-negative and sum to 1");
    return f;
  }

  static std::size_t as_source(internal::Index l)
  {
    return l == internal::null_index ? no_source() : std::size_t(l);
  }

  template <class OutputIterator>
  OutputIterator to_locations(const std::vector<internal::Surface_point>& path, OutputIterator out)
  {
    const std::vector<face_descriptor>& faces = faces_by_index();
    for(const internal::Surface_point& p : path) {
      std::array<FT, 3> w = {{FT(0), FT(0), FT(0)}};
      switch(p.kind) {
      case internal::Surface_point::VERTEX: {
        // any face around the vertex
        const vertex_descriptor v = m_vertices[p.element];
        halfedge_descriptor h = halfedge(v, m_tm);
        if(is_border(h, m_tm)) h = opposite(next(h, m_tm), m_tm);
        const face_descriptor f = face(h, m_tm);
        halfedge_descriptor k = halfedge(f, m_tm);
        for(int i = 0; i < 3; ++i, k = next(k, m_tm))
          if(source(k, m_tm) == v) w[i] = FT(1);
        *out++ = Face_location(f, w);
        break;
      }
      case internal::Surface_point::EDGE: {
        const internal::Index f = internal::Intrinsic_mesh::face(p.element);
        const int i = int(p.element % 3);
        w[i] = FT(1 - p.a);
        w[(i + 1) % 3] = FT(p.a);
        *out++ = Face_location(faces[f], w);
        break;
      }
      case internal::Surface_point::FACE:
        w[0] = FT(p.a); w[1] = FT(p.b); w[2] = FT(p.c);
        *out++ = Face_location(faces[p.element], w);
        break;
      }
    }
    return out;
  }

  const TriangleMesh& m_tm;
  Geom_traits m_gt;
  Vertex_point_map m_vpm;
  std::vector<vertex_descriptor> m_vertices;  // by index
  std::vector<face_descriptor> m_faces;       // by index (see faces_by_index())
  std::function<std::size_t(vertex_descriptor)> m_vertex_index;
  std::function<std::size_t(face_descriptor)> m_face_index;
  internal::Intrinsic_mesh m_mesh;
  std::unique_ptr<internal::Xin_Wang_propagation> m_engine;
  std::size_t m_number_of_sources = 0;
};

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_EXACT_GEODESIC_DISTANCES_3_H
