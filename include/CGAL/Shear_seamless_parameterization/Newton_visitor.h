// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_VISITOR_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_VISITOR_H

#include <algorithm>
#include <functional>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

struct Newton_iteration;
struct Newton_report;

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The time of the phases of one Newton iteration, as a `NewtonVisitor` receives it.
struct Newton_iteration_times
{
  double hessian_seconds = 0.;      ///< element evaluation and assembly
  double solve_seconds = 0.;        ///< numeric factorization and solve
  double line_search_seconds = 0.;  ///< line search
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// The base of visitors of `Newton_optimizer::minimize()` and a model of `NewtonVisitor` that
/// does nothing: derive from it and override what you need (the calls are not virtual: the
/// optimizer is a template on the visitor type).
struct Newton_visitor
{
  /// called once the symbolic analysis of the Hessian's pattern is done (not when it was reused)
  void analysis_done(double /*seconds*/) {}
  /// called after every iteration with what it did and the time of its phases; return false
  /// to stop (`Newton_stop::Callback`: the result so far is kept, the report's code is `OK`)
  bool iteration_done(const Newton_iteration&, const Newton_iteration_times&) { return true; }
  /// called when the optimizer returns
  void finished(const Newton_report&) {}
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What `Newton_timing_visitor` collected.
struct Newton_timings
{
  double analysis_seconds = 0.;                   ///< symbolic analysis (0 if reused)
  std::vector<Newton_iteration_times> iterations;  ///< one entry per iteration

  /// returns the mean over the iterations (zeros without iterations)
  Newton_iteration_times mean() const
  {
    Newton_iteration_times m;
    for(const Newton_iteration_times& t : iterations)
    {
      m.hessian_seconds += t.hessian_seconds;
      m.solve_seconds += t.solve_seconds;
      m.line_search_seconds += t.line_search_seconds;
    }
    const double n = double((std::max<std::size_t>)(iterations.size(), 1));
    m.hessian_seconds /= n;
    m.solve_seconds /= n;
    m.line_search_seconds /= n;
    return m;
  }
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// A `NewtonVisitor` that collects the times of the phases (what the benchmark and the
/// programs report) and calls an optional callback after every iteration (return false to stop).
struct Newton_timing_visitor : Newton_visitor
{
  Newton_timings timings;  ///< what was collected
  /// called after every iteration (may be empty); return false to stop
  std::function<bool(const Newton_iteration&)> callback;

  /// creates it, with an optional callback
  explicit Newton_timing_visitor(std::function<bool(const Newton_iteration&)> f = {}) : callback(std::move(f)) {}

  /// records the analysis time
  void analysis_done(double seconds) { timings.analysis_seconds = seconds; }
  /// records the iteration's times and calls the callback
  bool iteration_done(const Newton_iteration& it, const Newton_iteration_times& t)
  {
    timings.iterations.push_back(t);
    return !callback || callback(it);
  }
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_VISITOR_H
