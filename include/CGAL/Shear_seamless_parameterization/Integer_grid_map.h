// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H

#include <CGAL/Shear_seamless_parameterization/Quad_extraction.h>
#include <CGAL/Shear_seamless_parameterization/Quad_quality.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#ifdef CGAL_SSP_QUAD_DEBUG
#include <iostream>
#endif
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// options of `compute_integer_grid_map()`.
struct Integer_grid_options
{
  /// the target quad edge length `h` in the units of the mesh (one UV unit of the integer-grid
  /// map is `h` on the surface, for a seamless map whose UV area equals the surface area, as
  /// the pipeline writes it); if `<= 0`, `h = sqrt(UV area / target_quads)`
  double quad_size = 0.;
  /// the number of quads aimed at when `quad_size <= 0`
  std::size_t target_quads = 1000;
  /// whether boundary edges (those within 20 degrees of a UV axis) are put on integer iso-lines
  bool boundary_on_iso_lines = true;
  /// when the rounded map flips a triangle (or a constraint cannot be made integral), the
  /// quantization is redone with `h` times `refinement_factor`, at most this many times
  int max_refinements = 5;
  /// the factor of `h` for each refinement
  double refinement_factor = 0.75;
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// what `compute_integer_grid_map()` did.
struct Integer_grid_report
{
  bool ok = false;                 ///< an integer-grid map without flipped triangles was written
  std::string message;             ///< a sentence naming the problem (empty on success)
  double quad_size = 0.;           ///< the `h` of the map written (the last one tried on failure)
  int attempts = 0;                ///< quantizations run (1 + refinements)
  std::size_t constraints = 0;     ///< distinct integer constraints (real rows: seam translations, cone points, boundary lines)
  std::size_t rounded = 0;         ///< constraints rounded and fixed, in the greedy order
  std::size_t implied = 0;         ///< constraints that came out integral from the fixed ones
  std::size_t unsatisfiable = 0;   ///< dependent constraints left non-integral by the fixed ones
  std::size_t repairs = 0;         ///< fixed constraints rounded to their other neighbour so that a dependent one is integral
  std::size_t cones = 0;           ///< cone vertices (from the UV angle sums)
  std::size_t unaligned_boundary_edges = 0;  ///< boundary edges more than 20 degrees from a UV axis (not constrained)
  double max_rounding = 0.;        ///< the largest distance to its integer of a constraint when it was fixed
  double mean_displacement = 0.;   ///< mean distance (grid units) between the wedges of the map written and of the scaled input
  std::size_t flipped_faces = 0;   ///< faces with non-positive UV orientation in the last quantization
  double seconds = 0.;             ///< run time
};

namespace internal {

// One quantization at grid size h: the map closest to the scaled input in the Dirichlet sense
// (sum_f A_f |J_f - J_f^0|^2, plus a tiny pull to the input) among the seamless maps with the
// rounded constraints, fixed greedily (closest to an integer first, Bommes et al. 2009), each
// constraint added through the Schur complement of one Cholesky factorization.
template <class TriangleMesh, class CornerUVMap>
class Integer_grid_quantizer
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef std::complex<double> C;
  typedef std::vector<std::pair<std::size_t, double>> Row;

public:
  Integer_grid_quantizer(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space, CornerUVMap uv,
                         const Integer_grid_options& options)
    : tm(tm), space(space), uv(uv), options(options)
  {}

  const TriangleMesh& tm;
  const Seamless_space<TriangleMesh>& space;
  CornerUVMap uv;
  Integer_grid_options options;

  std::vector<C> x0;            // input wedge UVs
  std::vector<C> x;             // result, grid units
  double uv_area = 0.;

  static C quarter_turns(int k)
  {
    switch(((k % 4) + 4) % 4) { case 0: return C(1, 0); case 1: return C(0, 1); case 2: return C(-1, 0); default: return C(0, -1); }
  }

