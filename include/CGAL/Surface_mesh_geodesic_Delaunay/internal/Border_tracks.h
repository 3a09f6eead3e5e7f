// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BORDER_TRACKS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BORDER_TRACKS_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Fit_to_input.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Projected_relaxation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * The input's border loops as tracks the output's border vertices slide along.  The output's
 * border vertices come from samples on input border vertices; a vertex that moves along its
 * input loop's polyline (by arc length) stays on the input's border, so the loops keep their
 * samples, and it stays strictly between its two border neighbours (at most half way to each),
 * so the loop keeps its order.  finish() checks the order: the vertices of an output border
 * loop that are attached to one input loop, consecutively, must lie at distinct places, in the
 * loop's order (the output's border halfedges run the way the input's do), once round the loop
 * for a whole output loop, and no other output loop may touch that input loop; the others (a
 * repair's sample off the border, a pinched vertex, a part out of order) do not slide.
 */
template <class Kernel, class PolygonMesh>
class Border_tracks
{
  typedef typename Kernel::Point_3 Point;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;

  struct Loop { std::vector<Point> points; std::vector<double> arc; };   // arc[i]: length up to point i; arc.back(): the loop's
  // a vertex's loop and arc length, and its border neighbours ahead and behind on the loop
  struct Place { std::size_t loop; double s; vertex_descriptor ahead, behind; };

public:
  // a loop of the input's border, its points in order
  void add_loop(const std::vector<Point>& points)
  {
    Loop l;
    l.points = points;
    l.arc.assign(points.size() + 1, 0.);
    for(std::size_t i = 0; i < points.size(); ++i)
      l.arc[i + 1] = l.arc[i] + std::sqrt(CGAL::to_double(CGAL::squared_distance(points[i], points[(i + 1) % points.size()])));
    m_loops.push_back(std::move(l));
  }

  // v of the output sits at point `index` of loop `loop`
  void attach(vertex_descriptor v, std::size_t loop, std::size_t index)
  {
    m_place[v] = Place{loop, m_loops[loop].arc[index], vertex_descriptor(), vertex_descriptor()};
  }

  // after the attachments: the output's border loops checked as above, the others detached
  void finish(const PolygonMesh& out)
  {
    std::vector<std::vector<vertex_descriptor> > cycles;   // output border loops, in their halfedges' order
    std::vector<std::size_t> cycles_on(m_loops.size(), 0);
    std::set<halfedge_descriptor> seen;
    for(halfedge_descriptor h0 : halfedges(out)) {
      if(!CGAL::is_border(h0, out) || seen.count(h0)) continue;
      std::vector<vertex_descriptor> cycle;
      halfedge_descriptor h = h0;
      do { seen.insert(h); cycle.push_back(source(h, out)); h = next(h, out); } while(h != h0 && cycle.size() <= num_halfedges(out));
      // (every input loop the cycle touches counts it)
      std::set<std::size_t> loops;
      for(vertex_descriptor v : cycle) {
        const auto it = m_place.find(v);
        if(it != m_place.end()) loops.insert(it->second.loop);
      }
      for(std::size_t l : loops) ++cycles_on[l];
      cycles.push_back(std::move(cycle));
    }
    for(const std::vector<vertex_descriptor>& cycle : cycles) {
      const std::size_t n = cycle.size();
      std::vector<const Place*> place(n, nullptr);
      for(std::size_t i = 0; i < n; ++i) {
        const auto it = m_place.find(cycle[i]);
        if(it != m_place.end() && cycles_on[it->second.loop] == 1) place[i] = &it->second;
      }
      // runs of consecutive vertices on one loop: whole cycles must go once round it, parts of
      // cycles less, every step forward (the output's border runs the way the input's does)
      std::vector<char> keep(n, 0);
      const bool whole = place[0] && std::all_of(place.begin(), place.end(), [&](const Place* p) { return p && p->loop == place[0]->loop; });
      auto same_loop = [&](std::size_t i, std::size_t j) { return place[i] && place[j] && place[i]->loop == place[j]->loop; };
      std::size_t first = 0;   // a run's start: a vertex whose predecessor does not continue it
      if(!whole) while(first < n && same_loop((first + n - 1) % n, first)) ++first;
      for(std::size_t k = 0; k < n && n >= 3; ) {
        const std::size_t i0 = (first + k) % n;
        std::size_t len = 1;
        while(len < n && same_loop((i0 + len - 1) % n, (i0 + len) % n)) ++len;
        if(place[i0]) {
          const double length = m_loops[place[i0]->loop].arc.back();
          double turn = 0;
          bool forward = true;
          const std::size_t steps = whole ? n : len - 1;
          for(std::size_t j = 0; j < steps; ++j) {
            const double gap = wrap(place[(i0 + j + 1) % n]->s - place[(i0 + j) % n]->s, length);
            forward = forward && gap > 0;
            turn += gap;
          }
          const bool ok = forward && (whole ? std::abs(turn - length) <= 1e-9 * length : turn < length);
          for(std::size_t j = 0; j < len; ++j) keep[(i0 + j) % n] = ok;
        }
        k += len;
      }
      for(std::size_t i = 0; i < n; ++i) {
        const auto it = m_place.find(cycle[i]);
        if(it == m_place.end()) continue;
        if(!keep[i]) { m_place.erase(it); continue; }
        it->second.ahead = cycle[(i + 1) % n];
        it->second.behind = cycle[(i + n - 1) % n];
      }
    }
  }

  // whether v can slide, and by how much (arc length) back and forward: half the way to its
  // border neighbours along the loop
  bool range(vertex_descriptor v, double& back, double& forward) const
  {
    const Place* here;
    double behind, ahead;
    if(!neighbour_places(v, here, behind, ahead)) return false;
    forward = 0.5 * ahead;
    back = 0.5 * behind;
    return true;
  }

  // how far the input's border and the output's stray from each other around v with v at p: the
  // largest distance from the loop's points between v's border neighbours to the star of v, and
  // from the points of v's two border edges (seven on each) to that part of the loop (0 when v
  // cannot slide).  The second side is where a border edge cuts across a bay of a hole, over
  // nothing: without it, slides on stanford-bunny -> 5,000 left border edges 0.43 % of the
  // diagonal from the input (0.30 % with it).
  template <class OutputVpm>
  double border_error(const PolygonMesh& out, const OutputVpm& vpm, vertex_descriptor v, const Point& p) const
  {
    const Place* here;
    double behind, ahead;
    if(!neighbour_places(v, here, behind, ahead)) return 0;
    std::vector<typename Kernel::Triangle_3> star;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out))
      if(!CGAL::is_border(h, out)) star.emplace_back(get(vpm, source(h, out)), p, get(vpm, target(next(h, out), out)));
    const Loop& l = m_loops[here->loop];
    const double length = l.arc.back(), from = wrap(here->s - behind, length), span = behind + ahead;
    const std::size_t n = l.points.size();
    std::size_t i = std::size_t(std::upper_bound(l.arc.begin(), l.arc.end() - 1, from) - l.arc.begin()) % n;
    double largest = 0;
    std::vector<Point> between(1, point_at(l, from));   // the loop from the neighbour behind to the one ahead
    for(std::size_t k = 0; k < n; ++k, i = (i + 1) % n) {
      const double along = wrap(l.arc[i] - from, length);
      if(!(along > 0) || !(along < span)) break;
      between.push_back(l.points[i]);
      double nearest = std::numeric_limits<double>::infinity();
      for(const auto& t : star) nearest = (std::min)(nearest, CGAL::to_double(CGAL::squared_distance(l.points[i], t)));
      largest = (std::max)(largest, nearest);
    }
    between.push_back(point_at(l, wrap(from + span, length)));
    for(const Point& q : {get(vpm, here->behind), get(vpm, here->ahead)})
      for(int k = 1; k < 8; ++k) {
        const Point c = interpolate(p, q, k / 8.);
        double nearest = std::numeric_limits<double>::infinity();
        for(std::size_t s = 0; s + 1 < between.size(); ++s)
          nearest = (std::min)(nearest, CGAL::to_double(CGAL::squared_distance(c, typename Kernel::Segment_3(between[s], between[s + 1]))));
        largest = (std::max)(largest, nearest);
      }
    return std::sqrt(largest);
  }

  // the point of v's loop `offset` (arc length) from v's place
  Point position(vertex_descriptor v, double offset) const
  {
    const Place& p = m_place.find(v)->second;
    const Loop& l = m_loops[p.loop];
    return point_at(l, wrap(p.s + offset, l.arc.back()));
  }

  // v's place moved by `offset`; its place before
  double slide(vertex_descriptor v, double offset)
  {
    Place& p = m_place.find(v)->second;
    const double before = p.s;
    p.s = wrap(p.s + offset, m_loops[p.loop].arc.back());
    return before;
  }
  void set_place(vertex_descriptor v, double s) { m_place.find(v)->second.s = s; }

