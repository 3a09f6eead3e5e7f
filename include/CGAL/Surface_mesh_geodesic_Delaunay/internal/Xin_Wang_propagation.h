// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_XIN_WANG_PROPAGATION_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_XIN_WANG_PROPAGATION_H

// Multi-source exact polyhedral geodesics: the Xin-Wang improvement of the
// Chen-Han algorithm ("ICH"):
//   S.-Q. Xin, G.-J. Wang. Improving Chen and Han's algorithm on the discrete
//   geodesic problem. ACM Trans. Graph. 28(4), 2009.
//   J. Chen, Y. Han. Shortest paths on a polyhedron. SoCG 1990.
// Windows are processed in order of their smallest distance (priority queue);
// "one angle, one split" and the vertex-distance filter prune the rest.

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Chunked_buckets.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Prefaulted_array.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/// A point on the intrinsic mesh, as met along a traced shortest path.
struct Surface_point
{
  enum Kind { VERTEX, EDGE, FACE } kind;
  Index element;     // vertex, halfedge, or face
  double a = 0, b = 0, c = 0; // EDGE: `a` = parameter in [0,1] from source(h) to target(h);
                              // FACE: barycentric weights (a,b,c) of the face's corners 0,1,2
};

// Aligned to cache lines: threads run one engine each (Sample_evolution), and the counters an
// engine writes for every window must not share a line with the fields another engine reads
// for every window.  Without it, whether two heap-allocated engines shared a line depended on
// earlier allocations: the evolution's candidate runs on bunny00 -> 2,000 took 0.59 s or
// 0.95 s depending on the length of the input file's path.
class alignas(64) Xin_Wang_propagation
{
  static constexpr double infinity = std::numeric_limits<double>::infinity();
  // relative slack used when comparing path lengths: windows within it of a
  // competitor are kept (pruning them could only lose exactness)
  static constexpr double rel_eps = 1e-12;

  struct alignas(64) Window
  {
    double b0, b1;   // covered interval on the halfedge, 0 <= b0 <= b1 <= length
    double sx, sy;   // unfolded (pseudo-)source image in the halfedge frame, sy <= 0
    double sigma;    // distance at the (pseudo-)source
    Index halfedge;  // the window propagates into face(halfedge)
    Index label;     // index of the original source
    Index from;      // the parent window, or the pseudo-source vertex | vertex_bit, or null_index (a face source)
    Index next;      // next pending window on the same halfedge (EDGE_BATCHED), or no_window; once released, the next free window
    // EDGE_BATCHED, for the first window of a halfedge's pending list (the newest): the
    // smallest key of the list, i.e. of the halfedge's live event (kept here, not in the
    // halfedge state: 4 bytes less on every halfedge)
    float batch_key;
    bool may_hold_source; // the cone from the image to the interval may contain a face source
  };
  static_assert(sizeof(Window) == 64, "a window should stay one cache line");

  // A queued window, halfedge batch or vertex.  The key is a float rounded
  // down from the distance: a lower bound, which is all the order, the stop
  // radius and the target test need (8 bytes: with many sources the queue
  // holds a good part of a run's memory; the batch's first window, to
  // prefetch, is read from the halfedge state).  Two keys of one vertex within an
  // ulp can both look current: the vertex then emits twice, which is wasted
  // work, not a wrong answer.
  struct Event
  {
    float key;
    Index id;  // window id (ICH) or halfedge id (EDGE_BATCHED), or vertex | vertex_bit
    bool operator>(const Event& o) const { return key > o.key || (key == o.key && id > o.id); }
  };
  static constexpr Index vertex_bit = Index(1) << 31;

  struct Face_source { Index face; double w[3]; Index label; };

  // Windows in blocks of 4096 (256 KB): no reallocation copy and no doubling
  // overshoot as the front grows; blocks are kept for the next run.
  class Window_pool
  {
    static constexpr unsigned shift = 12;
    static constexpr std::size_t block = std::size_t(1) << shift;
    static constexpr std::size_t step = 1024;  // windows prefaulted at a time
    std::vector<std::unique_ptr<Window[]> > m_blocks;
    std::size_t m_size = 0, m_prefaulted = 0;  // (blocks are kept: what was prefaulted stays mapped)
  public:
    Window& operator[](Index i) { return m_blocks[i >> shift][i & (block - 1)]; }
    const Window& operator[](Index i) const { return m_blocks[i >> shift][i & (block - 1)]; }
    std::size_t size() const { return m_size; }
    void clear() { m_size = 0; }
    void push_back(const Window& w)
    {
      if(m_size == m_blocks.size() * block) m_blocks.emplace_back(new Window[block]);
      // a fresh block is mapped 64 KB ahead of use (not at once: the last block is seldom full)
      if(m_size >= m_prefaulted) {
        Window* b = m_blocks[m_size >> shift].get();
        const std::size_t in = m_size & (block - 1), n = std::min(block - in, step);
        prefault_for_writing(b + in, n * sizeof(Window));
        m_prefaulted = m_size + n;
      }
      (*this)[Index(m_size)] = w;
      ++m_size;
    }
    // appends `n` slots (a power of two up to a block, so never across blocks) and returns the first
    Index push_back_chunk(std::size_t n)
    {
      const Index first = Index(m_size);
      for(std::size_t i = 0; i < n; ++i) push_back(Window());
      return first;
    }
  };

public:
  /// ICH: one queue entry per window, in order of the window's smallest
  /// distance (Xin-Wang).  EDGE_BATCHED: the same windows, rules and filters,
  /// but the windows waiting on a halfedge are propagated together when the
  /// smallest of them is the smallest in the queue, so that they can be
  /// trimmed against each other and the queue holds halfedges, not windows.
  /// BUCKETED: EDGE_BATCHED with the priority queue replaced by buckets of
  /// distance (width: a multiple of the mean edge length), each bucket processed
  /// in halfedge order for memory locality.  The pruning rules only use upper
  /// bounds and real paths, so they hold in any processing order; the order
  /// changes how much is pruned, not the result.
  enum Algorithm { ICH, EDGE_BATCHED, BUCKETED };

  struct Statistics
  {
    std::size_t windows_created = 0;
    std::size_t windows_propagated = 0;
    std::size_t pseudo_sources = 0;
    std::size_t max_queue_size = 0;
    std::size_t max_live_windows = 0;
  };

  explicit Xin_Wang_propagation(const Intrinsic_mesh& mesh)
    : m_mesh(mesh)
  {
    assign_prefaulted(m_dist, mesh.number_of_vertices(), infinity);
    assign_prefaulted(m_label, mesh.number_of_vertices(), null_index);
    assign_prefaulted(m_arrival, mesh.number_of_vertices(), no_arrival());
    assign_prefaulted(m_hstate, mesh.number_of_halfedges(), Halfedge_state());
    // Address space only (pages are mapped as they are written): lists that would otherwise
    // double while a run grows, each copy leaving a resident hole in the heap
    m_touched_halfedges.reserve(mesh.number_of_halfedges() / 4 + 1);
    m_bucket_work.reserve(mesh.number_of_halfedges() / 4 + 1024);
    while(mesh.number_of_halfedges() > 0 && ((mesh.number_of_halfedges() - 1) >> m_group_shift) >= group_digits - 1)
      ++m_group_shift;
    m_touched_vertices.reserve(mesh.number_of_vertices());
    int exponent = 0;
    const double mean = mesh.mean_edge_length();
    if(mean > 0 && std::isfinite(mean)) std::frexp(mean, &exponent);
    m_unit = std::ldexp(1., exponent);
    m_inv_unit = std::ldexp(1., -exponent);
    if(mesh.number_of_vertices() >= std::size_t(vertex_bit))
      throw std::length_error("Xin_Wang_propagation: too many vertices");
  }

  const Intrinsic_mesh& mesh() const { return m_mesh; }

  // ---------------------------------------------------------------- set-up

  /// forgets sources, bounds and results; cost proportional to the last run
  void clear()
  {
    reset_results();
    m_vertex_sources.clear();
    m_face_sources.clear();
    m_targets.clear();
    m_max_distance = infinity;
    m_target_bound = infinity;
    m_distance_to_targets = nullptr;
  }

  void add_vertex_source(Index v, Index label)
  {
    if(v >= m_mesh.number_of_vertices())
      throw std::invalid_argument("exact geodesics: source vertex is not a vertex of the mesh");
    m_vertex_sources.emplace_back(v, label);
    m_dirty = true;
  }

  /// `w` are barycentric weights of the corners 0,1,2 of face `f`; points on
  /// edges and at corners are allowed.
  void add_face_source(Index f, double w0, double w1, double w2, Index label)
  {
    if(f >= m_mesh.number_of_faces())
      throw std::invalid_argument("exact geodesics: source face is not a face of the mesh");
    const double s = w0 + w1 + w2;
    if(!(std::isfinite(w0) && std::isfinite(w1) && std::isfinite(w2)) ||
       w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9 || std::abs(s - 1) > 1e-9)
      throw std::invalid_argument("exact geodesics: barycentric coordinates of a source must be "
                                  "non-negative and sum to 1");
    Face_source fs{f, {std::max(w0, 0.) / s, std::max(w1, 0.) / s, std::max(w2, 0.) / s}, label};
    m_face_sources.push_back(fs);
    m_dirty = true;
  }

  /// vertices farther than `r` get +infinity; the run stops there
  void set_max_distance(double r)
  {
    if(!(r >= 0)) throw std::invalid_argument("exact geodesics: the stop radius must be >= 0");
    m_max_distance = r;
    m_dirty = true;
  }

  /// stop as soon as the distances of all these vertices are final
  void set_target_vertices(std::vector<Index> targets)
  {
    for(Index t : targets)
      if(t >= m_mesh.number_of_vertices())
        throw std::invalid_argument("exact geodesics: target vertex is not a vertex of the mesh");
    m_targets = std::move(targets);
    m_dirty = true;
  }

  /// A target run that skips what cannot lead to a target (a bounded search, as A* prunes):
  /// `to_targets(v)` is a lower bound of the geodesic distance from vertex v to the nearest
  /// target that changes along an edge by at most the distance moved (such as the straight-line
  /// distance in space, or the geodesic distance itself) and `bound` an upper bound of every
  /// target's distance (the length of a real path to each).  An event whose distance plus
  /// that lower bound, over its halfedge or at its vertex, exceeds `bound` is not processed:
  /// no path through it reaches a target in time.  The targets' distances stay exact; every
  /// other vertex's is only an upper bound (settled_radius() is 0 after such a run).  For the
  /// next propagate() only (then forgotten, as by clear()); not used by the incremental runs.
  void set_target_pruning(const std::function<double(Index)>* to_targets, double bound)
  {
    m_distance_to_targets = to_targets;
    m_target_bound = bound;
    m_dirty = true;
  }

