// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_MAP_FROM_CORNER_UV_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_MAP_FROM_CORNER_UV_H

// A seamless map given per face corner (made elsewhere, e.g. read from an OBJ file with
// Read_options::read_texture_coordinates) as the start: its seams, the cross field, matchings
// and cones it induces, and its representation in the Seamless_space of those seams.

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>
#include <CGAL/Shear_seamless_parameterization/internal/vertex_index.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// The UV extent of a corner map (diagonal of the bounding box of all corner UVs). Returns false
// (and the first corner) if a UV is not finite.
template <class TriangleMesh, class CornerUVMap>
bool corner_uv_extent(const TriangleMesh& tm, CornerUVMap corner_uv, double& extent,
                      typename boost::graph_traits<TriangleMesh>::halfedge_descriptor& bad)
{
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for(auto h : halfedges(tm))
  {
    if(is_border(h, tm)) continue;
    const auto p = get(corner_uv, h);
    const double x = double(p.x()), y = double(p.y());
    if(!std::isfinite(x) || !std::isfinite(y))
    {
      bad = h;
      return false;
    }
    xmin = (std::min)(xmin, x);
    xmax = (std::max)(xmax, x);
    ymin = (std::min)(ymin, y);
    ymax = (std::max)(ymax, y);
  }
  extent = std::isfinite(xmax - xmin) ? std::hypot(xmax - xmin, ymax - ymin) : 0.;
  return true;
}

template <class TriangleMesh, class CornerUVMap>
std::complex<double> corner_uv_c(CornerUVMap corner_uv, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h)
{
  const auto p = get(corner_uv, h);
  return std::complex<double>(double(p.x()), double(p.y()));
}

template <class Indexing>
std::string edge_name(const Indexing& idx, typename Indexing::halfedge_descriptor h)
{
  return "the edge between vertices " + std::to_string(idx.v(source(h, idx.tm))) + " and " +
         std::to_string(idx.v(target(h, idx.tm))) + " (positions in vertices(tm))";
}

inline std::string non_finite_uv_message(std::size_t vertex)
{
  return "a corner UV at vertex " + std::to_string(vertex) + " (position in vertices(tm)) is not a finite number";
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationCutting
/// marks the seams of a map given per face corner: the interior edges across which the corner
/// UVs of the two faces disagree at either end (by more than `tolerance` times the diagonal of
/// the bounding box of all corner UVs). Border edges are never marked.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point type (`x()`,
///         `y()`): `get(corner_uv, h)` is the UV of the corner at `target(h)` in `face(h)`
///         (as `parameterize()` writes it and `read_triangle_mesh()` reads it into `"h:input_uv"`)
/// \tparam EdgeOnSeamMap a `WritablePropertyMap` from edges to `bool`; every edge is written
/// \param tm the mesh
/// \param corner_uv the UV of every face corner
/// \param seam receives the seam edges
/// \param tolerance corner UVs closer than this (relative to the UV bounding box diagonal) agree
/// \param error if not null, receives `OK` or `ERROR_INVALID_START_MAP` (a UV is not finite:
///        then no edge is marked)
/// \param message if not null, receives a sentence about the problem (or "Success")
/// \return the number of seam edges
template <class TriangleMesh, class CornerUVMap, class EdgeOnSeamMap>
std::size_t seams_from_corner_uv(const TriangleMesh& tm, CornerUVMap corner_uv, EdgeOnSeamMap seam,
                                 double tolerance = 1e-9, Error_code* error = nullptr, std::string* message = nullptr)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  for(auto e : edges(tm)) put(seam, e, false);
  double extent = 0.;
  halfedge_descriptor bad;
  if(!internal::corner_uv_extent(tm, corner_uv, extent, bad))
  {
    internal::Mesh_indexing<TriangleMesh> idx(tm);
    if(error != nullptr) *error = ERROR_INVALID_START_MAP;
    if(message != nullptr) *message = internal::non_finite_uv_message(idx.v(target(bad, tm)));
    return 0;
  }
  const double tol = tolerance * extent;
  std::size_t n = 0;
  auto uv = [&](halfedge_descriptor h) { return internal::corner_uv_c<TriangleMesh>(corner_uv, h); };
  for(auto e : edges(tm))
  {
    if(is_border(e, tm)) continue;
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    // source(h) = target(o): prev(h) and o; target(h) = source(o): h and prev(o)
    if(std::abs(uv(prev(h, tm)) - uv(o)) > tol || std::abs(uv(h) - uv(prev(o, tm))) > tol)
    {
      put(seam, e, true);
      ++n;
    }
  }
  if(error != nullptr) *error = OK;
  if(message != nullptr) *message = get_error_message(OK);
  return n;
}

