// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_OPTIMIZER_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_OPTIMIZER_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Line_search.h>
#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>
#include <CGAL/Shear_seamless_parameterization/Newton_visitor.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/internal/psd_projection.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// A principal block of the (lower-triangular) Hessian: the rows and columns of the active
// unknowns, factorized by its own instance of the solver traits; the Newton direction is zero
// outside the block. The block's pattern is analyzed at the first solve after `init()`.
template <class SolverTraits>
class Active_block
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;

  void init(const std::vector<Eigen::Index>& active, Eigen::Index dimension)
  {
    m_local.assign(std::size_t(dimension), -1);
    m_active = active;
    // ascending, so the block of the lower triangle is the lower triangle of the block
    std::sort(m_active.begin(), m_active.end());
    m_active.erase(std::unique(m_active.begin(), m_active.end()), m_active.end());
    for(std::size_t k = 0; k < m_active.size(); ++k) m_local[std::size_t(m_active[k])] = Eigen::Index(k);
    m_analyzed = false;
  }

  bool solve(const Matrix& H, const Eigen::VectorXd& g, Eigen::VectorXd& p)
  {
    const Eigen::Index n = Eigen::Index(m_active.size());
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd b(n);
    for(Eigen::Index k = 0; k < n; ++k)
    {
      const Eigen::Index c = m_active[std::size_t(k)];
      b[k] = -g[c];
      for(Matrix::InnerIterator it(H, c); it; ++it)
        if(m_local[std::size_t(it.row())] >= 0) t.emplace_back(m_local[std::size_t(it.row())], k, it.value());
    }
    Matrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    if(!m_analyzed)
    {
      if(!m_solver.analyze_pattern(A)) return false;
      m_analyzed = true;
    }
    Eigen::VectorXd q;
    if(!m_solver.factorize(A) || !m_solver.solve(b, q)) return false;
    p.setZero(H.rows());
    for(Eigen::Index k = 0; k < n; ++k) p[m_active[std::size_t(k)]] = q[k];
    return true;
  }

private:
  std::vector<Eigen::Index> m_local, m_active;
  SolverTraits m_solver;
  bool m_analyzed = false;
};

// A copy of a sparsity pattern, to tell whether a new one is the same (then its symbolic
// analysis is reused) by comparing it entry by entry, not by address.
class Pattern_signature
{
public:
  bool empty() const { return m_rows < 0; }
  void clear() { m_rows = -1; m_outer.clear(); m_inner.clear(); }
  void set(const Eigen::SparseMatrix<double>& A)
  {
    m_rows = A.rows();
    m_outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
    m_inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }
  bool same(const Eigen::SparseMatrix<double>& A) const
  {
    return A.isCompressed() && m_rows == A.rows() && Eigen::Index(m_outer.size()) == A.outerSize() + 1 &&
           std::equal(m_outer.begin(), m_outer.end(), A.outerIndexPtr()) &&
           Eigen::Index(m_inner.size()) == A.nonZeros() && std::equal(m_inner.begin(), m_inner.end(), A.innerIndexPtr());
  }

private:
  Eigen::Index m_rows = -1;
  std::vector<int> m_outer, m_inner;
};

// Keeps one unknown of the Newton system fixed: its gradient entry and the off-diagonal
// entries of its row and column are zeroed in place (the pattern, and so the solver's analysis,
// stays), so the direction's entry is 0. A scale-invariant energy is constant along the ray
// through `y`; fixing the largest |y_k| picks one point per ray, and the exact Hessian of the
// restricted problem is nonsingular at a minimum, where the full one is not (H y = -g = 0).
class Pinned_unknown
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  void set(Eigen::Index k) { m_k = k; m_positions.clear(); m_diagonal = -1; }
  Eigen::Index index() const { return m_k; }
  void apply(Matrix& H, Eigen::VectorXd& g)
  {
    if(m_k < 0) return;
    apply(H);
    g[m_k] = 0.;
  }
  // the matrix only (a second Hessian of the same gradient)
  void apply(Matrix& H)
  {
    if(m_k < 0) return;
    if(m_positions.empty() || m_nonzeros != H.nonZeros()) locate(H);
    double* values = H.valuePtr();
    for(Eigen::Index q : m_positions) values[q] = 0.;
    if(m_diagonal >= 0 && !(values[m_diagonal] > 0.)) values[m_diagonal] = 1.;
  }

private:
  void locate(const Matrix& H)
  {
    m_positions.clear();
    m_diagonal = -1;
    m_nonzeros = H.nonZeros();
    const auto* outer = H.outerIndexPtr();
    const auto* inner = H.innerIndexPtr();
    for(Eigen::Index j = 0; j < H.outerSize(); ++j)
      for(auto q = outer[j]; q < outer[j + 1]; ++q)
        if(j == m_k || inner[q] == m_k)
        {
          if(j == m_k && inner[q] == m_k) m_diagonal = q;
          else m_positions.push_back(q);
        }
  }

  Eigen::Index m_k = -1, m_diagonal = -1, m_nonzeros = -1;
  std::vector<Eigen::Index> m_positions;
};

