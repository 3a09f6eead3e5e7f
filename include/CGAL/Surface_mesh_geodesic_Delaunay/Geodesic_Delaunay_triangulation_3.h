// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_3_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_3_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/Exact_geodesic_distances_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Geodesic_Delaunay_combinatorics.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Geodesic_Voronoi_edges.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Polygon_soup_check.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/concept_checks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/named_params_helpers.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal {

// an output vertex point map that also records, in order, the vertices it is written for
// (polygon_soup_to_polygon_mesh() writes the i-th point to the i-th new vertex)
template <class Base, class Vertex>
struct GD_recording_point_map
{
  typedef Vertex key_type;
  typedef typename boost::property_traits<Base>::value_type value_type;
  typedef value_type reference;
  typedef boost::writable_property_map_tag category;
  Base base;
  std::vector<Vertex>* record;
  friend void put(const GD_recording_point_map& m, const key_type& k, const value_type& p)
  {
    put(m.base, k, p);
    m.record->push_back(k);
  }
};

// records which soup point duplicates which (orient_polygon_soup())
struct GD_orientation_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::vector<std::size_t>* origin;
  void duplicated_vertex(std::size_t v1, std::size_t v2)
  {
    if(origin->size() <= v2) origin->resize(v2 + 1, gd_none);
    (*origin)[v2] = (*origin)[v1];
  }
};

template <class NP>
struct GD_has_vertex_to_vertex_map
  : std::integral_constant<bool, !CGAL::parameters::is_default_parameter<NP, CGAL::internal_np::vertex_to_vertex_map_t>::value>
{};

// gives the evolution's labelling to a triangulation, and its components (defined after the class)
struct Geodesic_Delaunay_labelling_access;

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunayDelaunay
 *
 * \brief the geodesic Voronoi diagram of vertex samples on a triangle mesh, and its dual,
 * the geodesic Delaunay triangulation, with a validity check and a repair.
 *
 * The labelling comes from the exact multi-source propagation of
 * `Exact_geodesic_distances_3`: every vertex gets the index (in the order of the samples) of
 * its nearest sample.  The cell of a sample is the union of the barycentric dual regions of
 * the vertices it labels.  The dual follows from the labels:
 * - two samples are *neighbours* (a Delaunay edge) when a mesh edge joins their cells; the edge
 *   is a *border* edge when a border edge of the mesh joins them;
 * - a mesh face whose three vertices have three different labels marks a Voronoi vertex and
 *   gives one dual triangle, oriented like the face (edge-adjacent faces with the same three
 *   labels are one Voronoi vertex: their orientations are summed);
 * - where four or more cells meet around a mesh vertex and the rule above leaves a hole in the
 *   dual, the hole is triangulated in the cyclic order of its labels;
 * - connected components of the mesh are independent.
 *
 * The dual is a triangulation of the same surface when the closed-ball property holds.  It is
 * checked and reported as data: every cell connected and a topological disk meeting the border
 * in at most one arc, every pair of neighbours sharing one connected boundary, and, per
 * component, the dual a 2-manifold with the input's Euler characteristic and number of border
 * loops.  `repair()` inserts samples (the farthest vertex of each offending cell) until the dual
 * is valid.  A vertex where several fans of faces meet (a bow tie) lies in a cell that is not a
 * disk whatever the samples: such a mesh stays invalid, however many samples `repair()` adds;
 * split those vertices first (`CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices()`).
 *
 * Samples added with `add_sample()` relabel only the vertices they win: one propagation from
 * the new sample on the current distance field, whose windows stop wherever an older sample is
 * no farther (about the cost of the new cell).  Results are computed lazily at the first query
 * after a change.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
 * \tparam VertexPointMap a model of `ReadablePropertyMap` with key
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value `GeomTraits::Point_3`;
 *         `CGAL::Default` selects the internal point map of `TriangleMesh`
 * \tparam GeomTraits a model of `GeodesicTraits_3`; `CGAL::Default` selects the kernel of the point type
 *
 * \sa `geodesic_Delaunay_triangulation()`, `geodesic_Voronoi_labelling()`
 */
template <class TriangleMesh, class VertexPointMap = Default, class GeomTraits = Default>
class Geodesic_Delaunay_triangulation_3
{
  friend struct internal::Geodesic_Delaunay_labelling_access;

  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_FACE_LIST_GRAPH(TriangleMesh);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_HALFEDGE_LIST_GRAPH(TriangleMesh);

  typedef boost::graph_traits<TriangleMesh> Graph_traits;

public:
  /// \name Types
  /// @{

  /// the exact geodesic distances used for the labelling and the edge lengths
  typedef Exact_geodesic_distances_3<TriangleMesh, VertexPointMap, GeomTraits> Geodesic_distances;
  /// vertex descriptor of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  /// face descriptor of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;
  /// the vertex point map
  typedef typename Geodesic_distances::Vertex_point_map Vertex_point_map;
  /// the geometric traits
  typedef typename Geodesic_distances::Geom_traits Geom_traits;
  /// number type
  typedef typename Geom_traits::FT FT;
  /// point type
  typedef typename Geom_traits::Point_3 Point_3;
  /// a Delaunay edge: two sample indices, the smaller first
  typedef std::pair<std::size_t, std::size_t> Edge;
  /// a dual triangle: three sample indices, oriented like the mesh faces it comes from
  typedef std::array<std::size_t, 3> Triangle;