private:
  // v's place, and how far (arc length) its border neighbours are behind and ahead of it on
  // its loop; false when v is not on a track, or its neighbours are not on either side of it
  bool neighbour_places(vertex_descriptor v, const Place*& here, double& behind, double& ahead) const
  {
    const auto it = m_place.find(v);
    if(it == m_place.end()) return false;
    const auto a = m_place.find(it->second.ahead), b = m_place.find(it->second.behind);
    if(a == m_place.end() || b == m_place.end() || a->second.loop != it->second.loop || b->second.loop != it->second.loop)
      return false;
    const double length = m_loops[it->second.loop].arc.back();
    ahead = wrap(a->second.s - it->second.s, length);
    behind = wrap(it->second.s - b->second.s, length);
    if(!(ahead > 0) || !(behind > 0) || !(ahead + behind < length)) return false;
    here = &it->second;
    return true;
  }

  // the point of loop l at arc length s (in [0, length])
  static Point point_at(const Loop& l, double s)
  {
    const std::size_t i = std::min<std::size_t>(std::size_t(std::upper_bound(l.arc.begin(), l.arc.end(), s) - l.arc.begin()), l.arc.size() - 1) - 1;
    const double span = l.arc[i + 1] - l.arc[i];
    const double t = span > 0 ? (std::min)(1., (s - l.arc[i]) / span) : 0.;
    const Point& a = l.points[i];
    const Point& b = l.points[(i + 1) % l.points.size()];
    if(t == 0) return a;
    return interpolate(a, b, t);
  }

  // the point a fraction t of the way from a to b
  static Point interpolate(const Point& a, const Point& b, double t)
  {
    return Point(CGAL::to_double(a.x()) + t * (CGAL::to_double(b.x()) - CGAL::to_double(a.x())),
                 CGAL::to_double(a.y()) + t * (CGAL::to_double(b.y()) - CGAL::to_double(a.y())),
                 CGAL::to_double(a.z()) + t * (CGAL::to_double(b.z()) - CGAL::to_double(a.z())));
  }

  static double wrap(double s, double length)
  {
    if(!(length > 0)) return 0;
    s = std::fmod(s, length);
    return s < 0 ? s + length : s;
  }

  std::vector<Loop> m_loops;
  std::map<vertex_descriptor, Place> m_place;
};

