// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H

#include <CGAL/Shear_seamless_parameterization/Energies/Untangling_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationLayout
/// Options of `compute_initial_layout()`.
struct Initial_layout_options
{
  int stiffening_rounds = 10;       ///< at most this many re-solves of the Poisson system with stiffened weights
  int max_untangling_rounds = 100;  ///< rounds of (decrease epsilon, a few Newton steps)
  int newton_steps_per_round = 4;   ///< Newton iterations per value of epsilon
  double lambda = 0.5;              ///< area weight of the untangling energy
};

/// \ingroup PkgShearSeamlessParameterizationLayout
/// What `compute_initial_layout()` did and found.
struct Initial_layout_statistics
{
  std::size_t flipped_after_poisson = 0;     ///< faces with `det J <= 0` after the Poisson solve
  std::size_t flipped_after_stiffening = 0;  ///< the same after the stiffening rounds
  int stiffening_rounds = 0;                 ///< Poisson re-solves with stiffened weights
  std::size_t flipped_after_untangling = 0;  ///< the same at the end (0 on success)
  int untangling_rounds = 0;                 ///< epsilon values used
  int untangling_newton_iterations = 0;      ///< Newton iterations over all rounds
  double poisson_seconds = 0.;               ///< Poisson assembly, factorization and solve
  double untangling_seconds = 0.;            ///< untangling
  double seam_residual = 0.;                 ///< seamlessness residual of the result
};