  /// why a cell fails the closed-ball property
  enum Cell_defect_kind {
    EMPTY_CELL,                 ///< the sample labels no vertex, not even its own (e.g. a repeated sample)
    DISCONNECTED_CELL,          ///< the cell has several connected pieces (`value`: how many)
    CELL_NOT_A_DISK,            ///< the cell is connected but not a disk (`value`: its Euler characteristic)
    CELL_BORDER_NOT_ONE_ARC     ///< the cell meets the mesh border in several arcs or a whole loop (`value`: how many)
  };

  /// a cell that fails the closed-ball property
  struct Cell_defect {
    std::size_t sample;         ///< the sample of the cell
    Cell_defect_kind kind;      ///< what is wrong
    long value;                 ///< a count or an Euler characteristic, see `Cell_defect_kind`
  };

  /// two neighbour cells whose common boundary is not one connected piece
  struct Pair_defect {
    std::size_t first;                ///< the smaller sample index
    std::size_t second;               ///< the larger sample index
    std::size_t boundary_components;  ///< the number of connected pieces of the common boundary
  };

  /// the topology of the dual restricted to one connected component of the input mesh
  struct Component_report {
    std::size_t samples;                ///< samples on this component
    long input_euler_characteristic;    ///< of the input component
    std::size_t input_border_loops;     ///< of the input component
    long dual_euler_characteristic;     ///< vertices - edges (Delaunay edges) + triangles of the dual
    std::size_t dual_border_loops;      ///< border loops of the dual
    std::size_t dual_components;        ///< connected components of the dual (1 when valid)
    std::size_t non_manifold_edges;     ///< dual edges without one (border) or two opposite triangles
    std::size_t non_manifold_vertices;  ///< samples whose link in the dual is not one path or cycle
    std::size_t isolated_samples;       ///< samples in no dual triangle
    std::size_t dangling_edges;         ///< Delaunay edges in no dual triangle
    bool valid;                         ///< samples present, a manifold of the input's topology
  };

  /// @}

#ifndef DOXYGEN_RUNNING
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(Vertex_point_map, vertex_descriptor);
  CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_TYPE(Vertex_point_map, Point_3, "vertex_point_map");
#endif

  /// the label of the vertices that no sample reaches (a component without samples)
  static constexpr std::size_t no_sample() { return std::numeric_limits<std::size_t>::max(); }

