// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_WITH_CONES_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_WITH_CONES_H

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/internal/mesh_indexing.h>
#include <CGAL/Shear_seamless_parameterization/internal/union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// One linear constraint on the connection corrections x (one per edge, the value for the
// edge's canonical halfedge): sum coef_e x_e = rhs.
struct Connection_constraint
{
  std::vector<std::pair<std::size_t, double>> coef;  // (edge index, +1 or -1)
  double rhs = 0.;
  std::size_t vertex = std::size_t(-1);              // the vertex of a one-ring row
};

// minimal weighted norm sum_e x_e^2 / winv_e subject to the rows: x = Winv A^T (A Winv A^T)^-1 b
inline bool solve_connection_constraints(const std::vector<Connection_constraint>& rows, const std::vector<double>& winv,
                                         std::vector<double>& x, double& max_residual)
{
  typedef Eigen::SparseMatrix<double> Matrix;
  const Eigen::Index nr = Eigen::Index(rows.size()), ne = Eigen::Index(winv.size());
  x.assign(winv.size(), 0.);
  max_residual = 0.;
  if(nr == 0) return true;
  std::vector<Eigen::Triplet<double>> ta, tw;
  Eigen::VectorXd b(nr);
  for(Eigen::Index r = 0; r < nr; ++r)
  {
    for(const auto& c : rows[std::size_t(r)].coef) ta.emplace_back(int(r), int(c.first), c.second);
    b[r] = rows[std::size_t(r)].rhs;
  }
  Matrix A(nr, ne);
  A.setFromTriplets(ta.begin(), ta.end());  // duplicates are summed
  Eigen::VectorXd w(ne);
  for(Eigen::Index e = 0; e < ne; ++e) w[e] = winv[std::size_t(e)];
  const Matrix AW = A * w.asDiagonal();
  const Matrix N = AW * A.transpose();
  Eigen::SimplicialLDLT<Matrix> solver(N);
  if(solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd lambda = solver.solve(b);
  if(solver.info() != Eigen::Success || !lambda.allFinite()) return false;
  const Eigen::VectorXd xe = AW.transpose() * lambda;
  for(Eigen::Index e = 0; e < ne; ++e) x[std::size_t(e)] = xe[e];
  max_residual = (A * xe - b).cwiseAbs().maxCoeff();
  return xe.allFinite();
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationField
/// computes the smoothest cross field on the faces of `tm` whose cones are exactly the given
/// ones: afterwards `compute_matchings_and_cones(tm, face_angle, matching, cone, stats, false)`
/// gives back `cone_index` on every vertex (the function checks it before returning `OK`).
/// The angles are in the convention of `compute_cross_field()` (per face, in the face's local
/// basis, in `[-pi/4, pi/4]`).
///
/// Method (trivial connections: Crane, Desbrun and Schröder 2010; Ray, Vallet, Li and Lévy
/// 2008): the Levi-Civita transport angle `t_e` across every interior edge gets a correction
/// `x_e`, of smallest weighted norm `sum_e w_e x_e^2` (`w_e = |e|^2 / (A_f + A_g)`, the weights
/// of the smoothness energy of `compute_cross_field()`), such that
/// - around every interior vertex `v` the corrections sum (clockwise, the orientation of
///   `compute_matchings_and_cones()`) to `K_v - I_v pi/2` (`K_v` the angle defect, `I_v` the
///   prescribed index): the corrected connection has the holonomy `I_v pi/2` there;
/// - over the fan of faces of a boundary vertex, the corrections carry the boundary alignment of
///   the first face into that of the last one with the prescribed index;
/// - around each of the `2g` handle loops of a tree-cotree decomposition (and along a dual path
///   from the first boundary loop to every other one), the holonomy is a multiple of `pi/2`
///   (resp. matches the alignments): the multiple is that of the solution without these rows,
///   rounded, then everything is solved again.
///
/// This is one sparse factorization of `A W^-1 A^T` (Eigen's `SimplicialLDLT`; two if there are
/// handles or several boundary loops). The frame angle is then integrated over a spanning tree
/// of the dual graph: the field is parallel for the corrected connection, so its residual angle
/// across an edge is `x_e`. The rounding that defines the matchings needs `|x_e| < pi/4`: edges
/// above `pi/4 - 1e-4` are clamped there and the others solved again, until none is above.
///
/// Boundary (with `options.align_to_boundary`, the default): each face with a boundary edge is
/// aligned with it (with the longest one if several, as in `compute_cross_field()`), and the
/// index of a boundary vertex is the one `compute_matchings_and_cones()` defines from the
/// boundary turning `pi - angle sum`. A boundary vertex whose only face has two boundary edges
/// has no freedom: its index must be the rounded one, `round((pi - angle) / (pi/2))` (the corner
/// of its longest edge's axis and the axis nearest to the other; the ear keeps that cross also
/// with `Cross_field_options::boundary_ear_corners`, so cones taken from a field computed with
/// that option, index 1 at every ear, are refused at ears above 135 or below 45 degrees); so
/// does, in part, its neighbour along the shorter of these edges, whose fractional index the
/// snapping of that edge makes an integer in `compute_matchings_and_cones()`. Without
/// `align_to_boundary` the boundary vertices keep their prescribed indices exactly but the
/// field makes an arbitrary (smoothest) angle with the boundary. The other options (features,
/// curvature, power iterations) are not used: the field is not aligned with sharp edges.
///
/// Refused with `ERROR_INVALID_CONES` (and a sentence in `message`): indices that do not sum to
/// `4 chi` (Poincaré-Hopf, less the rounding of the ears' fractional indices, 0 in practice), an interior index `>= 4` or a
/// boundary index `>= 2` (a non-positive cone angle, which `compute_matchings_and_cones()`
/// would repair), an index too large for the valence of its vertex (the field would have to
/// turn by more than `pi/4` across an edge), the lone `+1`/`-1` pair of a closed torus (no
/// seamless map; `compute_matchings_and_cones()` cancels it), and non-finite or non-integer
/// values of a floating-point index map. A mesh with several connected components is refused
/// with `ERROR_MULTIPLE_COMPONENTS`, an empty one with `ERROR_EMPTY_MESH`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (or to a floating-point
///         type holding integers): the index of every vertex in quarter turns (0: not a cone)
/// \tparam FaceAngleMap a `WritablePropertyMap` from faces to `double`
/// \param tm the mesh (one component)
/// \param cone_index the prescribed index of every vertex
/// \param face_angle receives the field's angle per face
/// \param options `align_to_boundary` is used (the other fields are ignored: no feature alignment)
/// \param stats if not null: what `compute_matchings_and_cones()` reports on the result (cones,
///        index sum, residuals), with `constrained_faces` the boundary-aligned faces and
///        `field_seconds` the time of the field
/// \param message if not null: empty on success, else why the cones were refused
/// \return `OK`, `ERROR_INVALID_CONES`, `ERROR_MULTIPLE_COMPONENTS`, `ERROR_EMPTY_MESH` or
///         `ERROR_SOLVER_FAILED`
template <class TriangleMesh, class VertexIndexMap, class FaceAngleMap>
Error_code compute_cross_field_with_cones(const TriangleMesh& tm, VertexIndexMap cone_index, FaceAngleMap face_angle,
                                          const Cross_field_options& options = Cross_field_options(),
                                          Cross_field_statistics* stats = nullptr, std::string* message = nullptr)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  if(message != nullptr) message->clear();
  auto fail = [&](Error_code code, const std::string& why) {
    if(message != nullptr) *message = why;
    return code;
  };
  const auto vpm = get(CGAL::vertex_point, tm);
  internal::Mesh_indexing<TriangleMesh> idx(tm);
  const std::size_t nv = idx.vertex_list.size(), ne = idx.edge_list.size(), nf = idx.face_list.size();
  if(nf == 0) return fail(ERROR_EMPTY_MESH, "The mesh has no face.");
  internal::Face_geometry<TriangleMesh, decltype(vpm)> geo(idx, vpm);
  const double quarter = M_PI / 2.;
  auto interior_edge = [&](std::size_t ei) { return !is_border(idx.edge_list[ei], tm); };
  auto sign = [&](halfedge_descriptor h) { return idx.is_canonical(h) ? 1. : -1.; };
  auto vname = [&](std::size_t vi) {
    std::ostringstream s;
    s << "vertex #" << vi;
    return s.str();
  };

  // one component (faces joined by edges)
  {
    internal::Union_find faces_uf(nf);
    std::size_t parts = nf;
    for(std::size_t ei = 0; ei < ne; ++ei)
      if(interior_edge(ei))
      {
        const auto h = halfedge(idx.edge_list[ei], tm);
        if(faces_uf.unite(idx.f(face(h, tm)), idx.f(face(opposite(h, tm), tm)))) --parts;
      }
    if(parts > 1)
    {
      std::ostringstream s;
      s << "The mesh has " << parts << " connected components; prescribed cones need one (process them one by one).";
      return fail(ERROR_MULTIPLE_COMPONENTS, s.str());
    }
  }

  // the prescribed indices
  std::vector<int> index(nv, 0);
  for(std::size_t vi = 0; vi < nv; ++vi)
  {
    const auto value = get(cone_index, idx.vertex_list[vi]);
    typedef typename std::decay<decltype(value)>::type Value;
    if(std::is_floating_point<Value>::value)
    {
      const double d = double(value);
      if(!std::isfinite(d) || d != std::round(d) || std::abs(d) > 1e6)
      {
        std::ostringstream s;
        s << "The index of " << vname(vi) << " is " << d << ", not a finite integer.";
        return fail(ERROR_INVALID_CONES, s.str());
      }
    }
    index[vi] = int(value);
  }

  // boundary alignment targets: the direction of the longest boundary edge of a face
  std::vector<double> face_target(nf, 0.), target_length(nf, 0.);
  std::vector<char> aligned(nf, 0);
  std::size_t n_aligned = 0;
  if(options.align_to_boundary)
  {
    for(std::size_t ei = 0; ei < ne; ++ei)
    {
      if(interior_edge(ei)) continue;
      auto h = halfedge(idx.edge_list[ei], tm);
      if(is_border(h, tm)) h = opposite(h, tm);
      const std::size_t fi = idx.f(face(h, tm));
      if(geo.edge_length[ei] > target_length[fi])
      {
        target_length[fi] = geo.edge_length[ei];
        face_target[fi] = geo.halfedge_angle[idx.h(h)];
        aligned[fi] = 1;
      }
    }
    for(char c : aligned) n_aligned += c;
  }

  // the largest correction per edge: the rounding that defines the matchings needs |x_e| < pi/4
  const double limit = M_PI / 4. - 1e-4;

  // one-ring rows: the walk of compute_matchings_and_cones() (clockwise, crossing next(h))
  std::vector<internal::Connection_constraint> rows;
  std::vector<std::size_t> ring_edges(nv, 0);
  double frac_sum = 0.;
  std::vector<std::pair<std::size_t, double>> ears;  // boundary vertices of one face, their fractional index
  std::vector<std::size_t> row_of(nv, std::size_t(-1));
  std::vector<char> balanced(nv, 0);
  int index_sum = 0;
  bool has_border = false;
  for(std::size_t vi = 0; vi < nv; ++vi)
  {
    const auto v = idx.vertex_list[vi];
    index_sum += index[vi];
    if(halfedge(v, tm) == GT::null_halfedge()) continue;  // isolated vertex
    const bool on_border = static_cast<bool>(is_border(v, tm));
    has_border = has_border || on_border;
    auto start = halfedge(v, tm);
    if(on_border)
    {
      for(auto h : CGAL::halfedges_around_target(v, tm))
        if(!is_border(h, tm) && is_border(opposite(h, tm), tm)) { start = h; break; }
    }
    else if(is_border(start, tm))
      start = opposite(next(start, tm), tm);
    internal::Connection_constraint row;
    row.vertex = vi;
    double angle_sum = 0., transport_sum = 0.;
    auto h = start;
    for(;;)
    {
      angle_sum += geo.corner_angle[idx.h(h)];
      const auto c = next(h, tm);
      if(is_border(opposite(c, tm), tm)) break;
      row.coef.emplace_back(idx.e(edge(c, tm)), sign(c));
      transport_sum += geo.transport[idx.h(c)];
      h = opposite(c, tm);
      if(h == start) break;
    }
    ring_edges[vi] = row.coef.size();
    const double defect = (on_border ? M_PI : 2. * M_PI) - angle_sum;
    const int I = index[vi];
    if(!on_border)
    {
      if(I >= 4)
      {
        std::ostringstream s;
        s << "The index " << I << " of interior " << vname(vi)
          << " is >= 4 (a cone angle <= 0), which no layout realizes.";
        return fail(ERROR_INVALID_CONES, s.str());
      }
      row.rhs = defect - quarter * I;
    }
    else
    {
      // the residual of the rounded index when the fan's end faces are aligned with other edges
      double base = 0.;
      if(options.align_to_boundary || row.coef.empty())
      {
        const std::size_t f1 = idx.f(face(start, tm)), fk = idx.f(face(h, tm));
        base = face_target[fk] - face_target[f1] - transport_sum;
        if(row.coef.empty()) base = 0.;
      }
      else
        base = defect;  // exact integer index
      const double r = (defect - base) / quarter;
      const double frac = r - std::round(r);
      frac_sum += frac;
      if(row.coef.empty())
      {
        if(I != int(std::round(r)))
        {
          std::ostringstream s;
          s << "Boundary " << vname(vi) << " has a single face: its index is fixed by its angle to "
            << int(std::round(r)) << ", not " << I << ".";
          return fail(ERROR_INVALID_CONES, s.str());
        }
        ears.emplace_back(vi, frac);
        continue;  // (its index may be 2 at a needle-like corner: it is what the geometry gives)
      }
      if(I >= 2)
      {
        std::ostringstream s;
        s << "The index " << I << " of boundary " << vname(vi)
          << " is >= 2 (a boundary angle <= 0), which no layout realizes.";
        return fail(ERROR_INVALID_CONES, s.str());
      }
      row.rhs = defect - quarter * (I + frac);
    }
    // a field turning by less than pi/4 across each edge of the one ring
    if(!(std::abs(row.rhs) < limit * double(row.coef.size())))
    {
      std::ostringstream s;
      s << "The index " << I << " of " << vname(vi) << " cannot be realized with its " << row.coef.size()
        << " edges: the field would turn by more than pi/4 across one of them.";
      return fail(ERROR_INVALID_CONES, s.str());
    }
    row_of[vi] = rows.size();
    rows.push_back(row);
  }
  // Without alignment, the fractional index of a vertex whose only face has two boundary edges
  // is balanced by a neighbour (an aligned field does it by itself: see above).
  if(!options.align_to_boundary)
    for(const auto& ear : ears)
      for(auto h : CGAL::halfedges_around_target(idx.vertex_list[ear.first], tm))
      {
        const std::size_t ui = idx.v(source(h, tm));
        if(row_of[ui] == std::size_t(-1) || balanced[ui]) continue;
        balanced[ui] = 1;
        rows[row_of[ui]].rhs += quarter * ear.second;
        frac_sum -= ear.second;
        break;
      }
  const long chi = long(nv) - long(ne) + long(nf);
  const long expected_sum = 4 * chi - long(std::lround(frac_sum));
  if(index_sum != expected_sum)
  {
    std::ostringstream s;
    s << "The indices sum to " << index_sum << " quarter turns, but Poincare-Hopf requires " << expected_sum
      << " (4 times the Euler characteristic " << chi;
    if(expected_sum != 4 * chi) s << ", minus the rounding at the boundary";
    s << ").";
    return fail(ERROR_INVALID_CONES, s.str());
  }
  // the lone cone pair of a closed torus
  if(chi == 0 && !has_border)
  {
    std::vector<int> nonzero;
    for(int I : index) if(I != 0) nonzero.push_back(I);
    if(nonzero.size() == 2 && nonzero[0] + nonzero[1] == 0 && std::abs(nonzero[0]) == 1)
      return fail(ERROR_INVALID_CONES, "A closed torus whose only cones are one +1 and one -1 has no seamless map "
                                       "(and compute_matchings_and_cones() cancels such a pair).");
  }

  // Drop one row per connected part of the vertex graph of the interior edges: the rows of a
  // part sum to zero (each edge crosses two of its rings, in opposite directions).
  {
    internal::Union_find parts(nv);
    for(std::size_t ei = 0; ei < ne; ++ei)
      if(interior_edge(ei))
      {
        const auto h = halfedge(idx.edge_list[ei], tm);
        parts.unite(idx.v(source(h, tm)), idx.v(target(h, tm)));
      }
    std::vector<double> part_sum(nv, 0.);
    std::vector<std::size_t> part_rows(nv, 0);
    std::vector<char> dropped(nv, 0);
    std::vector<internal::Connection_constraint> kept;
    for(const auto& row : rows)
    {
      const std::size_t p = parts.find(row.vertex);
      part_sum[p] += row.rhs;
      ++part_rows[p];
      if(!dropped[p]) { dropped[p] = 1; continue; }
      kept.push_back(row);
    }
    for(std::size_t p = 0; p < nv; ++p)
      if(part_rows[p] > 0 && std::abs(part_sum[p]) > 1e-6 * M_PI * double(part_rows[p]))
        return fail(ERROR_INVALID_CONES, "The indices do not sum up on a part of the mesh joined to the rest by "
                                         "boundary vertices only (Poincare-Hopf holds there too).");
    rows.swap(kept);
  }

  // dual spanning tree (breadth first from a boundary-aligned face if any)
  std::size_t root = 0;
  for(std::size_t fi = 0; fi < nf; ++fi) if(aligned[fi]) { root = fi; break; }
  std::vector<halfedge_descriptor> parent(nf, GT::null_halfedge());  // from the parent to the face
  std::vector<char> in_dual_tree(ne, 0), reached(nf, 0);
  std::vector<std::size_t> order;
  order.reserve(nf);
  order.push_back(root);
  reached[root] = 1;
  for(std::size_t k = 0; k < order.size(); ++k)
  {
    const std::size_t fi = order[k];
    for(auto h : CGAL::halfedges_around_face(halfedge(idx.face_list[fi], tm), tm))
    {
      const auto o = opposite(h, tm);
      if(is_border(o, tm)) continue;
      const std::size_t gi = idx.f(face(o, tm));
      if(reached[gi]) continue;
      reached[gi] = 1;
      parent[gi] = h;
      in_dual_tree[idx.e(edge(h, tm))] = 1;
      order.push_back(gi);
    }
  }
  // the path from the root to a face, as crossings
  auto add_root_path = [&](std::size_t fi, double s, std::unordered_map<std::size_t, double>& coef) {
    for(std::size_t c = fi; c != root; c = idx.f(face(parent[c], tm)))
      coef[idx.e(edge(parent[c], tm))] += s * sign(parent[c]);
  };
  auto canonical_transport = [&](std::size_t ei) { return geo.transport[idx.h(halfedge(idx.edge_list[ei], tm))]; };
  struct Loop_row
  {
    internal::Connection_constraint row;
    double base;  // the row is sum coef x = base + n pi/2, n rounded
  };
  std::vector<Loop_row> loops;
  auto make_loop = [&](const std::unordered_map<std::size_t, double>& coef, double offset) {
    Loop_row l;
    for(const auto& c : coef)
      if(c.second != 0.) l.row.coef.emplace_back(c.first, c.second);
    std::sort(l.row.coef.begin(), l.row.coef.end());  // deterministic sums
    double t = 0.;
    for(const auto& c : l.row.coef) t += c.second * canonical_transport(c.first);
    l.base = offset - t;
    if(!l.row.coef.empty()) loops.push_back(l);
  };
  // primal spanning tree of the edges the dual tree does not cross, boundary edges first: the
  // interior edges left over close the 2g handle loops
  {
    internal::Union_find primal(nv);
    std::vector<char> in_primal(ne, 0);
    for(int pass = 0; pass < 2; ++pass)
      for(std::size_t ei = 0; ei < ne; ++ei)
      {
        if(in_dual_tree[ei] || (pass == 0) == interior_edge(ei)) continue;
        const auto h = halfedge(idx.edge_list[ei], tm);
        in_primal[ei] = primal.unite(idx.v(source(h, tm)), idx.v(target(h, tm)));
      }
    for(std::size_t ei = 0; ei < ne; ++ei)
    {
      if(in_dual_tree[ei] || in_primal[ei] || !interior_edge(ei)) continue;
      const auto h = halfedge(idx.edge_list[ei], tm);  // canonical: face(h) -> face(opposite(h))
      std::unordered_map<std::size_t, double> coef;
      coef[ei] += 1.;
      add_root_path(idx.f(face(opposite(h, tm), tm)), -1., coef);
      add_root_path(idx.f(face(h, tm)), 1., coef);
      make_loop(coef, 0.);
    }
  }
  // the alignment of every other boundary loop relative to the root's
  if(options.align_to_boundary && has_border)
  {
    std::vector<char> seen(idx.halfedge_list.size(), 0);
    for(std::size_t hi = 0; hi < idx.halfedge_list.size(); ++hi)
    {
      const auto h0 = idx.halfedge_list[hi];
      if(!is_border(h0, tm) || seen[hi]) continue;
      std::size_t ref = std::size_t(-1);
      for(auto h : CGAL::halfedges_around_face(h0, tm))
      {
        seen[idx.h(h)] = 1;
        const std::size_t fi = idx.f(face(opposite(h, tm), tm));
        if(ref == std::size_t(-1) || fi == root) ref = fi;
      }
      if(ref == root) continue;  // the root's loop
      std::unordered_map<std::size_t, double> coef;
      add_root_path(ref, 1., coef);
      make_loop(coef, face_target[ref] - face_target[root]);
    }
  }

  // solve: one-ring rows, then the loops with their rounded multiples of pi/2
  std::vector<double> winv(ne, 0.);
  for(std::size_t ei = 0; ei < ne; ++ei)
    if(interior_edge(ei))
    {
      const auto h = halfedge(idx.edge_list[ei], tm);
      const double a = geo.face_area[idx.f(face(h, tm))] + geo.face_area[idx.f(face(opposite(h, tm), tm))];
      const double l2 = geo.edge_length[ei] * geo.edge_length[ei];
      winv[ei] = (l2 > 0.) ? a / l2 : 1.;
    }
  {  // relative weights
    double mean = 0.;
    std::size_t n = 0;
    for(double w : winv) if(w > 0.) { mean += w; ++n; }
    if(n > 0) for(double& w : winv) w /= (mean / double(n));
  }
  std::vector<double> x;
  double residual = 0.;
  if(!internal::solve_connection_constraints(rows, winv, x, residual)) return fail(ERROR_SOLVER_FAILED, "The sparse solve failed.");
  if(!loops.empty())
  {
    for(auto& l : loops)
    {
      double s = 0.;
      for(const auto& c : l.row.coef) s += c.second * x[c.first];
      l.row.rhs = l.base + quarter * std::round((s - l.base) / quarter);
      rows.push_back(l.row);
    }
  }
  // |x_e| <= limit: the edges above it are clamped there and the others solved again (an
  // active set that only grows)
  std::vector<double> clamp(ne, 0.);
  std::vector<char> clamped(ne, 0);
  std::size_t n_clamped = 0;
  for(int it = 0;; ++it)
  {
    if(it > 0 || !loops.empty())
    {
      std::vector<internal::Connection_constraint> free_rows;
      free_rows.reserve(rows.size());
      for(const auto& row : rows)
      {
        internal::Connection_constraint r;
        r.rhs = row.rhs;
        for(const auto& c : row.coef)
          if(clamped[c.first]) r.rhs -= c.second * clamp[c.first];
          else r.coef.push_back(c);
        if(!r.coef.empty()) free_rows.push_back(r);
        else if(std::abs(r.rhs) > 1e-9) { n_clamped = ne; break; }  // infeasible
      }
      if(n_clamped == ne) break;
      if(!internal::solve_connection_constraints(free_rows, winv, x, residual))
        return fail(ERROR_SOLVER_FAILED, "The sparse solve failed.");
      if(!(residual < 1e-8)) return fail(ERROR_SOLVER_FAILED, "The constraints of the connection could not be solved accurately.");
      for(std::size_t ei = 0; ei < ne; ++ei) if(clamped[ei]) x[ei] = clamp[ei];
    }
    std::size_t above = 0;
    for(std::size_t ei = 0; ei < ne; ++ei)
      if(!clamped[ei] && std::abs(x[ei]) > limit)
      {
        clamped[ei] = 1;
        clamp[ei] = std::copysign(limit, x[ei]);
        ++above;
      }
    if(above == 0) break;
    n_clamped += above;
    if(it >= 200) { n_clamped = ne; break; }
  }
  if(n_clamped == ne)
    return fail(ERROR_INVALID_CONES, "The cones cannot be realized on this mesh: the field would have to turn by more "
                                     "than pi/4 across some edge (cones too strong for the valence of their vertices, "
                                     "or too close to each other).");

  // integrate over the dual tree: a_g = a_f + t + x
  std::vector<double> a(nf, 0.);
  a[root] = aligned[root] ? face_target[root] : 0.;
  for(std::size_t k = 1; k < order.size(); ++k)
  {
    const std::size_t gi = order[k];
    const auto h = parent[gi];
    a[gi] = a[idx.f(face(h, tm))] + geo.transport[idx.h(h)] + sign(h) * x[idx.e(edge(h, tm))];
  }
  for(double& ai : a) ai = std::remainder(ai, quarter);
  const double field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // check: the matchings and cones of this field are the prescribed ones
  auto angle_map = get(CGAL::dynamic_face_property_t<double>(), tm);
  auto matching_map = get(CGAL::dynamic_edge_property_t<int>(), tm);
  auto cone_map = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  for(std::size_t fi = 0; fi < nf; ++fi)
  {
    put(angle_map, idx.face_list[fi], a[fi]);
    put(face_angle, idx.face_list[fi], a[fi]);
  }
  Cross_field_statistics check;
  compute_matchings_and_cones(tm, angle_map, matching_map, cone_map, &check, false);
  check.constrained_faces = n_aligned;
  check.power_iterations = 0;
  check.field_seconds = field_seconds;
  if(stats != nullptr) *stats = check;
  for(std::size_t vi = 0; vi < nv; ++vi)
    if(get(cone_map, idx.vertex_list[vi]) != index[vi])
    {
      std::ostringstream s;
      s << "The field has index " << get(cone_map, idx.vertex_list[vi]) << " at " << vname(vi) << " instead of "
        << index[vi] << " (cones too close to each other or to the boundary for this mesh).";
      return fail(ERROR_INVALID_CONES, s.str());
    }
  return OK;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_CROSS_FIELD_WITH_CONES_H
