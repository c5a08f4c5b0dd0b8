// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H

#include <CGAL/Shear_seamless_parameterization/Energies/Untangling_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/Layout_check.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Subspace_problem.h>
#include <CGAL/Shear_seamless_parameterization/internal/complex_poisson.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationLayout
/// Options of `compute_initial_layout()`.
struct Initial_layout_options
{
  int stiffening_rounds = 10;       ///< at most this many re-solves of the Poisson system with stiffened weights
  /// when positive: the stiffening also stops after this many rounds in a row that leave no
  /// fewer flipped faces than the fewest so far (0: it runs all `stiffening_rounds`). The
  /// pipeline's first attempt with feature iso-lines uses 3, since its remedy for what is left
  /// is to release the iso-lines there (horse.ply, with the stiffening factors 2 and 1: 5, 5, 5,
  /// 5, 7, 7, 7, 7 flipped faces in rounds 3-10)
  int stiffening_patience = 0;
  /// each stiffening round multiplies the weight of a flipped face by this (>= 1) ...
  double stiffening_flipped_factor = 8.;
  /// ... and that of a face sharing a wedge (a corner on the same side of the seams) with a
  /// flipped one by this (>= 1), besides `1 + min(misfit, 1)` for every unflipped face
  /// (misfit: `||J - A||^2`); a weight never exceeds 1e6 (conditioning). The flipped factor
  /// was 2 (a doubling, as in Bommes et al. 2009): 8 takes fewer rounds to a flip-free layout
  /// for as many Newton iterations after it; a neighbour factor of 2 as well made the
  /// layout no faster and the Newton runs longer on most meshes, but reached lower minima on
  /// cheese.off (design note 42)
  double stiffening_neighbour_factor = 1.;
  int max_untangling_rounds = 100;  ///< rounds of (decrease epsilon, a few Newton steps)
  int newton_steps_per_round = 4;   ///< Newton iterations per value of epsilon
  double lambda = 0.5;              ///< area weight of the untangling energy
  /// the untangling's first epsilon solves `chi(d_min, eps) = mu` (Garanzha et al. 2021; `d_min`
  /// the smallest `det J`), in (0, 1): the smaller, the closer the energy is to a barrier for the
  /// faces that are not flipped. It was 0.1: the first rounds then folded faces far from the
  /// flipped ones and left them unfolded around the wrong point, a cone whose one-ring wraps a
  /// full turn short and an ordinary vertex nearby wrapped twice (man.off of CGAL's demo data:
  /// 3 such pairs after 30 + 4 rounds and 14.3 s of layout; with 0.01, none after 1 round, 2.1 s;
  /// design note 47)
  double untangling_mu = 0.01;
  int local_untangling_rings = 4;   ///< rings around flipped faces moved by the local untangling first (0: global only)
  /// rounds of each local attempt; it also ends after two rounds that leave as many faces
  /// flipped as before them (boot.obj: one face stayed flipped through 5 rounds, 1.1 s, and the
  /// next stiffening round freed it)
  int max_local_untangling_rounds = 5;
  /// with more faces than this flipped after the stiffening rounds, no untangling is tried
  /// (`ERROR_FLIPPED_FACES` at once): the pipeline's first attempt with feature iso-lines gives
  /// up early on a layout that is tangled everywhere (it then releases iso-lines)
  std::size_t max_flipped_to_untangle = std::size_t(-1);
  /// solve the Poisson and stiffening systems in complex form (the energy is a Hermitian form
  /// in the complex unknowns: half the unknowns, a quarter of the entries; CHOLMOD's complex
  /// supernodal Cholesky when available, else Eigen's `SimplicialLDLT`) instead of the real
  /// system through the `SolverTraits` (same minimizer up to round-off; 3-6x faster
  /// factorizations). The untangling always uses the `SolverTraits`.
  bool complex_poisson = true;
  /// the fill-reducing ordering of the layout's supernodal factorizations (the Poisson and
  /// stiffening solves, real and complex, and the global untangling's Newton steps; the local
  /// untangling's small blocks keep the traits' own), for solver traits that have
  /// `set_ordering()` (`Default_solver_traits`, `Cholmod_solver_traits`; no effect without
  /// CHOLMOD). AMD by default: the layout factorizes one pattern a few times, and METIS's
  /// nested dissection (the Newton phase's) costs more to compute than it saves there
  /// (beetle.off, 39.7k unknowns: the first Poisson solve 0.35 -> 0.12 s, the next ones the
  /// same 0.065 s; 28 shared meshes: design note 42)
  Cholmod_ordering ordering = Cholmod_ordering::AMD;
  /// progress log (may be empty): called with one short line after the Poisson solve, after
  /// each stiffening round and after each local and global untangling round, with the number
  /// of faces still flipped and the time of that step, e.g. `"stiffening round 2: 3 flipped
  /// faces (0.120 s)"`. `parameterize()` forwards its own `log` here (lines prefixed with
  /// `"initial layout: "`) when this one is empty.
  std::function<void(const std::string&)> log;
};

