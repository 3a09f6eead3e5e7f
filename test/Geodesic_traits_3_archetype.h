// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef SMGD_TEST_GEODESIC_TRAITS_3_ARCHETYPE_H
#define SMGD_TEST_GEODESIC_TRAITS_3_ARCHETYPE_H

// A minimal model of the concept `GeodesicTraits_3` (doc/Concepts/GeodesicTraits_3.h): it has
// exactly the types and functors the concept lists, and nothing else (no kernel, no `R`, no
// coordinate access, no arithmetic operators on points or vectors).  A public function of the
// package that compiles with it uses nothing beyond the concept.  Unlike a pure compile-time
// archetype, its functors compute real results (in `double`), so a test can also compare them
// with a CGAL kernel.

#include <CGAL/enum.h>

namespace smgd_test {

class Geodesic_traits_3_archetype
{
public:
  typedef double FT;

  class Point_3
  {
  public:
    Point_3() = default;
    // not part of the concept: used by the test's vertex point map to build points
    Point_3(double x, double y, double z) : m_x(x), m_y(y), m_z(z) {}

  private:
    friend class Geodesic_traits_3_archetype;
    double m_x = 0., m_y = 0., m_z = 0.;
  };

  class Vector_3
  {
  public:
    Vector_3() = default;

  private:
    friend class Geodesic_traits_3_archetype;
    Vector_3(double x, double y, double z) : m_x(x), m_y(y), m_z(z) {}
    double m_x = 0., m_y = 0., m_z = 0.;
  };

  class Point_2
  {
  public:
    Point_2() = default;
    // not part of the concept
    Point_2(double x, double y) : m_x(x), m_y(y) {}

  private:
    friend class Geodesic_traits_3_archetype;
    double m_x = 0., m_y = 0.;
  };

  struct Compute_squared_distance_3
  {
    FT operator()(const Point_3& p, const Point_3& q) const
    {
      const double dx = q.m_x - p.m_x, dy = q.m_y - p.m_y, dz = q.m_z - p.m_z;
      return dx * dx + dy * dy + dz * dz;
    }
  };

  struct Construct_vector_3
  {
    Vector_3 operator()(const Point_3& p, const Point_3& q) const
    {
      return Vector_3(q.m_x - p.m_x, q.m_y - p.m_y, q.m_z - p.m_z);
    }
  };

  struct Compute_scalar_product_3
  {
    FT operator()(const Vector_3& u, const Vector_3& v) const
    {
      return u.m_x * v.m_x + u.m_y * v.m_y + u.m_z * v.m_z;
    }
  };

  struct Construct_cross_product_vector_3
  {
    Vector_3 operator()(const Vector_3& u, const Vector_3& v) const
    {
      return Vector_3(u.m_y * v.m_z - u.m_z * v.m_y,
                      u.m_z * v.m_x - u.m_x * v.m_z,
                      u.m_x * v.m_y - u.m_y * v.m_x);
    }
  };

  struct Orientation_2
  {
    CGAL::Orientation operator()(const Point_2& p, const Point_2& q, const Point_2& r) const
    {
      const double d = (q.m_x - p.m_x) * (r.m_y - p.m_y) - (q.m_y - p.m_y) * (r.m_x - p.m_x);
      return d > 0 ? CGAL::LEFT_TURN : (d < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
    }
  };

  // the point with barycentric weights (wp, wq, wr) of p, q, r (weights sum to 1)
  struct Construct_barycenter_3
  {
    Point_3 operator()(const Point_3& p, const FT& wp, const Point_3& q, const FT& wq,
                       const Point_3& r, const FT& wr) const
    {
      return Point_3(wp * p.m_x + wq * q.m_x + wr * r.m_x, wp * p.m_y + wq * q.m_y + wr * r.m_y,
                     wp * p.m_z + wq * q.m_z + wr * r.m_z);
    }
  };

  Compute_squared_distance_3 compute_squared_distance_3_object() const { return {}; }
  Construct_barycenter_3 construct_barycenter_3_object() const { return {}; }
  Construct_vector_3 construct_vector_3_object() const { return {}; }
  Compute_scalar_product_3 compute_scalar_product_3_object() const { return {}; }
  Construct_cross_product_vector_3 construct_cross_product_vector_3_object() const { return {}; }
  Orientation_2 orientation_2_object() const { return {}; }
};

} // namespace smgd_test

#endif // SMGD_TEST_GEODESIC_TRAITS_3_ARCHETYPE_H
