// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Isotropic simplification by evolving the geodesic Delaunay triangulation of samples, with a
// visitor that prints the progress after every iteration and stops the evolution once the
// largest deviation no longer improves much.
//
//   isotropic_simplification_example [mesh] [vertices] [output.off]
//                                    (default: CGAL's elephant, 500, simplified.off)

#include <CGAL/Surface_mesh_geodesic_Delaunay/isotropic_simplification.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

// A visitor has one function, called after the initial triangulation (r.iterations == 0) and
// after every iteration; returning false stops the evolution (the best iterate is output).
struct Progress
{
  double previous = 1e300;   // the largest deviation after the previous call
  std::size_t calls = 0;

  bool iteration_done(const SMGD::Isotropic_simplification_result& r)
  {
    ++calls;
    const std::size_t i = r.iterations;
    const double max_dev = r.max_relative_deviation[i];
    std::printf("iteration %2zu: max deviation %.3f, mean deviation %.3f", i, max_dev, r.mean_relative_deviation[i]);
    if(i > 0) std::printf(", %zu samples moved, %.2f s", r.moved_samples[i - 1], r.seconds_per_iteration[i - 1]);
    std::printf("\n");
    const bool go_on = i < 3 || max_dev < 0.999 * previous;   // stop when the gain is below 0.1 %
    previous = (std::min)(previous, max_dev);
    return go_on;
  }
};

int main(int argc, char** argv)
{
  Mesh mesh;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 500;
  const std::string output = argc > 3 ? argv[3] : "simplified.off";

  // Named parameters are copied: pass the visitor with std::ref to read its state afterwards.
  Progress progress;
  Mesh out;
  const SMGD::Isotropic_simplification_result r = SMGD::isotropic_simplification(
    mesh, out,
    SMGD::parameters::number_of_vertices(n).number_of_iterations(20).random_seed(1).visitor(std::ref(progress)));

  std::cout << "output: " << num_vertices(out) << " vertices, " << num_faces(out) << " faces after "
            << r.iterations << " iterations (" << progress.calls << " visitor calls), iterate "
            << r.output_iteration << " output, " << r.samples_added_by_repair << " samples added by repair, "
            << (r.valid ? "valid" : "NOT valid") << ", " << r.seconds_total << " s\n";
  if(!CGAL::IO::write_polygon_mesh(output, out, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return r.valid ? EXIT_SUCCESS : EXIT_FAILURE;
}