  /// keep all useful windows, for point queries and path tracing
  void set_keep_windows(bool b) { m_keep_windows = b; m_dirty = true; }

  /// the propagation scheme (default: BUCKETED, the fastest measured); all are exact
  void set_algorithm(Algorithm a) { m_algorithm = a; m_dirty = true; }
  /// BUCKETED: bucket width as a multiple of the mean edge length
  void set_bucket_width_factor(double f) { m_bucket_factor = f > 0 ? f : 1; m_dirty = true; }
  /// a saddle vertex puts windows only into its shadow sector (default; see emit_from_vertex()),
  /// or, with false, into all its faces (as Chen-Han and Xin-Wang state it: the same distances)
  void set_saddle_sectors(bool b) { m_saddle_sectors = b; m_dirty = true; }
  Algorithm algorithm() const { return m_algorithm; }

  bool has_sources() const { return !m_vertex_sources.empty() || !m_face_sources.empty(); }

  // ---------------------------------------------------------------- run

  void propagate()
  {
    if(!has_sources())
      throw std::invalid_argument("exact geodesics: the set of sources is empty");
    reset_results();
    m_stats = Statistics();
    choose_chunk_size(m_vertex_sources.size() + m_face_sources.size());
    for(const auto& vs : m_vertex_sources) {
      relax_vertex(vs.first, 0., vs.second, null_index);
      m_arrival[vs.first] = no_arrival();
      push_vertex_event(vs.first, 0.);  // sources emit even when not saddles
    }
    mark_source_faces();
    for(const Face_source& fs : m_face_sources) seed_face_source(fs);

    run_queue();
    if(m_keep_windows) index_windows_by_halfedge();
    if(m_distance_to_targets) {
      // (a pruned run settles no disk; the function may be gone after this run)
      m_stop_key = 0;
      m_distance_to_targets = nullptr;
      m_target_bound = infinity;
    }
    m_dirty = false;
  }

  /// Incremental runs: `set_vertex_field()` gives every vertex a distance and a label (those of a
  /// set of sources propagated before, by any means); `add_vertex_source_incrementally()` adds a
  /// vertex source to them and propagates it only where it is nearer.  The field's distances are
  /// lengths of real paths, so they are valid bounds for the vertex filters, which prune a
  /// window of the new source wherever an older source is no farther: the run costs about the
  /// new source's cell.  A vertex whose shortest path from the new source is shorter than its
  /// old distance keeps, at every point of that path, the new source strictly nearer, so no
  /// filter prunes the path: the result is the field of all the sources (labels may differ at
  /// exact ties).  No windows are kept; radius and targets are not used.
  void set_vertex_field(const std::vector<double>& distance, const std::vector<Index>& label)
  {
    m_distance_to_targets = nullptr;   // (see set_target_pruning())
    m_target_bound = infinity;
    if(distance.size() != m_dist.size() || label.size() != m_label.size())
      throw std::invalid_argument("exact geodesics: the vertex field does not match the mesh");
    reset_results();
    m_vertex_sources.clear();
    m_face_sources.clear();
    m_targets.clear();
    m_max_distance = infinity;
    m_keep_windows = false;
    for(std::size_t v = 0; v < m_dist.size(); ++v) {
      m_dist[v] = distance[v];
      m_label[v] = label[v];
      if(m_dist[v] < infinity) m_touched_vertices.push_back(Index(v));   // reset by the next full run
    }
    m_field_stamp.assign(m_dist.size(), 0);
    m_field_run = 0;
    m_field_valid = true;
    m_dirty = true;   // a full propagate() starts afresh
  }

  /// adds vertex source `v` to the field (see `set_vertex_field()`) and returns the vertices
  /// whose distance decreased
  const std::vector<Index>& add_vertex_source_incrementally(Index v, Index label)
  {
    const std::pair<Index, Index> source(v, label);
    return add_vertex_sources_incrementally(&source, &source + 1);
  }

  /// adds the vertex sources (vertex, label) of `[first, last)` to the field together, in one
  /// run (their windows prune each other as in a multi-source run), and returns the vertices
  /// whose distance decreased.  The field may hold +infinity where the nearest old source is
  /// to be found again: a source added here that is nearest there reaches it, since the field
  /// prunes only where an old source is no farther.
  template <class PairIterator>
  const std::vector<Index>& add_vertex_sources_incrementally(PairIterator first, PairIterator last)
  {
    if(!m_field_valid) throw std::logic_error("exact geodesics: no vertex field to add a source to");
    for(PairIterator it = first; it != last; ++it)
      if(Index(it->first) >= m_mesh.number_of_vertices())
        throw std::invalid_argument("exact geodesics: source vertex is not a vertex of the mesh");
    reset_run_scratch();   // not the distances: they are the field
    m_stats = Statistics();
    m_chunk_shift = 0;   // (a few short lists; 8-slot chunks: bunny00 -> 2,000 within noise)
    m_improved.clear();
    if(++m_field_run == 0) { std::fill(m_field_stamp.begin(), m_field_stamp.end(), 0); m_field_run = 1; }
    m_incremental = true;
    for(PairIterator it = first; it != last; ++it) {
      const Index v = Index(it->first), label = Index(it->second);
      m_vertex_sources.emplace_back(v, label);
      relax_vertex(v, 0., label, null_index);
      m_arrival[v] = no_arrival();
      push_vertex_event(v, 0.);
    }
    run_queue();
    m_incremental = false;
    return m_improved;
  }

private:
  // the main loop of a run, from the queued events
  void run_queue()
  {
    double stop_key = infinity;
    Target_tracker targets(m_targets, m_cut);
    if(m_algorithm == BUCKETED) run_buckets(targets, stop_key);
    while(!m_queue.empty()) {
      const Event e = m_queue.top();
      const double lower = distance_of_key(e.key);
      if(lower > m_max_distance) { stop_key = m_max_distance; break; }
      if(!targets.empty() && targets.all_final(lower, m_dist, m_touched_vertices.size())) { stop_key = lower; break; }
      m_queue.pop();
      // With many sources the front is spread over the whole mesh: fetch the
      // next batch's halfedge state and one of its windows while this one runs.
      if(m_algorithm == EDGE_BATCHED && !m_queue.empty()) {
        const Event& nx = m_queue.top();
        if(!(nx.id & vertex_bit)) {
          prefetch(&m_hstate[nx.id]);
          const Index head = m_hstate[nx.id].pending_head();
          if(head != no_window) prefetch(&m_windows[head]);
        }
      }
      if(m_distance_to_targets) {
        const bool vertex = (e.id & vertex_bit) != 0;
        const bool window = !vertex && m_algorithm == ICH;
        if(cannot_reach_targets(vertex, window ? m_windows[e.id].halfedge : (e.id & ~vertex_bit), lower)) {
          if(window) release(e.id);
          continue;
        }
      }
      if(e.id & vertex_bit) {
        const Index v = e.id & ~vertex_bit;
        if(e.key == key_of(m_dist[v])) process_vertex(v);
      } else if(m_algorithm == ICH) {
        process_window(e.id);
      } else {
        process_halfedge(e.id, e.key);
      }
    }
    // what was not settled is not reported (the queue may run dry before any
    // key exceeds the radius: windows beyond it are never queued; nor those
    // beyond the targets' bound, nearer than which every distance is final)
    stop_key = std::min(stop_key, std::min(m_max_distance, m_dropped_min));
    if(stop_key < infinity) {
      for(Index v : m_touched_vertices)
        if(!(m_dist[v] <= stop_key)) { m_dist[v] = infinity; m_label[v] = null_index; }
      if(m_algorithm == ICH) {
        while(!m_queue.empty()) {
          const Event e = m_queue.top(); m_queue.pop();
          if(!(e.id & vertex_bit)) release(e.id);
        }
      } else {
        for_each_touched_halfedge([&](Index h) {
          Halfedge_state& hs = m_hstate[h];
          for(Index id = hs.pending_head(); id != no_window; ) {
            const Index next = m_windows[id].next;
            --m_live;
            if(is_chunk_start(id)) release_chunk(id);   // (links it into the free list through `next`)
            id = next;
          }
          hs.set_pending_head(no_window);
        });
        m_queue = decltype(m_queue)();
        m_buckets.clear();
      }
    }
    m_stop_key = stop_key;
  }

public:

  bool is_up_to_date() const { return !m_dirty; }

  // ---------------------------------------------------------------- results

  double distance(Index v) const { return m_dist[v]; }
  Index nearest_source(Index v) const { return m_label[v]; }
  const std::vector<double>& distances() const { return m_dist; }
  const std::vector<Index>& nearest_sources() const { return m_label; }
  const std::vector<Index>& touched_vertices() const { return m_touched_vertices; }
  // after a run: every vertex nearer than this to the sources was reached and every reported
  // distance (none is larger) is final; unreported vertices are at least this far.  It is the
  // radius, or less where a target run stopped or dropped windows first; +infinity after a run
  // with neither bound.
  double settled_radius() const { return m_stop_key; }
  const Statistics& statistics() const { return m_stats; }
  bool windows_kept() const { return m_keep_windows && !m_dirty; }

  /// distance and nearest source of the point with barycentric weights `w` in
  /// face `f`; needs kept windows.  After a bounded run (radius, targets) a point
  /// farther than where the run stopped is unreached, as a vertex would be: the
  /// windows there are not all propagated, their minimum is only a bound.
  std::pair<double, Index> point_distance(Index f, const double w[3]) const
  {
    Best b = best_at_face_point(f, w);
    if(!(b.dist <= m_stop_key)) return std::make_pair(infinity, null_index);
    return std::make_pair(b.dist, b.label);
  }

  /// A (pseudo-)source as seen from face `f`: its image (x, y) unfolded into the frame of
  /// halfedge 3f (corner 0 at (0,0), corner 1 at (length(3f),0), corner 2 at the apex) and its
  /// distance `sigma`: it offers sigma + |p - (x, y)| at the points p of its cone.
  struct Face_pseudo_source { double x = 0, y = 0, sigma = infinity; Index label = null_index; };