  bool read_input(std::string& message)
  {
    const std::size_t n = space.wedge_count();
    x0.assign(n, C(0, 0));
    std::vector<char> seen(n, 0);
    for(auto h : halfedges(tm))
    {
      if(is_border(h, tm)) continue;
      const std::size_t w = space.wedge(h);
      const auto p = get(uv, h);
      x0[w] = C(double(p.x()), double(p.y()));
      seen[w] = 1;
      if(!std::isfinite(x0[w].real()) || !std::isfinite(x0[w].imag()))
      {
        message = "a corner UV is not finite";
        return false;
      }
    }
    uv_area = 0.;
    for(auto f : faces(tm))
    {
      const auto h = halfedge(f, tm);
      const C a = x0[space.wedge(h)], b = x0[space.wedge(next(h, tm))], c = x0[space.wedge(next(next(h, tm), tm))];
      uv_area += 0.5 * ((b - a).real() * (c - a).imag() - (b - a).imag() * (c - a).real());
    }
    return true;
  }

  // complex unknown j < m: y_j; j == m: the global translation s
  void add_complex(Row& re, Row& im, std::size_t j, C c) const
  {
    re.emplace_back(2 * j, c.real());
    re.emplace_back(2 * j + 1, -c.imag());
    im.emplace_back(2 * j, c.imag());
    im.emplace_back(2 * j + 1, c.real());
  }
  void add_wedge(Row& re, Row& im, std::size_t w, C factor) const
  {
    for(const auto& t : space.terms(w)) add_complex(re, im, t.first, factor * t.second);
    add_complex(re, im, space.free_count(), factor);
  }

