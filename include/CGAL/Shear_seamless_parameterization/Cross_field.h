// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>
#include <CGAL/Shear_seamless_parameterization/internal/vertex_index.h>
#include <CGAL/Shear_seamless_parameterization/internal/union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationField
/// Options of `compute_cross_field()`.
struct Cross_field_options
{
  /// align the field with the edges marked in the sharp-edge map (hard constraints; see
  /// `detect_sharp_edges()`, for which 60 degrees and chains of 5 edges are sensible defaults)
  bool align_to_features = true;
  /// align the field with boundary edges (hard constraints)
  bool align_to_boundary = true;
  /// with `align_to_boundary`: a face with two boundary edges (an ear) is fixed to the cross
  /// whose axes make equal angles with both (their bisector turned by 45 degrees) instead of
  /// the direction of its longest constrained edge. A quad mesh needs both edges on
  /// iso-lines, on different ones, since on one iso-line the triangle would be flat: the ear's
  /// corner becomes a convex corner of the map (90 degrees). Aligned with one edge only, the
  /// other was 31-44 degrees off (mech-holes-shark.off: 18 such edges, whose faces have
  /// corners of 31-44 or 136-149 degrees), too far to be made an iso-line. It takes
  /// precedence over a sharp third edge of the ear (that feature edge is then not aligned).
  /// The pipeline turns it on with `Parameterization_options::boundary_iso_lines`; only this
  /// function reads it (`compute_cross_field_with_cones()` and given fields keep their crosses).
  bool boundary_ear_corners = false;
  /// weight of the soft alignment to principal curvature directions (paper, Fig. 11);
  /// 0 switches it off. It is relative to the smoothness term (both are area-normalized).
  double curvature_alignment_weight = 0.;
  /// maximal number of inverse power iterations for the unconstrained smoothest field (it stops
  /// earlier, when the Rayleigh quotient changes by less than 1e-3 relative)
  int power_iterations = 50;
  /// merge nearby cones (the post-processing of the paper's curvature-aligned fields, Fig. 11):
  /// pairs of interior cones of opposite signs closer than this distance (along mesh edges,
  /// relative to the diagonal of the bounding box; not along an edge between two feature- or
  /// boundary-aligned faces that another pair's path took) are cancelled by `merge_nearby_cones()`,
  /// which the pipeline calls after `compute_matchings_and_cones()`; 0 (the default) switches
  /// it off. Meant for curvature-aligned fields, whose noise makes many close dipoles.
  double cone_merge_distance = 0.;
  /// the same as an absolute length (in the mesh's units, along mesh edges): pairs closer than
  /// the larger of `cone_merge_length` and `cone_merge_distance` times the diagonal are
  /// cancelled; 0 (the default) switches it off. For quad meshes the scale is the quad size,
  /// not the mesh's extent: `parameterization_options_for_quads()` sets it to a multiple of it.
  double cone_merge_length = 0.;
};

/// \ingroup PkgShearSeamlessParameterizationField
/// What `compute_cross_field()` and `compute_matchings_and_cones()` report.
struct Cross_field_statistics
{
  std::size_t constrained_faces = 0;  ///< faces whose cross is fixed by a feature or boundary edge
  std::size_t cones = 0;              ///< vertices with a non-zero index
  int index_sum = 0;                  ///< sum of the indices, in quarter turns (4 chi for a consistent field)
  /// largest distance of an interior vertex's computed index to its integer (a round-off check)
  double max_index_residual = 0.;
  /// the same on the boundary. The index of a boundary vertex is the corner of a map whose two
  /// boundary edges there are iso-lines on the axes of the cross nearest to them (each edge's
  /// angle to its axis is subtracted), so it is an integer up to round-off too, also where a
  /// face with two boundary edges is aligned with one of them only (with `boundary_ear_corners`,
  /// with neither); before, such indices were rounded and this was up to 0.5
  double max_boundary_index_residual = 0.;
  int power_iterations = 0;           ///< inverse power iterations done (0 with constraints: one solve)
  double field_seconds = 0.;          ///< time of the field solve
  /// quarter turns of index moved off unrealizable cones (interior index >= 4, boundary >= 2) and
  /// off interior cones above `max_interior_index` of `compute_matchings_and_cones()`
  std::size_t repaired_quarter_turns = 0;
  /// pairs of adjacent cones of opposite signs cancelled (with `cancel_adjacent_cones`)
  std::size_t cancelled_cone_pairs = 0;
  /// closed genus-1 components whose only cones were one of index +1 and one of index -1 (a
  /// configuration no seamless map realizes), cancelled along a shortest path between them (turned
  /// around the torus's generator loops when that path leaves the field with holonomy)
  std::size_t cancelled_torus_cone_pairs = 0;
  double matching_seconds = 0.;       ///< time of matchings and cones
  /// pairs of opposite cones cancelled by `merge_nearby_cones()` (`Cross_field_options::cone_merge_distance`)
  std::size_t merged_cone_pairs = 0;
};

/// \ingroup PkgShearSeamlessParameterizationField
/// marks the sharp edges of `tm` and returns how many there are: interior edges whose dihedral
/// angle (the angle between the normals of their faces) exceeds `angle_degrees` and that belong
/// to a chain of at least `min_chain_edges` such edges (connected through shared vertices).
/// The chain length filters out the isolated creases of scanned or coarse organic meshes, which
/// are not features and would only pin the field (and create cones) at random places.
/// \tparam EdgeIsSharpMap a `ReadWritePropertyMap` from edges to `bool`
template <class TriangleMesh, class EdgeIsSharpMap>
std::size_t detect_sharp_edges(const TriangleMesh& tm, double angle_degrees, EdgeIsSharpMap sharp,
                               std::size_t min_chain_edges = 5)
{
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(get(CGAL::vertex_point, tm))> geo(idx, get(CGAL::vertex_point, tm));
  const double c = std::cos(angle_degrees * M_PI / 180.);
  std::vector<char> is_sharp(idx.edge_list.size(), 0);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto h = halfedge(idx.edge_list[ei], tm), o = opposite(h, tm);
    if(!is_border(h, tm) && !is_border(o, tm))
      is_sharp[ei] = geo.face_normal[idx.f(face(h, tm))].dot(geo.face_normal[idx.f(face(o, tm))]) < c;
  }
  // connected components of the sharp edges, through their vertices
  internal::Union_find chains(idx.vertex_list.size());
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
    if(is_sharp[ei])
    {
      const auto h = halfedge(idx.edge_list[ei], tm);
      chains.unite(idx.v(source(h, tm)), idx.v(target(h, tm)));
    }
  std::vector<std::size_t> chain_size(idx.vertex_list.size(), 0);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
    if(is_sharp[ei]) ++chain_size[chains.find(idx.v(source(halfedge(idx.edge_list[ei], tm), tm)))];
  std::size_t n = 0;
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const bool s = is_sharp[ei] &&
                   chain_size[chains.find(idx.v(source(halfedge(idx.edge_list[ei], tm), tm)))] >= min_chain_edges;
    put(sharp, idx.edge_list[ei], s);
    if(s) ++n;
  }
  return n;
}

