// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgSurfaceMeshGeodesicDelaunayConcepts

\cgalConcept

The concept `GeodesicTraits_3` lists the geometric types and operations that the algorithms of
this package use on the positions of the mesh vertices. It is kept small on purpose, like
`HeatMethodTraits_3`: every \cgal kernel is a model.

The tests check the requirements with an archetype, a class that provides exactly what this
page lists and nothing else (`test/Geodesic_traits_3_archetype.h`); every public function of
the package is instantiated with it.

\cgalHasModel
All models of the concept `Kernel`, for example `CGAL::Exact_predicates_inexact_constructions_kernel`
(recommended: the algorithms compute in `double`, and lazy exact number types only slow them down).
*/
class GeodesicTraits_3
{
public:
  /// \name Types
  /// The types `Point_3`, `Vector_3` and `Point_2` are models of `DefaultConstructible`,
  /// `CopyConstructible` and `Assignable`.
  /// @{

  /// The number type: a model of `FieldNumberType` and of `RealEmbeddable` (so that
  /// `CGAL::to_double()` applies), for which `CGAL::approximate_sqrt()` is defined.
  typedef unspecified_type FT;

  /// The point type of the vertex positions: the value type of the vertex point map.
  typedef unspecified_type Point_3;

  /// The vector type.
  typedef unspecified_type Vector_3;

  /// The point type of the planar unfoldings of faces.
  typedef unspecified_type Point_2;

  /// @}

  /// \name Functors
  /// @{

  /// A function object with the operator
  /// `FT operator()(const Point_3& p, const Point_3& q)`, which returns the squared distance
  /// between `p` and `q`.
  typedef unspecified_type Compute_squared_distance_3;

  /// A function object with the operator
  /// `Vector_3 operator()(const Point_3& p, const Point_3& q)`, which returns the vector
  /// from `p` to `q`.
  typedef unspecified_type Construct_vector_3;

  /// A function object with the operator
  /// `FT operator()(const Vector_3& u, const Vector_3& v)`, which returns the scalar product
  /// of `u` and `v`.
  typedef unspecified_type Compute_scalar_product_3;

  /// A function object with the operator
  /// `Vector_3 operator()(const Vector_3& u, const Vector_3& v)`, which returns the cross
  /// product of `u` and `v`.
  typedef unspecified_type Construct_cross_product_vector_3;

  /// A function object with the operator
  /// `CGAL::Orientation operator()(const Point_2& p, const Point_2& q, const Point_2& r)`,
  /// which returns the orientation of the triangle `pqr`.
  typedef unspecified_type Orientation_2;

  /// A function object with the operator
  /// `Point_3 operator()(const Point_3& p, const FT& wp, const Point_3& q, const FT& wq, const Point_3& r, const FT& wr)`,
  /// which returns the point with barycentric weights `wp`, `wq`, `wr` (summing to 1)
  /// with respect to `p`, `q`, `r`; used to turn surface locations into points.
  typedef unspecified_type Construct_barycenter_3;

  /// @}

  /// \name Operations
  /// @{

  /// returns a function object of type `Compute_squared_distance_3`.
  Compute_squared_distance_3 compute_squared_distance_3_object() const;

  /// returns a function object of type `Construct_vector_3`.
  Construct_vector_3 construct_vector_3_object() const;

  /// returns a function object of type `Compute_scalar_product_3`.
  Compute_scalar_product_3 compute_scalar_product_3_object() const;

  /// returns a function object of type `Construct_cross_product_vector_3`.
  Construct_cross_product_vector_3 construct_cross_product_vector_3_object() const;

  /// returns a function object of type `Orientation_2`.
  Orientation_2 orientation_2_object() const;

  /// returns a function object of type `Construct_barycenter_3`.
  Construct_barycenter_3 construct_barycenter_3_object() const;

  /// @}
};