/// \ingroup PkgShearSeamlessParameterizationLayout
/// What `compute_initial_layout()` did and found.
struct Initial_layout_statistics
{
  std::size_t flipped_after_poisson = 0;     ///< faces with `det J <= 0` after the Poisson solve
  std::size_t flipped_after_stiffening = 0;  ///< the same after the stiffening rounds (and the local untangling, if it finished)
  int stiffening_rounds = 0;                 ///< Poisson re-solves with stiffened weights
  std::size_t flipped_after_untangling = 0;  ///< the same at the end (0 on success)
  int untangling_rounds = 0;                 ///< epsilon values used
  int untangling_newton_iterations = 0;      ///< Newton iterations over all rounds
  int local_untangling_rounds = 0;           ///< of the rounds, those of the local attempt
  double poisson_seconds = 0.;               ///< Poisson assembly, factorizations and solves, local untangling
  double untangling_seconds = 0.;            ///< untangling
  double seam_residual = 0.;                 ///< seamlessness residual of the result
};

namespace internal {

// "(0.123 s)": the time of a phase for the progress logs
inline std::string format_seconds(double seconds)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "(%.*f s)", seconds < 10. ? 3 : 1, seconds);
  return buffer;
}

// "12 flipped faces", "1 flipped face"
inline std::string flipped_faces_phrase(std::size_t n)
{
  return std::to_string(n) + (n == 1 ? " flipped face" : " flipped faces");
}

// ||J - A||^2 (eq. 5): the quadratic energy of the field-aligned Poisson layout.
struct Frame_least_squares_energy : Face_energy_base<Frame_least_squares_energy>
{
  static constexpr Element_kind kind = Element_kind::Face;
  static constexpr bool is_scale_invariant = false;
  double evaluate(const Eigen::Matrix2d& J, const Face_data& d, Eigen::Matrix<double, 4, 1>* g,
                  Eigen::Matrix4d* H) const
  {
    const Eigen::Matrix2d R = J - d.frame;
    if(g != nullptr) *g = 2. * vec(R);
    if(H != nullptr) *H = 2. * Eigen::Matrix4d::Identity();
    return R.squaredNorm();
  }
  // its Hessian, 2 I, is positive definite: no eigen-decomposition per face and solve
  Eigen::Matrix4d projected_hessian(const Eigen::Matrix2d&, const Face_data&) const
  {
    return 2. * Eigen::Matrix4d::Identity();
  }
};

// The unknowns (entries of y) that only move wedges within `rings` rings (through shared
// wedges) of the flipped faces of x: moving them changes nothing far away.
template <class TriangleMesh>
std::vector<Eigen::Index> unknowns_near_flipped_faces(const Seamless_problem<TriangleMesh>& problem,
                                                      const Eigen::VectorXd& x, int rings)
{
  const auto& space = problem.space();
  const std::size_t nw = space.wedge_count(), nf = problem.face_count();
  std::vector<std::vector<std::size_t>> faces_of_wedge(nw);
  for(std::size_t i = 0; i < nf; ++i)
    for(std::size_t w : problem.wedges(i)) faces_of_wedge[w].push_back(i);
  std::vector<char> in_face(nf, 0), in_wedge(nw, 0);
  std::vector<std::size_t> front;
  for(std::size_t i = 0; i < nf; ++i)
    if(!(problem.jacobian(i, x).determinant() > 0.)) { in_face[i] = 1; front.push_back(i); }
  for(int r = 0; r < rings && !front.empty(); ++r)
  {
    std::vector<std::size_t> next;
    for(std::size_t i : front)
      for(std::size_t w : problem.wedges(i))
        for(std::size_t f : faces_of_wedge[w])
          if(!in_face[f]) { in_face[f] = 1; next.push_back(f); }
    front.swap(next);
  }
  for(std::size_t i = 0; i < nf; ++i)
    if(in_face[i]) for(std::size_t w : problem.wedges(i)) in_wedge[w] = 1;
  // an unknown is local when every wedge whose expression uses it is in the region
  std::vector<char> used(space.free_count(), 0), outside(space.free_count(), 0);
  for(std::size_t w = 0; w < nw; ++w)
    for(const auto& t : space.terms(w))
    {
      used[t.first] = 1;
      if(!in_wedge[w]) outside[t.first] = 1;
    }
  std::vector<Eigen::Index> active;
  for(std::size_t j = 0; j < space.free_count(); ++j)
    if(used[j] && !outside[j]) { active.push_back(Eigen::Index(2 * j)); active.push_back(Eigen::Index(2 * j + 1)); }
  return active;
}

