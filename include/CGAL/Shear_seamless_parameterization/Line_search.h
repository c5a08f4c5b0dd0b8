// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINE_SEARCH_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINE_SEARCH_H

#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// the smallest positive root of a s^2 + b s + c, +infinity if none (numerically stable roots)
inline double smallest_positive_root(double a, double b, double c)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if(!(scale > 0.)) return inf;
  if(std::abs(a) <= 1e-14 * scale)  // linear
    return (b < 0.) ? -c / b : inf;
  const double disc = b * b - 4. * a * c;
  if(disc < 0.) return inf;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (b + (b >= 0. ? sq : -sq));
  double r1 = q / a, r2 = (q != 0.) ? c / q : inf;
  double best = inf;
  if(r1 > 0. && r1 < best) best = r1;
  if(r2 > 0. && r2 < best) best = r2;
  return best;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// returns the largest `t` in (0, `t_max`] such that every face of `problem` keeps `det J > 0`
/// on the segment `x + s dx`, `s < t` (Smith and Schaefer 2015): the smallest positive root of
/// the quadratic `det(J + s D)` over the faces. The foldover-free line search of
/// `Newton_optimizer` starts at a fraction of it.
template <class TriangleMesh>
double max_injective_step(const Seamless_problem<TriangleMesh>& problem, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& dx, double t_max)
{
  double t = t_max;
  for(std::size_t i = 0; i < problem.face_count(); ++i)
  {
    const Eigen::Matrix2d J = problem.jacobian(i, x), D = problem.jacobian(i, dx);
    // det(J + s D) = c + b s + a s^2
    const double c = J.determinant();
    const double b = J(0, 0) * D(1, 1) + D(0, 0) * J(1, 1) - J(0, 1) * D(1, 0) - D(0, 1) * J(1, 0);
    const double a = D.determinant();
    const double r = internal::smallest_positive_root(a, b, c);
    if(r < t) t = r;
  }
  return t;
}

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What `backtracking_line_search()` found.
struct Line_search_result
{
  bool accepted = false;  ///< whether a step decreased the energy enough
  double step = 0.;       ///< the accepted step `t` (0 if none)
  double energy = 0.;     ///< the energy at `y + t p`
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Armijo backtracking along `p` from `y` for any model of `NewtonProblem`: the first of
/// `t0, t0/2, t0/4, ...` (at most `max_backtracks` trials) with
/// `E(y + t p) <= E(y) + armijo t g^T p`; then, if the full step `t = 1` was accepted and
/// `max_growth > 1`, the step is doubled while the energy keeps decreasing, up to `max_growth`
/// and `t_limit`.
/// \param problem a model of `NewtonProblem` (only its `energy()` is used)
/// \param e the energy at `y`
/// \param slope `g^T p` (negative for a descent direction)
/// \param y the start
/// \param p the direction
/// \param t0 the first step tried
/// \param armijo the sufficient-decrease constant
/// \param max_backtracks the largest number of trials
/// \param max_growth the largest step the growth may reach (1: no growth)
/// \param t_limit an upper bound of the grown step (the injective bound)
/// \param shrink_while_lower after the first accepted trial, go on halving the step while the
///        energy keeps decreasing, and take the lowest (for a first trial cut short by the
///        injective bound: it lies close to the barrier, where a barrier energy rises steeply)
template <class NewtonProblem>
Line_search_result backtracking_line_search(const NewtonProblem& problem, const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& p, double e, double slope, double t0,
                                            double armijo, int max_backtracks, double max_growth, double t_limit,
                                            bool shrink_while_lower = false)
{
  Line_search_result r;
  double t = t0, e_new = e;
  int k = 0;
  for(; k < max_backtracks; ++k, t *= 0.5)
  {
    e_new = problem.energy(y + t * p);
    if(e_new <= e + armijo * t * slope) { r.accepted = true; break; }
  }
  if(!r.accepted) return r;
  if(shrink_while_lower)
    for(++k; k < max_backtracks; ++k)
    {
      const double e2 = problem.energy(y + (0.5 * t) * p);
      if(!(e2 < e_new)) break;
      e_new = e2;
      t *= 0.5;
    }
  if(t == 1. && max_growth > 1.)
    for(double t2 = 2.; t2 <= max_growth && t2 <= t_limit; t2 *= 2.)
    {
      const double e2 = problem.energy(y + t2 * p);
      if(!(e2 < e_new)) break;
      e_new = e2;
      t = t2;
    }
  r.step = t;
  r.energy = e_new;
  return r;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINE_SEARCH_H
