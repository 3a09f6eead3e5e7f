// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_NAMED_PARAMS_HELPERS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_NAMED_PARAMS_HELPERS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// The geometric traits selected by the named parameters `np` for the mesh `TriangleMesh`.
//
// Same result as `CGAL::GetGeomTraits<TriangleMesh, NP>::type`, except that the default (the
// kernel of the vertex point map's value type) is only computed when `geom_traits` is *not*
// given.  `GetGeomTraits` always computes it, which requires `Kernel_traits<Point>` and therefore
// fails for a point type that is not a CGAL kernel point, such as the one of the
// `GeodesicTraits_3` archetype.
template <typename TriangleMesh, typename NamedParameters,
          bool given = !CGAL::parameters::is_default_parameter<NamedParameters,
                                                               CGAL::internal_np::geom_traits_t>::value>
struct Get_geom_traits
{
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type type;
};

template <typename TriangleMesh, typename NamedParameters>
struct Get_geom_traits<TriangleMesh, NamedParameters, true>
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t,
                                                             NamedParameters,
                                                             CGAL::internal_np::Param_not_found>::type type;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_NAMED_PARAMS_HELPERS_H