// whether a NewtonProblem evaluates the filtered and the exact Hessian in one pass (optional)
template <class P, class = void>
struct has_evaluate_with_exact : std::false_type {};
template <class P>
struct has_evaluate_with_exact<P, std::void_t<decltype(std::declval<P&>().evaluate_with_exact(
                                      std::declval<const Eigen::VectorXd&>(), std::declval<Eigen::VectorXd&>(),
                                      std::declval<typename P::Matrix&>(), std::declval<typename P::Matrix&>(),
                                      Eigenvalue_filter::Clamp, 0.))>> : std::true_type {};

// whether a NewtonProblem tells that its energy is scale invariant (an optional member)
template <class P, class = void>
struct has_scale_invariance : std::false_type {};
template <class P>
struct has_scale_invariance<P, std::void_t<decltype(std::declval<const P&>().scale_invariant())>> : std::true_type {};

// a visitor that forwards to a callback (the Callback overloads of minimize())
struct Callback_visitor : Newton_visitor
{
  const std::function<bool(const Newton_iteration&)>& callback;
  explicit Callback_visitor(const std::function<bool(const Newton_iteration&)>& f) : callback(f) {}
  bool iteration_done(const Newton_iteration& it, const Newton_iteration_times&) { return !callback || callback(it); }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Options of `Newton_optimizer`.
struct Newton_options
{
  int max_iterations = 100;            ///< iteration limit
  /// stop when `|grad E| <= tol * |grad E_0|` (relative to the gradient at the start, so that
  /// the rule does not depend on the units of the mesh: the gradient in `y` scales like 1/length)
  double gradient_tolerance = 1e-6;
  /// stop when the energy decrease is at most `tol * |E|` and so is the decrease the quadratic
  /// model predicts for the full step (half the Newton decrement)
  double energy_tolerance = 1e-9;
  double step_tolerance = 1e-9;        ///< stop when the UV change is at most `tol * |x|`
  bool foldover_free = true;           ///< restrict steps so no face's `det J` reaches 0
  double injective_step_fraction = 0.9;  ///< start the line search at this fraction of the injective bound
  double armijo = 1e-4;                ///< sufficient decrease constant
  int max_backtracks = 50;             ///< halvings of the step before giving up
  double regularization = 1e-9;        ///< relative diagonal regularization of the Hessian
  /// how the element Hessians are made PSD; `Clamp` (the default) is projected Newton as in
  /// the paper
  Hessian_projection projection = Hessian_projection::Clamp;
  /// with `Hessian_projection::Adaptive`: the next iteration uses `Absolute` when the
  /// accepted step's actual energy decrease is below this fraction of the decrease the
  /// quadratic model predicted (`Newton_iteration::model_ratio`), `Clamp` otherwise; with
  /// `Hessian_projection::Exact_when_definite`: the next iteration tries the exact Hessian
  /// when the ratio is at least this
  double adaptive_projection_ratio = 0.5;
  /// when larger than 1: after a full step is accepted, the step is doubled while the energy
  /// keeps decreasing, up to this multiple of the Newton step (and within the injective
  /// bound). The projection adds curvature along directions where the true energy is nearly
  /// flat; there the full projected-Newton step is much too short. 1 (the default): off
  double max_step_growth = 1.;
  /// for a scale-invariant problem (the optional `NewtonProblem::scale_invariant()` returns
  /// true, e.g. MIPS + shear or smoothness + shear): keep the unknown of largest magnitude
  /// fixed, which fixes the map's scale. Such an energy is constant along the ray through
  /// `y`, so its Hessian is singular there at the minimum: with the scale free, the Newton step
  /// drifts along the ray and the exact Hessian is never positive definite
  bool fix_scale = true;
  /// with `Hessian_projection::Preconditioned_exact`: at most this many conjugate-gradient
  /// iterations per Newton iteration
  int cg_max_iterations = 20;
  /// with `Hessian_projection::Preconditioned_exact`: the conjugate gradients stop at a residual
  /// `|r| <= min(cg_forcing, sqrt(|g| / |g0|)) |g|` (superlinear convergence, Eisenstat and
  /// Walker 1996)
  double cg_forcing = 0.1;
  /// with `Hessian_projection::Preconditioned_exact`: how the element Hessians of the
  /// preconditioner (the factorized matrix, whose direction starts the conjugate gradients) are
  /// made PSD for a problem that is not scale invariant: `Clamp`, `Absolute`, or `Adaptive`
  /// (`Absolute` while the last step's model ratio is below `adaptive_projection_ratio`, as
  /// with `Hessian_projection::Adaptive`)
  Hessian_projection cg_preconditioner = Hessian_projection::Clamp;
  /// the same for a scale-invariant problem (the optional `NewtonProblem::scale_invariant()`
  /// returns true: MIPS, smoothness, with or without shear). Measured on 22 shared meshes from
  /// the pipeline's start (design note 34): `Absolute` cuts the iterations of MIPS + shear
  /// (median 15.5 -> 13, max 59 -> 47) and smoothness + shear (median 17 -> 12.5, max 48 ->
  /// 30); for symmetric Dirichlet + shear `Clamp` is better (median 9.5 against 11): clamped
  /// eigenvalues give near-zero curvature along directions where MIPS's barrier is close,
  /// and the step runs into the injectivity bound
  Hessian_projection scale_invariant_cg_preconditioner = Hessian_projection::Absolute;
  /// with `Hessian_projection::Preconditioned_exact` and `foldover_free`: the conjugate
  /// gradients also stop before an iterate whose full step the injective bound
  /// (`NewtonProblem::max_step()`) cuts, and cuts more than the previous iterate's, and keep
  /// the previous one. The exact Hessian's quadratic model does not see a barrier energy rise
  /// near a flip; refined past that point the direction runs into the bound and the line
  /// search takes tiny steps. Measured on the 28 shared meshes from the pipeline's start
  /// (design note 41): MIPS + shear median 13 -> 11.5 iterations, 402 -> 390 in all
  bool cg_stop_at_injective_bound = true;
  /// with `foldover_free`: when the injective bound cuts the first step of the line search
  /// below 1, the step goes on halving after the first accepted one while the energy keeps
  /// decreasing (`backtracking_line_search()`'s `shrink_while_lower`): a barrier energy rises
  /// steeply near the bound, and the first acceptable step can be far above the lowest one
  bool shrink_cut_steps = false;
  /// with `Hessian_projection::Preconditioned_exact` (the whole system: not in the untangling's
  /// active-set block solves, which do no conjugate gradients), when larger than 1: where the conjugate
  /// gradients meet negative curvature of the exact Hessian after their first iteration (at
  /// iterate `x`, along the search direction `d`), a second direction goes on from `x` along
  /// `d` to `|x + tau d| = cg_negative_curvature_extension |x|` (the exact model decreases
  /// without bound along `d`: Steihaug's step to the boundary of a trust region of that
  /// radius); the line search runs along both and the iteration keeps the lower energy
  /// (`Newton_iteration::negative_curvature_step`). The slow tails of the pipeline's runs are
  /// iterations whose CG stopped at negative curvature after one iteration: the step along the
  /// projected direction alone then moves little along the directions where the energy bends
  /// down. Measured on the 28 shared meshes from the pipeline's start (design note 52, factor 4):
  /// iso + shear median 10 -> 9, max 28 -> 20 iterations; MIPS + shear max 53 -> 47, 403 -> 378 in
  /// all. Costs a second line search in such iterations. 0 (the default): off
  double cg_negative_curvature_extension = 0.;
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What one Newton iteration did.
struct Newton_iteration
{
  int iteration = 0;            ///< iteration number, from 1
  double energy = 0.;           ///< energy after the step
  double gradient_norm = 0.;    ///< gradient norm before the step
  double step = 0.;             ///< accepted step length (1 = full Newton step)
  double max_step = 0.;         ///< injective bound of the step (infinity without the foldover-free search)
  /// the Newton decrement `-g^T p = g^T H^-1 g` of the step's direction `p` (with the
  /// projected, regularized Hessian `H`): twice the decrease the quadratic model predicts
  /// for the full step
  double newton_decrement = 0.;
  /// actual energy decrease over the decrease predicted by the quadratic model for the
  /// accepted step `t p` (`-t g^T p (1 - t/2)`); near 1 where the model is accurate
  double model_ratio = 0.;
  /// whether the element Hessians were projected with absolute eigenvalues this iteration
  bool absolute_projection = false;
  /// whether the step used the exact (unprojected, positive definite) Hessian
  bool exact_hessian = false;
  /// whether the exact Hessian was tried (`Hessian_projection::Exact_when_definite`); tried
  /// but not used: it was not positive definite, and its factorization was wasted
  bool exact_hessian_tried = false;
  /// conjugate-gradient iterations on the exact Hessian (`Hessian_projection::Preconditioned_exact`)
  int cg_iterations = 0;
  /// whether the conjugate gradients stopped before an iterate whose full step the injective
  /// bound cut more than the previous one's (`Newton_options::cg_stop_at_injective_bound`)
  bool cg_stopped_at_injective_bound = false;
  /// whether the conjugate gradients stopped at negative (or zero) curvature of the exact
  /// Hessian, in their first iteration (the step is then the projected direction) or later
  bool cg_negative_curvature = false;
  /// whether the step went along the direction extended along that negative curvature (it
  /// ended lower than the CG iterate's; `Newton_options::cg_negative_curvature_extension`);
  /// `newton_decrement` stays that of the CG iterate
  bool negative_curvature_step = false;
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Why `Newton_optimizer::minimize()` stopped (`Newton_report::stop`); the criteria of
/// `Newton_options` are all relative, so none depends on the units of the mesh.
enum class Newton_stop
{
  None,              ///< not run
  Gradient_norm,     ///< `|grad E| <= gradient_tolerance |grad E_0|`
  Energy_change,     ///< the energy decreased by at most `energy_tolerance |E|`, and the model predicts as little