/*
 * Moves that made the output cut through itself go back (undo_intersecting_moves()), and so do
 * the places of the border vertices among them: `places` holds, for every entry of `moved`, the
 * place on its track before (or a NaN for a vertex off the tracks).  Undoing some slides and not
 * others can leave a border vertex past its neighbour (each slide was checked against the places
 * of the moment): the slides of such vertices go back too, and the output is checked again.
 * Returns the number of entries undone.
 */
template <class Kernel, class PolygonMesh, class OutputVpm>
std::size_t undo_intersecting_slides(PolygonMesh& out, const OutputVpm& vpm, Border_tracks<Kernel, PolygonMesh>& tracks,
                                     std::vector<std::pair<typename boost::graph_traits<PolygonMesh>::vertex_descriptor,
                                                           typename Kernel::Point_3> >& moved,
                                     const std::vector<double>& places)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  const vertex_descriptor null_vertex = boost::graph_traits<PolygonMesh>::null_vertex();
  std::vector<vertex_descriptor> who;
  for(const auto& m : moved) who.push_back(m.first);
  std::vector<char> placed_back(moved.size(), 0);
  std::size_t undone = 0;
  for(int round = 0; round < 8; ++round) {
    undone += undo_intersecting_moves<Kernel>(out, vpm, moved);
    for(std::size_t i = moved.size(); i-- > 0;)
      if(moved[i].first == null_vertex && !placed_back[i]) {
        if(!std::isnan(places[i])) tracks.set_place(who[i], places[i]);
        placed_back[i] = 1;
      }
    // the border vertices that slid and are no longer between their neighbours
    std::set<vertex_descriptor> disordered;
    double back, forward;
    for(std::size_t i = 0; i < moved.size(); ++i)
      if(!std::isnan(places[i]) && !tracks.range(who[i], back, forward)) disordered.insert(who[i]);
    if(disordered.empty()) break;
    for(std::size_t i = moved.size(); i-- > 0;) {
      if(moved[i].first == null_vertex || !disordered.count(moved[i].first)) continue;
      put(vpm, moved[i].first, moved[i].second);
      tracks.set_place(who[i], places[i]);
      moved[i].first = null_vertex;
      placed_back[i] = 1;
      ++undone;
    }
  }
  return undone;
}

