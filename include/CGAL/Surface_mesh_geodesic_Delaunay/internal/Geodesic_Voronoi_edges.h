// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// Traces the Voronoi edges inside the faces of a mesh on the exact distance field.
//
// The field.  Inside a face the distance is the lower envelope of the (pseudo-)sources seen
// from it: the windows entering it (a pseudo-source image s unfolded into the face plane, with
// its distance sigma, valid in the cone of its interval), its corners and the sources in it,
// D(x) = min(sigma_i + |x - s_i|).  Between two cells the bisector is where the nearest
// pseudo-sources of the two labels tie, |x - s_1| - |x - s_2| = sigma_2 - sigma_1: an arc of
// hyperbola for each pair of winners, so a Voronoi edge in a face is a chain of hyperbola arcs.
//
// The points.  Every output point is located on the arcs themselves, not interpolated:
//  - where the label of the winner switches along a segment: bisection of the segment's
//    parameter to 60 halvings, so the winners of the two sides tie to rounding;
//  - where three cells meet: the intersection of the two hyperbolas of the three labels'
//    nearest pseudo-sources, by Newton's method on (D_a - D_b, D_b - D_c) with the winners
//    re-read at every step, accepted when the three distances agree to 1e-13 relative and no
//    other label is nearer.
//
// The sampling.  Each face whose corners are not all in one cell is cut into
// `subdivisions`^2 = 16 similar triangles (marching triangles): a Voronoi edge has a point on
// every sub-triangle edge it crosses, so its chords are at most a quarter of the face long and
// a piece has 2 to 9 points per face; then a point of the arc is inserted in the middle of every
// chord that strays from the arc by more than `chord_tolerance` = 1e-3 of the face's longest edge
// (recursively, up to 6 times).  A sub-triangle whose edges meet a third cell between their
// ends, or whose three-cell point is not found inside it, is halved again, up to
// `max_refinement` times (1/64 of the face); what is still not resolved is left out and counted
// in `unresolved`.  A cell boundary that enters and leaves a face through the same edge, or a
// cell strictly inside a sub-triangle, is not seen.
//
// Consequences: every mesh edge whose ends are in different cells is crossed by a piece (its
// two ends are corners of sub-triangle edges with different labels), the pieces of a face with
// three labels meet at the three-cell point, and pieces of neighbouring faces meet on their
// common edge (both bisect the same field there, to rounding).
//
// `Field` gives, for a face `f` and barycentric weights `w` of its corners 0, 1, 2:
// `label(f, w)` (the label of the winner), `corner_label(f, i)` (the vertex labelling),
// `frame(f, L, ax, ay)` (corner 0 at (0,0), corner 1 at (L,0), corner 2 at (ax,ay)) and
// `pseudo_source(f, w, label, x, y, sigma)` (the nearest pseudo-source of that label at the
// point, in that frame; false if there is none).
template <class Face, class Field>
struct Voronoi_edge_tracer
{
  typedef std::array<double, 3> Weights;
  struct Piece
  {
    std::size_t first_cell, second_cell;   // the two cells the piece separates (first < second)
    Face face;
    std::vector<Weights> points;           // from the first point to the last, all in `face`
  };

  const Field& field;
  int subdivisions = 4;      // the face is cut into subdivisions^2 triangles
  int max_refinement = 4;    // halvings of an unresolved sub-triangle
  int bisection_steps = 60;
  double chord_tolerance = 1e-3;   // of the face's longest edge: largest gap between a chord and its arc
  mutable std::size_t unresolved = 0;   // sub-triangles left out

  std::size_t query(Face f, const Weights& w) const { return field.label(f, w); }

  typedef std::array<long, 3> Grid_point;   // integer barycentric coordinates, sum = resolution()

  long resolution() const { return long(subdivisions) << max_refinement; }

  Weights weights(const Grid_point& p) const
  {
    const double r = double(resolution());
    return {{double(p[0]) / r, double(p[1]) / r, double(p[2]) / r}};
  }

  static Weights lerp(const Weights& a, const Weights& b, double t)
  {
    return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
  }