// Untangling (Garanzha et al. 2021): rounds of a few Newton steps on the untangling energy,
// epsilon decreased as the map improves, until no face is flipped. With `active`, only those
// entries of y move. Returns the number of flipped faces left, or -1 if a solve failed.
// `reduction` (optional): the restriction of the problem's pattern to the space's subspace,
// shared with the Poisson solves (built here when empty, and kept for the next call).
template <class SolverTraits, class TriangleMesh>
std::size_t untangle(const Seamless_problem<TriangleMesh>& problem, Eigen::VectorXd& y, const Initial_layout_options& options,
                     Initial_layout_statistics& st, const std::vector<Eigen::Index>* active, int max_rounds,
                     std::shared_ptr<const Subspace_reduction>* reduction = nullptr)
{
  Eigen::VectorXd x = problem.x(y);
  auto min_det = [&](const Eigen::VectorXd& xx) {
    double m = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < problem.face_count(); ++i) m = (std::min)(m, problem.jacobian(i, xx).determinant());
    return m;
  };
  std::size_t flipped = count_flipped_faces(problem, x);
  double d_min = min_det(x);
  double mu = options.untangling_mu;
  double eps = (d_min < mu) ? 2. * std::sqrt(mu * (mu - d_min)) : 1e-8;
  Newton_options nopt;
  nopt.foldover_free = false;
  nopt.max_iterations = options.newton_steps_per_round;
  nopt.gradient_tolerance = 1e-12;
  nopt.energy_tolerance = 0.;
  typedef Weighted_sum<Untangling_energy> Energy;
  Newton_optimizer<Energy, SolverTraits> newton(nopt);
  internal::set_ordering_if_supported(newton.solver(), options.ordering);
  // one objective for all rounds (its pattern, and the solver's analysis, are reused); each
  // round sets its epsilon
  Seamless_objective<TriangleMesh, Energy> objective(problem, Energy({1.}, Untangling_energy(eps, options.lambda)));
  // a space restricted by other constraints (feature iso-lines): Newton runs in z, y = N z
  const Linear_subspace& subspace = problem.space().subspace();
  const bool restricted = problem.space().is_restricted();
  Eigen::VectorXd z;
  std::unique_ptr<Subspace_problem<Seamless_objective<TriangleMesh, Energy>>> on_subspace;
  std::vector<Eigen::Index> active_z;  // the entries of z that move active entries of y only
  if(restricted)
  {
    z = subspace.z(y);
    on_subspace.reset(new Subspace_problem<Seamless_objective<TriangleMesh, Energy>>(
        objective, subspace, reduction != nullptr ? *reduction : nullptr));
    if(reduction != nullptr) *reduction = on_subspace->reduction();
    if(active != nullptr)
    {
      std::vector<char> is_active(std::size_t(y.size()), 0);
      for(Eigen::Index k : *active) is_active[std::size_t(k)] = 1;
      for(Eigen::Index c = 0; c < subspace.N.outerSize(); ++c)
      {
        bool local = true;
        for(Linear_subspace::Sparse_matrix::InnerIterator it(subspace.N, c); it && local; ++it)
          local = is_active[std::size_t(it.row())] != 0;
        if(local) active_z.push_back(c);
      }
      if(active_z.empty()) return flipped;
    }
  }
  // stop as soon as no face is flipped: the barrier optimization takes over from there
  Newton_timing_visitor visitor([&](const Newton_iteration&) {
    ++st.untangling_newton_iterations;
    return count_flipped_faces(problem, problem.x(restricted ? subspace.y(z) : y)) > 0;
  });
  double e_prev = -1.;
  // the local attempt ends after two rounds without fewer flipped faces (the stiffening goes on)
  std::size_t fewest = flipped;
  int stalled = 0;
  for(int round = 1; round <= max_rounds && flipped > 0 && !(active != nullptr && stalled >= 2); ++round)
  {
    const auto t0 = std::chrono::steady_clock::now();
    objective.set_energy(Energy({1.}, Untangling_energy(eps, options.lambda)));
    Newton_report r;
    if(restricted)
    {
      r = newton.minimize(*on_subspace, z, visitor, active != nullptr ? &active_z : nullptr);
      y = subspace.y(z);
    }
    else
      r = newton.minimize(objective, y, visitor, active);
    if(r.code != OK) return std::size_t(-1);
    ++st.untangling_rounds;
    if(active != nullptr) ++st.local_untangling_rounds;
    x = problem.x(y);
    flipped = count_flipped_faces(problem, x);
    if(flipped < fewest) { fewest = flipped; stalled = 0; }
    else ++stalled;
    d_min = min_det(x);
    // epsilon update of Garanzha et al.: chi(d_min, eps_new) = mu = (1 - sigma) chi(d_min, eps)
    const double sigma = (e_prev > 0.) ? (std::max)(1. - r.final_energy / e_prev, 0.1) : 0.1;
    e_prev = r.final_energy;
    mu = (1. - sigma) * Untangling_energy::chi(d_min, eps);
    if(options.log)
      options.log(std::string(active != nullptr ? "local untangling round " : "untangling round ") + std::to_string(round) +
                  ": " + flipped_faces_phrase(flipped) + " " +
                  format_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    eps = (d_min < mu) ? 2. * std::sqrt(mu * (mu - d_min)) : 1e-12 * eps;
  }
  return flipped;
}