  /// the nearest (pseudo-)source of label `label` at the point with weights `w` of face `f`
  /// (`sigma` infinite if no window of that label covers the point); needs kept windows
  Face_pseudo_source nearest_pseudo_source_of_label(Index f, const double w[3], Index label) const
  {
    const Best b = best_at_face_point_if(f, w, [label](Index l) { return l == label; });
    Face_pseudo_source r;
    if(b.via == Best::NONE || !(b.dist <= m_stop_key)) return r;   // (see point_distance())
    r.label = b.label;
    if(b.via == Best::VERTEX) {
      for(int i = 0; i < 3; ++i)
        if(m_mesh.source(3 * f + Index(i)) == b.element) {
          const double wt[3] = {i == 0 ? 1. : 0., i == 1 ? 1. : 0., i == 2 ? 1. : 0.};
          face_point_in_frame(f, wt, 3 * f, r.x, r.y);
        }
      r.sigma = m_dist[b.element];
    } else if(b.via == Best::SOURCE) {
      face_source_in_face(m_face_sources[b.element], f, r.x, r.y);
      r.sigma = 0;
    } else {
      // the window's image, from the frame of its halfedge (a rigid motion: through the
      // barycentric weights, which are affine)
      const Window& win = m_windows[b.element];
      double wt[3];
      barycentric_in_face(f, win.halfedge, win.sx, win.sy, wt);
      face_point_in_frame(f, wt, 3 * f, r.x, r.y);
      r.sigma = win.sigma;
    }
    return r;
  }

  /// the shortest path from the face point back to its nearest source (first
  /// element: the query point, last: the source); needs kept windows
  std::vector<Surface_point> trace_back(Index f, const double w[3]) const
  {
    std::vector<Surface_point> path;
    Best b = best_at_face_point(f, w);
    Surface_point q{Surface_point::FACE, f, w[0], w[1], w[2]};
    path.push_back(q);
    if(b.dist == infinity || !(b.dist <= m_stop_key)) return {};   // unreached (see point_distance())
    double px, py;
    face_point_in_frame(f, w, 3 * f, px, py);
    follow(b, 3 * f, px, py, path);
    return path;
  }

  std::vector<Surface_point> trace_back_from_vertex(Index v) const
  {
    std::vector<Surface_point> path;
    if(m_dist[v] == infinity) return path;
    path.push_back(Surface_point{Surface_point::VERTEX, v});
    follow_vertex(v, path);
    return path;
  }

private:
  // ------------------------------------------------------------ utilities

  struct Target_tracker
  {
    const std::vector<Index>& targets;
    double& cut;                   // the engine's m_cut: cached_max, once finite
    double cached_max = infinity;  // an upper bound of the targets' largest distance
    std::size_t checked_at = 0;    // number of reached vertices at the last scan
    bool scanned = false;
    Target_tracker(const std::vector<Index>& t, double& c) : targets(t), cut(c) {}
    bool empty() const { return targets.empty(); }
    // All targets are final once the smallest unprocessed key reaches their
    // distances.  Distances only decrease, so a bound once found stays a bound:
    // a key at or above it needs no scan, and the scan is repeated only once
    // as many new vertices as there are targets were reached (amortised O(1)).
    bool all_final(double key, const std::vector<double>& dist, std::size_t reached)
    {
      if(scanned && key >= cached_max) return true;
      if(scanned && reached < checked_at + targets.size()) return false;
      scanned = true;
      checked_at = reached;
      cached_max = 0;
      for(Index t : targets) cached_max = std::max(cached_max, dist[t]);
      if(cached_max < infinity) cut = cached_max;
      return key >= cached_max;
    }
  };

  void reset_results()
  {
    m_field_valid = false;
    for(Index v : m_touched_vertices) { m_dist[v] = infinity; m_label[v] = null_index; }
    if(!m_vertex_parent.empty())
      for(Index v : m_touched_vertices) m_vertex_parent[v] = null_index;
    m_touched_vertices.clear();
    reset_run_scratch();
  }

  // what a run leaves besides the vertex results: halfedge states, windows, the queue
  void reset_run_scratch()
  {
    if(m_all_touched) std::fill(m_hstate.begin(), m_hstate.end(), Halfedge_state());
    else for(Index h : m_touched_halfedges) m_hstate[h] = Halfedge_state();
    m_touched_halfedges.clear();
    m_all_touched = false;
    for(Index h : m_slotted_halfedges) m_halfedge_slot[h] = 0;
    m_slotted_halfedges.clear();
    m_windows.clear();
    m_free_head = m_free_chunk = no_window;
    m_kept.clear();
    m_halfedge_window_begin.clear();
    m_halfedge_windows.clear();
    m_queue = decltype(m_queue)();
    m_buckets.clear();
    m_bucket_current = 0;
    m_bucket_width = std::max(m_bucket_factor * m_mesh.mean_edge_length(), 1e-300);
    m_live = 0;
    m_cut = m_dropped_min = infinity;
  }

  // BUCKETED main loop: bucket i holds the events with keys in
  // [i w, (i+1) w); its lower end bounds every key not yet processed, which is
  // what the stop radius and the target set need.
  void run_buckets(Target_tracker& targets, double& stop_key)
  {
    for(m_bucket_current = 0; m_bucket_current < m_buckets.number_of_buckets(); ) {
      if(m_buckets.empty(m_bucket_current)) {
        ++m_bucket_current;
        continue;
      }
      const double lower = double(m_bucket_current) * m_bucket_width;
      if(lower > m_max_distance) { stop_key = m_max_distance; return; }
      if(!targets.empty() && targets.all_final(lower, m_dist, m_touched_vertices.size())) { stop_key = lower; return; }
      drain_current_bucket();
      m_stats.max_queue_size = std::max(m_stats.max_queue_size, m_bucket_work.size());
      // The bucket's halfedges are spread over the mesh: fetch what the
      // batches a few steps ahead will read (their state, first window and
      // face; then the faces across, whose states the children update).
      const std::size_t n = m_bucket_work.size();
      const bool walk = n >= 256;   // (a small bucket's lists are in the cache: see drain_current_bucket())
      for(std::size_t i = 0; i < n; ++i) {
        if(walk && i % walk_block == 0) walk_pending_lists(i, std::min(n, i + walk_block));
        if(i + 8 < n) prefetch_batch_early(m_bucket_work[i + 8]);
        if(i + 4 < n) prefetch_batch_late(m_bucket_work[i + 4]);
        const Event& e = m_bucket_work[i];
        const double lower_e = distance_of_key(e.key);
        if(lower_e > m_max_distance) continue;  // left pending; released at the end
        // Beyond the targets' bound an event cannot improve a target: left
        // pending, and nothing at or beyond its key is reported.  (Scanning
        // per event is amortised O(1): see Target_tracker.)
        if(!targets.empty() && targets.all_final(lower_e, m_dist, m_touched_vertices.size())) {
          m_dropped_min = std::min(m_dropped_min, lower_e);
          continue;
        }
        if(m_distance_to_targets && cannot_reach_targets((e.id & vertex_bit) != 0, e.id & ~vertex_bit, lower_e))
          continue;  // left pending
        if(e.id & vertex_bit) {
          const Index v = e.id & ~vertex_bit;
          if(e.key == key_of(m_dist[v])) process_vertex(v);
        } else {
          process_halfedge(e.id, e.key);
        }
      }
    }
  }

  // set_target_pruning(): can no path through the event reach a target within the bound?
  // Over a halfedge of length L from a to b, a lower bound g that changes by at most the
  // distance moved (as the straight-line distance does) is at least (g(a) + g(b) - L) / 2.
  // (Not counted in m_dropped_min: the targets' distances stay final.)
  bool cannot_reach_targets(bool vertex, Index id, double lower) const
  {
    const std::function<double(Index)>& g = *m_distance_to_targets;
    const double ahead = vertex ? g(id) : 0.5 * (g(m_mesh.source(id)) + g(m_mesh.target(id)) - m_mesh.length(id));
    return lower + ahead > m_target_bound;
  }

  // Brings into the cache the pending windows of the halfedge events
  // m_bucket_work[begin, end), walking their lists side by side: one link of each
  // list per round, so that the cache misses of a round overlap.  Walked one list
  // after the other, as process_halfedge() reads them, each miss waits for the one
  // before: that walk was a third of a single-source run on 178K vertices (batches of
  // about 40 windows, spread over the pool by the free list).  Measured, one source,
  // blocks of 32 events: 711K vertices -42 % (-27 % with blocks of 16, then -20 %
  // from 16 to 32), 178K -9 to -13 %, 104K and below within noise.  (Advancing the
  // next block's walk by prefetches while this block is processed was slower.)
  // Reads only; a list that grows before it is processed changes nothing.
  void walk_pending_lists(std::size_t begin, std::size_t end)
  {
    Index cursor[walk_block];
    std::size_t active = 0;
    for(std::size_t i = begin; i < end; ++i) {
      const Index id = m_bucket_work[i].id;
      if(id & vertex_bit) continue;
      const Index head = m_hstate[id].pending_head();
      if(head != no_window) cursor[active++] = head;
    }
    std::size_t links = 0;
    const Index mask = Index(chunk_size() - 1);
    while(active > 0) {
      for(std::size_t a = 0; a < active; ) {
        // a chunk's slots up to the cursor are the list's next windows: fetched together,
        // then on to the chunk after it
        const Index first = cursor[a] & ~mask;
        for(Index k = first + 1; k <= cursor[a]; ++k) prefetch(&m_windows[k]);
        const Index next = m_windows[first].next;
        if(next == no_window) cursor[a] = cursor[--active];
        else { cursor[a++] = next; ++links; }
      }
    }
    m_walked_links += links;   // (observed, so that the walk is not optimised away)
  }