  /*!
   * builds the data of `tm` (intrinsic mesh, index arrays, border loops).  `tm` must stay
   * unchanged while the object is used.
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
   * \cgalNamedParamsEnd
   *
   * \pre `tm` is a triangle mesh (checked: `std::invalid_argument` otherwise)
   */
  template <typename CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Geodesic_Delaunay_triangulation_3(const TriangleMesh& tm,
                                             const CGAL_NP_CLASS& np = parameters::default_values())
    : m_tm(tm), m_geodesics(tm, np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    m_gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
    m_vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm));
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    m_vertices.resize(num_vertices(tm));
    for(vertex_descriptor v : vertices(tm)) m_vertices[std::size_t(get(vim, v))] = v;
    m_vertex_index = [vim](vertex_descriptor v) { return std::size_t(get(vim, v)); };

    std::vector<internal::GD_triangle> tris;
    tris.reserve(num_faces(tm));
    auto sq = m_gt.compute_squared_distance_3_object();
    double longest = 0;
    for(face_descriptor f : faces(tm)) {
      auto h = halfedge(f, tm);
      internal::GD_triangle t;
      for(int k = 0; k < 3; ++k, h = next(h, tm)) {
        t[k] = m_vertex_index(source(h, tm));
        longest = (std::max)(longest, CGAL::to_double(sq(get(m_vpm, source(h, tm)), get(m_vpm, target(h, tm)))));
      }
      tris.push_back(t);
    }
    m_longest_edge = std::sqrt(longest);
    m_mesh.build(m_vertices.size(), std::move(tris));
    m_distance.assign(m_vertices.size(), infinity());
    m_label.assign(m_vertices.size(), no_sample());
    m_farthest.resize(m_mesh.topology.number_of_components);
  }

  /// \name Samples
  /// @{

  /// replaces the samples by `samples` (a range of `vertex_descriptor`) and relabels every vertex
  /// with one multi-source propagation
  template <class VertexRange>
  void set_samples(const VertexRange& samples)
  {
    m_samples.clear();
    m_sample_index.clear();
    for(vertex_descriptor v : samples) {
      m_samples.push_back(v);
      m_sample_index.push_back(checked_index(v));
    }
    relabel_all();
  }

  /// adds one sample and relabels the vertices it wins; returns its index
  std::size_t add_sample(vertex_descriptor v)
  {
    const std::size_t i = checked_index(v);
    m_samples.push_back(v);
    m_sample_index.push_back(i);
    relabel_from(m_samples.size() - 1);
    return m_samples.size() - 1;
  }

  /// adds a range of samples, one after the other, with `add_sample()`
  template <class VertexRange>
  void add_samples(const VertexRange& samples)
  {
    for(vertex_descriptor v : samples) add_sample(v);
  }

  /// moves samples: `moves` is a range of `std::pair<std::size_t, vertex_descriptor>`, (sample
  /// index, its new vertex).  The labelling is then the one `set_samples()` would compute (the
  /// same distances; labels may differ where two samples are exactly as near), found again only
  /// where it can change: the cells of the moved samples and of the samples whose cells come
  /// within two mesh edges of them are cleared, and one propagation from those samples fills
  /// them, pruned wherever a sample that stays is no farther.  This relies on every cell that
  /// touches a moved cell having a vertex within those two edges (see the manual, "incremental
  /// relabelling").  When that region would hold most vertices, every vertex is relabelled.
  template <class MoveRange>
  void move_samples(const MoveRange& moves)
  {
    std::vector<std::size_t> moved;
    std::vector<std::size_t> new_index(m_sample_index);
    std::vector<vertex_descriptor> new_samples(m_samples);
    for(const auto& mv : moves) {
      const std::size_t s = std::size_t(mv.first);
      if(s >= m_samples.size()) throw std::invalid_argument("geodesic Delaunay: no sample of that index to move");
      const std::size_t i = checked_index(mv.second);
      if(i == new_index[s]) continue;
      new_index[s] = i;
      new_samples[s] = mv.second;
      moved.push_back(s);
    }
    if(moved.empty()) return;
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    const std::size_t n = m_vertices.size();
    // 0: stays; 1: moved; 2: stays, but its cell is relabelled with the moved ones'
    std::vector<char> kind(m_samples.size(), 0);
    for(std::size_t s : moved) kind[s] = 1;
    // The nearest sample that stays, at a vertex of a moved sample's cell, is one whose cell
    // touches the moved cells (every point of its shortest path to the vertex is nearer to it
    // than to any other sample that stays).  Cells touching only inside a face or an edge are
    // caught by taking the cells found within two edges of the moved cells.
    std::vector<char> near(n, 0);   // 1 + the number of edges to a moved cell, up to 3
    for(std::size_t v = 0; v < n; ++v)
      if(m_label[v] != no_sample() && kind[m_label[v]] == 1) near[v] = 1;
    for(char layer = 1; layer <= 2; ++layer)
      for(std::size_t v = 0; v < n; ++v) {
        if(near[v] != layer) continue;
        for(std::size_t k = m_mesh.ring_begin[v]; k < m_mesh.ring_begin[v + 1]; ++k)
          if(near[m_mesh.ring[k]] == 0) near[m_mesh.ring[k]] = char(layer + 1);
      }
    for(std::size_t v = 0; v < n; ++v)
      if(near[v] != 0 && m_label[v] != no_sample() && kind[m_label[v]] == 0) kind[m_label[v]] = 2;
    std::size_t region = 0;
    for(std::size_t v = 0; v < n; ++v)
      if(m_label[v] != no_sample() && kind[m_label[v]] != 0) ++region;
    m_samples.swap(new_samples);
    m_sample_index.swap(new_index);
    // measured on bunny00 -> 2,000 (evolution iterations): clearing 72 % of the vertices
    // relabels them in 0.84 of the time of a full run, 97 % in the same time
    if(10 * region > 9 * n) { relabel_all(); return; }

    m_dirty = true;
    m_heaps_valid = false;
    for(std::size_t v = 0; v < n; ++v)
      if(m_label[v] != no_sample() && kind[m_label[v]] != 0) { m_distance[v] = infinity(); m_label[v] = no_sample(); }
    load_field_into_incremental_engine();
    std::vector<std::pair<internal::Index, internal::Index> > sources;
    for(std::size_t s = 0; s < m_samples.size(); ++s)
      if(kind[s] != 0) sources.emplace_back(internal::Index(m_sample_index[s]), internal::Index(s));
    for(internal::Index v : m_incremental->add_vertex_sources_incrementally(sources.begin(), sources.end())) {
      m_distance[v] = m_incremental->distance(v);
      m_label[v] = std::size_t(m_incremental->nearest_source(v));
    }
    m_incremental_synced = true;   // the engine's field is ours again
  }

  /// the samples, in the order of their indices
  const std::vector<vertex_descriptor>& samples() const { return m_samples; }

  /// the number of samples
  std::size_t number_of_samples() const { return m_samples.size(); }

  /// the Voronoi label of `v`: the index of its nearest sample, or `no_sample()`
  std::size_t label(vertex_descriptor v) const { return m_label[checked_index(v)]; }

  /// the geodesic distance from `v` to its nearest sample (`+infinity` if unreachable)
  FT distance(vertex_descriptor v) const { return FT(m_distance[checked_index(v)]); }

  /// writes the label of every vertex in `label_map` (a `WritablePropertyMap` with key `vertex_descriptor`)
  template <class VertexLabelMap>
  void labels(VertexLabelMap label_map) const
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexLabelMap, vertex_descriptor);
    for(std::size_t i = 0; i < m_vertices.size(); ++i) put(label_map, m_vertices[i], m_label[i]);
  }

  /// writes the distance of every vertex to its nearest sample in `distance_map`
  template <class VertexDistanceMap>
  void distances(VertexDistanceMap distance_map) const
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(VertexDistanceMap, vertex_descriptor);
    for(std::size_t i = 0; i < m_vertices.size(); ++i) put(distance_map, m_vertices[i], FT(m_distance[i]));
  }

  /// the vertex farthest from the samples (a vertex of a component without samples first),
  /// and its distance; `nullopt`-like: the distance is `-1` when every vertex is a sample
  std::pair<vertex_descriptor, FT> farthest_vertex()
  {
    std::size_t best = internal::gd_none;
    for(std::size_t c = 0; c < m_farthest.size(); ++c) {
      const std::size_t v = top_of(c);
      if(v != internal::gd_none && (best == internal::gd_none || m_distance[v] > m_distance[best])) best = v;
    }
    if(best == internal::gd_none) return std::make_pair(vertex_descriptor(), FT(-1));
    return std::make_pair(m_vertices[best], FT(m_distance[best]));
  }

  /// @}

  /// \name Delaunay triangulation
  /// @{

  /// the Delaunay edges (pairs of neighbour samples), sorted
  const std::vector<Edge>& edges() { update(); return m_edges; }

  /// `true` iff Delaunay edge `k` is on the border of the dual (a border mesh edge joins the cells)
  bool is_border_edge(std::size_t k) { update(); return m_dual.pair_on_border.at(k); }

  /// the index of the Delaunay edge between samples `a` and `b`, or `no_sample()`
  std::size_t edge_index(std::size_t a, std::size_t b) { update(); return m_dual.pair_index(a, b); }

  /// the dual triangles
  const std::vector<Triangle>& triangles() { update(); return m_dual.triangles; }

  /// the number of holes triangulated in the cyclic order of their labels
  std::size_t number_of_filled_holes() { update(); return m_dual.filled_holes; }

  /// the neighbours of sample `i` in the order of its link in the dual (counterclockwise like the
  /// mesh faces); where the link is not one path or cycle, the neighbours sorted by index
  const std::vector<std::size_t>& neighbour_ring(std::size_t i) { update(); return m_dual.topology.rings.at(i); }

  /// `true` iff the link of sample `i` in the dual is a cycle (an interior dual vertex)
  bool is_ring_closed(std::size_t i) { update(); return m_dual.topology.ring_closed.at(i); }

  /// the exact geodesic length of every Delaunay edge, in the order of `edges()`: one propagation
  /// per sample, stopped when its neighbours of larger index are reached
  const std::vector<FT>& edge_lengths()
  {
    update();
    if(m_lengths_valid) return m_lengths;
    m_lengths.assign(m_edges.size(), FT(0));
    for_each_edge_run(false, [&](std::size_t k) {
      m_lengths[k] = m_geodesics.distance(m_samples[m_edges[k].second]);
    });
    m_lengths_valid = true;
    return m_lengths;
  }

  /// writes the exact shortest path on the surface of Delaunay edge `k` to `out`, as `Point_3`s
  /// from sample `edges()[k].first` to sample `edges()[k].second`
  template <class OutputIterator>
  OutputIterator edge_polyline(std::size_t k, OutputIterator out)
  {
    update();
    const Edge e = m_edges.at(k);
    m_geodesics.clear_sources();
    m_geodesics.add_source(m_samples[e.first]);
    std::vector<vertex_descriptor> target(1, m_samples[e.second]);
    m_geodesics.set_target_vertices(target);
    return write_path(e.second, out);
  }

  /// writes the polyline of every Delaunay edge (in the order of `edges()`) to `out`, as
  /// `std::vector<Point_3>`s; faster than `edge_polyline()` edge by edge
  template <class OutputIterator>
  OutputIterator edge_polylines(OutputIterator out)
  {
    update();
    std::vector<std::vector<Point_3> > lines(m_edges.size());
    for_each_edge_run(true, [&](std::size_t k) {
      write_path(m_edges[k].second, std::back_inserter(lines[k]));
    });
    for(auto& l : lines) *out++ = std::move(l);
    return out;
  }

  /*!
   * writes the dual into `out` with straight edges: one vertex per sample of a dual triangle, at
   * the sample's position, and the dual triangles as faces.  `out` is cleared first.  When the dual
   * is not a valid polygon mesh, non-manifold vertices and edges are duplicated
   * (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`) so that `out` still is one.
   *
   * \tparam PolygonMesh a model of `MutableFaceGraph` whose point type is constructible from `Point_3`
   *
   * \cgalNamedParamsBegin
   *   \cgalParamNBegin{vertex_point_map}
   *     \cgalParamDescription{the positions of the vertices of `out`}
   *     \cgalParamType{a model of `WritablePropertyMap` with key `boost::graph_traits<PolygonMesh>::%vertex_descriptor`}
   *     \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
   *   \cgalParamNEnd
   *   \cgalParamNBegin{vertex_to_vertex_map}
   *     \cgalParamDescription{receives, for every vertex of `out`, the vertex of the input mesh (a sample) it comes from}
   *     \cgalParamType{a model of `WritablePropertyMap` with key `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
   *       and value `vertex_descriptor`}
   *     \cgalParamDefault{unused}
   *   \cgalParamNEnd
   * \cgalNamedParamsEnd
   *
   * \return `is_valid()`
   */
  template <class PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
  bool extract(PolygonMesh& out, const CGAL_NP_CLASS& np = parameters::default_values())
  {
    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_MUTABLE_FACE_GRAPH(PolygonMesh);
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor out_vertex;
    update();
    CGAL::clear(out);

    std::vector<std::size_t> point_of(m_samples.size(), internal::gd_none);
    std::vector<Point_3> points;
    std::vector<std::size_t> origin;   // soup point -> sample
    std::vector<std::array<std::size_t, 3> > polygons;
    for(const Triangle& t : m_dual.triangles) {
      std::array<std::size_t, 3> p;
      for(int k = 0; k < 3; ++k) {
        if(point_of[t[k]] == internal::gd_none) {
          point_of[t[k]] = points.size();
          points.push_back(get(m_vpm, m_samples[t[k]]));
          origin.push_back(t[k]);
        }
        p[k] = point_of[t[k]];
      }
      polygons.push_back(p);
    }
    if(!internal::is_oriented_manifold_soup(polygons, points.size())) {
      internal::GD_orientation_visitor visitor;
      visitor.origin = &origin;
      CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
      origin.resize(points.size(), internal::gd_none);
      if(!internal::is_oriented_manifold_soup(polygons, points.size()))
        throw std::runtime_error("geodesic Delaunay triangulation: the dual could not be made a polygon mesh");
    }

    typedef typename CGAL::GetVertexPointMap<PolygonMesh, CGAL_NP_CLASS>::type Out_vpm;
    Out_vpm out_vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                       get_property_map(CGAL::vertex_point, out));
    std::vector<out_vertex> created;
    internal::GD_recording_point_map<Out_vpm, out_vertex> recorder{out_vpm, &created};
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out, CGAL::parameters::default_values(),
                                                                CGAL::parameters::vertex_point_map(recorder));
    write_vertex_map(np, created, origin, internal::GD_has_vertex_to_vertex_map<CGAL_NP_CLASS>());
    return m_dual.valid;
  }

  /// @}

  /// \name Validity
  /// @{

  /// `true` iff every cell and pair of cells passes the closed-ball checks and the dual of every
  /// component is a 2-manifold with the input's Euler characteristic and number of border loops
  bool is_valid() { update(); return m_dual.valid; }

  /// the cells that fail, and why
  const std::vector<Cell_defect>& cell_defects() { update(); return m_cell_defects; }

  /// the pairs of neighbours whose common boundary is not one connected piece
  const std::vector<Pair_defect>& pair_defects() { update(); return m_pair_defects; }

  /// the topology of the dual, per connected component of the input mesh (in an order fixed by the mesh)
  const std::vector<Component_report>& component_reports() { update(); return m_components; }

  /*!
   * makes the dual valid by inserting samples: while it is not valid, inserts the farthest vertex
   * of every offending cell (of every cell of a failed component when no cell is to blame; a
   * vertex of every component without samples), relabels, and checks again.
   *
   * \param max_rounds the maximum number of insert-relabel-check rounds
   * \param max_new_samples the maximum number of samples to add
   * \return the number of samples added
   */
  std::size_t repair(std::size_t max_rounds = 100,
                     std::size_t max_new_samples = (std::numeric_limits<std::size_t>::max)())
  {
    std::size_t added = 0;
    for(std::size_t round = 0; round < max_rounds && added < max_new_samples; ++round) {
      update();
      if(m_dual.valid) break;
      std::vector<bool> offending(m_samples.size(), false);
      for(const auto& d : m_dual.cell_defects) if(d.kind != internal::GD_EMPTY_CELL) offending[d.sample] = true;
      for(const auto& d : m_dual.pair_defects) offending[d.first] = offending[d.second] = true;
      for(std::size_t s : m_dual.bad_dual_samples) offending[s] = true;
      std::vector<std::size_t> to_add;   // vertex indices
      std::vector<bool> any_in_component(m_dual.components.size(), false);
      for(std::size_t s = 0; s < m_samples.size(); ++s)
        if(offending[s]) any_in_component[m_mesh.topology.component[m_sample_index[s]]] = true;
      for(std::size_t c = 0; c < m_dual.components.size(); ++c) {
        if(m_dual.components[c].valid || any_in_component[c]) continue;
        if(m_dual.components[c].samples == 0) {
          const std::size_t v = top_of(c);
          if(v != internal::gd_none) to_add.push_back(v);
          continue;
        }
        for(std::size_t s = 0; s < m_samples.size(); ++s)
          if(m_mesh.topology.component[m_sample_index[s]] == c) offending[s] = true;
      }
      // the farthest vertex of each offending cell
      std::vector<std::size_t> far(m_samples.size(), internal::gd_none);
      for(std::size_t v = 0; v < m_vertices.size(); ++v) {
        const std::size_t l = m_label[v];
        if(l == no_sample() || !offending[l] || !(m_distance[v] > 0)) continue;
        if(far[l] == internal::gd_none || m_distance[v] > m_distance[far[l]]) far[l] = v;
      }
      for(std::size_t s = 0; s < m_samples.size(); ++s) if(far[s] != internal::gd_none) to_add.push_back(far[s]);
      std::sort(to_add.begin(), to_add.end());
      to_add.erase(std::unique(to_add.begin(), to_add.end()), to_add.end());
      if(to_add.empty()) break;
      for(std::size_t v : to_add) {
        if(added == max_new_samples) break;
        if(!(m_distance[v] > 0)) continue;   // became a sample's vertex, or reached at distance 0
        add_sample(m_vertices[v]);
        ++added;
      }
    }
    update();
    return added;
  }

  /// @}

  /// a piece of a Voronoi edge inside one face: the two samples whose cells it
  /// separates, and points of the face from one end of the piece to the other
  struct Voronoi_edge_piece
  {
    std::size_t first_sample;   ///< index of a sample whose cell the piece bounds
    std::size_t second_sample;  ///< index of the sample on the other side
    std::vector<typename Geodesic_distances::Face_location> points;  ///< the piece, in one face
  };

  /*!
   * writes the Voronoi edges, face by face, to `out` (value type `Voronoi_edge_piece`).
   *
   * The edges are computed on the exact distance field of the windows: inside a face, the
   * distance is the lower envelope of the (pseudo-)sources unfolded into its plane, and the
   * Voronoi edge between two cells is a chain of hyperbola arcs, where the nearest sources of the
   * two cells tie.  Every point of a piece lies on these arcs (to rounding, found by bisection on
   * the field, not interpolated): it is equidistant from its two samples and no other sample is
   * nearer.  Sampling: each face whose corners are in several cells is cut into 16 triangles, and
   * a piece has a point on every edge of them that it crosses (chords of at most a quarter of
   * the face), halved again where a third cell comes between (up to 1/64 of the face).
   *
   * Every mesh edge whose ends have different labels is crossed by a piece; in a face whose
   * corners are in three cells, the three pieces meet at the point where the cells meet.  A face
   * whose corners are all in one cell gives nothing (a cell boundary that enters and leaves a face
   * through the same edge is not seen).
   */
  template <class OutputIterator>
  OutputIterator voronoi_edges(OutputIterator out)
  {
    typedef typename Geodesic_distances::Face_location Location;
    m_geodesics.clear_sources();
    m_geodesics.add_sources(m_samples);
    m_geodesics.prepare_point_queries();
    Voronoi_field field{m_tm, m_geodesics, m_geodesics.engine()};
    internal::Voronoi_edge_tracer<face_descriptor, Voronoi_field> tracer{field};
    std::vector<typename decltype(tracer)::Piece> pieces;
    for(face_descriptor f : faces(m_tm)) {
      pieces.clear();
      tracer.trace_face(f, std::back_inserter(pieces));
      for(const auto& pc : pieces) {
        Voronoi_edge_piece out_piece{pc.first_cell, pc.second_cell, {}};
        for(const auto& w : pc.points) out_piece.points.push_back(Location(f, {{FT(w[0]), FT(w[1]), FT(w[2])}}));
        *out++ = out_piece;
      }
    }
    m_voronoi_unresolved = tracer.unresolved;
    return out;
  }

