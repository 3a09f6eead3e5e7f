// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_DEVIATION_PEAKS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_DEVIATION_PEAKS_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Border_tracks.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Closest_point_in_triangle.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Fit_to_input.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Projected_relaxation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/*
 * After the fit to the input: the peaks of the two-sided distance between output and input
 * lowered by local moves.  The fit is a least-squares one, and the largest distances are left
 * where the output is too coarse for the input (the rims of thin parts, tips): there the
 * output is a chord under the input, or a vertex the fit pushed out stands off it.  The
 * symmetric Hausdorff distance is the largest of these, so here the vertices around the largest
 * ones move, in 3D (border vertices along the input's border), to where the largest distance
 * around them is smallest.
 *
 * The distance of a face: the largest of the distances of the input points matched to it (the
 * input's vertices, matched by a walk from the output vertex of their cell's sample as in
 * fit_to_input(), and points inside the input's faces, below) to the output, and of its own
 * sample points to the input (a barycentric grid
 * of step 1/4 without the corners: 12 points; with the 7 points of a step-1/2 grid and the
 * centroids, refined_elephant -> 2,000 kept 0.49 % where an edge's largest distance was a fifth
 * of the way along it).  The distance of a vertex's star: the largest over its faces and the
 * vertex itself, the star's points re-matched to its nearest face.  Each round, every
 * vertex whose star reaches `share` times the largest distance (the round's threshold) moves,
 * largest first, by a pattern search (the normal and two tangents, or both ways along the
 * track for a border vertex, from half the star's
 * distance, halved when no direction gains, stopped once the star is under the threshold: going
 * on to the star's own minimum cost Qavg 0.001-0.002 more for no lower peak): a trial point is
 * refused when it turns a triangle of the star over or folds one onto a neighbour
 * (star_stays_unfolded(): armadillo -> 2,077 seed 8 ends at Qmin 0.631 with it, 0.574 without, a
 * fold at an ear tip; on the same input to 2,000 seed 1 the unguarded pass reached an ear tip by
 * a fold, 0.771 % against 0.924 % in Hausdorff distance, the six-run mean the same), lies
 * farther than `clamp` mean star edges
 * from the start, or brings the worst `target_score()` of the star under the smaller of its start
 * value and `floor`.  At most `rounds` rounds, each after one that moved.  Vertices of faces that
 * then intersect another face go back to where they were before this pass.
 *
 * The input's corners alone miss the inside of its faces where the input is coarse: on
 * stanford-bunny -> 5,000 (seed 1) the farthest input point, 0.438 % of the diagonal from the
 * output, lay inside an input face whose corners were within 0.28 %, and the pass lowered other
 * peaks (0.360 % with the inner points; over 13 inputs and twice 6 runs each, the Hausdorff
 * distance 0.973 and 0.970 times what it was, geometric mean).  `input_triangles` are the input's
 * faces, as numbers of its vertices in `input_points`; those whose inside may be farther from
 * the output than `inner_share` times the largest distance at the start add their centroid and
 * edge midpoints to the input points (the bound: see below).
 *
 * The input side goes through `input` (a Projected_relaxation).  Every distance to the input
 * that is compared is exact (the search tree, from the last foot as a hint; the input points'
 * distances to the output are to their matched face, then to the nearest star face, as in
 * fit_to_input()): a walk over the input can stop on a farther face, and decisions taken on
 * walks made the output depend on the path, so on rounding (an input scaled by 1e6 gave 8
 * other vertices of 279).  Walks (through corners, see
 * walk_to_nearest_face()) only give upper bounds, which spare the tree's query where they are
 * under what is compared: under the round's threshold for a face, under the star's largest
 * distance so far in a search.  There, too, a distance moves by at most as much as what moves
 * (a sample point; the star, for a matched input point), which bounds it from its value at the
 * start.  Border vertices slide along their tracks (`tracks`, see Border_tracks), both ways,
 * so they stay on the input's border and the border loops keep their samples: on
 * stanford-bunny (5 holes) -> 5,000 the Hausdorff distance went from 0.470 % to 0.433 % (a
 * trial that moved them in 3D, off the border, reached 0.310 %).  What is left there is a
 * border edge cutting across a notch of a hole's border, where the input's border edges are
 * as long as the output's: no place of its ends on the border lowers it.  The
 * measures at the start run on `threads` threads, the rounds in order: the result does not
 * depend on the number of threads.  Returns the number of moves kept.
 *
 * Measured (seed 1, share 0.8, 4 rounds; symmetric Hausdorff distance in % of the diagonal by
 * mesh_quality.h's sampling, before -> after): bunny00 -> 2,000 0.665 -> 0.370, -> 5,000 0.408 ->
 * 0.229, refined_elephant -> 2,000 0.703 -> 0.380, armadillo -> 2,000 1.203 -> 1.070 (its peak is
 * on a 57-degree crease whose stars are at the shape floor); Qavg 0.001-0.004 lower, the
 * edge-length CV 0.001-0.004 higher, Qmin and the smallest angle unchanged; about 60 ms on
 * bunny00 -> 2,000 with 2 threads.
 */
template <class PolygonMesh, class OutputVpm, class Kernel, class Input>
std::size_t lower_deviation_peaks(PolygonMesh& out, const OutputVpm& vpm, const Kernel&,
                                  const std::vector<typename Kernel::Point_3>& input_points,
                                  const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& input_start,
                                  const std::vector<std::array<std::size_t, 3> >& input_triangles,
                                  const Input& input, Border_tracks<Kernel, PolygonMesh>& tracks, unsigned threads,
                                  double share = 0.8, int rounds = 4,
                                  double floor = 1.1, double clamp = 0.25, double inner_share = 0.5)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  typedef typename Input::input_face input_face;
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  const face_descriptor null_face = boost::graph_traits<PolygonMesh>::null_face();
  const halfedge_descriptor null_halfedge = boost::graph_traits<PolygonMesh>::null_halfedge();

  // ---- numbering (the parallel loops below write into vectors only)
  std::vector<vertex_descriptor> vertex_list;
  auto vertex_number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), out);
  for(vertex_descriptor v : vertices(out)) { put(vertex_number, v, vertex_list.size()); vertex_list.push_back(v); }
  std::vector<face_descriptor> face_list;
  auto face_number = get(CGAL::dynamic_face_property_t<std::size_t>(), out);
  for(face_descriptor f : faces(out)) { put(face_number, f, face_list.size()); face_list.push_back(f); }
  const std::size_t nv = vertex_list.size(), nf = face_list.size();
  if(nf == 0) return 0;

  // the input point nearest to q and its face (its "foot"), by the search tree from a known
  // foot nearby (exact: a walk over the input can stop on a farther face, and would make the
  // result depend on the path, so on rounding)
  typedef std::pair<Point, input_face> Foot;
  auto distance_from = [&](const Point& q, Foot& foot) {
    foot = input.closest_point_and_face(q, foot);
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(q, foot.first)));
  };
  // an upper bound of it, by a walk over the input from the foot's face (through corners;
  // measured on bunny00 -> 2,000: exact for all but 5 of 4,000 faces)
  auto distance_bound = [&](const Point& q, Foot& foot) {
    foot.first = input.closest_point_near(q, foot.second, true);
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(q, foot.first)));
  };
  auto corners = [&](face_descriptor f, Point& a, Point& b, Point& c) {
    const halfedge_descriptor h = halfedge(f, out);
    a = get(vpm, source(h, out)); b = get(vpm, target(h, out)); c = get(vpm, target(next(h, out), out));
  };
  // a face's samples: a barycentric grid of step 1/N without the corners (the vertices are
  // measured themselves), and the corner each starts its walk from
  const int N = 4;
  std::vector<std::array<double, 3> > bary;
  std::vector<int> nearest_corner;
  for(int i = 0; i <= N; ++i)
    for(int j = 0; i + j <= N; ++j) {
      const int k = N - i - j;
      if(i == N || j == N || k == N) continue;
      bary.push_back({double(i) / N, double(j) / N, double(k) / N});
      nearest_corner.push_back(i >= j && i >= k ? 0 : (j >= k ? 1 : 2));
    }
  const int S = int(bary.size());
  auto sample = [&](const Point& a, const Point& b, const Point& c, int j) {
    const double* w = bary[j].data();
    double q[3];
    for(int d = 0; d < 3; ++d) q[d] = w[0] * CGAL::to_double(a[d]) + w[1] * CGAL::to_double(b[d]) + w[2] * CGAL::to_double(c[d]);
    return Point(q[0], q[1], q[2]);
  };

  // ---- the vertices' distances to the input (search tree), the input face near each
  std::vector<Foot> vertex_foot(nv);
  std::vector<double> vertex_error(nv, 0.);
  std::vector<char> movable(nv, 0);   // (a border vertex is skipped later when it cannot slide)
  for(std::size_t k = 0; k < nv; ++k)
    movable[k] = halfedge(vertex_list[k], out) != null_halfedge;
  // f(i) for i in [0, n), on `threads` threads (each i writes only its own entries)
  auto for_each_index = [threads](std::size_t n, const auto& f) {
    const long long nn = static_cast<long long>(n);
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
#pragma omp parallel for schedule(dynamic, 64) num_threads((std::max)(1u, threads))
#endif
    for(long long i = 0; i < nn; ++i) f(std::size_t(i));
  };
  for_each_index(nv, [&](std::size_t k) {
    const Point p = get(vpm, vertex_list[k]);
    vertex_foot[k] = input.closest_point_and_face(p);
    vertex_error[k] = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, vertex_foot[k].first)));
  });

  // ---- the input points matched to the output (as in fit_to_input()): the input's vertices,
  // then points inside the input's faces where the output may be farther than at their corners
  const std::size_t corners_given = (std::min)(input_points.size(), input_start.size());
  std::vector<Point> points(input_points.begin(), input_points.begin() + corners_given);
  std::vector<vertex_descriptor> start(input_start.begin(), input_start.begin() + corners_given);
  std::vector<face_descriptor> matched;
  std::vector<double> point_error;
  auto match_points = [&](std::size_t first) {
    matched.resize(start.size(), null_face);
    point_error.resize(start.size(), 0.);
    for_each_index(start.size() - first, [&](std::size_t n) {
      const std::size_t i = first + n;
      const double p[3] = {CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()), CGAL::to_double(points[i].z())};
      double w[3];
      const double d = nearest_face_from_vertex(out, vpm, p, start[i], matched[i], w, 16, true);
      if(matched[i] != null_face) point_error[i] = std::sqrt(d);
    });
  };
  match_points(0);

  // ---- the faces' distances, from the feet of their corners at first
  std::vector<Foot> sample_foot(S * nf);
  std::vector<double> sample_distance(S * nf, 0.);   // exact, or a walk's bound under the threshold
  std::vector<char> sample_exact(S * nf, 0);
  std::vector<double> face_out(nf, 0.), face_in(nf, 0.);
  std::vector<std::vector<std::size_t> > on_face(nf);   // the input points matched to each face
  auto measure_in = [&](std::size_t k) {
    double e = 0;
    for(std::size_t i : on_face[k]) e = (std::max)(e, point_error[i]);
    face_in[k] = e;
  };
  // (the samples whose walk's bound reaches `threshold` measured exactly)
  auto measure_out = [&](std::size_t k, double threshold) {
    Point a, b, c;
    corners(face_list[k], a, b, c);
    for(int j = 0; j < S; ++j) {
      const std::size_t i = S * k + j;
      const Point q = sample(a, b, c, j);
      sample_distance[i] = distance_bound(q, sample_foot[i]);
      sample_exact[i] = 0;
      if(sample_distance[i] >= threshold) { sample_distance[i] = distance_from(q, sample_foot[i]); sample_exact[i] = 1; }
    }
    face_out[k] = *std::max_element(sample_distance.begin() + S * k, sample_distance.begin() + S * (k + 1));
  };
  auto measure_sample_exactly = [&](std::size_t i) {
    const std::size_t k = i / S;
    Point a, b, c;
    corners(face_list[k], a, b, c);
    sample_distance[i] = distance_from(sample(a, b, c, int(i % S)), sample_foot[i]);
    sample_exact[i] = 1;
    face_out[k] = *std::max_element(sample_distance.begin() + S * k, sample_distance.begin() + S * (k + 1));
  };
  for_each_index(nf, [&](std::size_t k) {
    const halfedge_descriptor h = halfedge(face_list[k], out);
    const std::size_t corner[3] = {get(vertex_number, source(h, out)), get(vertex_number, target(h, out)),
                                   get(vertex_number, target(next(h, out), out))};
    for(int j = 0; j < S; ++j) sample_foot[S * k + j] = vertex_foot[corner[nearest_corner[j]]];
    measure_out(k, std::numeric_limits<double>::infinity());
  });

  // ---- points inside the input's faces.  The distance to a triangle is convex, so on an input
  // triangle whose corners are all nearest to one output face f it stays under its corners'
  // largest; elsewhere it is at most the largest distance of the corners to any one face f
  // (d(x, output) <= d(x, f)).  Where that bound reaches `inner_share` of the largest distance
  // found so far, the input triangle's centroid and edge midpoints join the input points
  // (stanford-bunny -> 5,000: with the input's vertices alone, the farthest input point, 0.438 %
  // of the diagonal, lay inside an input face whose corners were within 0.28 %).
  {
    double top = 0;
    for(std::size_t k = 0; k < nv; ++k) top = (std::max)(top, vertex_error[k]);
    for(std::size_t k = 0; k < nf; ++k) top = (std::max)(top, face_out[k]);
    for(double e : point_error) top = (std::max)(top, e);
    const double cut = inner_share * top;
    const std::size_t nt = input_triangles.size();
    std::vector<char> inside(nt, 0);
    for_each_index(nt, [&](std::size_t t) {
      const std::array<std::size_t, 3>& c = input_triangles[t];
      if(!(c[0] < corners_given && c[1] < corners_given && c[2] < corners_given)) return;
      const face_descriptor f[3] = {matched[c[0]], matched[c[1]], matched[c[2]]};
      if(f[0] == null_face || f[1] == null_face || f[2] == null_face || (f[0] == f[1] && f[1] == f[2])) return;
      double bound = std::numeric_limits<double>::infinity();
      for(int j = 0; j < 3; ++j) {
        if((j > 0 && f[j] == f[0]) || (j > 1 && f[j] == f[1])) continue;
        double fa[3], fb[3], fc[3], w[3], largest = 0;
        face_corners(out, vpm, f[j], fa, fb, fc);
        for(int m = 0; m < 3; ++m) {
          const Point& x = points[c[m]];
          const double q[3] = {CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())};
          largest = (std::max)(largest, closest_point_in_triangle(q, fa, fb, fc, w));
        }
        bound = (std::min)(bound, std::sqrt(largest));
        if(bound < cut) return;
      }
      inside[t] = bound >= cut;
    });
    // (each edge's midpoint once, from the corner of smaller number)
    std::vector<std::pair<std::size_t, std::size_t> > edges;
    for(std::size_t t = 0; t < nt; ++t) {
      if(!inside[t]) continue;
      const std::array<std::size_t, 3>& c = input_triangles[t];
      const Point a = points[c[0]], b = points[c[1]], d = points[c[2]];   // (copies: points grows)
      const vertex_descriptor from = start[c[0]];
      points.push_back(Point((a.x() + b.x() + d.x()) / 3, (a.y() + b.y() + d.y()) / 3, (a.z() + b.z() + d.z()) / 3));
      start.push_back(from);
      for(int m = 0; m < 3; ++m) edges.emplace_back((std::min)(c[m], c[(m + 1) % 3]), (std::max)(c[m], c[(m + 1) % 3]));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for(const auto& e : edges) {
      const Point a = points[e.first], b = points[e.second];
      const vertex_descriptor from = start[e.first];
      points.push_back(Point((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, (a.z() + b.z()) / 2));
      start.push_back(from);
    }
    match_points(corners_given);
  }
  const std::size_t np = points.size();
  for(std::size_t i = 0; i < np; ++i)
    if(matched[i] != null_face) on_face[get(face_number, matched[i])].push_back(i);
  for_each_index(nf, measure_in);
  auto face_error = [&](std::size_t k) { return (std::max)(face_in[k], face_out[k]); };

  // ---- the star of vertex number `kv` with the vertex at p: its largest distance, exact, but
  // evaluation stops as soon as it reaches `bound`.  A distance moves by at most as much as
  // what moves (a sample; the star, for an input point), so its value at the start plus that
  // bounds it, and only what can exceed the largest so far is measured, largest bound first
  std::vector<std::size_t> star;              // face numbers
  std::vector<int> star_corner;               // the vertex's corner in each
  std::vector<std::size_t> star_points;       // input points matched to them
  std::vector<std::pair<double, std::size_t> > bounded;
  // the squared distance from input point i to the star with its current positions, and the
  // face number of the nearest star face: of two faces as near within a relative 1e-9 (a point
  // nearest to their common edge), the one of smaller number, so that the point joins the same
  // face at any scale (the stars that count it depend on it: elephant -> 250 scaled by 3 gave 66
  // other vertices when the first of the two by rounding won)
  auto to_star = [&](std::size_t i, std::size_t& nearest_face) {
    const double q[3] = {CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()), CGAL::to_double(points[i].z())};
    double nearest = std::numeric_limits<double>::infinity(), chosen = nearest, fa[3], fb[3], fc[3], w[3];
    std::size_t chosen_face = std::numeric_limits<std::size_t>::max();
    for(std::size_t k : star) {
      face_corners(out, vpm, face_list[k], fa, fb, fc);
      const double d = closest_point_in_triangle(q, fa, fb, fc, w);
      nearest = (std::min)(nearest, d);
      const bool nearer = d < chosen * (1 - 1e-9), as_near = !nearer && d <= chosen * (1 + 1e-9);
      if(nearer || (as_near && k < chosen_face)) { chosen = d; chosen_face = k; }
    }
    if(chosen_face != std::numeric_limits<std::size_t>::max()) nearest_face = chosen_face;
    return nearest;
  };
  auto star_error = [&](std::size_t kv, const Point& p, double bound) {
    const vertex_descriptor v = vertex_list[kv];
    const Point old = get(vpm, v);
    const double shift = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, old)));
    // (bound, what): what < S * star.size() is a sample, then the star's points, then the vertex
    const std::size_t samples = S * star.size();
    bounded.clear();
    for(std::size_t s = 0; s < star.size(); ++s)
      for(int j = 0; j < S; ++j)
        bounded.emplace_back(sample_distance[S * star[s] + j] + bary[j][star_corner[s]] * shift, S * s + std::size_t(j));
    for(std::size_t n = 0; n < star_points.size(); ++n)
      bounded.emplace_back(point_error[star_points[n]] + shift, samples + n);
    bounded.emplace_back(vertex_error[kv] + shift, samples + star_points.size());
    // a heap, largest bound on top (the few measured are popped, the rest never sorted)
    auto below = [](const std::pair<double, std::size_t>& x, const std::pair<double, std::size_t>& y) {
      return x.first < y.first || (x.first == y.first && x.second > y.second);
    };
    std::make_heap(bounded.begin(), bounded.end(), below);
    put(vpm, v, p);
    double worst = 0;
    for(auto end = bounded.end(); end != bounded.begin(); --end) {
      std::pop_heap(bounded.begin(), end, below);
      const std::pair<double, std::size_t>& b = *(end - 1);
      if(b.first <= worst || worst >= bound) break;
      if(b.second < samples) {
        const std::size_t s = b.second / S, j = b.second % S, k = star[s];
        Point a, bb, c;
        corners(face_list[k], a, bb, c);
        const Point q = sample(a, bb, c, int(j));
        Foot foot = sample_foot[S * k + j];
        if(distance_bound(q, foot) > worst) worst = (std::max)(worst, distance_from(q, foot));
      } else if(b.second < samples + star_points.size()) {
        std::size_t nearest_face;
        worst = (std::max)(worst, std::sqrt(to_star(star_points[b.second - samples], nearest_face)));
      } else {
        Foot foot = vertex_foot[kv];
        if(distance_bound(p, foot) > worst) worst = (std::max)(worst, distance_from(p, foot));
      }
    }
    put(vpm, v, old);
    return worst;
  };
  auto worst_score = [&](vertex_descriptor v, const Point& p) { return worst_star_score<Kernel>(out, vpm, v, p); };

  std::vector<std::pair<vertex_descriptor, Point> > moved;   // vertex, position before
  std::vector<double> places;                                // a border vertex's place on its track before
  for(int round = 0; round < rounds; ++round) {
    // the threshold, once the samples that reach it are measured exactly
    double threshold = 0;
    for(;;) {
      double top = 0;
      for(std::size_t k = 0; k < nf; ++k) top = (std::max)(top, face_error(k));
      for(std::size_t k = 0; k < nv; ++k) top = (std::max)(top, vertex_error[k]);
      threshold = share * top;
      bool remeasured = false;
      for(std::size_t i = 0; i < S * nf; ++i)
        if(!sample_exact[i] && sample_distance[i] >= threshold) { measure_sample_exactly(i); remeasured = true; }
      if(!remeasured) break;
    }
    if(!(threshold > 0)) break;
    // the vertices whose stars reach it, largest first
    std::vector<std::pair<double, std::size_t> > todo;
    for(std::size_t k = 0; k < nv; ++k) {
      if(!movable[k]) continue;
      double e = vertex_error[k];
      for(halfedge_descriptor h : CGAL::halfedges_around_target(vertex_list[k], out))
        if(!CGAL::is_border(h, out)) e = (std::max)(e, face_error(get(face_number, face(h, out))));
      if(e >= threshold) todo.emplace_back(e, k);
    }
    // in steps of 1e-8 of the threshold, then by vertex number: stars that share the same peak
    // measure it apart, equal but for the last bits, and their order then followed rounding
    // (elephant -> 250 at scales 1 and 1e6, with the sweep's guard at 5 %: four stars at 1.0878
    // times the threshold came in another order, and 17 output vertices ended elsewhere)
    for(auto& t : todo) t.first = double(std::llround(t.first / threshold * 1e8));
    std::sort(todo.begin(), todo.end(), [](const std::pair<double, std::size_t>& x, const std::pair<double, std::size_t>& y) {
      return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
    std::size_t moves = 0;
    for(const auto& t : todo) {
      const vertex_descriptor v = vertex_list[t.second];
      star.clear(); star_corner.clear(); star_points.clear();
      // a border vertex slides along its track (on the input's border, between its neighbours)
      double back = 0, forward = 0;
      const bool on_border = bool(CGAL::is_border(v, out));
      if(on_border && !tracks.range(v, back, forward)) continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, out)) {
        if(CGAL::is_border(h, out)) continue;
        const face_descriptor f = face(h, out);
        const std::size_t k = get(face_number, f);
        star.push_back(k);
        const halfedge_descriptor first = halfedge(f, out);
        star_corner.push_back(source(first, out) == v ? 0 : (target(first, out) == v ? 1 : 2));
        star_points.insert(star_points.end(), on_face[k].begin(), on_face[k].end());
      }
      Star_frame<Kernel> frame;
      if(!star_frame(out, vpm, v, frame)) continue;
      const Point old = get(vpm, v);
      const double infinity = std::numeric_limits<double>::infinity();
      const double e0 = star_error(t.second, old, infinity);
      if(e0 < threshold) continue;   // lowered by an earlier move of this round
      const double before = worst_score(v, old);
      auto acceptable = [&](const Point& p) {
        if(CGAL::to_double(CGAL::squared_distance(p, old)) > CGAL::square(clamp * frame.mean_edge)) return false;
        return star_stays_unfolded<Kernel>(out, vpm, v, old, p) && worst_score(v, p) >= (std::min)(before, floor);
      };
      // in 3D (the normal, two tangents), or for a border vertex both ways along its track
      const Vector direction[6] = {frame.normal, -frame.normal, frame.t1, -frame.t1, frame.t2, -frame.t2};
      Point best = old;
      double best_offset = 0, best_error = e0, step = 0.5 * e0;
      for(int iteration = 0; iteration < 16 && step > 0.05 * e0 && best_error >= threshold; ++iteration) {
        Point round_best = best;
        double round_offset = best_offset, round_error = best_error;
        for(int d = 0; d < (on_border ? 2 : 6); ++d) {
          const double offset = best_offset + (d == 0 ? step : -step);
          if(on_border && !(offset > -back && offset < forward)) continue;
          const Point p = on_border ? tracks.position(v, offset) : best + step * direction[d];
          if(!acceptable(p)) continue;
          const double e = star_error(t.second, p, round_error);
          if(e < round_error * (1 - 1e-9)) { round_error = e; round_best = p; round_offset = offset; }   // (a margin: the same choice at any scale)
        }
        if(round_error < best_error * (1 - 1e-3)) { best = round_best; best_offset = round_offset; best_error = round_error; }
        else step *= 0.5;
      }
      if(best == old) continue;
      put(vpm, v, best);
      moved.emplace_back(v, old);
      places.push_back(on_border ? tracks.slide(v, best_offset) : std::numeric_limits<double>::quiet_NaN());
      ++moves;
      // the star's points to their nearest star face, then the star's distances again
      for(std::size_t i : star_points) {
        const std::size_t was = get(face_number, matched[i]);
        std::size_t nearest_face = was;
        const double nearest = to_star(i, nearest_face);
        if(nearest_face != was) {
          std::vector<std::size_t>& list = on_face[was];
          list.erase(std::find(list.begin(), list.end(), i));
          on_face[nearest_face].push_back(i);
          matched[i] = face_list[nearest_face];
        }
        point_error[i] = std::sqrt(nearest);
      }
      for(std::size_t k : star) { measure_out(k, threshold); measure_in(k); }
      vertex_error[t.second] = distance_from(best, vertex_foot[t.second]);
    }
    if(moves == 0) break;
  }
  return moved.size() - undo_intersecting_slides<Kernel>(out, vpm, tracks, moved, places);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_DEVIATION_PEAKS_H