  Step_size,         ///< the UVs changed by at most `step_tolerance |x|`
  Iteration_limit,   ///< `max_iterations` iterations done (also when it is 0)
  Callback,          ///< the visitor (or callback) asked to stop
  Line_search,       ///< no step of the line search decreased the energy enough
  Solver_failed,     ///< the symbolic analysis or a factorization failed
  Infinite_start     ///< the start has infinite energy (a flipped face, for barrier energies)
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// What `Newton_optimizer::minimize()` did.
struct Newton_report
{
  Error_code code = OK;               ///< `OK` or what failed
  int iterations = 0;                 ///< iterations done
  double initial_energy = 0.;         ///< energy at the start
  double final_energy = 0.;           ///< energy at the end
  double total_seconds = 0.;          ///< total time (the phases' times go to the visitor)
  std::vector<Newton_iteration> history;  ///< one entry per iteration
  Newton_stop stop = Newton_stop::None;   ///< which criterion stopped it
  const char* stop_reason = "";       ///< why it stopped, a phrase naming the criterion of `stop`
  /// the unknown kept fixed to fix the scale (`Newton_options::fix_scale`), -1 if none
  Eigen::Index pinned_unknown = -1;
};

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// Projected Newton (Teran et al. 2005) over the unknowns of any model of `NewtonProblem`
/// (`Seamless_objective`: an energy over a `Seamless_problem`), with the foldover-free line
/// search of Smith and Schaefer 2015 and Armijo backtracking.
///
/// Per iteration: the problem's gradient and PSD-projected Hessian in its fixed pattern (for a
/// `Seamless_objective`: element gradients and J-space Hessians from the energy, pulled back
/// and scattered); one numeric factorization by the solver traits (the symbolic analysis is
/// done by `analyze()`, explicitly or at the first `minimize()`, and reused as long as the
/// pattern is the same, compared entry by entry); the Newton direction; the largest step before
/// some face's `det J` reaches zero (`NewtonProblem::max_step()`); backtracking until the
/// energy decreases enough. Starting from a locally injective map, every iterate is locally
/// injective. Progress, the phases' times and cancellation go through a `NewtonVisitor`.
/// \tparam Energy a model of `SeamlessEnergy`, a `Weighted_sum` of such models, or a user's
///         energy: what the `Seamless_problem` overloads of `minimize()` bind to the problem
///         (with `Seamless_objective`); the generic overload takes any `NewtonProblem`
/// \tparam SolverTraits a model of `NewtonSolverTraits`, used for every factorization
///         (the local untangling's blocks included)
template <class Energy, class SolverTraits = Default_solver_traits>
class Newton_optimizer
{
public:
  /// called after every iteration; return false to stop
  typedef std::function<bool(const Newton_iteration&)> Callback;

