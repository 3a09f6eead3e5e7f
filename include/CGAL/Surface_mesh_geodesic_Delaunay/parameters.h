// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_PARAMETERS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_PARAMETERS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

// The named parameters of this package.
//
// CGAL's tag list is closed (an X-macro inside CGAL), so a third-party package cannot add
// *member* functions to `CGAL::Named_function_parameters`.  What it can do is use its own
// enums as tags.  For each tag `X` this header defines, in
// `CGAL::Surface_mesh_geodesic_Delaunay::parameters`:
//   - `X(value)`      : starts a pack, to which CGAL's members chain:
//                       `parameters::nearest_source_map(m).vertex_point_map(vpm)`;
//   - `X(np, value)`  : appends to any existing pack:
//                       `parameters::max_distance(parameters::vertex_point_map(vpm), 2.0)`.
// Our `parameters` namespace imports `CGAL::parameters`, so `parameters::vertex_point_map()`,
// `parameters::default_values()`, `choose_parameter()` and `get_parameter()` work unchanged,
// and our `internal_np` imports `CGAL::internal_np`, so `internal_np::vertex_point` works too.
//
// Before adding a tag, check that CGAL has no tag of the same name
// (`CGAL/STL_Extension/internal/parameters_interface.h`): a same-named CGAL member would
// produce a *different* tag type that our functions silently ignore.  Re-check on every CGAL
// upgrade.

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {

namespace internal_np {

using namespace CGAL::internal_np;

// The package's tags, as an X-macro `X(enum type, enum value and function name)`.  It stays
// defined, so that code can iterate over the tags (the tests check that CGAL has none of
// these names).  To add a tag, add a line here.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TAG_LIST(X)                                          \
  X(nearest_source_map_t, nearest_source_map)                                                    \
  X(max_distance_t, max_distance)                                                                \
  X(target_vertices_t, target_vertices)                                                          \
  X(edge_length_map_t, edge_length_map)                                                          \
  X(tolerance_t, tolerance)                                                                      \
  X(number_of_threads_t, number_of_threads)                                                      \
  X(vertex_site_map_t, vertex_site_map)                                                          \
  X(number_of_vertices_t, number_of_vertices)                                                    \
  X(evolution_mode_t, evolution_mode)                                                            \
  X(initial_samples_t, initial_samples)                                                          \
  X(sampling_strategy_t, sampling_strategy)                                                      \
  X(fit_to_input_t, fit_to_input)

#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DECLARE_TAG(TAG, NAME) enum TAG { NAME };
CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TAG_LIST(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DECLARE_TAG)
#undef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DECLARE_TAG

} // namespace internal_np

namespace parameters {

using namespace CGAL::parameters;

#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DEFINE_NAMED_PARAMETER(TAG, NAME)                    \
  template <typename K>                                                                          \
  CGAL::Named_function_parameters<K, internal_np::TAG>                                           \
  NAME(const K& k)                                                                               \
  {                                                                                              \
    return CGAL::Named_function_parameters<K, internal_np::TAG>(k);                              \
  }                                                                                              \
  template <typename K, typename NP_T, typename NP_Tag, typename NP_Base>                        \
  CGAL::Named_function_parameters<K, internal_np::TAG,                                           \
                                  CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base> >       \
  NAME(const CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base>& np, const K& k)             \
  {                                                                                              \
    return CGAL::Named_function_parameters<K, internal_np::TAG,                                  \
                                CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base> >(k, np); \
  }
CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TAG_LIST(CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DEFINE_NAMED_PARAMETER)
#undef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_DEFINE_NAMED_PARAMETER

} // namespace parameters

} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_PARAMETERS_H