  Integer_grid_report run(double h)
  {
    Integer_grid_report r;
    r.quad_size = h;
    const std::size_t n = space.wedge_count(), m = space.free_count(), N = 2 * (m + 1);
    // A: x = A z (real, 2n x N)
    std::vector<Eigen::Triplet<double>> at;
    for(std::size_t w = 0; w < n; ++w)
    {
      Row re, im;
      add_wedge(re, im, w, C(1, 0));
      for(const auto& e : re) at.emplace_back(int(2 * w), int(e.first), e.second);
      for(const auto& e : im) at.emplace_back(int(2 * w + 1), int(e.first), e.second);
    }
    Eigen::SparseMatrix<double> A(int(2 * n), int(N));
    A.setFromTriplets(at.begin(), at.end());
    // cotangent Laplacian on the wedges (u and v), plus a tiny identity
    std::vector<Eigen::Triplet<double>> lt;
    double diag = 0.;
    for(auto f : faces(tm))
    {
      const auto h0 = halfedge(f, tm);
      const halfedge_descriptor hs[3] = {h0, next(h0, tm), next(next(h0, tm), tm)};
      for(int i = 0; i < 3; ++i)
      {
        const auto p = get(CGAL::vertex_point, tm, target(hs[i], tm));
        const auto a = get(CGAL::vertex_point, tm, target(hs[(i + 1) % 3], tm));
        const auto b = get(CGAL::vertex_point, tm, target(hs[(i + 2) % 3], tm));
        const double ux = double(a.x() - p.x()), uy = double(a.y() - p.y()), uz = double(a.z() - p.z());
        const double vx = double(b.x() - p.x()), vy = double(b.y() - p.y()), vz = double(b.z() - p.z());
        const double dot = ux * vx + uy * vy + uz * vz;
        const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        const double cr = std::sqrt(cx * cx + cy * cy + cz * cz);
        const double wgt = cr > 0 ? 0.5 * dot / cr : 0.;
        const std::size_t wa = space.wedge(hs[(i + 1) % 3]), wb = space.wedge(hs[(i + 2) % 3]);
        for(int c = 0; c < 2; ++c)
        {
          const int ia = int(2 * wa + c), ib = int(2 * wb + c);
          lt.emplace_back(ia, ia, wgt);
          lt.emplace_back(ib, ib, wgt);
          lt.emplace_back(ia, ib, -wgt);
          lt.emplace_back(ib, ia, -wgt);
        }
        diag += 2 * std::abs(wgt);
      }
    }
    const double eps = 1e-5 * diag / double(2 * n);  // the gauge: a weak pull to the input
    for(std::size_t i = 0; i < 2 * n; ++i) lt.emplace_back(int(i), int(i), eps);
    Eigen::SparseMatrix<double> L(int(2 * n), int(2 * n));
    L.setFromTriplets(lt.begin(), lt.end());
    Eigen::VectorXd xs(2 * n);
    for(std::size_t w = 0; w < n; ++w)
    {
      xs[Eigen::Index(2 * w)] = x0[w].real() / h;
      xs[Eigen::Index(2 * w + 1)] = x0[w].imag() / h;
    }
    const Eigen::SparseMatrix<double> At = A.transpose();
    const Eigen::SparseMatrix<double> H = At * L * A;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
    if(solver.info() != Eigen::Success)
    {
      r.message = "the quantization's system could not be factorized";
      return r;
    }
    const Eigen::VectorXd zstar = solver.solve(At * (L * xs));

    // the constraints, as real rows over z
    std::vector<Row> rows;
    std::vector<int> phase;  // 0 cone points, 1 boundary lines, 2 seam translations
    int current_phase = 2;
    std::map<std::vector<std::pair<std::size_t, long long>>, std::size_t> unique;
    auto push = [&](Row row) {
      std::map<std::size_t, double> merged;
      for(const auto& e : row) merged[e.first] += e.second;
      Row clean;
      std::vector<std::pair<std::size_t, long long>> key;
      for(const auto& e : merged)
        if(std::abs(e.second) > 1e-12)
        {
          clean.emplace_back(e.first, e.second);
          key.emplace_back(e.first, std::llround(e.second * 1e9));
        }
      if(clean.empty()) return;
      const auto it = unique.emplace(key, rows.size());
      if(it.second)
      {
        rows.push_back(clean);
        phase.push_back(current_phase);
      }
      else
        phase[it.first->second] = (std::min)(phase[it.first->second], current_phase);
    };
    for(const auto& se : space.seam_edges())
    {
      Row re, im;
      add_wedge(re, im, se.p2, C(1, 0));
      add_wedge(re, im, se.p1, -quarter_turns(se.rotation));
      push(re);
      push(im);
      Row re2, im2;
      add_wedge(re2, im2, se.q2, C(1, 0));
      add_wedge(re2, im2, se.q1, -quarter_turns(se.rotation));
      push(re2);
      push(im2);
    }
    // cones: UV angle sums
    std::map<vertex_descriptor, double> angle_sum;
    for(auto hh : halfedges(tm))
    {
      if(is_border(hh, tm)) continue;
      const C p = x0[space.wedge(hh)], a = x0[space.wedge(next(hh, tm))], b = x0[space.wedge(prev(hh, tm))];
      angle_sum[target(hh, tm)] += std::arg((b - p) / (a - p));
    }
    current_phase = 0;
    for(const auto& vs : angle_sum)
    {
      const double full = is_border(vs.first, tm) ? M_PI : 2 * M_PI;
      const long index = std::lround((full - vs.second) / (M_PI / 2));
      if(index == 0) continue;
      ++r.cones;
      for(auto hh : CGAL::halfedges_around_target(halfedge(vs.first, tm), tm))
      {
        if(is_border(hh, tm)) continue;
        Row re, im;
        add_wedge(re, im, space.wedge(hh), C(1, 0));
        push(re);
        push(im);
      }
    }
    current_phase = 1;
    if(options.boundary_on_iso_lines)
      for(auto hh : halfedges(tm))
      {
        if(!is_border(opposite(hh, tm), tm) || is_border(hh, tm)) continue;
        const std::size_t wa = space.wedge(prev(hh, tm)), wb = space.wedge(hh);
        const C d = x0[wb] - x0[wa];
        const double t20 = std::tan(20. * M_PI / 180.);
        int fixed_coordinate = -1;  // 0: u constant, 1: v constant
        if(std::abs(d.imag()) <= t20 * std::abs(d.real())) fixed_coordinate = 1;
        else if(std::abs(d.real()) <= t20 * std::abs(d.imag())) fixed_coordinate = 0;
        if(fixed_coordinate < 0) { ++r.unaligned_boundary_edges; continue; }
        for(std::size_t w : {wa, wb})
        {
          Row re, im;
          add_wedge(re, im, w, C(1, 0));
          push(fixed_coordinate == 0 ? re : im);
        }
      }
    r.constraints = rows.size();

    // greedy rounding through the Schur complement
    const std::size_t nr = rows.size();
    std::vector<char> state(nr, 0);  // 0 open, 1 fixed, 2 implied, 3 unsatisfiable
    std::vector<std::size_t> fixed;
    std::vector<double> g_at_fix;  // each fixed row's value when it was rounded
    Eigen::MatrixXd W(Eigen::Index(N), 0);   // H^-1 r_f of the fixed rows
    Eigen::MatrixXd Q(Eigen::Index(N), 0);   // orthonormal basis of the fixed rows (dependence test)
    Eigen::MatrixXd S(0, 0);
    Eigen::VectorXd b(0), rz(0);  // targets and R_F z*
    Eigen::VectorXd z = zstar;
    auto value = [&](std::size_t i, const Eigen::VectorXd& v) {
      double sum = 0;
      for(const auto& e : rows[i]) sum += e.second * v[Eigen::Index(e.first)];
      return sum;
    };
    auto solve_fixed = [&]() {
      // z = z* + W S^-1 (b - R_F z*), with two rounds of iterative refinement on R_F z = b
      const auto ldlt = S.ldlt();
      z = zstar + W * ldlt.solve(b - rz);
      for(int round = 0; round < 2; ++round)
      {
        Eigen::VectorXd res(b.size());
        for(Eigen::Index c = 0; c < b.size(); ++c) res[c] = b[c] - value(fixed[std::size_t(c)], z);
        z += W * ldlt.solve(res);
      }
    };
    for(;;)
    {
      // cone points first, then boundary lines, then the translations (most of which the
      // cones then imply: t = w2 - i^k w1 at a cone's wedges); closest to an integer first
      long best = -1;
      double best_d = 2.;
      int best_phase = 3;
      for(std::size_t i = 0; i < nr; ++i)
      {
        if(state[i] != 0 || phase[i] > best_phase) continue;
        const double g = value(i, z), d = std::abs(g - std::round(g));
        if(phase[i] < best_phase || d < best_d) { best_d = d; best = long(i); best_phase = phase[i]; }
      }
      if(best < 0) break;
      const std::size_t i = std::size_t(best);
      const double g = value(i, z);
      Eigen::VectorXd ri = Eigen::VectorXd::Zero(Eigen::Index(N));
      for(const auto& e : rows[i]) ri[Eigen::Index(e.first)] = e.second;
      // dependence on the fixed rows: Euclidean, by Gram-Schmidt (twice), not through the
      // (ill-conditioned) Schur pivot
      Eigen::VectorXd perp = ri;
      if(Q.cols() > 0)
        for(int round = 0; round < 2; ++round) perp -= Q * (Q.transpose() * perp);
      if(!(perp.norm() > 1e-7 * ri.norm()))
      {
        if(best_d < 1e-5)
        {
          state[i] = 2;
          ++r.implied;
          continue;
        }
        // a dependent row left non-integral: it is a combination of fixed rows with
        // fractional coefficients (e.g. a cone point at half a translation); round one of
        // those rows to its other neighbour integer so that the combination is integral
        // (the one whose value was closest to half-way), and look at the open rows again
        bool repaired = false;
        if(r.repairs < 4 * nr + 16)
        {
          const Eigen::Index k = Eigen::Index(fixed.size());
          Eigen::MatrixXd GF = Eigen::MatrixXd::Zero(k, Eigen::Index(N));
          for(Eigen::Index c = 0; c < k; ++c)
            for(const auto& e : rows[fixed[std::size_t(c)]]) GF(c, Eigen::Index(e.first)) = e.second;
          const Eigen::VectorXd alpha = (GF * GF.transpose()).ldlt().solve(GF * ri);
          const double current = alpha.dot(b);
          long best_f = -1;
          int best_delta = 0;
          double best_cost = 1e300;
          for(Eigen::Index c = 0; c < k; ++c)
          {
            if(std::abs(alpha[c] - std::round(alpha[c])) < 0.05) continue;
            for(int delta : {1, -1, 2, -2, 3, -3})
            {
              const double sum = current + alpha[c] * delta;
              if(std::abs(sum - std::round(sum)) > 1e-6) continue;
              const double cost = std::abs(g_at_fix[std::size_t(c)] - (b[c] + delta));
              if(cost < best_cost) { best_cost = cost; best_f = long(c); best_delta = delta; }
            }
          }
          if(best_f >= 0)
          {
            b[best_f] += best_delta;
            ++r.repairs;
            solve_fixed();
            for(std::size_t j = 0; j < nr; ++j)
              if(state[j] == 2) { state[j] = 0; --r.implied; }
            repaired = true;
          }
        }
        if(!repaired)
        {
          state[i] = 3;
          ++r.unsatisfiable;
#ifdef CGAL_SSP_QUAD_DEBUG
          std::cerr << "unsatisfiable row " << i << " phase " << phase[i] << " value " << g << "\n";
#endif
        }
        continue;
      }
      const Eigen::VectorXd wi = solver.solve(ri);
      const Eigen::Index k = W.cols();
      state[i] = 1;
      ++r.rounded;
      r.max_rounding = (std::max)(r.max_rounding, best_d);
      Q.conservativeResize(Eigen::NoChange, k + 1);
      Q.col(k) = perp / perp.norm();
      W.conservativeResize(Eigen::NoChange, k + 1);
      W.col(k) = wi;
      S.conservativeResize(k + 1, k + 1);
      for(Eigen::Index c = 0; c < k; ++c) S(k, c) = S(c, k) = value(i, W.col(c));
      S(k, k) = ri.dot(wi);
      b.conservativeResize(k + 1);
      b[k] = std::round(g);
      rz.conservativeResize(k + 1);
      rz[k] = value(i, zstar);
      fixed.push_back(i);
      g_at_fix.push_back(g);
      solve_fixed();
    }
    // the result and its checks
    const Eigen::VectorXd xz = A * z;
    x.assign(n, C(0, 0));
    double disp = 0.;
    for(std::size_t w = 0; w < n; ++w)
    {
      x[w] = C(xz[Eigen::Index(2 * w)], xz[Eigen::Index(2 * w + 1)]);
      disp += std::abs(x[w] - C(xs[Eigen::Index(2 * w)], xs[Eigen::Index(2 * w + 1)]));
    }
    r.mean_displacement = n > 0 ? disp / double(n) : 0.;
    // snap to integers as extract_quads() does (within 1e-9 max(1, max |uv|)), so that the
    // orientation test below sees the map the extraction will see: a triangle squeezed onto an
    // iso-line by the rounding is degenerate there, and counts as flipped here
    double extent = 1.;
    for(const C& c : x) extent = (std::max)(extent, (std::max)(std::abs(c.real()), std::abs(c.imag())));
    auto snap = [&](double v) {
      const double rv = std::round(v);
      return std::abs(v - rv) <= 1e-9 * extent ? rv : v;
    };
    for(C& c : x) c = C(snap(c.real()), snap(c.imag()));
    double worst = 0.;
    for(std::size_t i = 0; i < nr; ++i)
      if(state[i] == 1 || state[i] == 2)
      {
        const double g = value(i, z);
        worst = (std::max)(worst, std::abs(g - std::round(g)));
      }
    typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
    for(auto f : faces(tm))
    {
      const auto h0 = halfedge(f, tm);
      const C a = x[space.wedge(h0)], bb = x[space.wedge(next(h0, tm))], c = x[space.wedge(next(next(h0, tm), tm))];
      if(CGAL::orientation(Epick::Point_2(a.real(), a.imag()), Epick::Point_2(bb.real(), bb.imag()),
                           Epick::Point_2(c.real(), c.imag())) != CGAL::LEFT_TURN)
        ++r.flipped_faces;
    }
    std::ostringstream s;
    if(r.unsatisfiable > 0)
      s << r.unsatisfiable << " integer constraints could not be met (dependent on rounded ones with a non-integer value)";
    else if(worst > 1e-6)
      s << "the rounded constraints hold only to " << worst << " (ill-conditioned system)";
    else if(r.flipped_faces > 0)
      s << "the rounded map flips " << r.flipped_faces << " triangles at quad size " << h;
    r.message = s.str();
    r.ok = r.message.empty();
    return r;
  }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationQuads
/// turns a seamless map into an integer-grid map for quad size `h` (quantization, the step
/// between the pipeline and `extract_quads()`): the map is scaled by `1 / h` and the integer
/// constraints - every seam translation `t = uv(p2) - i^k uv(p1)` (complex-linear in the free
/// unknowns of `space`, see `Seamless_space::terms()`), every cone point (cones are found from
/// the UV angle sums) and, optionally, the constant coordinate of every boundary edge - are
/// rounded greedily, the one closest to an integer first, each time re-solving for the map
/// closest to the scaled input (Dirichlet energy of the difference, a Poisson problem; one
/// Cholesky factorization, the constraints added through its Schur complement), after
/// mixed-integer quadrangulation \cgalCite{bommes2009mixed}. A global translation is free.
/// Constraints implied by the rounded ones are recognized (a vanishing Schur pivot). The
/// rounded map is checked for flipped triangles (exact orientation, after the snapping of
/// `extract_quads()`); if it flips or a constraint could not be made integral, the
/// quantization is redone with a finer grid (`Integer_grid_options::refinement_factor`), and
/// if it still fails the report says so and `out` is not written.
/// \tparam TriangleMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point: the seamless map
///         (corner at `target(h)` in `face(h)`), e.g. as `parameterize()` writes it
/// \tparam OutUVMap a `WritablePropertyMap` from halfedges to a 2D point type with an `(x, y)`
///         constructor: receives the integer-grid map, in grid units (for `extract_quads()`)
/// \param tm the mesh
/// \param space the seamless space of the map's cut (built from the pipeline's `"e:on_seam"`,
///        `"f:frame_angle"` and `"e:matching"` maps)
/// \param uv the seamless map
/// \param out receives the integer-grid map
/// \param options the quad size and the repair
/// \return the report
template <class TriangleMesh, class CornerUVMap, class OutUVMap>
Integer_grid_report compute_integer_grid_map(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space,
                                             CornerUVMap uv, OutUVMap out,
                                             const Integer_grid_options& options = Integer_grid_options())
{
  const auto t0 = std::chrono::steady_clock::now();
  internal::Integer_grid_quantizer<TriangleMesh, CornerUVMap> q(tm, space, uv, options);
  Integer_grid_report r;
  std::string message;
  if(!q.read_input(message))
  {
    r.message = message;
    return r;
  }
  double h = options.quad_size;
  if(!(h > 0)) h = std::sqrt(std::abs(q.uv_area) / double((std::max)(std::size_t(1), options.target_quads)));
  if(!(h > 0) || !std::isfinite(h))
  {
    r.message = "the quad size is not positive";
    return r;
  }
  for(int attempt = 0; attempt <= (std::max)(0, options.max_refinements); ++attempt)
  {
    r = q.run(h);
    r.attempts = attempt + 1;
    if(r.ok) break;  // flips, and roundings that leave a dependent constraint non-integral, are retried on a finer grid
    h *= options.refinement_factor;
  }
  if(r.ok)
    for(auto hh : halfedges(tm))
    {
      if(is_border(hh, tm)) continue;
      typedef typename boost::property_traits<OutUVMap>::value_type Point_2;
      const auto c = q.x[space.wedge(hh)];
      put(out, hh, Point_2(c.real(), c.imag()));
    }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the quad mesh of a seamless map computed by `parameterize()`: rebuilds its seamless space
/// from the property maps the pipeline leaves on the mesh (`"e:on_seam"`, `"f:frame_angle"`,
/// `"e:matching"`), runs `compute_integer_grid_map()` and then `extract_quads()`.
/// \tparam SurfaceMesh a `CGAL::Surface_mesh` over a Cartesian kernel with `double` coordinates
/// \tparam CornerUVMap a `ReadablePropertyMap` from halfedges to a 2D point: the seamless map
/// \tparam Point_3 the point type of the quad mesh
/// \param tm the mesh, with the pipeline's property maps
/// \param uv the seamless map
/// \param quads receives the quad mesh
/// \param options the quad size
/// \param extraction if not null, receives the extraction's report (status `Trace_failed` with
///        an explaining message if the quantization failed and nothing was extracted)
/// \return the quantization's report; `ok` is also false when the extraction failed
template <class SurfaceMesh, class CornerUVMap, class Point_3>
Integer_grid_report quad_mesh_from_seamless_map(const SurfaceMesh& tm, CornerUVMap uv, CGAL::Surface_mesh<Point_3>& quads,
                                               const Integer_grid_options& options = Integer_grid_options(),
                                               Quad_extraction_report* extraction = nullptr)
{
  typedef typename boost::graph_traits<SurfaceMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<SurfaceMesh>::face_descriptor face_descriptor;
  Integer_grid_report r;
  Quad_extraction_report qr;
  quads.clear();
  const auto seam = tm.template property_map<edge_descriptor, bool>("e:on_seam");
  const auto angle = tm.template property_map<face_descriptor, double>("f:frame_angle");
  const auto matching = tm.template property_map<edge_descriptor, int>("e:matching");
  if(!seam.second || !angle.second || !matching.second)
    r.message = "the mesh has no \"e:on_seam\", \"f:frame_angle\" or \"e:matching\" map (run parameterize() first)";
  else
  {
    Seamless_space<SurfaceMesh> space;
    if(space.build(tm, seam.first, angle.first, matching.first) != OK)
      r.message = "the seamless space could not be rebuilt: " + space.message();
    else
    {
      auto grid = get(CGAL::dynamic_halfedge_property_t<typename boost::property_traits<CornerUVMap>::value_type>(), tm);
      r = compute_integer_grid_map(tm, space, uv, grid, options);
      if(r.ok)
      {
        const auto t0 = std::chrono::steady_clock::now();
        qr = extract_quads(tm, grid, quads);
        r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if(!qr.ok())
        {
          r.ok = false;
          r.message = "quad extraction: " + qr.message;
        }
      }
    }
  }
  if(!r.message.empty() && qr.ok() && qr.vertices == 0)
  {
    qr.status = Quad_extraction_status::Trace_failed;
    qr.message = "not extracted: " + r.message;
  }
  if(extraction != nullptr) *extraction = qr;
  return r;
}

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the results of `write_quads_of_seamless_map()`.
struct Quad_mesh_output
{
  Integer_grid_report grid;               ///< the quantization
  Quad_extraction_report extraction;      ///< the extraction
  Quad_quality_statistics quality;        ///< the quality of the quads
  /// returns a few lines for a program's output
  std::string summary() const
  {
    std::ostringstream s;
    s << "quads       h " << grid.quad_size << " (" << grid.attempts << " quantization" << (grid.attempts == 1 ? "" : "s")
      << ", " << grid.rounded << " rounded, " << grid.implied << " implied integer constraints): " << extraction.quads
      << " quads, " << extraction.vertices << " vertices, " << extraction.irregular_vertices.size()
      << " irregular, genus " << extraction.genus << (extraction.closed ? ", closed" : "")
      << (extraction.manifold ? ", manifold" : "") << ", " << grid.seconds << " s\n";
    if(extraction.quads > 0)
      s << "quality     mean |angle - 90| " << quality.mean_angle_deviation << " deg, within 10 deg "
        << quality.fraction_within_10_degrees << ", scaled Jacobian mean " << quality.mean_scaled_jacobian << " min "
        << quality.min_scaled_jacobian << ", edge length spread " << quality.edge_length_deviation << "\n";
    return s.str();
  }
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// `quad_mesh_from_seamless_map()`, the quality of the quads and `write_quad_mesh_obj()`: the
/// quad mesh of a seamless map computed by `parameterize()`, written to an OBJ file (only if
/// it is valid).
/// \return whether the file was written; `message` says why not
template <class SurfaceMesh, class CornerUVMap>
bool write_quads_of_seamless_map(const SurfaceMesh& tm, CornerUVMap uv, const std::string& filename,
                                 const Integer_grid_options& options, Quad_mesh_output& output, std::string& message)
{
  typedef typename boost::property_traits<typename boost::property_map<SurfaceMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  CGAL::Surface_mesh<Point_3> quads;
  output.grid = quad_mesh_from_seamless_map(tm, uv, quads, options, &output.extraction);
  if(!output.grid.ok)
  {
    message = output.grid.message;
    return false;
  }
  output.quality = quad_quality(quads);
  return write_quad_mesh_obj(filename, quads, &message) == OK;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_MAP_H