/// \ingroup PkgShearSeamlessParameterizationCutting
/// What `field_from_corner_uv()` found.
struct Map_field_report
{
  std::size_t seam_edges = 0;            ///< edges of the seam map (interior)
  std::size_t rotated_seam_edges = 0;    ///< seam edges whose transition rotates by a non-zero multiple of 90 degrees
  /// largest misfit of a seam transition, `|d_2 - R^k d_1|` for the edge vectors `d_1`, `d_2`
  /// of the two sides, relative to the diagonal of the UV bounding box (0 for an exactly
  /// seamless map)
  double max_transition_misfit = 0.;
  /// largest misfit across a non-seam edge (the corner UVs of its two faces), relative to the
  /// UV bounding box diagonal
  double max_continuity_misfit = 0.;
  /// seam edges of zero length in UV on both sides: their rotation follows the Jacobians instead
  std::size_t collapsed_seam_edges = 0;
  /// largest `|a_g - a_f - t_e - m_e pi/2|` over the interior edges: below pi/4,
  /// `compute_matchings_and_cones()` gives the same matchings from these angles
  double max_angle_residual = 0.;
  /// interior edges where `compute_matchings_and_cones()` would round to another matching
  /// (the angle residual exceeds pi/4: a strongly distorted or flipped map)
  std::size_t edges_rounding_differently = 0;
  std::size_t cones = 0;                 ///< vertices with a non-zero index
  int index_sum = 0;                     ///< sum of the indices (4 chi on a closed mesh)
  double max_index_residual = 0.;        ///< distance of the interior vertices' indices to integers (round-off)
  /// the same on the boundary, where the boundary edges are snapped to the nearest axes of the
  /// map's frames (as in `compute_matchings_and_cones()`): round-off too
  double max_boundary_index_residual = 0.;
  std::size_t faces_with_degenerate_uv = 0; ///< faces whose UV triangle has zero area (their angle is that of the nearest similarity, or 0)
};