namespace internal {

// Per-face principal curvature directions in the 4th-power representation, weighted by the
// anisotropy |k1 - k2| / (|k1| + |k2|): the face's shape operator is fitted to the change of the
// (area-weighted) vertex normals along its three edges (Rusinkiewicz 2004).
template <class TriangleMesh, class Geometry, class VertexPointMap>
std::vector<std::complex<double>> curvature_directions(const TriangleMesh& tm, const Geometry& geo,
                                                       VertexPointMap vpm)
{
  const auto& idx = geo.index;
  std::vector<Eigen::Vector3d> vn(idx.vertex_list.size(), Eigen::Vector3d::Zero());
  for(std::size_t fi = 0; fi < idx.face_list.size(); ++fi)
    for(auto v : CGAL::vertices_around_face(halfedge(idx.face_list[fi], tm), tm))
      vn[idx.v(v)] += (geo.face_area[fi] / geo.total_area) * geo.face_normal[fi];  // relative: no underflow
  for(auto& n : vn) if(n.norm() > 0.) n.normalize();
  std::vector<std::complex<double>> q(idx.face_list.size(), 0.);
  auto P = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  for(std::size_t fi = 0; fi < idx.face_list.size(); ++fi)
  {
    const auto h0 = halfedge(idx.face_list[fi], tm);
    const Eigen::Vector3d p0 = P(source(h0, tm)), p1 = P(target(h0, tm));
    const Eigen::Vector3d e1 = (p1 - p0).normalized(), e2 = geo.face_normal[fi].cross(e1);
    // least squares for S (symmetric 2x2: s11, s12, s22) with S e = dn, over the 3 edges
    Eigen::Matrix<double, 6, 3> A = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> b;
    int r = 0;
    for(auto h : CGAL::halfedges_around_face(h0, tm))
    {
      const Eigen::Vector3d d = P(target(h, tm)) - P(source(h, tm));
      const Eigen::Vector3d dn = vn[idx.v(target(h, tm))] - vn[idx.v(source(h, tm))];
      const double x = d.dot(e1), y = d.dot(e2);
      A.row(r) << x, y, 0.;
      b[r++] = dn.dot(e1);
      A.row(r) << 0., x, y;
      b[r++] = dn.dot(e2);
    }
    const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
    Eigen::Matrix2d S;
    S << s[0], s[1], s[1], s[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(S);
    const double k1 = eig.eigenvalues()[0], k2 = eig.eigenvalues()[1];
    const double denom = std::abs(k1) + std::abs(k2);
    if(!(denom > 0.)) continue;
    const double phi = std::atan2(eig.eigenvectors()(1, 0), eig.eigenvectors()(0, 0));
    q[fi] = std::polar(std::abs(k1 - k2) / denom, 4. * phi);
  }
  return q;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationField
/// computes the smoothest cross field on the faces of `tm` (Knöppel, Crane, Pinkall and
/// Schröder 2013, "Globally optimal direction fields", face-based): the cross of face `f` is
/// the set of directions at angles `a + k pi/2` in the face's local basis (origin at
/// `source(halfedge(f))`, first axis along `halfedge(f)`), represented by `z_f = exp(4 i a)`;
/// the field minimizes `sum_e w_e |z_g - r_e z_f|^2` (`r_e` the Levi-Civita transport across
/// edge `e`, `w_e = |e|^2 / (A_f + A_g)`) relative to the area-weighted norm of `z`.
///
/// Without constraints this is the eigenvector of the smallest eigenvalue (inverse power
/// iteration, one sparse factorization). Faces with a sharp or boundary edge are fixed to that
/// edge's direction (the longest one if several; faces with two boundary edges at equal angles
/// to both with `Cross_field_options::boundary_ear_corners`); the others then follow from one sparse
/// solve. The optional curvature term adds `w sum_f A_f |z_f - q_f|^2` with `q_f` the
/// principal directions weighted by anisotropy.
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam EdgeIsSharpMap a `ReadablePropertyMap` from edges to `bool`
/// \tparam FaceAngleMap a `WritablePropertyMap` from faces to `double`: the field's angle `a`
/// \return `OK`, or `ERROR_SOLVER_FAILED`
template <class TriangleMesh, class EdgeIsSharpMap, class FaceAngleMap>
Error_code compute_cross_field(const TriangleMesh& tm, EdgeIsSharpMap sharp, FaceAngleMap face_angle,
                               const Cross_field_options& options = Cross_field_options(),
                               Cross_field_statistics* statistics = nullptr)
{
  typedef std::complex<double> Complex;
  typedef Eigen::SparseMatrix<Complex> Matrix;
  const auto t0 = std::chrono::steady_clock::now();
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const std::size_t nf = idx.face_list.size();
  const double mean_area = geo.total_area / double(nf);

  // Hard constraints: the direction of the longest sharp/boundary edge of a face.
  std::vector<Complex> fixed(nf, 0.);
  std::vector<double> fixed_length(nf, 0.);
  std::vector<char> is_fixed(nf, 0);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const bool border = is_border(e, tm);
    if(!((border && options.align_to_boundary) || (!border && options.align_to_features && get(sharp, e))))
      continue;
    for(auto h : {halfedge(e, tm), opposite(halfedge(e, tm), tm)})
    {
      if(is_border(h, tm)) continue;
      const std::size_t fi = idx.f(face(h, tm));
      if(geo.edge_length[ei] > fixed_length[fi])
      {
        fixed_length[fi] = geo.edge_length[ei];
        fixed[fi] = std::polar(1., 4. * geo.halfedge_angle[idx.h(h)]);
        is_fixed[fi] = 1;
      }
    }
  }
  if(options.align_to_boundary && options.boundary_ear_corners)
    for(auto f : faces(tm))
    {
      // the cross at 45 degrees to both boundary lines (angles a1, a2 mod pi): 4 theta =
      // 2 (a1 + a2) + pi, independent of the halfedges' orientations
      double sum = 0.;
      int borders = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        if(is_border(opposite(h, tm), tm))
        {
          sum += geo.halfedge_angle[idx.h(h)];
          ++borders;
        }
      if(borders != 2) continue;  // (three: an isolated triangle, aligned with its longest edge)
      const std::size_t fi = idx.f(f);
      fixed[fi] = std::polar(1., 2. * sum + M_PI);
      is_fixed[fi] = 1;
    }
  std::size_t n_fixed = 0;
  for(char c : is_fixed) n_fixed += c;

  // Free faces get unknowns.
  std::vector<std::size_t> unknown(nf, std::size_t(-1));
  std::size_t nu = 0;
  for(std::size_t fi = 0; fi < nf; ++fi)
    if(!is_fixed[fi]) unknown[fi] = nu++;

  std::vector<Complex> z(nf, 0.);
  for(std::size_t fi = 0; fi < nf; ++fi) if(is_fixed[fi]) z[fi] = fixed[fi];

  if(nu > 0)
  {
    std::vector<Eigen::Triplet<Complex>> triplets;
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nu);
    Eigen::VectorXd mass(nu);
    for(std::size_t fi = 0; fi < nf; ++fi)
      if(!is_fixed[fi]) mass[unknown[fi]] = geo.face_area[fi] / mean_area;
    for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
    {
      const auto h = halfedge(idx.edge_list[ei], tm), o = opposite(h, tm);
      if(is_border(h, tm) || is_border(o, tm)) continue;
      const std::size_t f = idx.f(face(h, tm)), g = idx.f(face(o, tm));
      const double w = geo.edge_length[ei] * geo.edge_length[ei] / (geo.face_area[f] + geo.face_area[g]);
      const Complex r = std::polar(1., 4. * geo.transport[idx.h(h)]);  // z_g ~ r z_f
      const std::size_t uf = unknown[f], ug = unknown[g];
      if(uf != std::size_t(-1)) triplets.emplace_back(int(uf), int(uf), w);
      if(ug != std::size_t(-1)) triplets.emplace_back(int(ug), int(ug), w);
      if(uf != std::size_t(-1) && ug != std::size_t(-1))
      {
        triplets.emplace_back(int(ug), int(uf), -w * r);
        triplets.emplace_back(int(uf), int(ug), -w * std::conj(r));
      }
      else if(uf != std::size_t(-1))
        rhs[uf] += w * std::conj(r) * fixed[g];   // from |z_g - r z_f|^2 with z_g fixed
      else if(ug != std::size_t(-1))
        rhs[ug] += w * r * fixed[f];
    }
    const double wc = options.curvature_alignment_weight;
    if(wc > 0.)
    {
      const auto q = internal::curvature_directions(tm, geo, vpm);
      for(std::size_t fi = 0; fi < nf; ++fi)
        if(!is_fixed[fi])
        {
          triplets.emplace_back(int(unknown[fi]), int(unknown[fi]), wc * mass[unknown[fi]]);
          rhs[unknown[fi]] += wc * mass[unknown[fi]] * q[fi];
        }
    }
    const bool eigenproblem = (n_fixed == 0 && !(wc > 0.));
    if(eigenproblem)  // tiny shift: L is singular when a parallel field exists (flat torus)
      for(std::size_t i = 0; i < nu; ++i) triplets.emplace_back(int(i), int(i), 1e-8 * mass[i]);
    Matrix L(static_cast<Eigen::Index>(nu), static_cast<Eigen::Index>(nu));
    L.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Matrix> solver(L);
    if(solver.info() != Eigen::Success) return ERROR_SOLVER_FAILED;
    Eigen::VectorXcd x;
    if(eigenproblem)
    {
      // inverse power iteration L x_{k+1} = M x_k; a fixed pseudo-random start (deterministic)
      x.resize(nu);
      for(std::size_t i = 0; i < nu; ++i)
        x[i] = std::polar(1., 2.399963 * double(i));
      // stop when the Rayleigh quotient settles (relative change below 1e-3)
      double lambda_prev = -1.;
      int it = 0;
      for(; it < options.power_iterations; ++it)
      {
        const Eigen::VectorXcd mx = (mass.array() * x.array()).matrix();
        Eigen::VectorXcd y = solver.solve(mx);
        const double n = std::sqrt((mass.array() * y.array().abs2()).sum());
        if(!(n > 0.) || !y.allFinite()) return ERROR_SOLVER_FAILED;
        const double lambda = std::real(x.dot(mx)) / std::real(y.dot(mx));  // x^H M x / x^H M L^-1 M x
        x = y / n;
        if(lambda_prev > 0. && std::abs(lambda - lambda_prev) <= 1e-3 * std::abs(lambda)) { ++it; break; }
        lambda_prev = lambda;
      }
      if(statistics != nullptr) statistics->power_iterations = it;
    }
    else
    {
      x = solver.solve(rhs);
      if(!x.allFinite()) return ERROR_SOLVER_FAILED;
    }
    for(std::size_t fi = 0; fi < nf; ++fi)
      if(!is_fixed[fi]) z[fi] = x[unknown[fi]];
  }
  for(std::size_t fi = 0; fi < nf; ++fi)
    put(face_angle, idx.face_list[fi], std::abs(z[fi]) > 0. ? std::arg(z[fi]) / 4. : 0.);
  if(statistics != nullptr)
  {
    statistics->constrained_faces = n_fixed;
    statistics->field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationField
/// computes the matching (period jump) of every interior edge and the index of every vertex
/// from a cross field given by its angles per face (as written by `compute_cross_field()`, or
/// supplied by the user).
///
/// Matching: for `h = halfedge(e)`, `f = face(h)`, `g = face(opposite(h))`, the integer `m` with
/// `a_g = a_f + t_e + m pi/2 + eps`, `|eps| <= pi/4`, `t_e` the transport angle from `f` to `g`;
/// stored modulo 4 (0 on boundary edges). Index of a vertex, in quarter turns:
/// `(2/pi) (K_v + sum eps)` around the vertex (`K_v` the angle defect, `pi - angle sum` on the
/// boundary), an integer; cones are the vertices with a non-zero index. On the boundary the two
/// boundary edges at the vertex are snapped to the nearest axes of their faces' crosses (their
/// angles to them, `delta_in - delta_out`, are added to `K_v`): the index is the corner of a map
/// with the boundary on iso-lines, the one a quad mesh has there (valence `3 - index`), e.g. a
/// quarter turn (index 1) at every ear with `Cross_field_options::boundary_ear_corners`. The
/// indices sum to `4 chi` (Poincaré-Hopf; on the boundary the snapping angles cancel along each
/// loop).
///
/// An interior index above `max_interior_index` (at most 3: index 4 is a cone angle of 0, which
/// no layout realizes) and a boundary index above 1 are moved to neighbours, a quarter turn at a
/// time, by changing matchings, to neighbours spread around the vertex and not made cones of a
/// larger index where others can take them. A quad mesh needs `max_interior_index = 2`: a cone
/// of index 3 (cone angle pi/2, at a spike) would be a quad vertex of valence 1, which no polygon
/// mesh holds; with it, an interior index 2 at a vertex of angle sum >= 3 pi/2 is moved down to 1
/// too (a quad vertex of valence 2 there has a corner of at least 3 pi/4 on the surface, of pi at
/// a flat vertex such as the centre of a fan-triangulated planar cap, whose field aligned with the
/// cap's sharp rim has index 4).
/// Returns `ERROR_WRONG_PARAMETER` (and writes nothing) if `max_interior_index` is not 1, 2 or 3.
/// \tparam FaceAngleMap a `ReadablePropertyMap` from faces to `double`
/// \tparam EdgeMatchingMap a `WritablePropertyMap` from edges to `int`
/// \tparam VertexIndexMap a `WritablePropertyMap` from vertices to `int`
template <class TriangleMesh, class FaceAngleMap, class EdgeMatchingMap, class VertexIndexMap>
Error_code compute_matchings_and_cones(const TriangleMesh& tm, FaceAngleMap face_angle,
                                       EdgeMatchingMap matching, VertexIndexMap cone_index,
                                       Cross_field_statistics* statistics = nullptr,
                                       bool cancel_adjacent_cones = true,
                                       int max_interior_index = 3)
{
  if(max_interior_index < 1 || max_interior_index > 3) return ERROR_WRONG_PARAMETER;
  const auto t0 = std::chrono::steady_clock::now();
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const double quarter = M_PI / 2.;
  // signed matching and residual per halfedge (crossing from face(h) to face(opposite(h)))
  std::vector<int> m(idx.halfedge_list.size(), 0);
  std::vector<double> eps(idx.halfedge_list.size(), 0.);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm)) { put(matching, e, 0); continue; }
    const double af = get(face_angle, face(h, tm)), ag = get(face_angle, face(o, tm));
    const double d = ag - af - geo.transport[idx.h(h)];
    const int k = int(std::lround(d / quarter));
    m[idx.h(h)] = k;
    m[idx.h(o)] = -k;
    eps[idx.h(h)] = d - k * quarter;
    eps[idx.h(o)] = -eps[idx.h(h)];
    put(matching, e, ((k % 4) + 4) % 4);
  }
  std::size_t cones = 0;
  int sum = 0;
  double max_residual = 0., max_boundary_residual = 0.;
  std::vector<int> index_of(idx.vertex_list.size(), 0);
  std::vector<double> angle_of(idx.face_list.size(), 0.);  // (for the boundary edges' snapping)
  for(std::size_t fi = 0; fi < idx.face_list.size(); ++fi) angle_of[fi] = get(face_angle, idx.face_list[fi]);
  for(auto v : vertices(tm))
  {
    const bool on_border = static_cast<bool>(is_border(v, tm));
    double real_index = 0.;
    internal::real_vertex_index(tm, idx, geo, eps, v, real_index, &angle_of);
    const int index = int(std::lround(real_index));
    double& residual = on_border ? max_boundary_residual : max_residual;
    residual = (std::max)(residual, std::abs(real_index - index));
    index_of[idx.v(v)] = index;
  }
  // Cones that no layout can realize: an interior index >= 4 means a cone angle <= 0, a
  // boundary index >= 2 a boundary angle <= 0. They appear at spikes and slivers of bad
  // triangulations (a vertex whose angle defect is close to 2 pi); index 3 (a spike whose angle
  // sum is near pi/2) is realized but is refused by quad meshes (max_interior_index). Move the excess to a
  // neighbour, one quarter turn at a time, by changing the matching of the edge between them
  // (m -= 1 on the halfedge from v to w lowers v's index by one and raises w's by one).
  auto move_quarter_turn = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                               std::size_t vi, std::size_t wi) {
    const std::size_t ei = idx.e(edge(h, tm));
    const int k = m[idx.h(h)] - 1;
    m[idx.h(h)] = k;
    m[idx.h(opposite(h, tm))] = -k;
    const int km = idx.is_canonical(h) ? k : -k;
    put(matching, idx.edge_list[ei], ((km % 4) + 4) % 4);
    --index_of[vi];
    ++index_of[wi];
  };
  std::size_t repaired = 0;
  // With max_interior_index = 2 (quad meshes), an interior vertex of index 2 whose angle sum is
  // at least 3 pi/2 is over the limit too: its two quads (valence 2) have corners summing to its
  // angle sum, at least one of them >= 3 pi/4, and at a flat vertex (the centre of a fan
  // triangulating a planar cap, index 4 from the feature alignment alone) both are pi, a
  // non-positive scaled Jacobian. Two cones of index 1 have corners of 2 pi/3 there.
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  auto angle_sum_at = [&](std::size_t vi) {
    double s = 0.;
    for(auto h : CGAL::halfedges_around_target(idx.vertex_list[vi], tm))
      if(!is_border(h, tm)) s += geo.corner_angle[idx.h(h)];
    return s;
  };
  // whether `index` at the interior vertex vi is that flat index 2
  auto flat_index_two = [&](std::size_t vi, int index) {
    return max_interior_index == 2 && index >= 2 && !is_border(idx.vertex_list[vi], tm) && angle_sum_at(vi) >= 1.5 * M_PI;
  };
  auto limit = [&](std::size_t vi) {
    if(is_border(idx.vertex_list[vi], tm)) return 1;
    if(flat_index_two(vi, index_of[vi])) return 1;
    return max_interior_index;
  };
  for(std::size_t vi = 0; vi < idx.vertex_list.size(); ++vi)
  {
    // the quarter turns moved off one vertex go, among neighbours of equal cost, to one whose
    // index does not grow in magnitude, then to the one farthest (angle position of its edge)
    // from those already chosen: the centre of a fan has only cap-rim neighbours, and stacking
    // them on one rim vertex made a cone of index 2 there
    if(!(index_of[vi] > limit(vi))) continue;
    std::vector<double> moved_at;
    const auto v = idx.vertex_list[vi];
    const bool vi_on_border = static_cast<bool>(is_border(v, tm));
    const double around_vi = angle_sum_at(vi);
    // the first outgoing halfedge: on the boundary the one after the border, so that the
    // positions below grow across the faces only
    halfedge_descriptor first = opposite(halfedge(v, tm), tm);
    if(vi_on_border)
      for(auto h : CGAL::halfedges_around_source(v, tm))
        if(is_border(h, tm)) { first = next(opposite(h, tm), tm); break; }
    while(index_of[vi] > limit(vi))
    {
      halfedge_descriptor best = boost::graph_traits<TriangleMesh>::null_halfedge();
      int best_cost = std::numeric_limits<int>::max(), best_after = 0;
      double best_spread = -1., best_position = 0., position = 0.;
      for(auto h : CGAL::halfedges_around_source(first, tm))
      {
        // position of edge(h) around vi: the corner angles at vi summed (the circulator goes
        // h -> next(opposite(h)), so face(h) is between the previous edge and this one)
        if(!is_border(h, tm)) position += geo.corner_angle[idx.h(prev(h, tm))];
        if(is_border(edge(h, tm), tm)) continue;
        const std::size_t wi = idx.v(target(h, tm));
        const int after = index_of[wi] + 1;
        if(after > limit(wi) || flat_index_two(wi, after)) continue;
        const int cost = std::abs(after) - std::abs(index_of[wi]) + (is_border(idx.vertex_list[wi], tm) ? 2 : 0);
        // angular distance to the edges already chosen (around the whole angle sum inside, along
        // the boundary's fan at a boundary vertex)
        double spread = 4. * M_PI;
        for(double a : moved_at)
        {
          const double d = std::abs(position - a);
          spread = (std::min)(spread, vi_on_border ? d : (std::min)(d, around_vi - d));
        }
        if(cost < best_cost || (cost == best_cost && (std::abs(after) < std::abs(best_after) ||
                                                      (std::abs(after) == std::abs(best_after) && spread > best_spread))))
        {
          best_cost = cost;
          best_after = after;
          best_spread = spread;
          best_position = position;
          best = h;
        }
      }
      if(best == boost::graph_traits<TriangleMesh>::null_halfedge()) break;
      moved_at.push_back(best_position);
      move_quarter_turn(best, vi, idx.v(target(best, tm)));
      ++repaired;
    }
  }
  // Adjacent cones of opposite signs (typical of noisy or coarse regions) are cancelled the same
  // way when `cancel_adjacent_cones` is set: both become regular, and the field turns by a
  // quarter across the edge between them instead.
  std::size_t cancelled = 0;
  if(cancel_adjacent_cones)
  {
    bool changed = true;
    while(changed)
    {
      changed = false;
      for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
      {
        const auto e = idx.edge_list[ei];
        if(is_border(e, tm)) continue;
        auto h = halfedge(e, tm);  // from source (v) to target (w)
        std::size_t vi = idx.v(source(h, tm)), wi = idx.v(target(h, tm));
        if(is_border(idx.vertex_list[vi], tm) || is_border(idx.vertex_list[wi], tm)) continue;
        if(index_of[vi] < 0 && index_of[wi] > 0) { h = opposite(h, tm); std::swap(vi, wi); }
        if(!(index_of[vi] > 0 && index_of[wi] < 0)) continue;
        move_quarter_turn(h, vi, wi);
        ++cancelled;
        changed = true;
      }
    }
  }
  // A torus whose only cones are one of index +1 and one of index -1 (cone angles 3 pi/2 and
  // 5 pi/2) has no seamless map at all, whatever the mesh, the cut or the layout method: the
  // holonomy of a euclidean cone metric on the torus with exactly two cone points, of angles
  // 2 pi - a and 2 pi + a, is not contained in the rotations by multiples of a (Izmestiev,
  // Kusner, Rote, Springborn and Sullivan 2013, "There is no triangulation of the torus with
  // vertex degrees 5, 6, ..., 6, 7"; the one exception of Campen et al. 2019, "Seamless
  // parametrization with arbitrary cones for arbitrary genus"). The layout then either keeps a
  // flipped face or winds a vertex twice. Such a pair (left by the field, or by the
  // cancellation above) is cancelled along a shortest path between the two cones, one quarter
  // turn moved from vertex to vertex, if the cone-free field this leaves has trivial holonomy
  // (its faces can be combed consistently), without which no flat torus exists either.
  std::size_t torus_pairs = 0;
  {
    const std::size_t nv = idx.vertex_list.size();
    internal::Union_find component(nv);
    for(const auto& e : idx.edge_list)
      component.unite(idx.v(source(halfedge(e, tm), tm)), idx.v(target(halfedge(e, tm), tm)));
    std::vector<long> euler(nv, 0);
    std::vector<char> open(nv, 0);
    std::vector<std::vector<std::size_t>> cones_of(nv);
    for(std::size_t vi = 0; vi < nv; ++vi)
    {
      const std::size_t c = component.find(vi);
      ++euler[c];
      if(is_border(idx.vertex_list[vi], tm)) open[c] = 1;
      if(index_of[vi] != 0) cones_of[c].push_back(vi);
    }
    for(const auto& e : idx.edge_list) --euler[component.find(idx.v(source(halfedge(e, tm), tm)))];
    for(const auto& f : idx.face_list) ++euler[component.find(idx.v(target(halfedge(f, tm), tm)))];
    typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
    for(std::size_t c = 0; c < nv; ++c)
    {
      if(component.find(c) != c || euler[c] != 0 || open[c] || cones_of[c].size() != 2) continue;
      std::size_t from = cones_of[c][0], to = cones_of[c][1];
      if(index_of[from] < 0) std::swap(from, to);
      if(!(index_of[from] == 1 && index_of[to] == -1)) continue;
      // Dijkstra from the positive cone to the negative one (edge lengths)
      std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
      std::vector<halfedge_descriptor> pred(nv, boost::graph_traits<TriangleMesh>::null_halfedge());
      typedef std::pair<double, std::size_t> Item;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      dist[from] = 0.;
      queue.push(Item(0., from));
      while(!queue.empty())
      {
        const Item it = queue.top();
        queue.pop();
        if(it.first > dist[it.second]) continue;
        if(it.second == to) break;
        for(auto h : CGAL::halfedges_around_source(idx.vertex_list[it.second], tm))
        {
          const std::size_t wi = idx.v(target(h, tm));
          const double d = it.first + geo.edge_length[idx.e(edge(h, tm))];
          if(d < dist[wi]) { dist[wi] = d; pred[wi] = h; queue.push(Item(d, wi)); }
        }
      }
      if(pred[to] == boost::graph_traits<TriangleMesh>::null_halfedge()) continue;
      std::vector<halfedge_descriptor> path;  // from `from` to `to`
      for(std::size_t vi = to; vi != from; vi = idx.v(source(pred[vi], tm))) path.push_back(pred[vi]);
      std::reverse(path.begin(), path.end());
      for(auto h : path) move_quarter_turn(h, idx.v(source(h, tm)), idx.v(target(h, tm)));
      // trivial holonomy: the combing r_g = r_f - m across every edge of the component is consistent
      auto trivial_holonomy = [&]() {
        std::vector<int> comb(idx.face_list.size(), -1);
        for(std::size_t start = 0; start < idx.face_list.size(); ++start)
        {
          if(comb[start] >= 0 || component.find(idx.v(target(halfedge(idx.face_list[start], tm), tm))) != c) continue;
          comb[start] = 0;
          std::vector<std::size_t> stack(1, start);
          while(!stack.empty())
          {
            const std::size_t fi = stack.back();
            stack.pop_back();
            for(auto h : CGAL::halfedges_around_face(halfedge(idx.face_list[fi], tm), tm))
            {
              const std::size_t gi = idx.f(face(opposite(h, tm), tm));
              const int r = (((comb[fi] - m[idx.h(h)]) % 4) + 4) % 4;
              if(comb[gi] < 0) { comb[gi] = r; stack.push_back(gi); }
              else if(comb[gi] != r) return false;
            }
          }
        }
        return true;
      };
      if(trivial_holonomy()) { ++torus_pairs; continue; }
      // The shortest path leaves holonomy: another path between the cones, in another homology
      // class, may not. Paths differ by closed loops, and moving n quarter turns around a
      // closed edge loop changes no index but the holonomy of every dual loop that crosses it
      // by n times the crossing number. So try the shortest path plus n1 L1 + n2 L2 (n1, n2
      // in -1..2), L1 and L2 the two loops of a tree-cotree decomposition (the homology basis
      // of the torus): 15 more combings at most.
      std::vector<std::vector<halfedge_descriptor>> loops;
      {
        // primal BFS tree from `from`, then a dual spanning tree of the edges not in it; the
        // edges in neither close the generator loops
        std::vector<halfedge_descriptor> parent(nv, boost::graph_traits<TriangleMesh>::null_halfedge());  // parent(v) -> v
        std::vector<char> seen(nv, 0), in_tree(idx.edge_list.size(), 0);
        std::vector<std::size_t> bfs(1, from);
        seen[from] = 1;
        for(std::size_t k = 0; k < bfs.size(); ++k)
          for(auto h : CGAL::halfedges_around_source(idx.vertex_list[bfs[k]], tm))
          {
            const std::size_t wi = idx.v(target(h, tm));
            if(seen[wi]) continue;
            seen[wi] = 1;
            parent[wi] = h;
            in_tree[idx.e(edge(h, tm))] = 1;
            bfs.push_back(wi);
          }
        internal::Union_find dual(idx.face_list.size());
        for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
        {
          const auto h = halfedge(idx.edge_list[ei], tm);
          if(in_tree[ei] || component.find(idx.v(source(h, tm))) != c) continue;
          if(dual.unite(idx.f(face(h, tm)), idx.f(face(opposite(h, tm), tm)))) continue;
          // loop: h (u -> v), then v up to the root, then the root down to u
          std::vector<halfedge_descriptor> loop(1, h);
          std::vector<halfedge_descriptor> up_v, up_u;
          for(std::size_t x = idx.v(target(h, tm)); x != from; x = idx.v(source(parent[x], tm))) up_v.push_back(opposite(parent[x], tm));
          for(std::size_t x = idx.v(source(h, tm)); x != from; x = idx.v(source(parent[x], tm))) up_u.push_back(parent[x]);
          loop.insert(loop.end(), up_v.begin(), up_v.end());
          loop.insert(loop.end(), up_u.rbegin(), up_u.rend());
          loops.push_back(loop);
        }
      }
      // n quarter turns around a loop (n < 0: the other way); n in -1..2 (the holonomy is taken
      // mod 4, and |n| <= 2 keeps every angle jump within two quarter turns of the field's)
      auto turn_around = [&](const std::vector<halfedge_descriptor>& loop, int n) {
        for(int k = 0; k < std::abs(n); ++k)
          for(auto h : loop)
          {
            if(n > 0) move_quarter_turn(h, idx.v(source(h, tm)), idx.v(target(h, tm)));
            else move_quarter_turn(opposite(h, tm), idx.v(target(h, tm)), idx.v(source(h, tm)));
          }
      };
      bool found = false;
      if(loops.size() == 2)
        for(int n1 = -1; n1 <= 2 && !found; ++n1)
          for(int n2 = -1; n2 <= 2 && !found; ++n2)
          {
            if(n1 == 0 && n2 == 0) continue;
            turn_around(loops[0], n1);
            turn_around(loops[1], n2);
            if(trivial_holonomy()) { found = true; break; }
            turn_around(loops[1], -n2);
            turn_around(loops[0], -n1);
          }
      if(found) { ++torus_pairs; continue; }
      for(auto it = path.rbegin(); it != path.rend(); ++it)  // undo
        move_quarter_turn(opposite(*it, tm), idx.v(target(*it, tm)), idx.v(source(*it, tm)));
    }
  }
  for(std::size_t vi = 0; vi < idx.vertex_list.size(); ++vi)
  {
    put(cone_index, idx.vertex_list[vi], index_of[vi]);
    sum += index_of[vi];
    if(index_of[vi] != 0) ++cones;
  }
  if(statistics != nullptr)
  {
    statistics->cones = cones;
    statistics->index_sum = sum;
    statistics->max_index_residual = max_residual;
    statistics->max_boundary_index_residual = max_boundary_residual;
    statistics->repaired_quarter_turns = repaired;
    statistics->cancelled_cone_pairs = cancelled;
    statistics->cancelled_torus_cone_pairs = torus_pairs;
    statistics->matching_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return OK;
}

