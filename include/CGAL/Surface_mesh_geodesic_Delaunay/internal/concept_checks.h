// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CONCEPT_CHECKS_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CONCEPT_CHECKS_H

#include <CGAL/disable_warnings.h>

#include <CGAL/Real_embeddable_traits.h>
#include <CGAL/boost/graph/graph_concepts.h>
#include <CGAL/tags.h>

#include <boost/concept/assert.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <type_traits>
#include <utility>

// Compile-time checks of the arguments of the public templates of this package.
//
// Two layers, used together in every public function:
//
// 1. *Gates*: SFINAE-friendly traits (`internal::Is_face_list_graph`, `Is_readable_property_map`,
//    `Is_writable_property_map`, `Is_real_embeddable`) in a `static_assert` with a message that
//    names the argument, followed by `if constexpr` on the same condition, so that the rest of
//    the function is not compiled for a wrong argument: the user sees one error, not the pages
//    a failed instantiation of the body would add.  Check the mesh first: the descriptor types
//    the other checks need come from `boost::graph_traits<TriangleMesh>`.
//
//      constexpr bool valid_mesh = internal::Is_face_list_graph<TriangleMesh>::value;
//      static_assert(valid_mesh, CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TRIANGLE_MESH_REQUIREMENT);
//      if constexpr(valid_mesh) { ... the next checks, then the body ... }
//
// 2. *Concept asserts*: `BOOST_CONCEPT_ASSERT` with CGAL's graph concepts
//    (`CGAL/boost/graph/graph_concepts.h`) and Boost's property map concepts, through the
//    CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_* macros below, at the top of the (gated) body.
//    They check the complete concepts (every valid expression), where the gates only check
//    what is needed to go on compiling.  Each BOOST_CONCEPT_ASSERT declares a typedef named
//    after its line: use at most one of these macros per line.

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// --- gates ---------------------------------------------------------------------------------------

// true iff the free functions of `FaceListGraph` and `HalfedgeListGraph` that the package calls
// apply to a `const Graph&`.  The functions are looked up (by ADL) before `boost::graph_traits`
// is instantiated, since `graph_traits` of a type that is no graph at all is a hard error.
template <typename Graph, typename = void>
struct Is_face_list_graph : std::false_type {};

template <typename Graph>
struct Is_face_list_graph<
  Graph,
  std::void_t<decltype(vertices(std::declval<const Graph&>())),
              decltype(halfedges(std::declval<const Graph&>())),
              decltype(edges(std::declval<const Graph&>())),
              decltype(faces(std::declval<const Graph&>())),
              decltype(num_vertices(std::declval<const Graph&>())),
              typename boost::graph_traits<Graph>::halfedge_descriptor,
              typename boost::graph_traits<Graph>::face_descriptor,
              decltype(halfedge(std::declval<typename boost::graph_traits<Graph>::face_descriptor>(),
                                std::declval<const Graph&>())),
              decltype(next(std::declval<typename boost::graph_traits<Graph>::halfedge_descriptor>(),
                            std::declval<const Graph&>())),
              decltype(target(std::declval<typename boost::graph_traits<Graph>::halfedge_descriptor>(),
                              std::declval<const Graph&>()))> >
  : std::true_type
{};

template <typename PropertyMap>
using Property_map_value_t =
  std::remove_cv_t<typename boost::property_traits<PropertyMap>::value_type>;

template <typename PropertyMap>
using Property_map_category_t = typename boost::property_traits<PropertyMap>::category;

// true iff `get(map, key)` works and the category is readable
template <typename PropertyMap, typename Key, typename = void>
struct Is_readable_property_map : std::false_type {};

template <typename PropertyMap, typename Key>
struct Is_readable_property_map<
  PropertyMap, Key,
  std::void_t<Property_map_value_t<PropertyMap>, Property_map_category_t<PropertyMap>,
              decltype(get(std::declval<const PropertyMap&>(), std::declval<const Key&>()))> >
  : std::is_convertible<Property_map_category_t<PropertyMap>, boost::readable_property_map_tag>
{};

// true iff `put(map, key, value)` works for a `value` of type `Value` and the category is writable
template <typename PropertyMap, typename Key, typename Value, typename = void>
struct Is_writable_property_map : std::false_type {};

template <typename PropertyMap, typename Key, typename Value>
struct Is_writable_property_map<
  PropertyMap, Key, Value,
  std::void_t<Property_map_value_t<PropertyMap>, Property_map_category_t<PropertyMap>,
              decltype(put(std::declval<PropertyMap&>(), std::declval<const Key&>(),
                           std::declval<const Value&>()))> >
  : std::is_convertible<Property_map_category_t<PropertyMap>, boost::writable_property_map_tag>
{};

// true iff `CGAL::to_double()` (and the other `RealEmbeddable` functions) apply to `T`
template <typename T>
struct Is_real_embeddable
  : std::is_same<typename CGAL::Real_embeddable_traits<std::remove_cv_t<T> >::Is_real_embeddable,
                 CGAL::Tag_true>
{};

// --- concept classes for BOOST_CONCEPT_ASSERT ----------------------------------------------------