namespace internal {

// ||J - A||^2 (eq. 5): the quadratic energy of the field-aligned Poisson layout.
struct Frame_least_squares_energy
{
  double evaluate_face(const Eigen::Matrix2d& J, const Face_data& d, Eigen::Matrix<double, 4, 1>* g,
                       Eigen::Matrix4d* H) const
  {
    const Eigen::Matrix2d R = J - d.frame;
    if(g != nullptr) *g = 2. * vec(R);
    if(H != nullptr) *H = 2. * Eigen::Matrix4d::Identity();
    return R.squaredNorm();
  }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationLayout
/// computes an initial, locally injective seamless layout in the unknowns `y` of `problem`.
///
/// 1. Field-aligned Poisson layout: the minimizer of `sum_f A_f ||J_f - A_f||^2` (eq. 5, `A_f`
///    the target frame of face `f`: a rotation, so the UV area is of the order of the surface
///    area): one sparse SPD solve.
/// 2. If a face has `det J <= 0`: untangling with the barrier-free energy of Garanzha et al.
///    2021 (`Untangling_energy`), a few Newton steps per value of epsilon, epsilon decreased as
///    the map improves, until every face is positive.
/// The result satisfies the seam constraints exactly (it is `T y`).
/// \return `OK`, `ERROR_SOLVER_FAILED`, or `ERROR_FLIPPED_FACES` if untangling did not finish
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
Error_code compute_initial_layout(Seamless_problem<TriangleMesh>& problem, Eigen::VectorXd& y,
                                  const Initial_layout_options& options = Initial_layout_options(),
                                  Initial_layout_statistics* statistics = nullptr)
{
  typedef std::chrono::steady_clock Clock;
  Initial_layout_statistics st;
  auto t0 = Clock::now();
  // 1. Poisson: the energy is quadratic, so one Newton step from 0 is its minimizer. Then
  // local stiffening (Bommes et al. 2009): faces that fit their frame badly, flipped ones
  // above all, get a larger weight and the system is solved again (same pattern, a new
  // numeric factorization each round). This moves cone points back inside their stars,
  // which untangling alone (a local method) does not: see the closing note of the issue.
  Eigen::VectorXd x;
  {
    SolverTraits solver;
    bool analyzed = false;
    Eigen::VectorXd best_y;
    std::size_t best_flipped = std::numeric_limits<std::size_t>::max();
    for(int round = 0; round <= options.stiffening_rounds; ++round)
    {
      Eigen::VectorXd zero = Eigen::VectorXd::Zero(Eigen::Index(problem.dimension())), g, p;
      typename Seamless_problem<TriangleMesh>::Matrix H;
      problem.evaluate(internal::Frame_least_squares_energy(), zero, g, H, 0.);
      if(!analyzed && !solver.analyze_pattern(H)) return ERROR_SOLVER_FAILED;
      analyzed = true;
      if(!solver.factorize(H) || !solver.solve(-g, p)) return ERROR_SOLVER_FAILED;
      x = problem.x(p);
      const std::size_t flipped = problem.flipped_faces(x);
      if(round == 0) st.flipped_after_poisson = flipped;
      if(flipped < best_flipped) { best_flipped = flipped; best_y = p; }
      if(flipped == 0 || round == options.stiffening_rounds) break;
      st.stiffening_rounds = round + 1;
      // flipped faces weigh twice as much each round, badly fitted ones a little more
      for(std::size_t i = 0; i < problem.face_count(); ++i)
      {
        const Eigen::Matrix2d J = problem.jacobian(i, x);
        const double misfit = (J - problem.data(i).frame).squaredNorm();
        const double factor = (J.determinant() > 0.) ? 1. + (std::min)(misfit, 1.) : 2.;
        problem.set_stiffness(i, problem.stiffness(i) * factor);
      }
    }
    y = best_y;
    x = problem.x(y);
    st.flipped_after_stiffening = best_flipped;
    problem.reset_stiffness();
  }
  st.poisson_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // 2. Untangling.
  t0 = Clock::now();
  std::size_t flipped = st.flipped_after_stiffening;
  if(flipped > 0)
  {
    auto min_det = [&](const Eigen::VectorXd& xx) {
      double m = std::numeric_limits<double>::infinity();
      for(std::size_t i = 0; i < problem.face_count(); ++i) m = (std::min)(m, problem.jacobian(i, xx).determinant());
      return m;
    };
    double d_min = min_det(x);
    double mu = 0.1;
    double eps = (d_min < mu) ? 2. * std::sqrt(mu * (mu - d_min)) : 1e-8;
    Newton_options nopt;
    nopt.foldover_free = false;
    nopt.max_iterations = options.newton_steps_per_round;
    nopt.gradient_tolerance = 1e-12;
    nopt.energy_tolerance = 0.;
    Newton_optimizer<Weighted_sum<Untangling_energy>, SolverTraits> newton(nopt);
    double e_prev = -1.;
    for(int round = 1; round <= options.max_untangling_rounds && flipped > 0; ++round)
    {
      const Weighted_sum<Untangling_energy> E({1.}, Untangling_energy(eps, options.lambda));
      // stop as soon as no face is flipped: the barrier optimization takes over from there
      const Newton_report r = newton.minimize(problem, E, y, [&](const Newton_iteration&) {
        ++st.untangling_newton_iterations;
        return problem.flipped_faces(problem.x(y)) > 0;
      });
      if(r.code != OK) return r.code;
      st.untangling_rounds = round;
      x = problem.x(y);
      flipped = problem.flipped_faces(x);
      d_min = min_det(x);
      // epsilon update of Garanzha et al.: chi(d_min, eps_new) = mu = (1 - sigma) chi(d_min, eps)
      const double sigma = (e_prev > 0.) ? (std::max)(1. - r.final_energy / e_prev, 0.1) : 0.1;
      e_prev = r.final_energy;
      mu = (1. - sigma) * Untangling_energy::chi(d_min, eps);
      eps = (d_min < mu) ? 2. * std::sqrt(mu * (mu - d_min)) : 1e-12 * eps;
    }
  }
  st.untangling_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  st.flipped_after_untangling = flipped;
  st.seam_residual = problem.space().seam_residual(x);
  if(statistics != nullptr) *statistics = st;
  return flipped == 0 ? OK : ERROR_FLIPPED_FACES;
}

/// \ingroup PkgShearSeamlessParameterizationLayout
/// What `check_layout()` found.
struct Layout_check
{
  std::size_t flipped_faces = 0;         ///< UV triangles not strictly counterclockwise (exact predicate)
  std::size_t angle_sum_failures = 0;    ///< interior vertices whose UV angle sum is not 2 pi (1 - index/4)
  double max_angle_sum_error = 0.;       ///< largest deviation of an interior vertex's angle sum, radians
};

/// \ingroup PkgShearSeamlessParameterizationLayout
/// checks a layout: every UV triangle counterclockwise by the exact orientation predicate of
/// `CGAL::Epick`, and at every interior vertex the sum of its UV corner angles equal to
/// `2 pi (1 - index/4)` (up to `1e-6`). `det J > 0` alone misses vertices whose faces wrap
/// around them more than once.
/// \tparam VertexIndexMap a `ReadablePropertyMap` from vertices to `int` (cone indices)
template <class TriangleMesh, class VertexIndexMap>
Layout_check check_layout(const TriangleMesh& tm, const Seamless_problem<TriangleMesh>& problem,
                          const Eigen::VectorXd& x, VertexIndexMap cone_index)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  Layout_check c;
  const auto& space = problem.space();
  auto uv = [&](std::size_t w) { return Epick::Point_2(x[Eigen::Index(2 * w)], x[Eigen::Index(2 * w + 1)]); };
  for(std::size_t i = 0; i < problem.face_count(); ++i)
  {
    const auto& w = problem.wedges(i);
    if(CGAL::orientation(uv(w[0]), uv(w[1]), uv(w[2])) != CGAL::LEFT_TURN) ++c.flipped_faces;
  }
  for(auto v : vertices(tm))
  {
    if(is_border(v, tm)) continue;
    double sum = 0.;
    for(auto h : CGAL::halfedges_around_target(v, tm))
    {
      // corner at v = target(h) in face(h); its neighbours in the face
      const Epick::Point_2 p = uv(space.wedge(h)), a = uv(space.wedge(prev(h, tm))), b = uv(space.wedge(next(h, tm)));
      const double ux = b.x() - p.x(), uy = b.y() - p.y(), vx = a.x() - p.x(), vy = a.y() - p.y();
      sum += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);  // signed angle from (next) to (prev)
    }
    const double expected = 2. * M_PI * (1. - get(cone_index, v) / 4.);
    const double err = std::abs(sum - expected);
    c.max_angle_sum_error = (std::max)(c.max_angle_sum_error, err);
    if(err > 1e-6) ++c.angle_sum_failures;
  }
  return c;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H