/// \ingroup PkgShearSeamlessParameterizationCutting
/// computes the cross field, matchings and cones that a seamless map given per face corner
/// induces, such that `Seamless_space::build(tm, seam, face_angle, matching)` succeeds (if the
/// seams cut the mesh into one disk) with combed frames and seam rotations that agree with the
/// map, so that `project_to_seamless_space()` represents the map exactly.
///
/// - Face angle `a_f`: the rotation of the map's Jacobian `J` in the face (the rotation of the
///   similarity nearest to `J`, `J ~ s R(-a_f)`; the face's local basis is that of
///   `compute_cross_field()` and `Triangle_jacobian`: origin `source(halfedge(f))`, first axis
///   along `halfedge(f)`), i.e. the direction of the surface that the map sends to the U axis
///   (exactly so for a conformal map). Then `Seamless_space`'s target frame of every face,
///   `R(-a_f)`, is the rotation of `J` (every face is combed by 0 quarter turns).
/// - Matching of edge `e` (`h = halfedge(e)`, `f = face(h)`, `g = face(opposite(h))`): 0 off
///   the seams; on a seam, the UV charts of the two sides must differ by a rotation by `k`
///   quarter turns and a translation (`d_g = R^k d_f` for the edge vector in both charts), and
///   the matching is `-k` modulo 4, the period jump with which `compute_matchings_and_cones()`
///   describes the same field (the angles then satisfy `a_g = a_f + t_e + m pi/2 + eps`).
/// - Index of every vertex (quarter turns) as `compute_matchings_and_cones()` computes it,
///   from the angle defect and the residuals `eps` (without its cone repairs and
///   cancellations: these are the cones of the map itself, `4 - (UV angle sum) / (pi/2)` at
///   an interior vertex of a map without flips).
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point type (see
///         `seams_from_corner_uv()`)
/// \tparam EdgeOnSeamMap a `ReadablePropertyMap` from edges to `bool`, e.g. from
///         `seams_from_corner_uv()`
/// \tparam FaceAngleMap a `WritablePropertyMap` from faces to `double`
/// \tparam EdgeMatchingMap a `WritablePropertyMap` from edges to `int` (0..3)
/// \tparam VertexIndexMap a `WritablePropertyMap` from vertices to `int`
/// \param tm the mesh
/// \param corner_uv the UV of every face corner
/// \param seam the seam edges of the map
/// \param face_angle receives the field's angle per face
/// \param matching receives the matchings
/// \param cone_index receives the cone indices
/// \param report if not null, receives what was found
/// \param message if not null, receives a sentence about the problem
/// \param tolerance the largest misfit of a transition (and of the UVs across a non-seam edge),
///        relative to the diagonal of the UV bounding box
/// \return `OK`, or `ERROR_INVALID_START_MAP` if a UV is not finite, the corner UVs disagree
///         across an edge that is not a seam, or a seam transition is not a rotation by a
///         multiple of 90 degrees plus a translation (the message names the edge and the misfit)
template <class TriangleMesh, class CornerUVMap, class EdgeOnSeamMap, class FaceAngleMap, class EdgeMatchingMap,
          class VertexIndexMap>
Error_code field_from_corner_uv(const TriangleMesh& tm, CornerUVMap corner_uv, EdgeOnSeamMap seam,
                                FaceAngleMap face_angle, EdgeMatchingMap matching, VertexIndexMap cone_index,
                                double tolerance = 1e-6, Map_field_report* report = nullptr,
                                std::string* message = nullptr)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef std::complex<double> Complex;
  Map_field_report local;
  Map_field_report& r = report != nullptr ? *report : local;
  r = Map_field_report();
  auto fail = [&](const std::string& m) {
    if(message != nullptr) *message = std::string(get_error_message(ERROR_INVALID_START_MAP)) + ": " + m;
    return ERROR_INVALID_START_MAP;
  };
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  double extent = 0.;
  {
    halfedge_descriptor bad;
    if(!internal::corner_uv_extent(tm, corner_uv, extent, bad))
      return fail(internal::non_finite_uv_message(idx.v(target(bad, tm))));
  }
  if(!(extent > 0.)) return fail("all corner UVs are the same point");
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  auto uv = [&](halfedge_descriptor h) { return internal::corner_uv_c<TriangleMesh>(corner_uv, h); };
  const double quarter = M_PI / 2.;

  // face angles: the rotation of the similarity nearest to J
  std::vector<double> beta(idx.face_list.size(), 0.);
  for(std::size_t fi = 0; fi < idx.face_list.size(); ++fi)
  {
    const auto f = idx.face_list[fi];
    const halfedge_descriptor h0 = halfedge(f, tm);
    const Triangle_jacobian tj(get(vpm, source(h0, tm)), get(vpm, target(h0, tm)), get(vpm, target(next(h0, tm), tm)));
    const Complex u0 = uv(prev(h0, tm)), u1 = uv(h0), u2 = uv(next(h0, tm));
    if(std::abs(std::imag(std::conj(u1 - u0) * (u2 - u0))) <= 1e-14 * extent * extent) ++r.faces_with_degenerate_uv;
    // J in units of the UV extent (J = Q P^-1 is linear in the UVs): no overflow
    const Eigen::Matrix2d J = tj.jacobian(u0.real() / extent, u0.imag() / extent, u1.real() / extent,
                                          u1.imag() / extent, u2.real() / extent, u2.imag() / extent);
    const double c = J(0, 0) + J(1, 1), s = J(1, 0) - J(0, 1);
    beta[fi] = (c == 0. && s == 0.) ? 0. : -std::atan2(s, c);
    put(face_angle, f, beta[fi]);
  }

  // matchings from the transitions, and the residuals eps per halfedge
  std::vector<double> eps(idx.halfedge_list.size(), 0.);
  const double tol = tolerance * extent;
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm))
    {
      put(matching, e, 0);
      continue;
    }
    // the edge from source(h) (A) to target(h) (B) in both charts
    const Complex Af = uv(prev(h, tm)), Bf = uv(h), Ag = uv(o), Bg = uv(prev(o, tm));
    const double d = beta[idx.f(face(o, tm))] - beta[idx.f(face(h, tm))] - geo.transport[idx.h(h)];
    int k = 0;  // R^k: the chart of f to the chart of g
    if(!get(seam, e))
    {
      const double misfit = (std::max)(std::abs(Af - Ag), std::abs(Bf - Bg));
      r.max_continuity_misfit = (std::max)(r.max_continuity_misfit, misfit / extent);
      if(misfit > tol)
      {
        std::ostringstream m;
        m << internal::edge_name(idx, h) << " is not on the seam, but the corner UVs of its two faces differ by "
          << misfit / extent << " of the UV extent (tolerance " << tolerance << ")";
        return fail(m.str());
      }
    }
    else
    {
      ++r.seam_edges;
      const Complex df = Bf - Af, dg = Bg - Ag;
      const double tiny = 1e-12 * extent;
      if(std::abs(df) > tiny && std::abs(dg) > tiny)
        k = int(std::lround(std::arg(dg / df) / quarter));
      else
      {
        ++r.collapsed_seam_edges;
        k = -int(std::lround(d / quarter));  // the rotation of the Jacobians
      }
      k = ((k % 4) + 4) % 4;
      static const Complex rot[4] = {{1., 0.}, {0., 1.}, {-1., 0.}, {0., -1.}};
      const double misfit = std::abs(dg - rot[k] * df);
      r.max_transition_misfit = (std::max)(r.max_transition_misfit, misfit / extent);
      if(misfit > tol)
      {
        std::ostringstream m;
        m << internal::edge_name(idx, h) << " is a seam whose two sides are not related by a rotation by a multiple of "
          << "90 degrees and a translation: the edge's UV vectors (" << df.real() << ", " << df.imag() << ") and ("
          << dg.real() << ", " << dg.imag() << ") differ by " << misfit / extent
          << " of the UV extent after the best quarter-turn rotation (" << 90 * k << " degrees; tolerance "
          << tolerance << ")";
        return fail(m.str());
      }
      if(k != 0) ++r.rotated_seam_edges;
    }
    // the matching m = -k modulo 4, lifted to the integer closest to the angle jump
    const int m0 = (4 - k) % 4;
    const int m = m0 + 4 * int(std::lround((d / quarter - m0) / 4.));
    put(matching, e, m0);
    eps[idx.h(h)] = d - m * quarter;
    eps[idx.h(o)] = -eps[idx.h(h)];
    r.max_angle_residual = (std::max)(r.max_angle_residual, std::abs(eps[idx.h(h)]));
    if(std::abs(eps[idx.h(h)]) > quarter / 2.) ++r.edges_rounding_differently;
  }

  // indices, as compute_matchings_and_cones() computes them (walking clockwise around v)
  for(auto v : vertices(tm))
  {
    const bool on_border = static_cast<bool>(is_border(v, tm));
    double real_index = 0.;
    if(!internal::real_vertex_index(tm, idx, geo, eps, v, real_index, &beta))  // an isolated vertex
    {
      put(cone_index, v, 0);
      continue;
    }
    const int index = int(std::lround(real_index));
    double& residual = on_border ? r.max_boundary_index_residual : r.max_index_residual;
    residual = (std::max)(residual, std::abs(real_index - index));
    put(cone_index, v, index);
    r.index_sum += index;
    if(index != 0) ++r.cones;
  }
  if(message != nullptr) *message = get_error_message(OK);
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationCutting
/// What `project_to_seamless_space()` found.
struct Map_projection_report
{
  /// `|T y + t - x| / |x - mean(x)|`: `x` the given UVs per wedge, `t` the translation (both
  /// coordinates of every wedge): round-off for a seamless map
  double residual = 0.;
  /// the largest `|uv_w(T y + t) - uv_w(x)|` over the wedges, relative to the diagonal of the
  /// UV bounding box
  double max_wedge_residual = 0.;
  /// the translation `t` that was removed (the space pins one wedge at the origin)
  double translation_u = 0.;  ///< the translation removed, U
  double translation_v = 0.;  ///< the translation removed, V
  std::size_t wedges = 0;                ///< wedges of the space
  /// wedges whose corners have different UVs (by more than the tolerance): their mean is used
  std::size_t averaged_wedges = 0;
  /// the largest distance of a corner's UV to its wedge's mean, relative to the UV bounding box
  double max_corner_spread = 0.;
  double seconds = 0.;                   ///< time of the projection
};