// the requirements on every input mesh of the package (one class, so that one
// BOOST_CONCEPT_ASSERT checks both graph concepts)
template <typename Graph>
struct Input_triangle_mesh_concept
{
  BOOST_CONCEPT_ASSERT((CGAL::FaceListGraphConcept<Graph>));
  BOOST_CONCEPT_ASSERT((CGAL::HalfedgeListGraphConcept<Graph>));
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

/// The message of the gate on an input mesh.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_TRIANGLE_MESH_REQUIREMENT                            \
  "TriangleMesh must be a model of FaceListGraph and HalfedgeListGraph (e.g. CGAL::Surface_mesh " \
  "or CGAL::Polyhedron_3, with its CGAL/boost/graph/graph_traits_*.h header included)"

// --- graph concepts ------------------------------------------------------------------------------

/// `Graph` is a model of `HalfedgeGraph`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_HALFEDGE_GRAPH(Graph)                          \
  BOOST_CONCEPT_ASSERT((CGAL::HalfedgeGraphConcept<Graph>))

/// `Graph` is a model of `HalfedgeListGraph`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_HALFEDGE_LIST_GRAPH(Graph)                     \
  BOOST_CONCEPT_ASSERT((CGAL::HalfedgeListGraphConcept<Graph>))

/// `Graph` is a model of `FaceGraph`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_FACE_GRAPH(Graph)                              \
  BOOST_CONCEPT_ASSERT((CGAL::FaceGraphConcept<Graph>))

/// `Graph` is a model of `FaceListGraph`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_FACE_LIST_GRAPH(Graph)                         \
  BOOST_CONCEPT_ASSERT((CGAL::FaceListGraphConcept<Graph>))

/// `Graph` is a model of `MutableFaceGraph` (for output meshes).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_MUTABLE_FACE_GRAPH(Graph)                      \
  BOOST_CONCEPT_ASSERT((CGAL::MutableFaceGraphConcept<Graph>))

/// What every input mesh of this package must be: a model of `FaceListGraph` and of
/// `HalfedgeListGraph` (whether its faces are triangles is a run-time precondition).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_TRIANGLE_MESH(Graph)                           \
  BOOST_CONCEPT_ASSERT((                                                                         \
    ::CGAL::Surface_mesh_geodesic_Delaunay::internal::Input_triangle_mesh_concept<Graph>))

// --- property map concepts -----------------------------------------------------------------------

/// `PropertyMap` is a model of `ReadablePropertyMap` with key type `Key`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READABLE_PROPERTY_MAP(PropertyMap, Key)        \
  BOOST_CONCEPT_ASSERT((boost::ReadablePropertyMapConcept<PropertyMap, Key>))

/// `PropertyMap` is a model of `WritablePropertyMap` with key type `Key`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_WRITABLE_PROPERTY_MAP(PropertyMap, Key)        \
  BOOST_CONCEPT_ASSERT((boost::WritablePropertyMapConcept<PropertyMap, Key>))

/// `PropertyMap` is a model of `ReadWritePropertyMap` with key type `Key`.
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_READ_WRITE_PROPERTY_MAP(PropertyMap, Key)      \
  BOOST_CONCEPT_ASSERT((boost::ReadWritePropertyMapConcept<PropertyMap, Key>))

// --- value types (static_assert; `What` is a string literal naming the argument) -----------------

/// The value type of `PropertyMap` is exactly `Type` (up to cv-qualifiers).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_TYPE(PropertyMap, Type, What)            \
  static_assert(std::is_same<                                                                    \
                  ::CGAL::Surface_mesh_geodesic_Delaunay::internal::                             \
                    Property_map_value_t<PropertyMap>, Type>::value,                             \
                What ": the value type of the property map must be " #Type)

/// The value type of `PropertyMap` can be constructed from a `Type` (for output maps).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_CONSTRUCTIBLE_FROM(PropertyMap, Type, What) \
  static_assert(std::is_constructible<                                                           \
                  ::CGAL::Surface_mesh_geodesic_Delaunay::internal::                             \
                    Property_map_value_t<PropertyMap>, Type>::value,                             \
                What ": the value type of the property map must be constructible from " #Type)

/// The value type of `PropertyMap` is a model of `RealEmbeddable` (e.g. `double`, a kernel `FT`).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_REAL_EMBEDDABLE(PropertyMap, What)       \
  static_assert(::CGAL::Surface_mesh_geodesic_Delaunay::internal::Is_real_embeddable<            \
                  ::CGAL::Surface_mesh_geodesic_Delaunay::internal::                             \
                    Property_map_value_t<PropertyMap> >::value,                                  \
                What ": the value type of the property map must be a number type "               \
                "(a model of RealEmbeddable, e.g. double)")

/// The value type of `PropertyMap` is an integral type (index maps).
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_CHECK_VALUE_INTEGRAL(PropertyMap, What)              \
  static_assert(std::is_integral<                                                                \
                  ::CGAL::Surface_mesh_geodesic_Delaunay::internal::                             \
                    Property_map_value_t<PropertyMap> >::value,                                  \
                What ": the value type of the property map must be an integral type")

#include <CGAL/enable_warnings.h>

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_CONCEPT_CHECKS_H