  // the switch of label along [a,b], label(a) == la != label(b); `other`
  // receives the label just past the switch (not always label(b): a third
  // cell can lie in between), `past` the end of the final bracket on that side
  Weights bisect(Face f, Weights a, Weights b, std::size_t la, std::size_t& other, Weights& past) const
  {
    other = query(f, b);
    for(int k = 0; k < bisection_steps; ++k) {
      const Weights m = lerp(a, b, 0.5);
      const std::size_t lm = query(f, m);
      if(lm == la) a = m; else { b = m; other = lm; }
    }
    past = b;
    return lerp(a, b, 0.5);
  }

  // a switch of label along an edge: from `before` to `after` at `point`
  struct Switch { Weights point; std::size_t before, after; };
  struct Segment { std::size_t a, b; Weights p, q; };   // a < b

  // per-face state
  struct Face_state
  {
    Face f;
    std::size_t corner[3];
    std::map<Grid_point, std::size_t> labels;
    std::map<std::pair<Grid_point, Grid_point>, std::vector<Switch> > crossings;
    std::vector<Segment> segments;
  };

  std::size_t label_at(Face_state& s, const Grid_point& p) const
  {
    const long r = resolution();
    for(int i = 0; i < 3; ++i) if(p[i] == r) return s.corner[i];
    auto it = s.labels.find(p);
    if(it != s.labels.end()) return it->second;
    const std::size_t l = query(s.f, weights(p));
    s.labels.emplace(p, l);
    return l;
  }

  // The switches of label along grid edge pq, in order from p (up to three: a cell between the
  // ends, or two), computed once per edge from its smaller end, so that both sub-triangles
  // sharing the edge see the same points.
  std::vector<Switch> crossings(Face_state& s, const Grid_point& p, const Grid_point& q) const
  {
    const bool reversed = q < p;
    const auto key = reversed ? std::make_pair(q, p) : std::make_pair(p, q);
    auto it = s.crossings.find(key);
    if(it == s.crossings.end()) {
      std::vector<Switch> list;
      std::size_t l = label_at(s, key.first);
      const std::size_t end = label_at(s, key.second);
      Weights a = weights(key.first);
      const Weights b = weights(key.second);
      while(l != end && list.size() < 3) {
        std::size_t other;
        Weights past;
        const Weights x = bisect(s.f, a, b, l, other, past);
        list.push_back(Switch{x, l, other});
        l = other;
        a = past;
      }
      if(l != end) list.push_back(Switch{b, gd_voronoi_none(), gd_voronoi_none()});   // marks a failure
      it = s.crossings.emplace(key, std::move(list)).first;
    }
    std::vector<Switch> r = it->second;
    if(reversed) {
      std::reverse(r.begin(), r.end());
      for(Switch& w : r) std::swap(w.before, w.after);
    }
    return r;
  }

  static constexpr std::size_t gd_voronoi_none() { return std::size_t(-1) - 1; }

  static Segment segment(std::size_t a, std::size_t b, const Weights& p, const Weights& q)
  {
    return a < b ? Segment{a, b, p, q} : Segment{b, a, p, q};
  }

