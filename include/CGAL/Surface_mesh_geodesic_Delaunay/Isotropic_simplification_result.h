// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_RESULT_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_RESULT_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunaySimplification
 *
 * \brief how `isotropic_simplification()` moves the samples.
 */
enum class Evolution_mode {
  /// the rule of Xin et al. (2011), Section III-D: every sample looks at the vertices of its
  /// 1-ring and moves to the one whose exact geodesic distances to the sample's Delaunay
  /// neighbours have the smallest standard deviation; all samples move at once (Jacobi)
  PAPER,
  /// the default: the paper's rule, then moves that also pull every edge towards the mean
  /// Delaunay edge length and look one ring further, applied to independent sets of samples so
  /// that the energy cannot oscillate (see the user manual for the measured gain)
  IMPROVED,
  /// the mode used when none is given: `IMPROVED`
  DEFAULT = IMPROVED
};

/*!
 * \ingroup PkgSurfaceMeshGeodesicDelaunaySimplification
 *
 * \brief what `isotropic_simplification()` did: convergence history, repair, validity, timings.
 *
 * The deviation of a sample is the standard deviation of the exact geodesic lengths of its
 * Delaunay edges divided by their mean.
 */
struct Isotropic_simplification_result
{
  /// the number of iterations done (moves of the samples)
  std::size_t iterations = 0;
  /// the largest deviation of a sample; entry 0 is before the first iteration, entry `i` after
  /// iteration `i`
  std::vector<double> max_relative_deviation;
  /// the mean deviation of the samples, indexed as `max_relative_deviation`
  std::vector<double> mean_relative_deviation;
  /// the iteration whose samples are output, before the border and repair steps below: with
  /// `Evolution_mode::IMPROVED`, of the iterates whose largest deviation is within 5 % of the
  /// smallest largest deviation of the run, the one of smallest mean deviation (the later on
  /// ties; 0 is the initial samples); with `Evolution_mode::PAPER` the last one
  std::size_t output_iteration = 0;
  /// the number of samples that moved in each iteration (entry `i - 1` for iteration `i`)
  std::vector<std::size_t> moved_samples;
  /// the number of samples the evolution started from
  std::size_t initial_samples = 0;
  /// the number of interior samples moved onto the border after the evolution, because their
  /// cells reached it (the output's border vertices are then all on the input's border)
  std::size_t samples_moved_to_the_border = 0;
  /// the number of samples inserted by the repair of the Delaunay triangulation
  std::size_t samples_added_by_repair = 0;
  /// `true` if the output is the dual of a valid geodesic Voronoi diagram (closed-ball property,
  /// Euler characteristic and border loops of the input on every component)
  bool valid = false;
  /// the number of faces of the output whose three points are collinear (zero area)
  std::size_t degenerate_faces = 0;
  /// `true` if two faces of the output intersect other than at a common edge or vertex, or a
  /// face is degenerate (`CGAL::Polygon_mesh_processing::does_self_intersect()`).  The output
  /// optimisation undoes the crossings that its own moves and flips make, but the straight
  /// edges of the triangulation itself can cut through a thin part of the input (measured:
  /// `anchor.off` to 100 vertices without output optimisation, `cheese.off` to 300 with it).
  /// Reported, not repaired.
  bool self_intersecting = false;
  /// `true` if the visitor stopped the evolution
  bool cancelled = false;
  /// the number of iterations whose new labelling was read from the candidates' bounded
  /// propagations (certified exact, see the user manual) instead of computed by a propagation
  std::size_t labellings_from_runs = 0;
  /// the number of bounded exact propagations run for the candidates' distances
  std::size_t propagations = 0;
  /// the number of such propagations kept from the previous iteration instead of run again
  std::size_t reused_propagations = 0;
  /// the number of edge flips of the output optimisation (`number_of_relaxation_steps`)
  std::size_t flips = 0;
  /// the number of moves of output border vertices along the input's border loops, for the
  /// shape of the triangles at the border (`number_of_relaxation_steps`)
  std::size_t border_slides = 0;
  /// the number of output vertices moved off the input surface along their normals by the fit
  /// to the input (`fit_to_input`)
  std::size_t fitted_vertices = 0;
  /// the number of moves kept, after the fit, that lower the largest distances between the
  /// output and the input (`fit_to_input`; a vertex can move in several rounds)
  std::size_t peak_moves = 0;
  /// seconds spent choosing the initial samples
  double seconds_sampling = 0;
  /// seconds spent on the triangulation of the initial samples and its candidates' distances
  /// (with two threads or more, the output optimisation's search trees on the input are built
  /// meanwhile, beside the first labelling)
  double seconds_initial_triangulation = 0;
  /// seconds of each iteration: the moves, the new labelling and Delaunay structure, and the
  /// candidates' distances for the next moves
  std::vector<double> seconds_per_iteration;
  /// seconds spent in the labelling and the Delaunay structure, over all iterations: the first
  /// by a multi-source propagation; after a move, read from the candidates' runs (with the radius
  /// runs that certify it) or, failing that, by propagation on one thread while the other
  /// threads start the candidates' runs
  double seconds_labelling = 0;
  /// seconds spent computing the candidates' distances, over all iterations, beyond the time
  /// they overlap with a labelling by propagation
  double seconds_candidates = 0;
  /// seconds spent repairing the final triangulation
  double seconds_repair = 0;
  /// seconds spent writing the output mesh
  double seconds_extraction = 0;
  /// seconds spent optimising the output (flips, relaxation and the fit to the input,
  /// `number_of_relaxation_steps`; with one thread, also building the search trees on the input)
  double seconds_relaxation = 0;
  /// seconds from the call to the return
  double seconds_total = 0;
};

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_ISOTROPIC_SIMPLIFICATION_RESULT_H