/// \ingroup PkgShearSeamlessParameterizationCutting
/// computes the unknowns `y` of `space` whose seamless map is closest to a map given per face
/// corner (least squares over the wedges): with `x` the given UV of every wedge (the mean of
/// its corners' UVs, if they differ: `Map_projection_report::averaged_wedges`), `y` and the
/// translation `t` minimize `|T y + t - x|` (normal equations, sparse Cholesky, one step of
/// iterative refinement). The space pins one wedge at the origin, so the translation of the
/// given map is taken out: `T y` is the given map moved by `-t`. For a seamless map whose seams,
/// field and matchings are those of `space` (from `seams_from_corner_uv()` and
/// `field_from_corner_uv()`), the residual is at round-off level.
/// \tparam TriangleMesh the mesh type of `space`
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point type (see
///         `seams_from_corner_uv()`)
/// \param space the seamless space (of the map's seams, field and matchings)
/// \param tm the mesh of `space`
/// \param corner_uv the UV of every face corner
/// \param y receives the unknowns
/// \param report if not null, receives the residuals
/// \param message if not null, receives a sentence about the problem
/// \param tolerance corners of a wedge whose UVs differ by more than this (relative to the UV
///        bounding box diagonal) are counted in `averaged_wedges`
/// \return `OK`, `ERROR_INVALID_START_MAP` (a UV is not finite, or the space does not fit
///         `tm`) or `ERROR_SOLVER_FAILED`
template <class TriangleMesh, class CornerUVMap>
Error_code project_to_seamless_space(const Seamless_space<TriangleMesh>& space, const TriangleMesh& tm,
                                     CornerUVMap corner_uv, Eigen::VectorXd& y, Map_projection_report* report = nullptr,
                                     std::string* message = nullptr, double tolerance = 1e-9)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef Eigen::SparseMatrix<double> Sparse;
  const auto t0 = std::chrono::steady_clock::now();
  Map_projection_report local;
  Map_projection_report& r = report != nullptr ? *report : local;
  r = Map_projection_report();
  auto fail = [&](Error_code code, const std::string& m) {
    if(message != nullptr) *message = std::string(get_error_message(code)) + ": " + m;
    return code;
  };
  double extent = 0.;
  {
    halfedge_descriptor bad;
    if(!internal::corner_uv_extent(tm, corner_uv, extent, bad))
    {
      internal::Mesh_indexing<TriangleMesh> idx(tm);
      return fail(ERROR_INVALID_START_MAP, internal::non_finite_uv_message(idx.v(target(bad, tm))));
    }
  }
  const std::size_t n = space.wedge_count(), m = space.free_count();
  r.wedges = n;
  if(std::size_t(space.T().rows()) != 2 * n || n == 0)
    return fail(ERROR_INVALID_START_MAP, "the seamless space is empty or was not built");
  // x: the mean UV of every wedge's corners
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Eigen::Index(2 * n));
  std::vector<std::size_t> count(n, 0);
  for(auto h : halfedges(tm))
  {
    if(is_border(h, tm)) continue;
    const std::size_t w = space.wedge(h);
    if(w >= n) return fail(ERROR_INVALID_START_MAP, "the seamless space was built for another mesh");
    const auto p = get(corner_uv, h);
    x[Eigen::Index(2 * w)] += double(p.x());
    x[Eigen::Index(2 * w + 1)] += double(p.y());
    ++count[w];
  }
  for(std::size_t w = 0; w < n; ++w)
    if(count[w] > 0) x.segment<2>(Eigen::Index(2 * w)) /= double(count[w]);
  {
    std::vector<double> spread(n, 0.);
    for(auto h : halfedges(tm))
    {
      if(is_border(h, tm)) continue;
      const std::size_t w = space.wedge(h);
      const auto p = get(corner_uv, h);
      spread[w] = (std::max)(spread[w], std::hypot(double(p.x()) - x[Eigen::Index(2 * w)], double(p.y()) - x[Eigen::Index(2 * w + 1)]));
    }
    const double scale = extent > 0. ? extent : 1.;
    for(double s : spread)
    {
      r.max_corner_spread = (std::max)(r.max_corner_spread, s / scale);
      if(s > tolerance * scale) ++r.averaged_wedges;
    }
  }
  // A = [T | E], E the translation (ones in the u rows, ones in the v rows); in units of the extent
  const double unit = extent > 0. ? extent : 1.;
  Eigen::VectorXd xs = x / unit;
  std::vector<Eigen::Triplet<double>> triplets;
  const Sparse& T = space.T();
  triplets.reserve(std::size_t(T.nonZeros()) + 2 * n);
  for(int k = 0; k < T.outerSize(); ++k)
    for(Sparse::InnerIterator it(T, k); it; ++it) triplets.emplace_back(int(it.row()), int(it.col()), it.value());
  for(std::size_t w = 0; w < n; ++w)
  {
    triplets.emplace_back(int(2 * w), int(2 * m), 1.);
    triplets.emplace_back(int(2 * w + 1), int(2 * m + 1), 1.);
  }
  Sparse A(Eigen::Index(2 * n), Eigen::Index(2 * m + 2));
  A.setFromTriplets(triplets.begin(), triplets.end());
  const Sparse At = A.transpose();
  const Sparse N = At * A;
  Eigen::SimplicialLDLT<Sparse> solver(N);
  if(solver.info() != Eigen::Success) return fail(ERROR_SOLVER_FAILED, "the normal equations could not be factorized");
  Eigen::VectorXd z = solver.solve(At * xs);
  if(solver.info() != Eigen::Success || !z.allFinite())
    return fail(ERROR_SOLVER_FAILED, "the normal equations could not be solved");
  {
    // one step of iterative refinement (the normal equations square the condition number)
    const Eigen::VectorXd dz = solver.solve(At * (xs - A * z));
    if(solver.info() == Eigen::Success && dz.allFinite()) z += dz;
  }
  const Eigen::VectorXd fit = A * z;
  y = z.head(Eigen::Index(2 * m)) * unit;
  r.translation_u = z[Eigen::Index(2 * m)] * unit;
  r.translation_v = z[Eigen::Index(2 * m + 1)] * unit;
  // residuals
  Eigen::VectorXd centred = xs;
  {
    double mu = 0., mv = 0.;
    for(std::size_t w = 0; w < n; ++w) { mu += xs[Eigen::Index(2 * w)]; mv += xs[Eigen::Index(2 * w + 1)]; }
    mu /= double(n);
    mv /= double(n);
    for(std::size_t w = 0; w < n; ++w) { centred[Eigen::Index(2 * w)] -= mu; centred[Eigen::Index(2 * w + 1)] -= mv; }
  }
  const Eigen::VectorXd diff = fit - xs;
  const double denominator = centred.norm();
  r.residual = denominator > 0. ? diff.norm() / denominator : diff.norm();
  for(std::size_t w = 0; w < n; ++w)
    r.max_wedge_residual = (std::max)(r.max_wedge_residual, diff.segment<2>(Eigen::Index(2 * w)).norm());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(message != nullptr) *message = get_error_message(OK);
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationCutting
/// What `seamless_space_from_corner_uv()` did.
struct Map_start_report
{
  Map_field_report field;               ///< the field, matchings and cones of the map
  Map_projection_report projection;     ///< its projection into the seamless space
  std::size_t seam_edges = 0;           ///< seams found by `seams_from_corner_uv()`
};