  // A sub-triangle: the labels along its border, in order, are arcs separated by switches.  Three
  // arcs of three different labels give three segments to the point where the three cells meet;
  // otherwise, if each switch x|y has exactly one partner y|x and these pairs do not interleave,
  // each pair gives a segment (two arcs, or a strip of a cell across the sub-triangle).  Anything
  // else (a meeting point not found, two meeting points, a failed edge) is halved again.
  void march(Face_state& s, const Grid_point (&t)[3], int depth) const
  {
    const std::size_t l[3] = {label_at(s, t[0]), label_at(s, t[1]), label_at(s, t[2])};
    if(l[0] == l[1] && l[1] == l[2]) return;
    std::vector<Switch> border;   // around the sub-triangle, from corner 0
    bool resolved = true;
    for(int i = 0; i < 3; ++i) {
      if(l[i] == l[(i + 1) % 3]) continue;   // (a cell crossing such an edge is not seen)
      for(const Switch& w : crossings(s, t[i], t[(i + 1) % 3])) {
        if(w.before == gd_voronoi_none()) resolved = false;
        border.push_back(w);
      }
    }
    // the arcs are the labels after each switch
    std::vector<std::size_t> arcs;
    for(const Switch& w : border) arcs.push_back(w.after);
    std::vector<std::size_t> sorted = arcs;
    std::sort(sorted.begin(), sorted.end());
    const bool distinct = std::unique(sorted.begin(), sorted.end()) == sorted.end();
    // without a meeting point, the boundaries join the two switches of each pair of cells,
    // without crossing each other
    std::vector<std::pair<std::size_t, std::size_t> > match;   // positions in `border`
    bool matched = resolved && !(distinct && arcs.size() == 3);
    for(std::size_t i = 0; i < border.size() && matched; ++i) {
      std::size_t partners = 0, partner = 0;
      for(std::size_t j = 0; j < border.size(); ++j)
        if(j != i && border[j].before == border[i].after && border[j].after == border[i].before) { ++partners; partner = j; }
      if(partners != 1) matched = false;
      else if(i < partner) match.push_back(std::make_pair(i, partner));
    }
    for(std::size_t x = 0; x < match.size() && matched; ++x)
      for(std::size_t y = 0; y < match.size(); ++y) {
        const bool in = match[y].first > match[x].first && match[y].first < match[x].second;
        const bool in2 = match[y].second > match[x].first && match[y].second < match[x].second;
        if(in != in2) matched = false;   // the two boundaries would cross
      }
    Weights v;
    bool meeting = resolved && distinct && arcs.size() == 3;
    if(meeting) {
      const Weights w[3] = {weights(t[0]), weights(t[1]), weights(t[2])};
      const std::size_t cells[3] = {arcs[0], arcs[1], arcs[2]};
      const Weights start[3] = {border[0].point, border[1].point, border[2].point};
      meeting = three_cell_point(s.f, w, cells, start, v);
    }
    if(!meeting && !matched) {
      if(depth == max_refinement) { ++unresolved; return; }
      Grid_point m[3];
      for(int i = 0; i < 3; ++i)
        for(int k = 0; k < 3; ++k) m[i][k] = (t[i][k] + t[(i + 1) % 3][k]) / 2;   // exact: even at this depth
      const Grid_point sub[4][3] = {{t[0], m[0], m[2]}, {m[0], t[1], m[1]}, {m[2], m[1], t[2]}, {m[0], m[1], m[2]}};
      for(const auto& st : sub) march(s, st, depth + 1);
      return;
    }
    if(meeting) {
      for(const Switch& w : border) s.segments.push_back(segment(w.before, w.after, w.point, v));
    } else {
      for(const auto& mt : match)
        s.segments.push_back(segment(border[mt.first].before, border[mt.first].after, border[mt.first].point,
                                     border[mt.second].point));
    }
  }

  // Two points of the field found by different bisections (a grid edge and a halved one)
  // agree to rounding: 1e-9 of the face is far below the grid (1/64) and far above rounding.
  static bool same_point(const Weights& a, const Weights& b)
  {
    return std::abs(a[0] - b[0]) < 1e-9 && std::abs(a[1] - b[1]) < 1e-9 && std::abs(a[2] - b[2]) < 1e-9;
  }