/// \ingroup PkgShearSeamlessParameterizationField
/// computes the cone index of every vertex of a field given with its matchings (instead of the
/// matchings `compute_matchings_and_cones()` rounds from the angles, e.g. matchings changed by
/// a cone cancellation, or those of another tool): across every interior edge the angle jump
/// `a_g - a_f - transport` minus the matching's lift (the matching plus the multiple of 4
/// closest to the jump) is the field's turning, and the index of a vertex is its angle defect
/// minus the turning around it, in quarter turns (on the boundary with the boundary edges
/// snapped to their nearest axes, as in `compute_matchings_and_cones()`). Nothing is repaired
/// or cancelled.
/// \param tm the mesh
/// \param face_angle the field's angle per face (as `compute_cross_field()` writes it)
/// \param matching the period jump of every edge (0..3, as `compute_matchings_and_cones()` writes it)
/// \param cone_index receives the indices
/// \param statistics if not null: `cones`, `index_sum`, `max_index_residual` and
///        `max_boundary_index_residual` are set
/// \return `OK`, or `ERROR_INVALID_FIELD` if an angle is not finite or an index is unrealizable
///         (interior index >= 4 or boundary index >= 2: a cone angle <= 0)
template <class TriangleMesh, class FaceAngleMap, class EdgeMatchingMap, class VertexIndexMap>
Error_code compute_cone_indices(const TriangleMesh& tm, FaceAngleMap face_angle, EdgeMatchingMap matching,
                                VertexIndexMap cone_index, Cross_field_statistics* statistics = nullptr)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const double quarter = M_PI / 2.;
  std::vector<double> eps(idx.halfedge_list.size(), 0.);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm)) continue;
    const double af = get(face_angle, face(h, tm)), ag = get(face_angle, face(o, tm));
    if(!std::isfinite(af) || !std::isfinite(ag)) return ERROR_INVALID_FIELD;
    const double d = ag - af - geo.transport[idx.h(h)];
    const int m0 = ((int(get(matching, e)) % 4) + 4) % 4;
    const int m = m0 + 4 * int(std::lround((d / quarter - m0) / 4.));
    eps[idx.h(h)] = d - m * quarter;
    eps[idx.h(o)] = -eps[idx.h(h)];
  }
  Cross_field_statistics st;
  bool realizable = true;
  std::vector<double> angle_of(idx.face_list.size(), 0.);  // (for the boundary edges' snapping)
  for(std::size_t fi = 0; fi < idx.face_list.size(); ++fi) angle_of[fi] = get(face_angle, idx.face_list[fi]);
  for(auto v : vertices(tm))
  {
    double real_index = 0.;
    internal::real_vertex_index(tm, idx, geo, eps, v, real_index, &angle_of);
    const int index = int(std::lround(real_index));
    const bool on_border = static_cast<bool>(is_border(v, tm));
    double& residual = on_border ? st.max_boundary_index_residual : st.max_index_residual;
    residual = (std::max)(residual, std::abs(real_index - index));
    if(index > (on_border ? 1 : 3)) realizable = false;
    put(cone_index, v, index);
    st.index_sum += index;
    if(index != 0) ++st.cones;
  }
  if(statistics != nullptr)
  {
    statistics->cones = st.cones;
    statistics->index_sum = st.index_sum;
    statistics->max_index_residual = st.max_index_residual;
    statistics->max_boundary_index_residual = st.max_boundary_index_residual;
  }
  return realizable ? OK : ERROR_INVALID_FIELD;
}