/// \ingroup PkgShearSeamlessParameterizationCutting
/// the whole chain for a seamless map given per face corner: its seams
/// (`seams_from_corner_uv()`), field, matchings and cones (`field_from_corner_uv()`), the
/// seamless space of these (`Seamless_space::build()`) and the map's unknowns `y` in it
/// (`project_to_seamless_space()`). The map is accepted if its projection residual (relative to
/// the UV bounding box, per wedge) is below `tolerance`.
/// \tparam SurfaceMesh a model of `FaceListGraph` with an internal vertex point map
/// \return `OK`; `ERROR_INVALID_START_MAP` (not finite, not seamless: the message says where and
///         by how much); the error of `Seamless_space::build()` (`ERROR_NOT_A_TOPOLOGICAL_DISK`
///         if the seams do not cut the mesh into one disk); `ERROR_SOLVER_FAILED`
template <class TriangleMesh, class CornerUVMap, class EdgeOnSeamMap, class FaceAngleMap, class EdgeMatchingMap,
          class VertexIndexMap>
Error_code seamless_space_from_corner_uv(const TriangleMesh& tm, CornerUVMap corner_uv, EdgeOnSeamMap seam,
                                         FaceAngleMap face_angle, EdgeMatchingMap matching, VertexIndexMap cone_index,
                                         Seamless_space<TriangleMesh>& space, Eigen::VectorXd& y,
                                         Map_start_report* report = nullptr, std::string* message = nullptr,
                                         double tolerance = 1e-6)
{
  Map_start_report local;
  Map_start_report& r = report != nullptr ? *report : local;
  r = Map_start_report();
  Error_code code = OK;
  r.seam_edges = seams_from_corner_uv(tm, corner_uv, seam, 1e-9, &code, message);
  if(code != OK)
  {
    if(message != nullptr) *message = std::string(get_error_message(code)) + ": " + *message;
    return code;
  }
  code = field_from_corner_uv(tm, corner_uv, seam, face_angle, matching, cone_index, tolerance, &r.field, message);
  if(code != OK) return code;
  code = space.build(tm, seam, face_angle, matching);
  if(code != OK)
  {
    if(message != nullptr)
      *message = std::string(get_error_message(code)) + ": the seams of the given map (" + std::to_string(r.seam_edges) +
                 " edges) do not give a seamless space: " + space.message();
    return code;
  }
  code = project_to_seamless_space(space, tm, corner_uv, y, &r.projection, message);
  if(code != OK) return code;
  if(!(r.projection.max_wedge_residual <= tolerance))
  {
    if(message != nullptr)
    {
      std::ostringstream m;
      m << get_error_message(ERROR_INVALID_START_MAP) << ": the given map is not seamless: its closest seamless map moves a UV by "
        << r.projection.max_wedge_residual << " of the UV extent (tolerance " << tolerance << ")";
      *message = m.str();
    }
    return ERROR_INVALID_START_MAP;
  }
  if(message != nullptr) *message = get_error_message(OK);
  return OK;
}