  template <class OutputIterator>
  OutputIterator trace_face(Face f, OutputIterator out) const
  {
    Face_state s;
    s.f = f;
    for(int i = 0; i < 3; ++i) s.corner[i] = field.corner_label(f, i);
    if(s.corner[0] == s.corner[1] && s.corner[1] == s.corner[2]) return out;
    const long n = subdivisions, step = long(1) << max_refinement;
    for(long i = 0; i < n; ++i)
      for(long j = 0; i + j < n; ++j) {
        const long k = n - 1 - i - j;
        const Grid_point up[3] = {{{(i + 1) * step, j * step, k * step}}, {{i * step, (j + 1) * step, k * step}},
                                  {{i * step, j * step, (k + 1) * step}}};
        march(s, up, 0);
        if(k > 0) {   // the triangle below, (i+1, j+1, k-1) (i, j+1, k) (i+1, j, k)
          const Grid_point down[3] = {{{(i + 1) * step, (j + 1) * step, (k - 1) * step}},
                                      {{i * step, (j + 1) * step, k * step}}, {{(i + 1) * step, j * step, k * step}}};
          march(s, down, 0);
        }
      }
    // chain the segments of each pair of cells into polylines
    std::vector<bool> used(s.segments.size(), false);
    for(std::size_t i = 0; i < s.segments.size(); ++i) {
      if(used[i]) continue;
      used[i] = true;
      const Segment& seed = s.segments[i];
      std::vector<Weights> line = {seed.p, seed.q};
      for(int end = 0; end < 2; ++end) {
        bool grown = true;
        while(grown) {
          grown = false;
          for(std::size_t j = 0; j < s.segments.size(); ++j) {
            if(used[j] || s.segments[j].a != seed.a || s.segments[j].b != seed.b) continue;
            const Segment& g = s.segments[j];
            const Weights& tip = line.back();
            if(same_point(g.p, tip)) line.push_back(g.q);
            else if(same_point(g.q, tip)) line.push_back(g.p);
            else continue;
            used[j] = true;
            grown = true;
          }
        }
        std::reverse(line.begin(), line.end());
      }
      std::vector<Weights> fine(1, line.front());
      for(std::size_t k = 1; k < line.size(); ++k) refine(f, seed.a, seed.b, line[k - 1], line[k], 0, fine);
      *out++ = Piece{seed.a, seed.b, f, std::move(fine)};
    }
    return out;
  }

  // Adds the points of the arc of cells (a, b) from p to q (both on it), p excluded: where the
  // chord pq strays more than `chord_tolerance` x the face's longest edge from the arc (measured
  // along the chord's perpendicular bisector, whose crossing of the arc is found by bisection),
  // that crossing is inserted and both halves are refined, up to 6 times.
  void refine(Face f, std::size_t a, std::size_t b, const Weights& p, const Weights& q, int depth,
              std::vector<Weights>& out) const
  {
    if(depth < 6) {
      double L, ax, ay;
      field.frame(f, L, ax, ay);
      auto to_xy = [&](const Weights& w, double& x, double& y) { x = w[1] * L + w[2] * ax; y = w[2] * ay; };
      auto to_weights = [&](double x, double y) {
        const double w2 = y / ay, w1 = (x - w2 * ax) / L;
        return Weights{{1 - w1 - w2, w1, w2}};
      };
      const double size = std::max(L, std::max(std::sqrt(ax * ax + ay * ay), std::sqrt((ax - L) * (ax - L) + ay * ay)));
      double px, py, qx, qy;
      to_xy(p, px, py);
      to_xy(q, qx, qy);
      const double mx = (px + qx) / 2, my = (py + qy) / 2, nx = -(qy - py) / 2, ny = (qx - px) / 2;
      const double half = std::sqrt(nx * nx + ny * ny);
      if(L > 0 && ay > 0 && half > chord_tolerance * size) {
        // the perpendicular bisector, as long as the chord, clipped to the face
        Weights e0 = to_weights(mx - nx, my - ny), e1 = to_weights(mx + nx, my + ny);
        const Weights m = to_weights(mx, my);
        auto clip = [&m](Weights& e) {   // move e towards m until it is in the face
          double t = 1;
          for(int k = 0; k < 3; ++k) if(e[k] < 0) t = std::min(t, m[k] / (m[k] - e[k]));
          e = lerp(m, e, t);
          for(double& x : e) x = std::max(x, 0.);
        };
        clip(e0);
        clip(e1);
        const std::size_t l0 = query(f, e0), l1 = query(f, e1);
        if((l0 == a && l1 == b) || (l0 == b && l1 == a)) {
          std::size_t other;
          Weights past;
          const Weights x = bisect(f, e0, e1, l0, other, past);
          double xx, xy;
          to_xy(x, xx, xy);
          if(other == l1 && std::hypot(xx - mx, xy - my) > chord_tolerance * size) {
            refine(f, a, b, p, x, depth + 1, out);
            refine(f, a, b, x, q, depth + 1, out);
            return;
          }
        }
      }
    }
    out.push_back(q);
  }