#ifndef DOXYGEN_RUNNING
  // the sub-triangles left out by the last voronoi_edges() (see internal/Geodesic_Voronoi_edges.h)
  std::size_t number_of_unresolved_voronoi_regions() const { return m_voronoi_unresolved; }
#endif

  /// the exact geodesic distances object (its sources change with every call of this class)
  Geodesic_distances& geodesic_distances() { return m_geodesics; }

private:
  static double infinity() { return std::numeric_limits<double>::infinity(); }

  // new samples (vertex indices, one per sample) with their exact labelling computed elsewhere
  // (internal::Geodesic_Delaunay_labelling_access: the evolution reads it from its bounded runs)
  void assign_labelling(const std::vector<std::size_t>& sample_index, std::vector<double>& distance,
                        std::vector<std::size_t>& label)
  {
    CGAL_precondition(distance.size() == m_vertices.size() && label.size() == m_vertices.size());
    m_sample_index = sample_index;
    m_samples.clear();
    for(std::size_t i : m_sample_index) m_samples.push_back(m_vertices[i]);
    m_distance.swap(distance);
    m_label.swap(label);
    m_dirty = true;
    m_heaps_valid = false;
    m_incremental_synced = false;
  }

  // the exact distance field of the samples, read from the engine's windows (voronoi_edges())
  struct Voronoi_field
  {
    const TriangleMesh& tm;
    Geodesic_distances& geodesics;
    const internal::Xin_Wang_propagation& engine;

    std::size_t label(face_descriptor f, const std::array<double, 3>& w) const
    {
      const internal::Index l = engine.point_distance(geodesics.face_index(f), w.data()).second;
      return l == internal::null_index ? no_sample() : std::size_t(l);
    }
    std::size_t corner_label(face_descriptor f, int i) const
    {
      auto h = halfedge(f, tm);
      for(int k = 0; k < i; ++k) h = next(h, tm);
      return geodesics.nearest_source(source(h, tm));
    }
    void frame(face_descriptor f, double& L, double& ax, double& ay) const
    {
      const internal::Index h = 3 * geodesics.face_index(f);
      L = engine.mesh().length(h);
      ax = engine.mesh().apex_x(h);
      ay = engine.mesh().apex_y(h);
    }
    bool pseudo_source(face_descriptor f, const std::array<double, 3>& w, std::size_t label,
                       double& x, double& y, double& sigma) const
    {
      const auto p = engine.nearest_pseudo_source_of_label(geodesics.face_index(f), w.data(), internal::Index(label));
      x = p.x; y = p.y; sigma = p.sigma;
      return sigma < infinity();
    }
  };

  std::size_t checked_index(vertex_descriptor v) const
  {
    const std::size_t i = m_vertex_index(v);
    if(i >= m_vertices.size() || m_vertices[i] != v)
      throw std::invalid_argument("geodesic Delaunay: the sample is not a vertex of the mesh");
    return i;
  }

  void relabel_all()
  {
    m_dirty = true;
    m_incremental_synced = false;
    std::fill(m_distance.begin(), m_distance.end(), infinity());
    std::fill(m_label.begin(), m_label.end(), no_sample());
    if(!m_samples.empty()) {
      m_geodesics.clear_sources();
      m_geodesics.add_sources(m_samples);
      m_geodesics.propagate();
      // the engine's vertex indices are ours (the same vertex index map)
      const auto& engine = m_geodesics.engine();
      for(std::size_t i = 0; i < m_vertices.size(); ++i) {
        m_distance[i] = engine.distance(internal::Index(i));
        const internal::Index l = engine.nearest_source(internal::Index(i));
        m_label[i] = (l == internal::null_index) ? no_sample() : std::size_t(l);
      }
    }
    m_heaps_valid = false;   // the farthest-vertex heaps are rebuilt when first needed
  }

  // One incremental run from the new sample on the current field (a second engine on the same
  // intrinsic mesh, whose vertex distances and labels are ours): its windows are pruned wherever
  // an older sample is no farther, so it costs about the new cell.  The field is copied into the
  // engine only after a relabelling from scratch (O(V)).
  void relabel_from(std::size_t s)
  {
    m_dirty = true;
    const std::size_t vi = m_sample_index[s];
    if(m_distance[vi] == 0) return;   // the vertex of another sample: nothing to win
    if(!m_incremental || !m_incremental_synced) load_field_into_incremental_engine();
    for(internal::Index v : m_incremental->add_vertex_source_incrementally(internal::Index(vi), internal::Index(s))) {
      m_distance[v] = m_incremental->distance(v);
      m_label[v] = s;
      push(v);
    }
  }

  // copies our distances and labels into the incremental engine (a second engine on the same
  // intrinsic mesh, made when first needed), O(V)
  void load_field_into_incremental_engine()
  {
    if(!m_incremental) m_incremental.reset(new internal::Xin_Wang_propagation(m_geodesics.engine().mesh()));
    std::vector<internal::Index> l(m_label.size());
    for(std::size_t i = 0; i < l.size(); ++i)
      l[i] = (m_label[i] == no_sample()) ? internal::null_index : internal::Index(m_label[i]);
    m_incremental->set_vertex_field(m_distance, l);
    m_incremental_synced = true;
  }

  typedef std::pair<double, std::size_t> Heap_entry;
  typedef std::priority_queue<Heap_entry> Heap;

  void push(std::size_t v)
  {
    if(!m_heaps_valid) return;   // top_of() rebuilds them
    const std::size_t c = m_mesh.topology.component[v];
    if(c != internal::gd_none && m_distance[v] > 0) m_farthest[c].push(Heap_entry(m_distance[v], v));
  }

  // the vertex of largest distance in component c (gd_none if all are at distance 0)
  std::size_t top_of(std::size_t c)
  {
    if(!m_heaps_valid) {
      for(auto& q : m_farthest) q = Heap();
      m_heaps_valid = true;
      for(std::size_t i = 0; i < m_vertices.size(); ++i) push(i);
    }
    Heap& q = m_farthest[c];
    while(!q.empty() && q.top().first != m_distance[q.top().second]) q.pop();
    return q.empty() ? internal::gd_none : q.top().second;
  }

  void update()
  {
    if(!m_dirty) return;
    m_dual = internal::gd_build_dual(m_mesh, m_label, m_sample_index);
    m_edges.clear();
    for(const auto& p : m_dual.pairs) m_edges.push_back(Edge(p[0], p[1]));
    m_cell_defects.clear();
    for(const auto& d : m_dual.cell_defects)
      m_cell_defects.push_back(Cell_defect{d.sample, Cell_defect_kind(int(d.kind)), d.value});
    m_pair_defects.clear();
    for(const auto& d : m_dual.pair_defects)
      m_pair_defects.push_back(Pair_defect{d.first, d.second, d.boundary_components});
    m_components.clear();
    for(const auto& r : m_dual.components)
      m_components.push_back(Component_report{r.samples, r.input_euler_characteristic, r.input_border_loops,
                                              r.dual_euler_characteristic, r.dual_border_loops, r.dual_components,
                                              r.non_manifold_edges, r.non_manifold_vertices, r.isolated_samples,
                                              r.dangling_edges, r.valid});
    m_lengths_valid = false;
    m_dirty = false;
  }

  // one propagation per sample a with neighbours b > a, stopped at those neighbours; `f(k)` is
  // called for each such edge while the propagation from a is current
  // The run is also bounded by a radius: d(a, b) <= D(u) + |uw| + D(w) for every mesh edge uw
  // from cell a to cell b (the triangle inequality through the edge).
  template <class F>
  void for_each_edge_run(bool /*paths*/, F f)
  {
    std::vector<double> bound(m_edges.size(), infinity());
    auto sq = m_gt.compute_squared_distance_3_object();
    for(const auto& e : m_mesh.topology.edges) {
      const std::size_t a = m_label[e[0]], b = m_label[e[1]];
      if(a == b || a == no_sample() || b == no_sample()) continue;
      const std::size_t k = m_dual.pair_index(a, b);
      const double l = std::sqrt(CGAL::to_double(sq(get(m_vpm, m_vertices[e[0]]), get(m_vpm, m_vertices[e[1]]))));
      bound[k] = (std::min)(bound[k], m_distance[e[0]] + l + m_distance[e[1]]);
    }
    std::size_t k = 0;
    while(k < m_edges.size()) {
      const std::size_t a = m_edges[k].first;
      std::size_t end = k;
      std::vector<vertex_descriptor> targets;
      double radius = 0;
      while(end < m_edges.size() && m_edges[end].first == a) {
        radius = (std::max)(radius, bound[end]);
        targets.push_back(m_samples[m_edges[end++].second]);
      }
      m_geodesics.clear_sources();
      m_geodesics.add_source(m_samples[a]);
      m_geodesics.set_target_vertices(targets);
      if(std::isfinite(radius)) m_geodesics.set_max_distance(FT(radius * (1 + 1e-9) + 1e-9 * m_longest_edge));
      m_geodesics.propagate();
      for(; k < end; ++k) f(k);
    }
  }

  template <class OutputIterator>
  OutputIterator write_path(std::size_t to_sample, OutputIterator out)
  {
    std::vector<Point_3> pts;
    m_geodesics.shortest_path_points(m_samples[to_sample], std::back_inserter(pts));
    for(auto it = pts.rbegin(); it != pts.rend(); ++it) *out++ = *it;
    return out;
  }

  template <class NP, class Out_vertex>
  void write_vertex_map(const NP& np, const std::vector<Out_vertex>& created, const std::vector<std::size_t>& origin,
                        std::true_type)
  {
    auto map = CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_to_vertex_map);
    for(std::size_t i = 0; i < created.size() && i < origin.size(); ++i)
      if(origin[i] != internal::gd_none) put(map, created[i], m_samples[origin[i]]);
  }
  template <class NP, class Out_vertex>
  void write_vertex_map(const NP&, const std::vector<Out_vertex>&, const std::vector<std::size_t>&, std::false_type) {}

  const TriangleMesh& m_tm;
  Geodesic_distances m_geodesics;
  Geom_traits m_gt;
  Vertex_point_map m_vpm;
  std::vector<vertex_descriptor> m_vertices;
  std::function<std::size_t(vertex_descriptor)> m_vertex_index;
  internal::GD_mesh m_mesh;
  double m_longest_edge = 0;

  std::vector<vertex_descriptor> m_samples;
  std::vector<std::size_t> m_sample_index;
  std::vector<double> m_distance;
  std::vector<std::size_t> m_label;
  std::vector<Heap> m_farthest;
  bool m_heaps_valid = false;
  std::unique_ptr<internal::Xin_Wang_propagation> m_incremental;   // created by the first add_sample()
  bool m_incremental_synced = false;   // its field is ours

  bool m_dirty = true;
  internal::GD_dual m_dual;
  std::vector<Edge> m_edges;
  std::vector<Cell_defect> m_cell_defects;
  std::vector<Pair_defect> m_pair_defects;
  std::vector<Component_report> m_components;
  std::vector<FT> m_lengths;
  bool m_lengths_valid = false;
  std::size_t m_voronoi_unresolved = 0;
};

namespace internal {

// lets the evolution hand a labelling it computed to the triangulation
struct Geodesic_Delaunay_labelling_access
{
  template <class Triangulation>
  static void assign(Triangulation& dt, const std::vector<std::size_t>& sample_index,
                     std::vector<double>& distance, std::vector<std::size_t>& label)
  {
    dt.assign_labelling(sample_index, distance, label);
  }
  // per vertex (in the triangulation's vertex order), the index of its nearest sample, or
  // no_sample()
  template <class Triangulation>
  static const std::vector<std::size_t>& labels(const Triangulation& dt) { return dt.m_label; }
  // per vertex, its connected component (gd_none: in no face), and their number
  template <class Triangulation>
  static const std::vector<std::size_t>& vertex_components(const Triangulation& dt) { return dt.m_mesh.topology.component; }
  template <class Triangulation>
  static std::size_t number_of_components(const Triangulation& dt) { return dt.m_mesh.topology.number_of_components; }
};

} // namespace internal

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_GEODESIC_DELAUNAY_TRIANGULATION_3_H