/// \ingroup PkgShearSeamlessParameterizationCutting
/// measures a map given per face corner as the pipeline measures its results (the "before"
/// of a map whose shear is reduced): the Jacobian of every face (in the order of
/// `faces(tm)`), scaled by one factor so that the total UV area equals the total surface area
/// (as `parameterize()` scales its result), and its theta, tau, k and xi. The target frame of
/// xi is the rotation of each face's own Jacobian (its polar decomposition's rotation, for
/// `det J > 0`), which is the frame `field_from_corner_uv()` gives the face: xi then says how
/// far the map is from its own frames, i.e. from a local isometry.
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point type (see
///         `seams_from_corner_uv()`)
/// \param tm the mesh
/// \param corner_uv the UV of every face corner
/// \param scale if not null, receives the factor applied to the UVs (1 if the UV area is not
///        positive: then the map is measured as it is)
/// \return the distortion report (`flipped_faces` counts the faces with `det J <= 0`)
template <class TriangleMesh, class CornerUVMap>
Distortion_report measure_corner_uv_distortion(const TriangleMesh& tm, CornerUVMap corner_uv, double* scale = nullptr)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  std::vector<Eigen::Matrix2d> J, frames;
  std::vector<double> areas;
  double surface = 0., uv_area = 0.;
  for(auto f : faces(tm))
  {
    const auto h0 = halfedge(f, tm);
    const Triangle_jacobian tj(get(vpm, source(h0, tm)), get(vpm, target(h0, tm)), get(vpm, target(next(h0, tm), tm)));
    const auto a = get(corner_uv, prev(h0, tm)), b = get(corner_uv, h0), c = get(corner_uv, next(h0, tm));
    J.push_back(tj.jacobian(double(a.x()), double(a.y()), double(b.x()), double(b.y()), double(c.x()), double(c.y())));
    areas.push_back(tj.area());
    surface += areas.back();
    uv_area += areas.back() * J.back().determinant();
  }
  const double s = (uv_area > 0. && std::isfinite(uv_area) && surface > 0.) ? std::sqrt(surface / uv_area) : 1.;
  for(Eigen::Matrix2d& j : J)
  {
    j *= s;
    const double angle = std::atan2(j(1, 0) - j(0, 1), j(0, 0) + j(1, 1));
    Eigen::Matrix2d R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    frames.push_back(R);
  }
  if(scale != nullptr) *scale = s;
  return measure_distortion(J, areas, &frames);
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_MAP_FROM_CORNER_UV_H