  // Where cells l[0], l[1], l[2] meet in sub-triangle t (c: the switches on its border):
  // Newton's method from the centroid of the crossings on the tie of the three labels' nearest
  // pseudo-sources; the point must lie in t (or within a tenth of its size) and in the face.
  bool three_cell_point(Face f, const Weights (&t)[3], const std::size_t (&l)[3], const Weights (&c)[3],
                        Weights& v) const
  {
    double L, ax, ay;
    field.frame(f, L, ax, ay);
    if(!(L > 0) || !(ay > 0)) return false;
    auto to_xy = [&](const Weights& w, double& x, double& y) { x = w[1] * L + w[2] * ax; y = w[2] * ay; };
    auto to_weights = [&](double x, double y) {
      const double w2 = y / ay, w1 = (x - w2 * ax) / L;
      return Weights{{1 - w1 - w2, w1, w2}};
    };
    double x = 0, y = 0;
    for(int i = 0; i < 3; ++i) {
      double px, py;
      to_xy(c[i], px, py);
      x += px / 3; y += py / 3;
    }
    double size = 0;   // of t, in weights
    for(int i = 0; i < 3; ++i)
      for(int k = 0; k < 3; ++k) size = std::max(size, std::abs(t[i][k] - t[(i + 1) % 3][k]));
    bool converged = false;
    double d[3] = {0, 0, 0};
    Weights w = to_weights(x, y);
    for(int iteration = 0; iteration < 40; ++iteration) {
      double ux[3], uy[3];
      for(int k = 0; k < 3; ++k) {
        Weights q = w;   // the field of this face, read at the nearest point of the face
        double sum = 0;
        for(double& qi : q) { qi = std::max(qi, 0.); sum += qi; }
        for(double& qi : q) qi /= sum;
        double sx, sy, sigma;
        if(!field.pseudo_source(f, q, l[k], sx, sy, sigma)) return false;
        const double r = std::sqrt((x - sx) * (x - sx) + (y - sy) * (y - sy));
        if(!(r > 0)) return false;
        d[k] = sigma + r;
        ux[k] = (x - sx) / r;
        uy[k] = (y - sy) / r;
      }
      const double f0 = d[0] - d[1], f1 = d[1] - d[2];
      const double scale = std::max(d[0], std::max(d[1], d[2]));
      if(std::abs(f0) <= 1e-13 * scale && std::abs(f1) <= 1e-13 * scale) { converged = true; break; }
      const double j00 = ux[0] - ux[1], j01 = uy[0] - uy[1], j10 = ux[1] - ux[2], j11 = uy[1] - uy[2];
      const double det = j00 * j11 - j01 * j10;
      if(!(std::abs(det) > 1e-300)) return false;
      double dx = -(j11 * f0 - j01 * f1) / det, dy = -(-j10 * f0 + j00 * f1) / det;
      const double step = std::sqrt(dx * dx + dy * dy), limit = 0.5 * size * (L + std::sqrt(ax * ax + ay * ay));
      if(step > limit) { dx *= limit / step; dy *= limit / step; }   // stay near t
      x += dx; y += dy;
      w = to_weights(x, y);
    }
    if(!converged) return false;
    // in the face, and in t up to a tenth of its size
    for(int k = 0; k < 3; ++k) if(w[k] < -1e-12) return false;
    double lo[3] = {2, 2, 2}, hi[3] = {-1, -1, -1};
    for(int i = 0; i < 3; ++i)
      for(int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], t[i][k]); hi[k] = std::max(hi[k], t[i][k]); }
    for(int k = 0; k < 3; ++k) if(w[k] < lo[k] - 0.1 * size || w[k] > hi[k] + 0.1 * size) return false;
    for(double& wk : w) wk = std::max(wk, 0.);
    const double sum = w[0] + w[1] + w[2];
    for(double& wk : w) wk /= sum;
    // no fourth cell nearer
    const std::size_t winner = query(f, w);
    if(winner != l[0] && winner != l[1] && winner != l[2]) return false;
    v = w;
    return true;
  }
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H