  /// creates it with options (the solver is default-constructed: factorizations do not copy)
  explicit Newton_optimizer(const Newton_options& options = Newton_options()) : m_options(options) {}

  /// returns the solver
  SolverTraits& solver() { return m_solver; }

  /// returns the options
  Newton_options& options() { return m_options; }

  /// a diagnostic hook (may be empty): called every iteration with `y`, the gradient and the
  /// Newton direction, after the solve and before the line search
  typedef std::function<void(const Eigen::VectorXd& y, const Eigen::VectorXd& g, const Eigen::VectorXd& p)> Direction_observer;
  /// sets the diagnostic hook
  void set_direction_observer(const Direction_observer& f) { m_direction_observer = f; }

  /// does the symbolic analysis of `pattern` (the lower triangle of the Hessian) with the
  /// solver traits, for the `minimize()` calls that follow on problems of this pattern;
  /// returns false if it failed
  bool analyze(const Eigen::SparseMatrix<double>& pattern)
  {
    m_pattern.clear();
    if(!m_solver.analyze_pattern(pattern)) return false;
    m_pattern.set(pattern);
    return true;
  }
  /// returns whether an analysis of `pattern` (the same pattern, entry by entry) is held
  bool is_analyzed(const Eigen::SparseMatrix<double>& pattern) const { return !m_pattern.empty() && m_pattern.same(pattern); }
  /// drops the analysis: the next `minimize()` redoes it
  void forget_analysis() { m_pattern.clear(); }