// Whether every corner of every flipped face of x can move with the `active` unknowns: its
// wedge's expression is not empty (the pinned wedge) and uses active unknowns only (a cone
// point, a combination of arc translations, usually does not): otherwise the local untangling
// cannot help.
template <class TriangleMesh>
bool flipped_faces_are_movable(const Seamless_problem<TriangleMesh>& problem, const Eigen::VectorXd& x,
                               const std::vector<Eigen::Index>& active)
{
  std::vector<char> is_active(problem.dimension(), 0);
  for(Eigen::Index k : active) is_active[std::size_t(k)] = 1;
  for(std::size_t i = 0; i < problem.face_count(); ++i)
  {
    if(problem.jacobian(i, x).determinant() > 0.) continue;
    for(std::size_t w : problem.wedges(i))
    {
      const auto& terms = problem.space().terms(w);
      if(terms.empty()) return false;
      for(const auto& t : terms)
        if(!is_active[2 * t.first]) return false;
    }
  }
  return true;
}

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
/// \return `OK`, `ERROR_SOLVER_FAILED`, `ERROR_FLIPPED_FACES` if untangling did not finish, or
///         `ERROR_WRONG_PARAMETER` if `options.untangling_mu` is not in (0, 1)
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
Error_code compute_initial_layout(const Seamless_problem<TriangleMesh>& problem, Eigen::VectorXd& y,
                                  const Initial_layout_options& options = Initial_layout_options(),
                                  Initial_layout_statistics* statistics = nullptr)
{
  typedef std::chrono::steady_clock Clock;
  if(!(options.untangling_mu > 0. && options.untangling_mu < 1.)) return ERROR_WRONG_PARAMETER;
  Initial_layout_statistics st;
  auto t0 = Clock::now();
  // 1. Poisson: the energy is quadratic, so one Newton step from 0 is its minimizer. Then
  // local stiffening (Bommes et al. 2009): faces that fit their frame badly, flipped ones
  // above all, get a larger weight and the system is solved again (same pattern, a new
  // numeric factorization each round). This moves cone points back inside their stars,
  // which untangling alone (a local method) does not: see the closing note of the issue.
  Eigen::VectorXd x;
  // with other constraints (feature iso-lines): the problem's pattern restricted to them, built
  // once for the Poisson solves and the untangling
  std::shared_ptr<const internal::Subspace_reduction> reduction;
  {
    // the stiffness: face weight factors of the Poisson energy
    std::vector<double> stiffness(problem.face_count(), 1.);
    typedef Seamless_objective<TriangleMesh, internal::Frame_least_squares_energy> Poisson_objective;
    std::unique_ptr<Poisson_objective> poisson;
    // built once, not per stiffening round: its reduction (N^T P N and its plan) costs about as
    // much as a re-solve (horse.ply, 130 iso-line edges: 0.3 s)
    std::unique_ptr<Subspace_problem<Poisson_objective>> poisson_on_subspace;
    std::unique_ptr<internal::Complex_poisson_system<TriangleMesh>> complex_system;
    SolverTraits solver;
    internal::Complex_cholesky complex_solver;
    internal::set_ordering_if_supported(solver, options.ordering);
    complex_solver.set_ordering(options.ordering);
    // feature iso-lines (or other real constraints) restrict y to a subspace: real solves in it
    const Linear_subspace& subspace = problem.space().subspace();
    const bool restricted = problem.space().is_restricted();
    bool analyzed = false;
    // the minimizer of the Poisson energy with the current stiffness, in p
    auto solve_poisson = [&](Eigen::VectorXd& p) {
      if(options.complex_poisson && !restricted)
      {
        if(!complex_system) complex_system.reset(new internal::Complex_poisson_system<TriangleMesh>(problem));
        Eigen::VectorXcd b, yc;
        complex_system->assemble(stiffness, b);
        if(!analyzed && !complex_solver.analyze_pattern(complex_system->matrix())) return false;
        analyzed = true;
        if(!complex_solver.factorize(complex_system->matrix()) || !complex_solver.solve(b, yc)) return false;
        p.resize(2 * yc.size());
        for(Eigen::Index j = 0; j < yc.size(); ++j) { p[2 * j] = yc[j].real(); p[2 * j + 1] = yc[j].imag(); }
        return true;
      }
      if(!poisson) poisson.reset(new Poisson_objective(problem, internal::Frame_least_squares_energy()));
      for(std::size_t i = 0; i < problem.face_count(); ++i) poisson->set_face_weight_factor(i, stiffness[i]);
      // the energy is quadratic, so one Newton step from 0 is its minimizer
      Eigen::VectorXd zero = Eigen::VectorXd::Zero(Eigen::Index(problem.dimension())), g;
      typename Seamless_problem<TriangleMesh>::Matrix H;
      if(restricted)
      {
        // in the subspace z of the other constraints: p = N z
        if(!poisson_on_subspace)
        {
          poisson_on_subspace.reset(new Subspace_problem<Poisson_objective>(*poisson, subspace, reduction));
          reduction = poisson_on_subspace->reduction();
        }
        Eigen::VectorXd zz = Eigen::VectorXd::Zero(Eigen::Index(subspace.dimension())), pz;
        poisson_on_subspace->evaluate(zz, g, H, Eigenvalue_filter::Clamp, 0.);
        if(!analyzed && !solver.analyze_pattern(H)) return false;
        analyzed = true;
        if(!solver.factorize(H) || !solver.solve(-g, pz)) return false;
        p = subspace.direction(pz);
        return true;
      }
      poisson->evaluate(zero, g, H, Eigenvalue_filter::Clamp, 0.);
      if(!analyzed && !solver.analyze_pattern(H)) return false;
      analyzed = true;
      return solver.factorize(H) && solver.solve(-g, p);
    };
    Eigen::VectorXd best_y;
    std::size_t best_flipped = std::numeric_limits<std::size_t>::max();
    int rounds_without_progress = 0;
    for(int round = 0; round <= options.stiffening_rounds; ++round)
    {
      const auto t_round = Clock::now();
      Eigen::VectorXd p;
      if(!solve_poisson(p)) return ERROR_SOLVER_FAILED;
      x = problem.x(p);
      const std::size_t flipped = count_flipped_faces(problem, x);
      if(round == 0) st.flipped_after_poisson = flipped;
      if(options.log)
        options.log((round == 0 ? std::string("Poisson solve: ") : "stiffening round " + std::to_string(round) + ": ") +
                    internal::flipped_faces_phrase(flipped) + " " +
                    internal::format_seconds(std::chrono::duration<double>(Clock::now() - t_round).count()));
      if(flipped < best_flipped) { best_flipped = flipped; best_y = p; rounds_without_progress = 0; }
      else ++rounds_without_progress;
      if(flipped == 0) break;
      // A few flipped faces away from cone points: untangle them locally, moving only the
      // unknowns whose wedges all lie within a few rings (a small block of the Newton system),
      // and keep this less stiffened, less distorted layout. Horse (97k faces, 2 flips left
      // after 10 rounds): global untangling 17 iterations, 8 s; local: 0.3 s.
      if(options.local_untangling_rings > 0)
      {
        const std::vector<Eigen::Index> active = internal::unknowns_near_flipped_faces(problem, x, options.local_untangling_rings);
        if(!active.empty() && active.size() * 10 < std::size_t(problem.dimension()) &&
           internal::flipped_faces_are_movable(problem, x, active))
        {
          // (the untangling objective has its own weights: no stiffness)
          Eigen::VectorXd y_local = p;
          const std::size_t left = internal::untangle<SolverTraits>(problem, y_local, options, st, &active,
                                                                    options.max_local_untangling_rounds, &reduction);
          if(left == 0)
          {
            best_flipped = 0;
            best_y = y_local;
            break;
          }
        }
      }
      if(round == options.stiffening_rounds) break;
      if(options.stiffening_patience > 0 && rounds_without_progress >= options.stiffening_patience)
      {
        if(options.log)
          options.log("stiffening stopped: " + std::to_string(rounds_without_progress) + " rounds without fewer than " +
                      internal::flipped_faces_phrase(best_flipped));
        break;
      }
      st.stiffening_rounds = round + 1;
      // flipped faces weigh `stiffening_flipped_factor` times more each round, the faces that
      // share a wedge with one `stiffening_neighbour_factor` times, badly fitted ones a little
      // more: a flipped face is freed by its neighbourhood carrying it, not by itself alone
      std::vector<char> near_flipped(problem.face_count(), 0);
      if(options.stiffening_neighbour_factor != 1.)
      {
        std::vector<char> flipped_wedge(problem.space().wedge_count(), 0);
        for(std::size_t i = 0; i < problem.face_count(); ++i)
          if(!(problem.jacobian(i, x).determinant() > 0.))
            for(std::size_t w : problem.wedges(i)) flipped_wedge[w] = 1;
        for(std::size_t i = 0; i < problem.face_count(); ++i)
          for(std::size_t w : problem.wedges(i))
            if(flipped_wedge[w]) near_flipped[i] = 1;
      }
      for(std::size_t i = 0; i < problem.face_count(); ++i)
      {
        const Eigen::Matrix2d J = problem.jacobian(i, x);
        const double misfit = (J - problem.frame(i)).squaredNorm();
        const double factor = (J.determinant() > 0.)
                                ? (near_flipped[i] ? options.stiffening_neighbour_factor : 1.) * (1. + (std::min)(misfit, 1.))
                                : options.stiffening_flipped_factor;
        // (a face flipped through all rounds would reach 8^10)
        stiffness[i] = (std::min)(stiffness[i] * factor, 1e6);
      }
    }
    y = best_y;
    x = problem.x(y);
    st.flipped_after_stiffening = best_flipped;
  }
  st.poisson_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // 2. Untangling (global), unless the local attempt during stiffening finished.
  t0 = Clock::now();
  std::size_t flipped = st.flipped_after_stiffening;
  if(flipped > 0 && flipped <= options.max_flipped_to_untangle)
  {
    flipped = internal::untangle<SolverTraits>(problem, y, options, st, nullptr, options.max_untangling_rounds, &reduction);
    if(flipped == std::size_t(-1)) return ERROR_SOLVER_FAILED;
    x = problem.x(y);
  }
  st.untangling_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  st.flipped_after_untangling = flipped;
  st.seam_residual = problem.space().seam_residual(x);
  if(statistics != nullptr) *statistics = st;
  return flipped == 0 ? OK : ERROR_FLIPPED_FACES;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INITIAL_LAYOUT_H
