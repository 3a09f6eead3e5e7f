// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BEST_ITERATE_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BEST_ITERATE_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/// The iterate of the evolution to output (`Evolution_mode::IMPROVED`): of those whose largest
/// deviation is within the factor `band` of the smallest largest deviation of the run, the one
/// of smallest mean deviation (ties: the later).  The largest deviation is one sample's, often
/// at a feature, and moves by several percent from one iterate to the next while the mean
/// goes down steadily (bunny00 -> 5,000: 0.430-0.473 against 0.188 -> 0.158); chosen by the
/// largest deviation alone, the initial samples were output there.  Only iterates that can
/// still be chosen are kept: none other has both deviations at most its own.
class Best_iterate
{
public:
  struct Iterate
  {
    std::size_t iteration;
    double max_deviation, mean_deviation;
    std::vector<Index> samples;
  };

  /// `band` >= 1
  explicit Best_iterate(double band) : m_band(std::max(band, 1.)) {}

  void offer(std::size_t iteration, double max_deviation, double mean_deviation,
             const std::vector<Index>& samples)
  {
    const double inf = std::numeric_limits<double>::infinity();
    if(!(max_deviation >= 0)) max_deviation = inf;   // NaN: never better than a number
    if(!(mean_deviation >= 0)) mean_deviation = inf;
    m_smallest_max = std::min(m_smallest_max, max_deviation);
    // a later iterate with no larger deviations replaces an earlier one; an iterate out of the
    // band stays out (the smallest largest deviation only goes down)
    m_kept.erase(std::remove_if(m_kept.begin(), m_kept.end(), [&](const Iterate& x) {
                   return (max_deviation <= x.max_deviation && mean_deviation <= x.mean_deviation) ||
                          !in_band(x.max_deviation);
                 }),
                 m_kept.end());
    for(const Iterate& x : m_kept)
      if(x.max_deviation <= max_deviation && x.mean_deviation < mean_deviation) return;  // never chosen
    m_kept.push_back(Iterate{iteration, max_deviation, mean_deviation, samples});
  }

  /// the iterate to output (at least one was offered)
  const Iterate& chosen() const
  {
    if(m_kept.empty()) throw std::logic_error("Best_iterate: no iterate offered");
    const Iterate* best = &m_kept.front();
    for(const Iterate& x : m_kept)
      if(in_band(x.max_deviation) &&
         (!in_band(best->max_deviation) || x.mean_deviation < best->mean_deviation ||
          (x.mean_deviation == best->mean_deviation && x.iteration > best->iteration)))
        best = &x;
    return *best;
  }

private:
  bool in_band(double max_deviation) const { return max_deviation <= m_band * m_smallest_max; }

  double m_band;
  double m_smallest_max = std::numeric_limits<double>::infinity();
  std::vector<Iterate> m_kept;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_BEST_ITERATE_H