  /// minimizes `E` over the unknowns `y` of `problem` (bound by a `Seamless_objective`),
  /// starting from `y` (which must have finite energy, i.e. be locally injective for barrier
  /// energies), and writes the result into `y`; `callback` (may be empty) is called after
  /// every iteration, return false to stop. See the generic overload for `active`.
  template <class TriangleMesh>
  Newton_report minimize(const Seamless_problem<TriangleMesh>& problem, const Energy& E, Eigen::VectorXd& y,
                         const Callback& callback = Callback(), const std::vector<Eigen::Index>* active = nullptr)
  {
    internal::Callback_visitor visitor(callback);
    return minimize(problem, E, y, visitor, active);
  }

  /// same with a `NewtonVisitor`
  template <class TriangleMesh, class Visitor,
            class = std::enable_if_t<!std::is_convertible<Visitor&, const Callback&>::value>>
  Newton_report minimize(const Seamless_problem<TriangleMesh>& problem, const Energy& E, Eigen::VectorXd& y,
                         Visitor& visitor, const std::vector<Eigen::Index>* active = nullptr)
  {
    Seamless_objective<TriangleMesh, Energy> objective(problem, E);
    return minimize(objective, y, visitor, active);
  }

  /// minimizes the energy of `problem`, a model of `NewtonProblem`, over its unknowns `y`,
  /// starting from `y` (finite energy), and writes the result into `y`. The visitor is told
  /// of the analysis, of every iteration (it may stop the run) and of the end.
  ///
  /// With `active` not null, only the listed entries of `y` move (a block of the Newton
  /// system: the Hessian's rows and columns of `active`, factorized by an instance of the
  /// solver traits of its own); the others stay fixed. Used to untangle a few faces without
  /// factorizing the whole system.
  template <class NewtonProblem, class Visitor = Newton_visitor>
  Newton_report minimize(NewtonProblem& problem, Eigen::VectorXd& y, Visitor&& visitor = Visitor(),
                         const std::vector<Eigen::Index>* active = nullptr)
  {
    typedef std::chrono::steady_clock Clock;
    auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    const auto t_start = Clock::now();
    Newton_report report;
    auto finish = [&]() {
      report.total_seconds = seconds(t_start);
      visitor.finished(report);
      return report;
    };
    Eigen::VectorXd g;
    typename NewtonProblem::Matrix H, H_exact;
    internal::Active_block<SolverTraits> block;
    if(active != nullptr) block.init(*active, Eigen::Index(problem.dimension()));
    // the symbolic analysis, unless one of the same pattern is held (the untangling rounds
    // reuse it: METIS analysis costs about one factorization)
    if(active == nullptr && !is_analyzed(problem.pattern()))
    {
      const auto t0 = Clock::now();
      if(!analyze(problem.pattern()))
      {
        report.code = ERROR_SOLVER_FAILED;
        set_stop(report, Newton_stop::Solver_failed, "the symbolic analysis of the Hessian failed");
        return finish();
      }
      visitor.analysis_done(seconds(t0));
    }
    double e = problem.energy(y);
    report.initial_energy = report.final_energy = e;
    if(!(e < std::numeric_limits<double>::infinity()))
    {
      report.code = ERROR_FLIPPED_FACES;
      set_stop(report, Newton_stop::Infinite_start, "the start has infinite energy");
      return finish();
    }
    if(m_options.max_iterations <= 0)
      set_stop(report, Newton_stop::Iteration_limit, "iteration limit (max_iterations = 0)");
    internal::Pinned_unknown pin;
    if constexpr(internal::has_scale_invariance<std::decay_t<NewtonProblem>>::value)
      if(active == nullptr && m_options.fix_scale && problem.scale_invariant() && y.size() > 0)
      {
        Eigen::Index k = 0;
        y.cwiseAbs().maxCoeff(&k);
        pin.set(k);
      }
    report.pinned_unknown = pin.index();
    const bool refine = m_options.projection == Hessian_projection::Preconditioned_exact && active == nullptr;
    bool have_exact = false;  // H_exact holds the exact Hessian of this iteration
    auto evaluate = [&](Eigenvalue_filter f, double reg) {
      have_exact = false;
      if constexpr(internal::has_evaluate_with_exact<std::decay_t<NewtonProblem>>::value)
        if(refine && f != Eigenvalue_filter::None)
        {
          problem.evaluate_with_exact(y, g, H, H_exact, f, reg);
          pin.apply(H_exact);
          have_exact = true;
        }
      if(!have_exact) problem.evaluate(y, g, H, f, reg);
      pin.apply(H, g);
    };
    double g0 = -1.;
    const Hessian_projection mode = m_options.projection;
    // the projection of the factorized matrix: the mode's, or with Preconditioned_exact the
    // preconditioner's
    bool scale_invariant = false;
    if constexpr(internal::has_scale_invariance<std::decay_t<NewtonProblem>>::value) scale_invariant = problem.scale_invariant();
    const Hessian_projection factorized =
        mode != Hessian_projection::Preconditioned_exact ? mode
        : scale_invariant                                 ? m_options.scale_invariant_cg_preconditioner
                                                          : m_options.cg_preconditioner;
    bool absolute = factorized == Hessian_projection::Absolute || factorized == Hessian_projection::Adaptive;
    // Exact_when_definite: the exact Hessian is tried after a step the model predicted well (or
    // that grew beyond the Newton step). Measured: waiting after a failed attempt (an indefinite
    // Hessian, one factorization wasted) saves fewer factorizations than it costs iterations
    bool want_exact = false;
    for(int it = 1; it <= m_options.max_iterations; ++it)
    {
      Newton_iteration rec;
      Newton_iteration_times times;
      rec.iteration = it;
      auto t0 = Clock::now();
      rec.absolute_projection = absolute;
      const Eigenvalue_filter filter = absolute ? Eigenvalue_filter::Absolute : Eigenvalue_filter::Clamp;
      Eigen::VectorXd p, extended;  // extended: see Newton_options::cg_negative_curvature_extension
      auto solve = [&]() { return active != nullptr ? block.solve(H, g, p) : (m_solver.factorize(H) && m_solver.solve(-g, p)); };
      bool ok = false;
      double exact_solve_seconds = 0.;
      const bool try_exact = want_exact;
      if(try_exact)
      {
        evaluate(Eigenvalue_filter::None, m_options.regularization);
        const auto t1 = Clock::now();
        // the factorizations of this package's solver traits fail on indefinite matrices
        ok = solve() && g.dot(p) < 0.;
        exact_solve_seconds = seconds(t1);
        rec.exact_hessian = ok;
        rec.exact_hessian_tried = true;
      }
      if(!ok) evaluate(filter, m_options.regularization);
      times.hessian_seconds = seconds(t0) - exact_solve_seconds;
      rec.gradient_norm = g.norm();
      if(g0 < 0.) g0 = rec.gradient_norm;
      // relative to the first gradient: |g| scales like 1/length, an absolute floor would stop
      // large meshes at once (and 0 <= 0 stops at an exact critical point)
      if(rec.gradient_norm <= m_options.gradient_tolerance * g0)
      {
        set_stop(report, Newton_stop::Gradient_norm, "relative gradient norm (|g| <= gradient_tolerance |g0|)");
        break;
      }
      t0 = Clock::now();
      if(!ok) ok = solve();
      for(double reg = 1e-6; !ok && reg < 1.; reg *= 100.)  // rare: numerically indefinite
      {
        evaluate(filter, reg);
        ok = solve();
      }
      times.solve_seconds = seconds(t0) + exact_solve_seconds;
      if(!ok)
      {
        report.code = ERROR_SOLVER_FAILED;
        set_stop(report, Newton_stop::Solver_failed, "factorization failed");
        break;
      }
      if(refine)
      {
        // refine the clamped direction towards the exact Newton step by conjugate gradients on
        // the exact Hessian, preconditioned by the clamped Hessian's factorization (held by the
        // solver): no second factorization
        const auto t1 = Clock::now();
        if(!have_exact)  // a problem without evaluate_with_exact(): a second evaluation
        {
          Eigen::VectorXd g_exact;
          problem.evaluate(y, g_exact, H_exact, Eigenvalue_filter::None, m_options.regularization);
          pin.apply(H_exact);
        }
        const double hessian_part = seconds(t1);
        times.hessian_seconds += hessian_part;
        const double eta = (std::min)(m_options.cg_forcing, std::sqrt(rec.gradient_norm / g0));
        if(m_options.foldover_free && m_options.cg_stop_at_injective_bound)
        {
          // the injective bound of a full step along an iterate, capped where it no longer cuts
          const double uncut = 1. / m_options.injective_step_fraction;
          rec.cg_iterations = preconditioned_cg(H_exact, g, eta, p, rec.exact_hessian,
                                                [&](const Eigen::VectorXd& d) { return problem.max_step(y, d, uncut); }, uncut,
                                                &rec.cg_stopped_at_injective_bound, &rec.cg_negative_curvature, &extended);
        }
        else
          rec.cg_iterations = preconditioned_cg(H_exact, g, eta, p, rec.exact_hessian, {}, 1., nullptr,
                                                &rec.cg_negative_curvature, &extended);
        times.solve_seconds += seconds(t1) - hessian_part;
      }
      // (the observer sees the CG iterate, not the extension along negative curvature)
      if(m_direction_observer) m_direction_observer(y, g, p);
      t0 = Clock::now();
      // the foldover-free line search along a direction d: its injective bound and the result
      auto search = [&](const Eigen::VectorXd& d, double& bound) {
        const double inf = std::numeric_limits<double>::infinity();
        bound = m_options.foldover_free ? problem.max_step(y, d, inf) : inf;
        const double t_first = m_options.foldover_free ? (std::min)(1., m_options.injective_step_fraction * bound) : 1.;
        return backtracking_line_search(problem, y, d, e, g.dot(d), t_first, m_options.armijo, m_options.max_backtracks,
                                        m_options.max_step_growth,
                                        m_options.foldover_free ? m_options.injective_step_fraction * bound : inf,
                                        m_options.shrink_cut_steps && m_options.foldover_free && t_first < 1.);
      };
      double slope = g.dot(p);
      rec.newton_decrement = -slope;
      double extension_curvature = std::numeric_limits<double>::quiet_NaN();  // set if the extension is taken
      Line_search_result ls = search(p, rec.max_step);
      if(refine && extended.size() == p.size() && g.dot(extended) < 0.)
      {
        // the direction extended along the negative curvature the CG met: kept if lower
        double bound = 0.;
        const Line_search_result lq = search(extended, bound);
        if(lq.accepted && (!ls.accepted || lq.energy < ls.energy))
        {
          ls = lq;
          p = extended;
          slope = g.dot(p);
          rec.max_step = bound;
          rec.negative_curvature_step = true;
          // p^T H p for the model ratio: along the extension the exact Hessian's curvature is
          // not -g^T p (the CG iterates' property the ratio's formula assumes)
          extension_curvature = p.dot(H_exact.template selfadjointView<Eigen::Lower>() * p);
        }
      }
      times.line_search_seconds = seconds(t0);
      if(!ls.accepted) { set_stop(report, Newton_stop::Line_search, "line search found no decrease"); break; }
      const double t = ls.step;
      const double e_new = ls.energy;
      const double y_norm = problem.change_norm(y), step_norm = problem.change_norm(p);
      y += t * p;
      rec.step = t;
      rec.energy = e_new;
      // the quadratic model's decrease for t p: -t g^T p - t^2 p^T H p / 2, with p^T H p = -g^T p
      // for a Newton or CG direction
      const double predicted = rec.negative_curvature_step ? -t * slope - 0.5 * t * t * extension_curvature
                                                           : -t * slope * (1. - 0.5 * t);
      rec.model_ratio = predicted > 0. ? (e - e_new) / predicted : 0.;
      if(factorized == Hessian_projection::Adaptive)
        absolute = !(rec.model_ratio >= m_options.adaptive_projection_ratio);
      // a step grown beyond the Newton step (t > 1) means the model overestimated the curvature
      // along it: the exact Hessian is worth a try then too (the ratio is meaningless for t > 2)
      if(mode == Hessian_projection::Exact_when_definite)
        want_exact = rec.model_ratio >= m_options.adaptive_projection_ratio || t > 1.;
      report.history.push_back(rec);
      report.iterations = it;
      const double decrease = e - e_new;
      e = e_new;
      report.final_energy = e;
      if(!visitor.iteration_done(rec, times)) { set_stop(report, Newton_stop::Callback, "stopped by the visitor"); break; }
      // a small decrease is convergence only if the model also predicts little more (half the
      // Newton decrement): a step cut short by the injectivity bound or by backtracking far from
      // the minimum decreases little too
      if(decrease <= m_options.energy_tolerance * std::abs(e) &&
         0.5 * rec.newton_decrement <= m_options.energy_tolerance * std::abs(e))
      {
        set_stop(report, Newton_stop::Energy_change, "relative energy change (decrease and predicted decrease <= energy_tolerance |E|)");
        break;
      }
      if(t * step_norm <= m_options.step_tolerance * y_norm)
      {
        set_stop(report, Newton_stop::Step_size, "relative UV change (|dx| <= step_tolerance |x|)");
        break;
      }
      if(it == m_options.max_iterations) set_stop(report, Newton_stop::Iteration_limit, "iteration limit");
    }
    return finish();
  }

private:
  // Conjugate gradients on H_exact p = -g (lower triangle stored), preconditioned by the
  // factorization the solver holds, from 0; p holds the preconditioned gradient step (the
  // clamped Newton direction) on entry and the result on exit. Truncated (Steihaug 1983) at
  // negative curvature, at |r| <= eta |g|, or after `cg_max_iterations`; every iterate is a
  // descent direction. `converged`: the residual test was met (the exact Newton step up to
  // eta). Returns the iterations done.
  //
  // With `injective_bound` (the largest step along a direction before a face flips, capped at
  // `uncut`, the bound above which the line search's first trial is the full step): the CG
  // also stops before an iterate whose full step is cut, and cut more than the previous
  // iterate's, and keeps the previous one (x_1 = alpha p, a multiple of the projected
  // direction, is kept whatever its bound; alpha >= 1, since the projected Hessian bounds the
  // exact one from above: the line search's first trial along that ray may start farther out).
  // The exact Hessian's quadratic model does not see a barrier energy rising near a flip: on
  // mech-holes-shark (MIPS + shear) the projected direction's full step was injective where
  // the refined one's was cut to 0.01-0.06 of it, and the line search then took steps of
  // 0.001-0.01.
  int preconditioned_cg(const Eigen::SparseMatrix<double>& H_exact, const Eigen::VectorXd& g, double eta,
                        Eigen::VectorXd& p, bool& converged,
                        const std::function<double(const Eigen::VectorXd&)>& injective_bound = {}, double uncut = 1.,
                        bool* stopped_at_bound = nullptr, bool* negative_curvature = nullptr,
                        Eigen::VectorXd* extended = nullptr)
  {
    converged = false;
    if(extended != nullptr) extended->resize(0);
    const double g_norm = g.norm();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(g.size()), r = -g, z = p, d = z, q;
    double rz = r.dot(z);
    double bound = -1.;  // with injective_bound: that of x (< 0: not computed yet)
    bool at_bound = false;
    int k = 0;
    for(; k < m_options.cg_max_iterations; ++k)
    {
      q = H_exact.template selfadjointView<Eigen::Lower>() * d;
      const double kappa = d.dot(q);
      if(!(kappa > 0.) || !(rz > 0.))
      {
        if(negative_curvature != nullptr && !(kappa > 0.)) *negative_curvature = true;
        if(k == 0) return 0;  // negative curvature along the clamped direction: keep it
        const double c = m_options.cg_negative_curvature_extension;
        // only a clearly negative curvature: d.H d below -1% of d's preconditioner norm r.z (the
        // projected Hessian's curvature along d, about): a curvature near 0 flips its sign with
        // round-off, and the extension would act on noise (measured on the 28 shared meshes:
        // iterations as without the guard but for one, cheese MIPS + shear 46 -> 47)
        if(extended != nullptr && c > 1. && rz > 0. && kappa < -1e-2 * rz)
        {
          // the model's slope along d at x is -r.d = -r.z < 0 and its curvature d.H d <= 0: it
          // decreases without bound along d. Steihaug's step to a trust region's boundary, the
          // radius c |x|: |x + tau d| = c |x|, i.e. with tau = s |x| / |d| and the unit vectors
          // u, v of x, d: s^2 + 2 (u.v) s + 1 - c^2 = 0 (in unit vectors: the squares of a mesh
          // in units of 1e-80 or 1e80 would underflow or overflow)
          const double nx = x.norm(), nd = d.norm();
          if(nx > 0. && nd > 0. && std::isfinite(nx) && std::isfinite(nd))
          {
            const double uv = x.dot(d) / (nx * nd);
            const double s = -uv + std::sqrt(uv * uv + c * c - 1.);
            const double tau = s * (nx / nd);
            if(tau > 0. && std::isfinite(tau)) *extended = x + tau * d;
          }
        }
        break;
      }
      const double alpha = rz / kappa;
      if(injective_bound && k > 0)
      {
        const Eigen::VectorXd x_next = x + alpha * d;
        if(bound < 0.) bound = injective_bound(x);
        const double bound_next = injective_bound(x_next);
        if(bound_next < uncut && bound_next < bound)
        {
          at_bound = true;
          break;
        }
        x = x_next;
        bound = bound_next;
      }
      else
        x += alpha * d;
      r -= alpha * q;
      if(r.norm() <= eta * g_norm)
      {
        converged = true;
        ++k;
        break;
      }
      if(!m_solver.solve(r, z)) { ++k; break; }
      const double rz_next = r.dot(z);
      d = z + (rz_next / rz) * d;
      rz = rz_next;
    }
    if(k > 0 && x.allFinite() && g.dot(x) < 0.)
    {
      p = x;
      if(stopped_at_bound != nullptr) *stopped_at_bound = at_bound;
    }
    return k;
  }

  static void set_stop(Newton_report& r, Newton_stop stop, const char* reason)
  {
    r.stop = stop;
    r.stop_reason = reason;
  }

  Newton_options m_options;
  Direction_observer m_direction_observer;
  SolverTraits m_solver;
  internal::Pattern_signature m_pattern;
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_NEWTON_OPTIMIZER_H