  // (GCC deletes calls to a function that only prefetches, as free of side
  // effects, unless it is inlined)
#if defined(__GNUC__) || defined(__clang__)
  __attribute__((always_inline))
#endif
  inline void prefetch_batch_early(const Event& e) const
  {
    if(e.id & vertex_bit) return;
    prefetch(&m_hstate[e.id]);
    m_mesh.prefetch(e.id);
  }

#if defined(__GNUC__) || defined(__clang__)
  __attribute__((always_inline))
#endif
  inline void prefetch_batch_late(const Event& e) const
  {
    if(e.id & vertex_bit) return;
    const Index h = e.id;
    const Index a = m_mesh.opposite(Intrinsic_mesh::prev(h)), b = m_mesh.opposite(Intrinsic_mesh::next(h));
    const Index o = m_mesh.opposite(h);
    if(a != null_index) prefetch(&m_hstate[a]);
    if(b != null_index) prefetch(&m_hstate[b]);
    if(o != null_index) m_mesh.prefetch(Intrinsic_mesh::prev(o));
    prefetch(&m_dist[m_mesh.apex(h)]);
    const Index head = m_hstate[h].pending_head();  // (the state was fetched 4 events ago)
    if(head != no_window) prefetch(&m_windows[head]);
  }

  // A bucket is processed grouped by halfedge id (groups of 2^m_group_shift
  // consecutive halfedges, at most 2047 groups; the vertex events last), for
  // memory locality: one counting pass straight from the bucket's chunks.
  // Only the grouping matters: of the events of one halfedge or vertex exactly
  // one is not stale (pushed only when its key decreases), whatever their
  // order, and the pruning rules hold in any order.  (A full three-pass radix
  // sort by id needed a second array of the bucket's size and was no faster.)
  // A small bucket is left as it is: what it reads fits in the cache
  // (measured: sorting buckets under 256 events cost 3-5 % of the evolution's
  // target runs, which are made of them, and nothing on full runs).
  void drain_current_bucket()
  {
    if(m_buckets.size(m_bucket_current) < 256) { m_buckets.drain(m_bucket_current, m_bucket_work); return; }
    const unsigned shift = m_group_shift;
    m_buckets.drain_grouped(m_bucket_current, m_bucket_work, [shift](const Event& e) -> std::size_t {
      return (e.id & vertex_bit) ? group_digits - 1 : std::min<std::size_t>(e.id >> shift, group_digits - 2);
    }, m_group_count);
  }

  Index allocate(const Window& w)
  {
    ++m_stats.windows_created;
    ++m_live;
    m_stats.max_live_windows = std::max(m_stats.max_live_windows, m_live);
    if(m_free_head != no_window) {
      const Index id = m_free_head;
      m_free_head = m_windows[id].next;
      m_windows[id] = w;
      return id;
    }
    if(m_windows.size() >= std::size_t(no_window))
      throw std::length_error("exact geodesics: too many windows");
    m_windows.push_back(w);
    return Index(m_windows.size() - 1);
  }

  void release(Index id)
  {
    --m_live;
    if(!m_keep_windows) { m_windows[id].next = m_free_head; m_free_head = id; }
  }

  // Batched modes: the windows of a halfedge's pending list lie in chunks of
  // 2^m_chunk_shift consecutive slots, filled from slot 0 up, the newest (the
  // list's head) last; a list owns its chunks until it is consumed whole.  The
  // list's walk then reads a few adjacent cache lines per miss instead of one
  // (see walk_pending_lists()).  With one slot a chunk this is the free list of
  // windows.  The windows come out in the same order either way: the results
  // do not depend on the chunk size.
  Index allocate_in_list(const Window& w, Index head)
  {
    ++m_stats.windows_created;
    ++m_live;
    m_stats.max_live_windows = std::max(m_stats.max_live_windows, m_live);
    Index id;
    if(head != no_window && !is_chunk_start(head + 1)) id = head + 1;  // the head's chunk has room
    else if(m_free_chunk != no_window) { id = m_free_chunk; m_free_chunk = m_windows[id].next; }
    else {
      if(m_windows.size() + chunk_size() > std::size_t(no_window))
        throw std::length_error("exact geodesics: too many windows");
      id = m_windows.push_back_chunk(chunk_size());
    }
    m_windows[id] = w;
    return id;
  }

  // Long lists want long chunks; but every list has a partly empty chunk, and with many
  // sources the front is long and its lists short.  (Called with the pool empty: the chunks
  // of a run are all aligned to their size.)
  void choose_chunk_size(std::size_t sources)
  {
    // (kept windows are never reused: a list's partly empty chunks would stay empty for good,
    // +20 % of the pool from one source on bunny00)
    m_chunk_shift = !m_keep_windows && m_mesh.number_of_vertices() >= 1000 * sources ? 3 : 0;
  }

  std::size_t chunk_size() const { return std::size_t(1) << m_chunk_shift; }
  bool is_chunk_start(Index id) const { return (id & ((Index(1) << m_chunk_shift) - 1)) == 0; }

  // `first`: a chunk's slot 0.  Kept windows are never reused (their ids are kept).
  void release_chunk(Index first)
  {
    if(m_keep_windows) return;
    m_windows[first].next = m_free_chunk;
    m_free_chunk = first;
  }

  void push(float key, Index id)
  {
    if(m_algorithm == BUCKETED) {
      // keys never fall below the bucket being processed (children are farther
      // than their parents); the clamp only guards against rounding
      const double b = std::floor(distance_of_key(key) / m_bucket_width);
      std::size_t i = b < double(max_buckets) ? std::size_t((std::max)(b, 0.)) : max_buckets;
      i = std::max(i, m_bucket_current);
      m_buckets.push(i, Event{key, id});
      return;
    }
    m_queue.push(Event{key, id});
    m_stats.max_queue_size = std::max(m_stats.max_queue_size, m_queue.size());
  }

  void push_vertex_event(Index v, double d)
  {
    if(d > m_max_distance) return;
    if(d >= m_cut) { m_dropped_min = std::min(m_dropped_min, d); return; }
    push(key_of(d), v | vertex_bit);
  }

  // Where the shortest path to a saddle comes from: the direction at `offset` radians
  // counterclockwise from the outgoing halfedge `out` (inside out's corner), or no halfedge.
  struct Arrival { Index out; float offset; };
  static Arrival no_arrival() { return Arrival{null_index, 0.f}; }

  // A saddle v given the distance d: its event, and where its path comes from (see
  // emit_from_vertex()).  (Only saddles and sources emit, so only theirs are kept, written with
  // every distance they are given.)
  void queue_saddle(Index v, double d, Arrival arrival)
  {
    m_arrival[v] = arrival;
    push_vertex_event(v, d);
  }

  // The direction from the apex c of h towards the image (sx, sy) of a window of h: prev(h)
  // leaves c towards source(h), and the direction lies in the face's corner at c,
  // counterclockwise from it.
  Arrival window_arrival(Index h, double sx, double sy, double cx, double cy) const
  {
    if(!m_mesh.is_interior_saddle(m_mesh.apex(h))) return no_arrival();
    const double ux = -cx, uy = -cy, wx = sx - cx, wy = sy - cy;
    const double cross = ux * wy - uy * wx;   // (>= 0 but for rounding)
    const double angle = Intrinsic_mesh::approximate_angle(ux * wx + uy * wy, cross > 0 ? cross : 0.);
    return Arrival{Intrinsic_mesh::prev(h), float(angle)};
  }

  // provider encoding for path tracing: window id, or vertex | vertex_bit, or null (source)
  bool relax_vertex(Index v, double d, Index label, Index provider)
  {
    if(!(d < m_dist[v])) return false;
    if(m_dist[v] == infinity) m_touched_vertices.push_back(v);
    if(m_incremental && m_field_stamp[v] != m_field_run) { m_field_stamp[v] = m_field_run; m_improved.push_back(v); }
    m_dist[v] = d;
    m_label[v] = label;
    if(m_keep_windows) {
      if(m_vertex_parent.empty()) m_vertex_parent.assign(m_mesh.number_of_vertices(), null_index);
      m_vertex_parent[v] = provider;
    }
    return true;
  }

  static double window_key(const Window& w)
  {
    // (as max()es, not branches: which side the image lies on is a coin toss, and the
    // branches mispredicted a quarter of the time)
    const double dx = (std::max)(0., (std::max)(w.b0 - w.sx, w.sx - w.b1));
    return w.sigma + std::sqrt(dx * dx + w.sy * w.sy);
  }

  static bool longer(double a, double b) { return a > b * (1 + rel_eps) + 1e-300; }

  static double hyp(double x, double y) { return std::sqrt(x * x + y * y); }

  static void prefetch(const void* p)
  {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
  }

  void touch_halfedge(Index h)
  {
    Halfedge_state& hs = m_hstate[h];
    if(hs.touched()) return;
    hs.pending |= touched_bit;
    // Past a quarter of the halfedges the list is dropped: the next reset
    // clears all states (cheaper then, and 4 bytes a halfedge less).
    if(m_all_touched) return;
    if(m_touched_halfedges.size() >= m_hstate.size() / 4) {
      m_all_touched = true;
      release_pages_of(m_touched_halfedges);
      m_touched_halfedges.clear();
      return;
    }
    m_touched_halfedges.push_back(h);
  }

  template <class F>
  void for_each_touched_halfedge(const F& f)
  {
    if(!m_all_touched) { for(Index h : m_touched_halfedges) f(h); return; }
    for(std::size_t h = 0; h < m_hstate.size(); ++h)
      if(m_hstate[h].touched()) f(Index(h));
  }