/// \ingroup PkgShearSeamlessParameterizationField
/// What `merge_nearby_cones()` did.
struct Cone_merge_report
{
  std::size_t cones_before = 0;        ///< cones of the input field
  std::size_t cones_after = 0;         ///< cones of the result
  std::size_t merged_pairs = 0;        ///< quarter turns of index cancelled between a positive and a negative cone
  /// the longest path along which a pair was cancelled, relative to the bounding box diagonal
  double longest_path = 0.;
  /// interior edges where the re-solved angles round to another matching than the one kept
  /// (`compute_matchings_and_cones()` would not give these matchings back; the pipeline uses
  /// the matchings as they are, so this is information only)
  std::size_t edges_rounding_differently = 0;
  double max_angle_residual = 0.;      ///< largest `|a_g - a_f - t_e - m_e pi/2|` of the result
  double seconds = 0.;                 ///< time of the merge
};

/// \ingroup PkgShearSeamlessParameterizationField
/// merges nearby cones of a cross field given with its matchings and cones (as
/// `compute_matchings_and_cones()` writes them): the post-processing of the paper's
/// curvature-aligned fields (Fig. 11, "merging nearby cones; the cost is increased distortion").
///
/// A positive and a negative interior cone whose distance along the mesh edges is below
/// `distance` times the bounding box diagonal are cancelled, closest pairs first: one quarter
/// turn of index is moved from the positive cone to the negative one along a shortest path of
/// interior edges, by lowering the matching of every path edge by one (each inner vertex of
/// the path keeps its index); repeated until no such pair is left (a cone of index 2 can
/// cancel twice). Cones of the same sign are not merged into one of a higher index (a valence
/// 2 or 6 singularity costs more distortion than two valence 3 or 5 ones), and on a closed
/// torus no pair is cancelled that would leave two cones or fewer (entry 21 of the design
/// notes: such fields may have no seamless map).
///
/// The field would then turn by a quarter across every path edge. So the face angles get a
/// correction `d` (`a = a0 + d`, `a0` the input angles) that spreads these quarter turns: `d`
/// minimizes `sum_e w_e (d_g - d_f - c_e)^2 + mu sum_f (A_f / mean area) d_f^2`, `c_e` the
/// change of the edge's matching times pi/2 (zero off the paths), `w_e` the weights of
/// `compute_cross_field()`, `mu` = 0.01 (the quarter turn spreads over about ten faces around
/// the path; away from it the field, and its curvature alignment, stay as they were), with the
/// faces that have a boundary edge or an edge of `constrained_edge` fixed (boundary and feature
/// alignment are kept exactly). Along an edge between two fixed faces a path's quarter turn
/// stays a jump of the field, so a path may run along such an edge only if no earlier path of
/// the same call changed its matching (two in one direction would make the field and its
/// matching differ by 180 degrees there; a second call starts afresh). The distances above are
/// measured along the edges a path may take, so a pair may stay although its cones are closer
/// (cheese.off at the quad scale: 202 of 211 pairs). The angles are then brought back
/// into `[-pi/4, pi/4]` with the matchings changed accordingly. Checked: the real index of
/// every vertex (from the angle residuals, as `compute_cone_indices()` computes it) changes by
/// the quarter turns moved to it. (Not that it equals `cone_index`: at a vertex whose angle
/// defect is near 2 pi the real index of the input can differ from the one
/// `compute_matchings_and_cones()` gives by a full turn, horse.ply's vertex 14451; such a
/// difference is carried over as it is.)
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam FaceAngleMap a `ReadWritePropertyMap` from faces to `double`
/// \tparam EdgeMatchingMap a `ReadWritePropertyMap` from edges to `int` (0..3)
/// \tparam VertexIndexMap a `ReadWritePropertyMap` from vertices to `int`
/// \tparam EdgeIsConstrainedMap a `ReadablePropertyMap` from edges to `bool` (e.g. the sharp edges)
/// \param tm the mesh
/// \param face_angle the field, replaced by the merged one (where a pair was merged)
/// \param matching the matchings, replaced
/// \param cone_index the cones, replaced
/// \param constrained_edge faces with such an edge keep their angle
/// \param distance the largest distance of a merged pair, relative to the bounding box diagonal
/// \param report if not null, receives what was done
/// \param length the same as an absolute length along mesh edges (in the units of the points of
///        `tm`): pairs closer than the larger of the two are merged
/// \return `OK`, `ERROR_INVALID_FIELD` (a non-finite angle, or cones that do not follow from the
///         matchings) or `ERROR_SOLVER_FAILED`
template <class TriangleMesh, class FaceAngleMap, class EdgeMatchingMap, class VertexIndexMap, class EdgeIsConstrainedMap>
Error_code merge_nearby_cones(const TriangleMesh& tm, FaceAngleMap face_angle, EdgeMatchingMap matching,
                              VertexIndexMap cone_index, EdgeIsConstrainedMap constrained_edge, double distance,
                              Cone_merge_report* report = nullptr, double length = 0.)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  Cone_merge_report local;
  Cone_merge_report& r = report != nullptr ? *report : local;
  r = Cone_merge_report();
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const double quarter = M_PI / 2.;
  const std::size_t nv = idx.vertex_list.size(), nf = idx.face_list.size();
  auto finish = [&](Error_code code) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return code;
  };
  // angles, lifted matchings (per halfedge, crossing from face(h) to face(opposite(h))), indices
  std::vector<double> a0(nf);
  for(std::size_t fi = 0; fi < nf; ++fi)
  {
    a0[fi] = get(face_angle, idx.face_list[fi]);
    if(!std::isfinite(a0[fi])) return finish(ERROR_INVALID_FIELD);
  }
  std::vector<int> k(idx.halfedge_list.size(), 0);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm)) continue;
    const double d = a0[idx.f(face(o, tm))] - a0[idx.f(face(h, tm))] - geo.transport[idx.h(h)];
    const int m0 = ((int(get(matching, e)) % 4) + 4) % 4;
    k[idx.h(h)] = m0 + 4 * int(std::lround((d / quarter - m0) / 4.));
    k[idx.h(o)] = -k[idx.h(h)];
  }
  std::vector<int> index_of(nv, 0);
  for(std::size_t vi = 0; vi < nv; ++vi)
  {
    index_of[vi] = int(get(cone_index, idx.vertex_list[vi]));
    if(index_of[vi] != 0) ++r.cones_before;
  }
  r.cones_after = r.cones_before;
  // the bounding box diagonal, and whether the mesh is a closed torus
  double diagonal = 0.;
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(auto v : idx.vertex_list)
    {
      const auto& p = get(vpm, v);
      const Eigen::Vector3d q(p.x(), p.y(), p.z());
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    if(nv > 0) diagonal = (hi - lo).norm();
  }
  bool has_border = false;
  for(auto v : idx.vertex_list) has_border = has_border || static_cast<bool>(is_border(v, tm));
  const long chi = long(nv) - long(idx.edge_list.size()) + long(nf);
  const bool closed_torus = !has_border && chi == 0;
  const double radius = (std::max)(distance * diagonal, length);
  if(!(radius > 0.) || r.cones_before < 2) return finish(OK);
  auto interior = [&](std::size_t vi) { return !is_border(idx.vertex_list[vi], tm); };
  // the faces whose angles the correction below keeps: those with a boundary or constrained
  // edge (the alignment is exact there)
  std::vector<char> fixed(nf, 0);
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const bool border = is_border(h, tm) || is_border(o, tm);
    if(!border && !get(constrained_edge, e)) continue;
    if(!is_border(h, tm)) fixed[idx.f(face(h, tm))] = 1;
    if(!is_border(o, tm)) fixed[idx.f(face(o, tm))] = 1;
  }
  const std::vector<int> k_before = k;
  // An edge between two fixed faces keeps the quarter turns of the paths across it as a jump
  // of the field against its matching (the correction cannot spread them). One is a quarter
  // turn; two make the field and its matching differ by 180 degrees, the two faces' Poisson
  // targets fold against each other: cheese.off with the options for quads (its paths along
  // the feature curves, nearly every face fixed) had 78 such edges, and its layout two vertices
  // wound a full turn wrong. A path takes such an edge only if no earlier path did.
  auto usable = [&](halfedge_descriptor h) {
    return !fixed[idx.f(face(h, tm))] || !fixed[idx.f(face(opposite(h, tm), tm))] || k[idx.h(h)] == k_before[idx.h(h)];
  };

  // Dijkstra over interior edges from `from`, up to `radius`; `pred` holds the halfedge into each vertex reached
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<halfedge_descriptor> pred(nv, boost::graph_traits<TriangleMesh>::null_halfedge());
  std::vector<std::size_t> touched;
  auto search = [&](std::size_t from, std::vector<std::size_t>& reached) {
    for(std::size_t vi : touched) { dist[vi] = std::numeric_limits<double>::infinity(); pred[vi] = boost::graph_traits<TriangleMesh>::null_halfedge(); }
    touched.clear();
    reached.clear();
    typedef std::pair<double, std::size_t> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[from] = 0.;
    touched.push_back(from);
    queue.push(Item(0., from));
    while(!queue.empty())
    {
      const Item it = queue.top();
      queue.pop();
      if(it.first > dist[it.second]) continue;
      reached.push_back(it.second);
      for(auto h : CGAL::halfedges_around_source(idx.vertex_list[it.second], tm))
      {
        if(is_border(edge(h, tm), tm) || !usable(h)) continue;
        const std::size_t wi = idx.v(target(h, tm));
        const double d = it.first + geo.edge_length[idx.e(edge(h, tm))];
        if(d <= radius && d < dist[wi])
        {
          if(!std::isfinite(dist[wi])) touched.push_back(wi);
          dist[wi] = d;
          pred[wi] = h;
          queue.push(Item(d, wi));
        }
      }
    }
  };
  std::vector<std::size_t> reached;
  bool changed = true;
  while(changed)
  {
    changed = false;
    // every pair (positive, negative) within the radius, closest first
    std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> pairs;
    for(std::size_t p = 0; p < nv; ++p)
    {
      if(index_of[p] <= 0 || !interior(p)) continue;
      search(p, reached);
      for(std::size_t n : reached)
        if(index_of[n] < 0 && interior(n)) pairs.push_back(std::make_pair(dist[n], std::make_pair(p, n)));
    }
    std::sort(pairs.begin(), pairs.end());
    for(const auto& c : pairs)
    {
      const std::size_t p = c.second.first, n = c.second.second;
      if(index_of[p] <= 0 || index_of[n] >= 0) continue;
      const std::size_t after = r.cones_after - (index_of[p] == 1 ? 1 : 0) - (index_of[n] == -1 ? 1 : 0);
      if(closed_torus && after <= 2) continue;
      search(p, reached);
      if(!std::isfinite(dist[n])) continue;
      for(std::size_t vi = n; vi != p; vi = idx.v(source(pred[vi], tm)))
      {
        const halfedge_descriptor h = pred[vi];  // from source (index - 1) to target (index + 1)
        k[idx.h(h)] -= 1;
        k[idx.h(opposite(h, tm))] += 1;
      }
      --index_of[p];
      ++index_of[n];
      r.cones_after = after;
      ++r.merged_pairs;
      r.longest_path = (std::max)(r.longest_path, diagonal > 0. ? dist[n] / diagonal : 0.);
      changed = true;
    }
  }
  if(r.merged_pairs == 0) return finish(OK);

  // the angles again, with the matchings fixed
  std::vector<std::size_t> unknown(nf, std::size_t(-1));
  std::size_t nu = 0;
  for(std::size_t fi = 0; fi < nf; ++fi)
    if(!fixed[fi]) unknown[fi] = nu++;
  // the correction d = a - a0 takes the quarter turns moved onto the path edges (the jumps
  // (k - k_before) pi/2) and spreads them; where no matching changed, d -> 0
  std::vector<double> a = a0;
  if(nu > 0)
  {
    typedef Eigen::SparseMatrix<double> Matrix;
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(nu));
    const double mean_area = geo.total_area / double(nf), mu = 0.01;
    for(std::size_t fi = 0; fi < nf; ++fi)
      if(!fixed[fi])
      {
        const double wa = mu * geo.face_area[fi] / mean_area;
        triplets.emplace_back(int(unknown[fi]), int(unknown[fi]), wa);
      }
    for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
    {
      const auto e = idx.edge_list[ei];
      const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
      if(is_border(h, tm) || is_border(o, tm)) continue;
      const std::size_t f = idx.f(face(h, tm)), g = idx.f(face(o, tm));
      const double w = geo.edge_length[ei] * geo.edge_length[ei] / (geo.face_area[f] + geo.face_area[g]);
      const double c = (k[idx.h(h)] - k_before[idx.h(h)]) * quarter;  // d_g - d_f = c
      const std::size_t uf = unknown[f], ug = unknown[g];
      if(uf != std::size_t(-1)) { triplets.emplace_back(int(uf), int(uf), w); rhs[Eigen::Index(uf)] -= w * c; }
      if(ug != std::size_t(-1)) { triplets.emplace_back(int(ug), int(ug), w); rhs[Eigen::Index(ug)] += w * c; }
      if(uf != std::size_t(-1) && ug != std::size_t(-1))
      {
        triplets.emplace_back(int(uf), int(ug), -w);
        triplets.emplace_back(int(ug), int(uf), -w);
      }
    }
    Matrix A(static_cast<Eigen::Index>(nu), static_cast<Eigen::Index>(nu));
    A.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Matrix> solver(A);
    if(solver.info() != Eigen::Success) return finish(ERROR_SOLVER_FAILED);
    const Eigen::VectorXd x = solver.solve(rhs);
    if(solver.info() != Eigen::Success || !x.allFinite()) return finish(ERROR_SOLVER_FAILED);
    for(std::size_t fi = 0; fi < nf; ++fi)
      if(!fixed[fi]) a[fi] = a0[fi] + x[Eigen::Index(unknown[fi])];
  }
  // back into [-pi/4, pi/4]: a face turned by q quarter turns changes the matchings of its edges
  std::vector<int> turns(nf, 0);
  for(std::size_t fi = 0; fi < nf; ++fi)
    if(!fixed[fi])
    {
      turns[fi] = int(std::lround(a[fi] / quarter));
      a[fi] -= turns[fi] * quarter;
    }
  for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
  {
    const auto e = idx.edge_list[ei];
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm)) { put(matching, e, 0); continue; }
    const std::size_t f = idx.f(face(h, tm)), g = idx.f(face(o, tm));
    const int kh = k[idx.h(h)] - (turns[g] - turns[f]);
    const double eps = a[g] - a[f] - geo.transport[idx.h(h)] - kh * quarter;
    r.max_angle_residual = (std::max)(r.max_angle_residual, std::abs(eps));
    if(std::abs(eps) > quarter / 2.) ++r.edges_rounding_differently;
    put(matching, e, ((kh % 4) + 4) % 4);
  }
  for(std::size_t fi = 0; fi < nf; ++fi) put(face_angle, idx.face_list[fi], a[fi]);
  // the cones of the result follow from it (checked): the real index of every vertex, from the
  // angle residuals, changes by the quarter turns moved there. (Compared as changes, not as
  // values: at a vertex whose angle defect is near 2 pi, horse.ply's vertex 14451, the real
  // index of the input field is -4 where compute_matchings_and_cones() gives 0.)
  auto real_indices = [&](const std::vector<double>& angle, const std::vector<int>& lift, const std::vector<int>& turned,
                          const std::vector<int>& fallback) {
    std::vector<int> out(nv, 0);
    std::vector<double> eps(idx.halfedge_list.size(), 0.);
    for(std::size_t ei = 0; ei < idx.edge_list.size(); ++ei)
    {
      const auto e = idx.edge_list[ei];
      const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
      if(is_border(h, tm) || is_border(o, tm)) continue;
      const std::size_t f = idx.f(face(h, tm)), g = idx.f(face(o, tm));
      const int kh = lift[idx.h(h)] - (turned[g] - turned[f]);
      eps[idx.h(h)] = angle[g] - angle[f] - geo.transport[idx.h(h)] - kh * quarter;
      eps[idx.h(o)] = -eps[idx.h(h)];
    }
    for(std::size_t vi = 0; vi < nv; ++vi)
    {
      double real_index = 0.;
      if(internal::real_vertex_index(tm, idx, geo, eps, idx.vertex_list[vi], real_index, &angle))
        out[vi] = int(std::lround(real_index));
      else
        out[vi] = fallback[vi];
    }
    return out;
  };
  std::vector<int> index_before(nv, 0);
  for(std::size_t vi = 0; vi < nv; ++vi) index_before[vi] = int(get(cone_index, idx.vertex_list[vi]));
  const std::vector<int> check = real_indices(a, k, turns, index_of);
  const std::vector<int> check_before = real_indices(a0, k_before, std::vector<int>(nf, 0), index_before);
  for(std::size_t vi = 0; vi < nv; ++vi)
    if(check[vi] - check_before[vi] != index_of[vi] - index_before[vi]) return finish(ERROR_INVALID_FIELD);
  for(std::size_t vi = 0; vi < nv; ++vi) put(cone_index, idx.vertex_list[vi], index_of[vi]);
  return finish(OK);
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_H