/*
 * The worst triangles at the border: every output border vertex on a track, of a triangle whose
 * `target_score()` is under `threshold`, slides along its input border loop to where the
 * smallest `target_score()` of its triangles is largest (the border vertices stay where they
 * were placed otherwise, on input border vertices: on scans with jagged holes the triangles
 * against the border were left at Q 0.2-0.5).  A search along the track: both ways, from a
 * fifth of the mean incident edge, the step halved when neither gains.  A place is refused when
 * it turns a triangle of the star over, lies farther than `max_jump` mean incident edges along
 * the track, leaves the start (a point of the input's border) more than `fidelity` mean
 * edges away from the new star, or takes the new star and the input's border between v's
 * neighbours farther from each other than the larger of `border_fidelity` mean edges and its
 * start value (`border_error()`, both ways since session 16; measured one way, seed 1: without
 * it lato270.ply -> 3,000 went from 0.935 % to 1.010 % of the diagonal in Hausdorff distance,
 * an input border vertex left 1.18 -> 2.11 units from the output; with 0.2, 0.565 %, Qmin 0.207
 * instead of 0.243, the other seven inputs with borders of benchmark/README's session 15 within
 * 0.02 in Qmin and no higher in Hausdorff distance; with 0.05 Qmin fell on six of the eight,
 * with 0.1 on four, and Laurana50k's Hausdorff distance rose from 0.486 % to 0.61 %).
 * `passes` sweeps in vertex order, each after one that moved; then the moves that made the
 * output intersect itself go back.  Sequential and deterministic.  Returns the number of moves
 * kept.
 */
template <class Kernel, class PolygonMesh, class OutputVpm>
std::size_t raise_worst_border_triangles(PolygonMesh& out, const OutputVpm& vpm, Border_tracks<Kernel, PolygonMesh>& tracks,
                                         double threshold, std::size_t passes, double fidelity, double border_fidelity,
                                         double max_jump)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename Kernel::Point_3 Point;
  std::vector<std::pair<vertex_descriptor, Point> > moved;
  std::vector<double> places;
  for(std::size_t pass = 0; pass < passes; ++pass) {
    std::size_t moved_this_pass = 0;
    for(vertex_descriptor v : vertices(out)) {
      double back = 0, forward = 0;
      if(!CGAL::is_border(v, out) || !tracks.range(v, back, forward)) continue;
      const Point old = get(vpm, v);
      if(!(worst_star_score<Kernel>(out, vpm, v, old) < threshold)) continue;
      double edge_sum = 0;
      std::size_t degree = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, out)), old)));
        ++degree;
      }
      if(degree == 0) continue;
      const double mean_edge = edge_sum / double(degree);
      const double reach = max_jump * mean_edge;
      const double border_allowed = (std::max)(tracks.border_error(out, vpm, v, old), border_fidelity * mean_edge);
      // the smallest score of the star with v at the place `offset` from its own, or -1 when refused
      auto score = [&](double offset) -> double {
        if(!(offset > -back && offset < forward) || std::abs(offset) > reach) return -1;
        const Point p = tracks.position(v, offset);
        const double smallest = moved_star_score<Kernel>(out, vpm, v, old, p, CGAL::square(fidelity * mean_edge));
        if(smallest < 0 || tracks.border_error(out, vpm, v, p) > border_allowed) return -1;
        return smallest;
      };
      const double start = score(0);
      double best = 0, best_score = start, step = 0.2 * mean_edge;
      for(int it = 0; it < 24 && step > 0.005 * mean_edge; ++it) {
        double trial = best, trial_score = best_score;
        for(double d : {step, -step}) {
          const double s = score(best + d);
          if(s > trial_score) { trial_score = s; trial = best + d; }
        }
        if(trial_score > best_score) { best_score = trial_score; best = trial; }
        else step *= 0.5;
      }
      if(!(best_score > start + 1e-4)) continue;
      moved.emplace_back(v, old);
      places.push_back(tracks.slide(v, best));
      put(vpm, v, tracks.position(v, 0));
      ++moved_this_pass;
    }
    if(moved_this_pass == 0) break;
  }
  return moved.size() - undo_intersecting_slides<Kernel>(out, vpm, tracks, moved, places);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BORDER_TRACKS_H