  // Float bounds of the halfedge state (see Halfedge_state): the nearest float, then one step
  // outwards, always (a bound one ulp looser than needed; a test for which way the rounding
  // went mispredicts half the time and cost 15% of a single-source run).  The step is taken
  // on the bits: std::nextafter is a library call, and this runs for every window offered.
  static float step_magnitude(float f, int step)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    bits = std::uint32_t(std::int64_t(bits) + step);
    std::memcpy(&f, &bits, sizeof bits);
    return f;
  }
  static float round_up(double d)
  {
    if(!(d <= double(std::numeric_limits<float>::max()))) return std::numeric_limits<float>::infinity();
    const float f = float(d);
    if(f > 0) return step_magnitude(f, +1);
    return double(f) >= d ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  static float round_down(double d)
  {
    if(d >= double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::max();
    const float f = float(d);
    if(f > 0) return step_magnitude(f, -1);
    return double(f) <= d ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());  // 0 stays 0
  }
  // The floats hold distances and crossings in units of m_unit, a power of
  // two near the mean edge length: scaling by it is exact, and it keeps them
  // far from the float range's ends whatever the mesh's size (a mesh scaled
  // by a power of two gets the same floats).
  float key_of(double d) const { return round_down(d * m_inv_unit); }
  double distance_of_key(float key) const { return double(key) * m_unit; }
  float apex_bound(double d) const { return round_up(d * m_inv_unit); }
  double recorded_distance(float f) const { return double(f) * m_unit; }
  // the crossing `x` of the winner's ray with an edge of length `L` (0 < x < L: the winner
  // splits), as the nearest of 65536 steps
  static std::uint16_t crossing_of(double x, double L)
  {
    const double f = x / L * 65535.;
    return f > 0 ? (f < 65535. ? std::uint16_t(f + 0.5) : std::uint16_t(65535)) : std::uint16_t(0);
  }

  // One angle, one split against the recorded crossing `best_x` (within half a
  // step, L / 131070, of the winner's, up to the rounding of x / L): a window
  // crossing within a whole step of it keeps both children.  Keeping is always
  // safe; only pruning needs the side to be certain.  (Called only once a
  // crossing is recorded.)
  static void one_split(double xs, std::uint16_t best_x, double L, bool& left, bool& right)
  {
    const double step = L / 65535.;
    const double bx = double(best_x) * step;
    if(xs < bx - step) right = false;
    else if(xs > bx + step) left = false;
  }

  // Xin-Wang filter on the two endpoints v1 = source(h), v2 = target(h) of the
  // window's own edge: with D1 = D(v1) (the length of an actual path to v1),
  // f(x) = sigma + |s x| - (D1 + x) is non-increasing along the edge
  // (f' = cos - 1 <= 0), so if the window is longer than the path through v1
  // at its far end b1 it is longer everywhere; mirror for v2 at b0.  Such a
  // window is on no shortest path (a prefix of a shortest path is shortest).
  // (Trimming the interval to the root of f instead was tried: 5% faster, but
  // it lost the shortest path to vertex 4157 of mech-holes-shark with 1000
  // face sources, seed 7919001, both schemes; the cause is not understood.)
  bool survives_edge_ends(const Window& w) const
  {
    const Index h = w.halfedge;
    return survives_edge_ends(w, m_mesh.length(h), m_dist[m_mesh.source(h)], m_dist[m_mesh.target(h)]);
  }

  // the same with the edge's length and the bounds at its ends given
  static bool survives_edge_ends(const Window& w, double L, double D1, double D2)
  {
    if(D1 < infinity && longer(w.sigma + hyp(w.b1 - w.sx, w.sy), D1 + w.b1)) return false;
    if(D2 < infinity && longer(w.sigma + hyp(w.b0 - w.sx, w.sy), D2 + (L - w.b0))) return false;
    return true;
  }

  // A vertex c at (cx, +-cy) in the window's frame with an edge-free straight
  // segment to every point of the window's edge (the apex of the face ahead, or
  // the third corner of the face behind) offers D(c) + |cp| at every point p of
  // the interval.  f(p) = |sp| - |cp| has at most one critical point on the
  // edge line (where the rays from s and from c, reflected to one side, meet it
  // at the same angle), so its minimum over the interval is at an end or there.
  bool dominated_by_point(const Window& w, double cx, double cy, double dc) const
  {
    return dominated_on(w, w.b0, w.b1, cx, cy, dc);
  }

  // the same on the part [a, b] of the window's interval (c may also be the image
  // of another window on the same edge, whose interval covers [a, b])
  bool dominated_on(const Window& w, double a, double b, double cx, double cy, double dc) const
  {
    if(dc == infinity) return false;
    cy = std::abs(cy);
    const double sy = -w.sy;
    auto dominated_at = [&](double p) {
      const double ours = w.sigma + hyp(p - w.sx, sy);
      return longer(ours, dc + hyp(p - cx, cy));
    };
    if(!dominated_at(a) || !dominated_at(b)) return false;
    if(cy != sy) {
      const double p = (w.sx * cy - cx * sy) / (cy - sy);
      if(p > a && p < b && !dominated_at(p)) return false;
    }
    return true;
  }

  bool dominated_by_apex(const Window& w) const
  {
    const Index h = w.halfedge;
    double cx, cy;
    m_mesh.apex_frame(h, cx, cy);
    return dominated_by_point(w, cx, cy, m_dist[m_mesh.apex(h)]);
  }

  // The third corner of the face behind (across the window's edge) reaches
  // every point of the edge straight through that face.
  bool dominated_by_behind(const Window& w) const
  {
    const Index o = m_mesh.opposite(w.halfedge);
    if(o == null_index) return false;
    double ox, oy;
    m_mesh.apex_frame(o, ox, oy);
    return dominated_by_point(w, m_mesh.length(o) - ox, oy, m_dist[m_mesh.apex(o)]);
  }

  // all vertex filters; false if the window is useless
  bool prune_by_vertices(const Window& w) const
  {
    return survives_edge_ends(w) && !dominated_by_apex(w) && !dominated_by_behind(w);
  }

  // ------------------------------------------------------------ seeding

  // One angle, one split (Chen-Han) drops the child of a losing window on the
  // far side of the winner's ray to the apex.  Why that is safe: the winner's
  // path to the apex crosses the loser's interval, so it enters the loser's
  // cone (image -> interval) through a lateral side; from there on it is
  // shorter than the loser's distance and cuts off every ray on the far side.
  // A face source inside the loser's cone can start the winner's path inside
  // it, with no lateral crossing (seen: handle with 1000 face sources), so
  // such windows keep both children.  Vertices never lie inside a cone.
  static bool one_split_applies(const Window& w) { return !w.may_hold_source; }

  // faces holding a face source (a point on an edge counts for both faces)
  void mark_source_faces()
  {
    for(Index f : m_source_faces) m_source_face_label[f] = no_face_source;
    m_source_faces.clear();
    if(m_face_sources.empty()) return;
    if(m_source_face_label.empty()) m_source_face_label.assign(m_mesh.number_of_faces(), no_face_source);
    for(const Face_source& fs : m_face_sources) {
      note_source_face(fs.face, fs.label);
      for(int i = 0; i < 3; ++i) {
        if(fs.w[(i + 2) % 3] != 0) continue;
        const Index g = m_mesh.opposite(3 * fs.face + Index(i));
        if(g != null_index) note_source_face(Intrinsic_mesh::face(g), fs.label);
      }
    }
  }

  void note_source_face(Index f, Index label)
  {
    Index& l = m_source_face_label[f];
    if(l == no_face_source) { l = label; m_source_faces.push_back(f); }
    else if(l != label) l = several_face_sources;
  }

  // does face f hold a face source other than the one labelled `own` (null_index: any)?
  // (on the path of every child window: an array lookup, nothing when there is no face source)
  bool face_holds_source(Index f, Index own) const
  {
    if(m_source_faces.empty()) return false;
    const Index l = m_source_face_label[f];
    return l != no_face_source && (own == null_index || l != own);
  }

  void emit_from_vertex(Index v, double d, Index label)
  {
    // A shortest path through an interior saddle v leaves it at least pi away, on both sides, from
    // the direction it came from (else cutting the corner at v would shorten it): with that
    // direction known (m_arrival: an outgoing halfedge and the angle from it), the part of each
    // face's corner at v outside that sector gets no window. Angles run counterclockwise around v
    // from its first outgoing halfedge, in the order of for_each_outgoing(). (The margin, 1e-3,
    // covers the approximation of the angles: 2e-5 a corner, at most 32 corners, and as much for
    // the arrival; a saddle of more corners, or with a degenerate face, emits into all.)
    const Arrival arrival = m_arrival[v];
    bool sector = m_saddle_sectors && arrival.out != null_index && m_mesh.is_interior_saddle(v);
    double total = 0, from_arrival = 0;   // v's angle sum; the arrival's angle
    if(sector) {
      std::size_t corners = 0;
      bool found = false;
      m_mesh.for_each_outgoing(v, [&](Index h) {
        if(h == arrival.out) { from_arrival = total + double(arrival.offset); found = true; }
        total += double(m_mesh.corner_angle_at(h));   // (NaN in a degenerate face)
        ++corners;
      });
      sector = found && corners <= 32 && total > 0;   // (false if NaN)
    }
    const double pi = 3.14159265358979323846, margin = 1e-3;
    const double lo = pi - margin, hi = total - pi + margin;
    double position = 0;   // of the halfedge being walked
    // relax the neighbours along edges, and put a window over each opposite edge
    m_mesh.for_each_outgoing(v, [&](Index h) {
      const Index u = m_mesh.target(h);
      const Index back = m_mesh.opposite(h);
      if(relax_vertex(u, d + m_mesh.length(h), label, v | vertex_bit) && m_mesh.is_saddle(u))
        queue_saddle(u, m_dist[u], Arrival{back, 0.f});
      const Index hp = Intrinsic_mesh::prev(h);
      if(m_mesh.opposite(hp) == null_index) { // border edge into v: its other end is no target of v's outgoing
        const Index w = m_mesh.source(hp);
        if(relax_vertex(w, d + m_mesh.length(hp), label, v | vertex_bit) && m_mesh.is_saddle(w))
          queue_saddle(w, m_dist[w], no_arrival());
      }
      const double corner = double(m_mesh.corner_angle_at(h)), here = position;
      position += corner;
      if(m_mesh.is_degenerate_face(Intrinsic_mesh::face(h))) return;
      // the part [from, to] of the face's corner at v (angles from the direction of h) in the
      // sector
      double from = 0, to = infinity;
      if(sector) {
        double start = here - from_arrival;   // the corner is [start, start + corner] from the arrival
        if(start < 0) start += total;
        from = corner; to = 0;
        for(double turn : {0., total}) {   // the sector [lo, hi], and once more a turn later
          const double a = std::max(0., lo - start + turn), b = std::min(corner, hi - start + turn);
          if(a <= b) { from = std::min(from, a); to = std::max(to, b); }
        }
        if(from > to) return;
        if(to >= corner) to = infinity;
      }
      const Index e = Intrinsic_mesh::next(h);   // edge opposite v in this face
      const Index g = m_mesh.opposite(e);
      if(g == null_index || m_mesh.is_degenerate_face(Intrinsic_mesh::face(g))) return;
      const double Lg = m_mesh.length(g);
      double ex, ey;
      m_mesh.apex_frame(e, ex, ey);
      // in g's frame v is at (Lg - ex, -ey), target(h) at (Lg, 0) and the corner turns
      // counterclockwise from it: the ray at angle t from v -> target(h) meets the edge at x(t)
      auto x_at = [&](double t, double fallback) {
        const double dx = ex * std::cos(t) - ey * std::sin(t), dy = ex * std::sin(t) + ey * std::cos(t);
        return dy > 0 ? std::max(0., std::min(Lg, Lg - ex + ey * dx / dy)) : fallback;
      };
      const double b1 = from > 0 ? x_at(from, Lg) : Lg, b0 = to < infinity ? x_at(to, 0.) : 0.;
      Window w{b0, std::max(b0, b1), Lg - ex, -ey, d, g, label, v | vertex_bit, no_window, 0.f,
               face_holds_source(Intrinsic_mesh::face(h), null_index)};
      offer(w);
    });
  }

  // Windows of a source point with weights `wt` in face `f`, over every edge
  // of `f` that does not contain the point; a point on an edge also seeds the
  // face across that edge.
  void seed_face_source(const Face_source& fs)
  {
    int zeros = 0, nonzero = -1;
    for(int i = 0; i < 3; ++i) { if(fs.w[i] == 0) ++zeros; else nonzero = i; }
    if(zeros == 2) { // at a corner
      const Index v = m_mesh.source(3 * fs.face + Index(nonzero));
      relax_vertex(v, 0., fs.label, null_index);
      queue_saddle(v, 0., no_arrival());
      return;
    }
    seed_point_in_face(fs.face, fs.w, fs.label, true);
  }

  void seed_point_in_face(Index f, const double wt[3], Index label, bool cross_edges)
  {
    // vertex distances
    double px, py;
    face_point_in_frame(f, wt, 3 * f, px, py);
    const double L0 = m_mesh.length(3 * f);
    const double cx[3] = {0., L0, m_mesh.apex_x(3 * f)}, cy[3] = {0., 0., m_mesh.apex_y(3 * f)};
    for(int i = 0; i < 3; ++i) {
      const Index v = m_mesh.source(3 * f + Index(i));
      if(relax_vertex(v, hyp(px - cx[i], py - cy[i]), label, null_index) && m_mesh.is_saddle(v))
        queue_saddle(v, m_dist[v], no_arrival());
    }
    if(m_mesh.is_degenerate_face(f)) return;
    for(int i = 0; i < 3; ++i) {
      const Index h = 3 * f + Index(i);
      const double w_apex = wt[(i + 2) % 3];
      if(w_apex == 0) { // the point lies on this edge
        const Index g = m_mesh.opposite(h);
        if(cross_edges && g != null_index) {
          const double t = wt[(i + 1) % 3];    // parameter from source(h) to target(h)
          double wg[3] = {0, 0, 0};
          const int j = int(g % 3);            // g runs from target(h) to source(h)
          wg[j] = t; wg[(j + 1) % 3] = 1 - t;
          seed_point_in_face(Intrinsic_mesh::face(g), wg, label, false);
        }
        continue;
      }
      const Index g = m_mesh.opposite(h);
      if(g == null_index || m_mesh.is_degenerate_face(Intrinsic_mesh::face(g))) continue;
      double hx, hy;
      face_point_in_frame(f, wt, h, hx, hy);
      const double Lg = m_mesh.length(g);
      Window w{0., Lg, Lg - hx, -hy, 0., g, label, null_index, no_window, 0.f,
               face_holds_source(f, label)};
      offer(w);
    }
  }

  // coordinates of the face point in the frame of halfedge `h` of face `f`
  void face_point_in_frame(Index f, const double wt[3], Index h, double& x, double& y) const
  {
    const int i = int(h - 3 * f);
    const double wt_target = wt[(i + 1) % 3], wt_apex = wt[(i + 2) % 3];
    x = wt_target * m_mesh.length(h) + wt_apex * m_mesh.apex_x(h);
    y = wt_apex * m_mesh.apex_y(h);
  }

  // ------------------------------------------------------------ propagation

  void offer(const Window& w)
  {
    const Index h = w.halfedge;
    offer(w, m_mesh.length(h), m_mesh.source(h), m_mesh.target(h));
  }

  // `L`, `v1`, `v2`: length, source and target of the window's halfedge (known
  // to the caller from the face the window leaves: no look-up across the edge)
  void offer(const Window& w, double L, Index v1, Index v2)
  {
    const Index h = w.halfedge;
    if(!(w.b1 - w.b0 > 1e-12 * L) || !(w.sy <= 0)) return;
    if(m_algorithm == ICH) {
      if(!prune_by_vertices(w)) return;
      const double key = window_key(w);
      if(key <= m_max_distance) push(key_of(key), allocate(w));
      return;
    }
    // EDGE_BATCHED: the filter on the edge's ends, here only (see process_halfedge())
    if(m_offer_filter == 1 && !survives_edge_ends(w, L, m_dist[v1], m_dist[v2])) return;
    if(m_offer_filter == 2 && !prune_by_vertices(w)) return;
    const double key = window_key(w);
    if(key > m_max_distance) return;
    if(key >= m_cut) { m_dropped_min = std::min(m_dropped_min, key); return; }  // see run_queue()
    touch_halfedge(h);
    Halfedge_state& hs = m_hstate[h];
    const Index head = hs.pending_head();
    const Index id = allocate_in_list(w, head);
    const float batch = head == no_window ? std::numeric_limits<float>::infinity() : m_windows[head].batch_key;
    const float lower = key_of(key);
    Window& added = m_windows[id];
    added.next = head;
    added.batch_key = std::min(lower, batch);
    hs.set_pending_head(id);
    if(lower < batch) push(lower, h);
  }

  void process_vertex(Index v)
  {
    ++m_stats.pseudo_sources;
    emit_from_vertex(v, m_dist[v], m_label[v]);
  }

  void process_window(Index id)
  {
    if(!prune_by_vertices(m_windows[id])) { release(id); return; }
    const Window w = m_windows[id];
    const Index h = w.halfedge;
    ++m_stats.windows_propagated;
    if(m_keep_windows) m_kept.push_back(id);
    else release(id);

    const double L = m_mesh.length(h);
    double cx, cy;
    m_mesh.apex_frame(h, cx, cy);
    // where the ray from the image through the apex meets the edge
    const double xs = w.sx + (cx - w.sx) * (-w.sy) / (cy - w.sy);
    bool left = xs > w.b0, right = xs < w.b1;
    if(left && right) {
      const double dc = w.sigma + hyp(cx - w.sx, cy - w.sy);
      touch_halfedge(h);
      Halfedge_state& best = m_hstate[h];
      const double recorded = recorded_distance(best.apex_dist);
      if(dc < recorded && longer(recorded, dc)) {  // a clearly better window: it may split
        best.apex_dist = apex_bound(dc); best.apex_x = crossing_of(xs, L);
        const Index c = m_mesh.apex(h);
        if(relax_vertex(c, dc, w.label, id) && m_mesh.is_saddle(c))
          queue_saddle(c, dc, window_arrival(h, w.sx, w.sy, cx, cy));
      } else {
        // One angle, one split: a window reaching the apex later than the
        // recorded one keeps only the child on its own side of the winner's ray
        // (unless a face source may lie in its cone: see one_split_applies()).
        if(one_split_applies(w)) one_split(xs, best.apex_x, L, left, right);
      }
    } else if(grazes_apex(w, xs, L)) {
      relax_grazed_apex(w, id, h, cx, cy);
    }
    if(left) make_child(w, id, Intrinsic_mesh::prev(h), xs, true, L, cx, cy);
    if(right) make_child(w, id, Intrinsic_mesh::next(h), xs, false, L, cx, cy);
  }

  // The ray through the apex runs along an end of the window (up to rounding): the apex is seen
  // from the window's edge, at the distance through that end, but the window does not split.
  // Without this, vertices exactly in line with window ends are never given a distance (an
  // axis-aligned cylinder: the source's generator line and, developed, its border circle).
  // Such a window must not become the one-angle-one-split winner: it covers one side only.
  static bool grazes_apex(const Window& w, double xs, double L)
  {
    const double tol = 1e-10 * L;
    return xs >= w.b0 - tol && xs <= w.b1 + tol;
  }

  void relax_grazed_apex(const Window& w, Index id, Index h, double cx, double cy)
  {
    const double dc = w.sigma + hyp(cx - w.sx, cy - w.sy);
    const Index c = m_mesh.apex(h);
    if(relax_vertex(c, dc, w.label, id) && m_mesh.is_saddle(c)) queue_saddle(c, dc, window_arrival(h, w.sx, w.sy, cx, cy));
  }

  // EDGE_BATCHED: propagate all windows waiting on halfedge h across its face
  void process_halfedge(Index h, float key)
  {
    Halfedge_state& hs = m_hstate[h];
    const Index head = hs.pending_head();
    if(head == no_window || key != m_windows[head].batch_key) return;  // stale
    m_batch.clear();
    m_batch_chunks.clear();
    for(Index id = head; id != no_window; id = m_windows[id].next) {
      m_batch.push_back(id);
      if(is_chunk_start(id)) m_batch_chunks.push_back(id);
    }
    hs.set_pending_head(no_window);

    // The vertex filters ran when the windows were offered (the edge's ends), not again here
    // with the bounds of now and the face ahead and behind: that pruned 0.2 % of the windows
    // (armadillo +1 Loop -> 2,500: 50K of 23M; one source on bunny00 or the 711K mesh: 1-2 %
    // more windows without it) for a sixth of the time (one source on the 711K mesh: 11.7 ->
    // 9.7 s; the evolution's runs -13 %).
    const double L = m_mesh.length(h);
    double cx, cy;
    m_mesh.apex_frame(h, cx, cy);
    const std::size_t n = m_batch.size();

    // one angle, one split, over the batch: the window reaching the apex first
    // (if clearly better than any earlier one) may split, the others keep the
    // child on their side of the winner's ray (Chen-Han).
    m_batch_xs.resize(n);
    double dmin = infinity;
    std::size_t imin = n;
    for(std::size_t i = 0; i < n; ++i) {
      const Window& w = m_windows[m_batch[i]];
      const double xs = w.sx + (cx - w.sx) * (-w.sy) / (cy - w.sy);
      m_batch_xs[i] = xs;
      // selected without branches (whether the ray splits the window mispredicted a third of
      // the time; the root is cheaper)
      const double dc = w.sigma + hyp(cx - w.sx, cy - w.sy);
      const bool better = (xs > w.b0) & (xs < w.b1) & (dc < dmin);
      dmin = better ? dc : dmin;
      imin = better ? i : imin;
    }
    std::size_t winner = n;
    if(imin < n) {
      touch_halfedge(h);
      Halfedge_state& best = m_hstate[h];
      const double recorded = recorded_distance(best.apex_dist);
      if(dmin < recorded && longer(recorded, dmin)) {
        best.apex_dist = apex_bound(dmin); best.apex_x = crossing_of(m_batch_xs[imin], L);
        winner = imin;
        const Index c = m_mesh.apex(h);
        const Window& wmin = m_windows[m_batch[imin]];
        if(relax_vertex(c, dmin, wmin.label, m_batch[imin]) && m_mesh.is_saddle(c))
          queue_saddle(c, dmin, window_arrival(h, wmin.sx, wmin.sy, cx, cy));
      }
    }
    const std::uint16_t best_x = m_hstate[h].apex_x;
    // The window reaching the apex first also bounds the others where their intervals
    // overlap its own (there its distance is that of a real path): a window it beats on
    // the whole overlap is dropped if the overlap covers it, else cut back to the part
    // outside (if that is one end).  One source: 5-9 % fewer windows on bunny00,
    // armadillo and refined_elephant (26K-44K vertices), 6 % at 178K, 12 % at 711K;
    // 0-4 % faster below 178K, 2 s of 21.9 at 711K; distances identical.
    Window first{};
    if(imin < n) first = m_windows[m_batch[imin]];
    for(std::size_t i = 0; i < n; ++i) {
      const Index id = m_batch[i];
      Window w = m_windows[id];
      if(imin < n && i != imin) {
        const double a = std::max(w.b0, first.b0), b = std::min(w.b1, first.b1);
        if(a < b && dominated_on(w, a, b, first.sx, first.sy, first.sigma)) {
          if(a <= w.b0 && b >= w.b1) { --m_live; continue; }
          if(a <= w.b0) w.b0 = b;
          else if(b >= w.b1) w.b1 = a;
        }
      }
      ++m_stats.windows_propagated;
      if(m_keep_windows) { m_windows[id].b0 = w.b0; m_windows[id].b1 = w.b1; m_kept.push_back(id); }
      else --m_live;   // (its slot is given back with its chunk, after the batch)
      const double xs = m_batch_xs[i];
      bool left = xs > w.b0, right = xs < w.b1;
      if(!(left && right) && grazes_apex(w, xs, L)) relax_grazed_apex(w, id, h, cx, cy);
      if(left && right && i != winner && one_split_applies(w)) one_split(xs, best_x, L, left, right);
      if(left) make_child(w, id, Intrinsic_mesh::prev(h), xs, true, L, cx, cy);
      if(right) make_child(w, id, Intrinsic_mesh::next(h), xs, false, L, cx, cy);
    }
    for(Index c : m_batch_chunks) release_chunk(c);   // (not before: the batch reads its windows to the end)
  }

  // Child of `w` over the face edge `e` (prev(h): apex -> source(h), or next(h):
  // target(h) -> apex), re-expressed on the halfedge across it.
  void make_child(const Window& w, Index id, Index e, double xs, bool is_left,
                  double L, double cx, double cy)
  {
    const Index g = m_mesh.opposite(e);
    if(g == null_index || m_mesh.is_degenerate_face(Intrinsic_mesh::face(g))) return;
    const double Lg = m_mesh.length(e);  // = length(g): one length per edge
    // frame of g: origin at source(g), x towards target(g)
    double ox, oy, ux, uy;
    if(is_left) { ox = 0; oy = 0; ux = cx / Lg; uy = cy / Lg; }             // g: source(h) -> apex
    else { ox = cx; oy = cy; ux = (L - cx) / Lg; uy = -cy / Lg; }            // g: apex -> target(h)
    auto to_g = [&](double x, double y, double& X, double& Y) {
      const double dx = x - ox, dy = y - oy;
      X = dx * ux + dy * uy;
      Y = ux * dy - uy * dx;
    };
    double sX, sY;
    to_g(w.sx, w.sy, sX, sY);
    if(sY > 0) sY = 0;
    // where the ray from the image through the edge point (b,0) meets g's line
    auto hit = [&](double b) {
      double qX, qY;
      to_g(b, 0., qX, qY);
      const double den = qY - sY;
      if(!(den > 0)) return qX;
      return sX + (qX - sX) * (-sY) / den;
    };
    double b0, b1;
    if(is_left) { b0 = hit(w.b0); b1 = (w.b1 < xs) ? hit(w.b1) : Lg; }
    else { b0 = (w.b0 > xs) ? hit(w.b0) : 0.; b1 = hit(w.b1); }
    b0 = std::max(0., std::min(Lg, b0));
    b1 = std::max(0., std::min(Lg, b1));
    Window c{b0, b1, sX, sY, w.sigma, g, w.label, id, no_window, 0.f,
             w.may_hold_source || face_holds_source(Intrinsic_mesh::face(w.halfedge), null_index)};
    // g runs from target(e) to source(e)
    offer(c, Lg, m_mesh.target(e), m_mesh.source(e));
  }

  // ------------------------------------------------------------ queries

  void index_windows_by_halfedge()
  {
    // counting sort over the halfedges holding kept windows only (their slots), so that a
    // small run costs what it kept
    if(m_halfedge_slot.empty()) m_halfedge_slot.assign(m_hstate.size(), 0);
    for(Index id : m_kept) {
      const Index h = m_windows[id].halfedge;
      if(m_halfedge_slot[h] == 0) { m_slotted_halfedges.push_back(h); m_halfedge_slot[h] = Index(m_slotted_halfedges.size()); }
    }
    const std::size_t nt = m_slotted_halfedges.size();
    m_halfedge_window_begin.assign(nt + 1, 0);
    for(Index id : m_kept) ++m_halfedge_window_begin[m_halfedge_slot[m_windows[id].halfedge]];
    for(std::size_t t = 0; t < nt; ++t) m_halfedge_window_begin[t + 1] += m_halfedge_window_begin[t];
    m_halfedge_windows.resize(m_kept.size());
    for(Index id : m_kept) m_halfedge_windows[m_halfedge_window_begin[m_halfedge_slot[m_windows[id].halfedge] - 1]++] = id;
    for(std::size_t t = nt; t > 0; --t) m_halfedge_window_begin[t] = m_halfedge_window_begin[t - 1];
    m_halfedge_window_begin[0] = 0;
  }

  struct Best
  {
    double dist = infinity;
    Index label = null_index;
    enum Via { NONE, WINDOW, VERTEX, SOURCE } via = NONE;
    Index element = null_index;  // window id, vertex, or face source position
  };

  Best best_at_face_point(Index f, const double w[3]) const
  {
    return best_at_face_point_if(f, w, [](Index) { return true; });
  }

  // the same among the (pseudo-)sources whose label passes `keep`
  template <class Keep>
  Best best_at_face_point_if(Index f, const double w[3], const Keep& keep) const
  {
    if(!windows_kept())
      throw std::logic_error("exact geodesics: point queries need a propagation that keeps its windows");
    if(f >= m_mesh.number_of_faces())
      throw std::invalid_argument("exact geodesics: query face is not a face of the mesh");
    Best best;
    double px, py;
    face_point_in_frame(f, w, 3 * f, px, py);
    const double L0 = m_mesh.length(3 * f);
    const double cx[3] = {0., L0, m_mesh.apex_x(3 * f)}, cy[3] = {0., 0., m_mesh.apex_y(3 * f)};
    for(int i = 0; i < 3; ++i) {
      const Index v = m_mesh.source(3 * f + Index(i));
      const double d = m_dist[v] + hyp(px - cx[i], py - cy[i]);
      if(d < best.dist && keep(m_label[v])) { best.dist = d; best.label = m_label[v]; best.via = Best::VERTEX; best.element = v; }
    }
    // sources inside this face (or on its edges, seen from this face)
    for(std::size_t k = 0; k < m_face_sources.size(); ++k) {
      const Face_source& fs = m_face_sources[k];
      double sx, sy;
      if(!face_source_in_face(fs, f, sx, sy)) continue;
      const double d = hyp(px - sx, py - sy);
      if(d < best.dist && keep(fs.label)) { best.dist = d; best.label = fs.label; best.via = Best::SOURCE; best.element = Index(k); }
    }
    for(int i = 0; i < 3; ++i) {
      const Index h = 3 * f + Index(i);
      double qx, qy;
      face_point_in_frame(f, w, h, qx, qy);
      const Index t = m_halfedge_slot.empty() ? 0 : m_halfedge_slot[h];  // slot + 1; 0: no window
      if(t == 0) continue;
      for(Index k = m_halfedge_window_begin[t - 1]; k < m_halfedge_window_begin[t]; ++k) {
        const Window& win = m_windows[m_halfedge_windows[k]];
        if(!keep(win.label)) continue;
        const double den = qy - win.sy;
        if(!(den > 0)) continue;
        const double x = win.sx + (qx - win.sx) * (-win.sy) / den;  // crossing of the edge
        if(x < win.b0 - 1e-12 * m_mesh.length(h) || x > win.b1 + 1e-12 * m_mesh.length(h)) continue;
        const double d = win.sigma + hyp(qx - win.sx, qy - win.sy);
        if(d < best.dist) {
          best.dist = d; best.label = win.label; best.via = Best::WINDOW; best.element = m_halfedge_windows[k];
        }
      }
    }
    return best;
  }

  // position (in the frame of halfedge 3f) of a face source if it lies in face f
  bool face_source_in_face(const Face_source& fs, Index f, double& x, double& y) const
  {
    if(fs.face == f) { face_point_in_frame(f, fs.w, 3 * f, x, y); return true; }
    // on an edge shared with f?
    for(int i = 0; i < 3; ++i) {
      if(fs.w[(i + 2) % 3] != 0) continue;
      const Index h = 3 * fs.face + Index(i);
      const Index g = m_mesh.opposite(h);
      if(g == null_index || Intrinsic_mesh::face(g) != f) continue;
      const double t = fs.w[(i + 1) % 3];
      double wg[3] = {0, 0, 0};
      const int j = int(g % 3);
      wg[j] = t; wg[(j + 1) % 3] = 1 - t;
      face_point_in_frame(f, wg, 3 * f, x, y);
      return true;
    }
    return false;
  }

  // continue a path at the point (px,py) in the frame of halfedge h0 of face f
  void follow(const Best& b, Index h0, double px, double py, std::vector<Surface_point>& path) const
  {
    if(b.via == Best::VERTEX) {
      path.push_back(Surface_point{Surface_point::VERTEX, b.element});
      follow_vertex(b.element, path);
    } else if(b.via == Best::SOURCE) {
      const Face_source& fs = m_face_sources[b.element];
      path.push_back(Surface_point{Surface_point::FACE, fs.face, fs.w[0], fs.w[1], fs.w[2]});
    } else if(b.via == Best::WINDOW) {
      // express the point in the window's frame
      const Window& win = m_windows[b.element];
      const Index f = Intrinsic_mesh::face(h0);
      double wt[3];
      barycentric_in_face(f, h0, px, py, wt);
      double qx, qy;
      face_point_in_frame(f, wt, win.halfedge, qx, qy);
      follow_window(b.element, qx, qy, path);
    }
  }

  void barycentric_in_face(Index f, Index h, double x, double y, double wt[3]) const
  {
    // frame of h: source (0,0), target (L,0), apex (ax,ay)
    const int i = int(h - 3 * f);
    const double L = m_mesh.length(h), ax = m_mesh.apex_x(h), ay = m_mesh.apex_y(h);
    const double wa = ay > 0 ? y / ay : 0.;
    const double wtg = L > 0 ? (x - wa * ax) / L : 0.;
    wt[(i + 2) % 3] = wa;
    wt[(i + 1) % 3] = wtg;
    wt[i] = 1 - wa - wtg;
  }

  // the path arrives at (qx,qy) (frame of the window's halfedge, inside its face)
  // along a ray of window `id`; walk back to the source
  void follow_window(Index id, double qx, double qy, std::vector<Surface_point>& path) const
  {
    std::size_t guard = 0;
    while(true) {
      if(++guard > 4 * m_windows.size() + 16)
        throw std::runtime_error("exact geodesics: path tracing did not terminate");
      const Window& win = m_windows[id];
      const Index h = win.halfedge;
      const double L = m_mesh.length(h);
      const double den = qy - win.sy;
      double x = den > 0 ? win.sx + (qx - win.sx) * (-win.sy) / den : win.sx;
      x = std::max(0., std::min(L, x));
      // crossing point on the edge, reported on the halfedge across (the parent's side)
      if(win.from == null_index || (win.from & vertex_bit)) {  // emitted by a (pseudo-)source
        if(win.sy < 0 || (x > 0 && x < L)) // skip when the crossing is the source itself
          path.push_back(Surface_point{Surface_point::EDGE, h, L > 0 ? x / L : 0.});
        if(win.from != null_index) {
          const Index origin = win.from & ~vertex_bit;
          path.push_back(Surface_point{Surface_point::VERTEX, origin});
          follow_vertex(origin, path);
        } else {
          // a face source: the one whose image this is
          const Face_source* fs = nullptr;
          for(const Face_source& s : m_face_sources) if(s.label == win.label) { fs = &s; }
          if(fs) path.push_back(Surface_point{Surface_point::FACE, fs->face, fs->w[0], fs->w[1], fs->w[2]});
        }
        return;
      }
      path.push_back(Surface_point{Surface_point::EDGE, h, L > 0 ? x / L : 0.});
      // the point (x,0) of h is the point (L-x, 0) of the opposite halfedge, an edge of the parent's face
      const Index g = m_mesh.opposite(h);
      const Window& par = m_windows[win.from];
      const Index f = Intrinsic_mesh::face(g);
      double wt[3] = {0, 0, 0};
      const int j = int(g - 3 * f);
      const double t = L > 0 ? (L - x) / L : 0.;  // from source(g)
      wt[j] = 1 - t; wt[(j + 1) % 3] = t;
      face_point_in_frame(f, wt, par.halfedge, qx, qy);
      id = win.from;
    }
  }

  void follow_vertex(Index v, std::vector<Surface_point>& path) const
  {
    std::size_t guard = 0;
    while(true) {
      if(++guard > m_mesh.number_of_vertices() + 16)
        throw std::runtime_error("exact geodesics: path tracing did not terminate");
      const Index p = m_vertex_parent.empty() ? null_index : m_vertex_parent[v];
      if(p == null_index) {
        // a vertex source, or a vertex of a face holding a source point
        for(const Face_source& s : m_face_sources) {
          if(s.label != m_label[v]) continue;
          bool incident = false;
          for(int i = 0; i < 3; ++i) incident = incident || m_mesh.source(3 * s.face + Index(i)) == v;
          if(incident && m_dist[v] > 0)
            path.push_back(Surface_point{Surface_point::FACE, s.face, s.w[0], s.w[1], s.w[2]});
          if(incident) return;
        }
        return;
      }
      if(p & vertex_bit) {
        v = p & ~vertex_bit;
        path.push_back(Surface_point{Surface_point::VERTEX, v});
        continue;
      }
      // apex of the window's face
      const Window& win = m_windows[p];
      follow_window(p, m_mesh.apex_x(win.halfedge), m_mesh.apex_y(win.halfedge), path);
      return;
    }
  }

  // ------------------------------------------------------------ data

  const Intrinsic_mesh& m_mesh;
  std::vector<std::pair<Index, Index> > m_vertex_sources;  // (vertex, label)
  std::vector<Face_source> m_face_sources;
  // per face: the label of the face source in it, or one of these two
  static constexpr Index no_face_source = null_index, several_face_sources = null_index - 1;
  std::vector<Index> m_source_face_label;  // allocated at the first run with face sources
  std::vector<Index> m_source_faces;       // faces whose entry is set
  std::vector<Index> m_targets;
  double m_max_distance = infinity;
  double m_target_bound = infinity;                                        // set_target_pruning()
  const std::function<double(Index)>* m_distance_to_targets = nullptr;
  // target runs: the targets' distance bound once all are reached (windows and
  // vertex events at or beyond it are dropped), and the smallest key dropped
  double m_cut = infinity, m_dropped_min = infinity;
  double m_stop_key = infinity;
  bool m_keep_windows = false;
  bool m_saddle_sectors = true;
  bool m_dirty = true;
  // incremental runs (set_vertex_field())
  bool m_field_valid = false, m_incremental = false;
  std::vector<std::uint32_t> m_field_stamp;
  std::uint32_t m_field_run = 0;
  std::vector<Index> m_improved;

  std::vector<double> m_dist;
  std::vector<Index> m_label;
  std::vector<Arrival> m_arrival;   // per saddle, see queue_saddle()
  std::vector<Index> m_touched_vertices;
  // Everything the propagation keeps per halfedge, in 10 bytes (with many
  // sources every halfedge's state is live: it is most of a run's memory).
  // The recorded values are bounds, never answers: the apex distance is a
  // float rounded up, in units of m_unit (see key_of()); the crossing is a
  // 16-bit fraction of the edge, and a crossing within its rounding decides
  // nothing (see one_split()).  The smallest key of the pending windows is in
  // the first of them (Window::batch_key).  Distances come from the windows,
  // in double.  (Packed to 2-byte alignment: `pending` sits at offset 6.)
#pragma pack(push, 2)
  struct Halfedge_state
  {
    float apex_dist = std::numeric_limits<float>::infinity(); // best distance seen at the apex of the face ahead ...
    std::uint16_t apex_x = 0;  // ... and where its ray crossed the edge, in 1/65535 of its length (one angle, one split)
    Index pending = no_window; // the windows waiting on it (EDGE_BATCHED) (linked through Window::next), | touched_bit once touched
    Index pending_head() const { return pending & ~touched_bit; }
    void set_pending_head(Index id) { pending = (pending & touched_bit) | id; }
    bool touched() const { return (pending & touched_bit) != 0; }
  };
  static constexpr Index touched_bit = Index(1) << 31;
  static constexpr Index no_window = touched_bit - 1;  // window ids are below it
#pragma pack(pop)
  static_assert(sizeof(Halfedge_state) == 10, "the halfedge state should stay 10 bytes");
  std::vector<Halfedge_state> m_hstate;
  std::vector<Index> m_touched_halfedges;   // unless m_all_touched
  bool m_all_touched = false;
  // queries: per halfedge 0, or 1 + its slot in m_halfedge_window_begin (allocated by the
  // first run that keeps windows)
  std::vector<Index> m_halfedge_slot, m_slotted_halfedges;
  std::vector<Index> m_batch, m_batch_chunks;
  std::vector<double> m_batch_xs;
  Algorithm m_algorithm = BUCKETED;
  // Tuning, measured on bunny00 / refined_elephant / armadillo with 1, 100 and
  // 2000 sources (CPU time): at creation only the edge-end filter runs (1; 0:
  // none, 2: all vertex filters), which keeps the queue small with many
  // sources.  (Trimming the windows of a batch against each other removed up
  // to 25% of the windows but cost more than it saved; it was taken out.)
  int m_offer_filter = 1;

  Window_pool m_windows;
  Index m_free_head = no_window;   // ICH: released windows, linked through Window::next
  Index m_free_chunk = no_window;  // batched modes: released chunks, linked through the first slot's Window::next
  unsigned m_chunk_shift = 0;      // see allocate_in_list()
  std::vector<Index> m_kept;
  std::vector<Index> m_vertex_parent;
  std::vector<Index> m_halfedge_window_begin, m_halfedge_windows;
  std::priority_queue<Event, std::vector<Event>, std::greater<Event> > m_queue;
  static constexpr std::size_t max_buckets = std::size_t(1) << 24;
  Chunked_buckets<Event> m_buckets;   // BUCKETED
  std::vector<Event> m_bucket_work;
  static constexpr std::size_t walk_block = 32;   // see walk_pending_lists()
  std::size_t m_walked_links = 0;
  static constexpr std::size_t group_digits = 2048;
  std::vector<std::uint32_t> m_group_count = std::vector<std::uint32_t>(group_digits);
  unsigned m_group_shift = 0;   // the smallest with (number of halfedges - 1) >> it < group_digits - 1
  std::size_t m_bucket_current = 0;
  double m_bucket_width = 1;
  double m_unit = 1, m_inv_unit = 1;  // of the float state: a power of two near the mean edge length
  // bucket width / mean edge length.  0.7 rather than 1: a thinner front, so fewer windows wait
  // at once (2,000 sources: peak RSS -0.15 to -0.3 MB on armadillo and bunny00) and slightly
  // fewer are created (-0.2 to -0.6 % with 1, 100 and 2,000 sources); time within noise
  double m_bucket_factor = 0.7;
  std::size_t m_live = 0;
  Statistics m_stats;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_XIN_WANG_PROPAGATION_H
