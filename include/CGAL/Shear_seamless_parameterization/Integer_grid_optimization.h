// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_OPTIMIZATION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_OPTIMIZATION_H

// The re-optimization of an integer-grid map: the pipeline's energy (lambda E_shear + E_reg)
// minimized again by the foldover-free Newton, on the affine subspace of the seamless maps in
// which the rounded integers (seam translations, cone points, boundary lines) keep their
// values. The quantization minimizes a Dirichlet distance to the input map, not the energy;
// this step gives back what the rounding cost in shear and distortion.

#include <CGAL/Shear_seamless_parameterization/Feature_iso_lines.h>
#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>
#include <CGAL/Shear_seamless_parameterization/Linear_subspace.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Newton_visitor.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Subspace_problem.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Pipeline_energy.h>

#include <Eigen/Sparse>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationQuads
/// the energy and the iterations of `reoptimize_integer_grid_map()`
struct Integer_grid_optimization_options
{
  Regularizer regularizer = Regularizer::Symmetric_Dirichlet;  ///< `E_reg`, as in `Parameterization_options`
  double shear_weight = 10.;   ///< `lambda`; 0 switches the shear term off
  int max_iterations = 30;     ///< Newton iterations at most (0: no re-optimization)
};

/// \ingroup PkgShearSeamlessParameterizationQuads
/// what `reoptimize_integer_grid_map()` did
struct Integer_grid_optimization_report
{
  bool ran = false;               ///< whether Newton ran and decreased the energy
  /// whether its result was kept (`compute_integer_grid_map()`: the re-optimized map keeps the
  /// integers and, snapped as `extract_quads()` snaps, flips no triangle; else the rounded map is written)
  bool kept = false;
  int iterations = 0;             ///< Newton iterations
  double initial_energy = 0.;     ///< the energy of the rounded map
  double final_energy = 0.;       ///< the energy after the re-optimization
  std::size_t fixed_unknowns = 0; ///< `dim(y) - dim(z)`: the unknowns the integers fix
  const char* stop_reason = "";   ///< why Newton stopped
  double seconds = 0.;            ///< run time
};

namespace internal {

// the affine subspace {y : R y = R y0} of the space's unknowns (R: the fixed integers' rows)
inline Linear_subspace affine_subspace_through(const Eigen::SparseMatrix<double, Eigen::RowMajor>& R, const Eigen::VectorXd& y0)
{
  Real_eliminator eliminator(std::size_t(y0.size()));
  for(Eigen::Index i = 0; i < R.outerSize(); ++i)
  {
    Real_row row;
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, i); it; ++it) row.emplace_back(std::size_t(it.col()), it.value());
    eliminator.add(row);
  }
  Linear_subspace s = eliminator.subspace();
  // y0 = N y0[free] + offset; the offset is zero on the free entries (N's rows there are unit rows)
  s.offset = y0 - s.N * s.z(y0);
  return s;
}

// calls f with the pipeline's energy of `options` (the face energies, or the smoothness
// energy's hinge form), the one dispatch of the re-optimization and the quantizer's homotopy
template <class F>
auto with_pipeline_energy(const Integer_grid_optimization_options& options, F&& f)
{
  return options.regularizer == Regularizer::Smoothness ? f(smooth_pipeline_energy(options.shear_weight))
                                                        : f(pipeline_energy(options.regularizer, options.shear_weight));
}

template <class TriangleMesh, class Energy>
Integer_grid_optimization_report minimize_on_affine_subspace(const Seamless_problem<TriangleMesh>& problem, const Energy& energy,
                                                            const Linear_subspace& subspace, Eigen::VectorXd& y, int max_iterations)
{
  Integer_grid_optimization_report r;
  Seamless_objective<TriangleMesh, Energy> objective(problem, energy);
  Subspace_problem<Seamless_objective<TriangleMesh, Energy>> on_subspace(objective, subspace);
  Newton_options newton = Parameterization_options().newton;
  newton.max_iterations = max_iterations;
  Eigen::VectorXd z = subspace.z(y);
  r.initial_energy = on_subspace.energy(z);
  // A start near the barrier (an untangled map: one triangle of det J ~ 1e-13, E ~ 1e26) is
  // dominated by that triangle: the relative energy test would stop Newton while the triangle
  // widens. First iterations without it until the energy is of the order of the minimum's
  // (the energies are normalized by the area: 4 for an isometry, 2 for MIPS).
  if(std::isfinite(r.initial_energy) && r.initial_energy > 1e3)
  {
    Newton_options barrier = newton;
    barrier.energy_tolerance = 0.;
    Newton_optimizer<Energy, Default_solver_traits> widening(barrier);
    const Newton_report wr = widening.minimize(on_subspace, z, Newton_timing_visitor([](const Newton_iteration& it) { return it.energy > 1e2; }));
    if(wr.code != OK) return r;
    r.iterations += wr.iterations;
    newton.max_iterations = (std::max)(0, max_iterations - wr.iterations);
  }
  Newton_optimizer<Energy, Default_solver_traits> optimizer(newton);
  const Newton_report nr = optimizer.minimize(on_subspace, z);
  r.iterations += nr.iterations;
  r.final_energy = nr.final_energy;
  r.stop_reason = nr.stop_reason;
  r.ran = nr.code == OK && std::isfinite(nr.final_energy) && nr.final_energy <= r.initial_energy;
  if(r.ran) y = subspace.y(z);
  return r;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationQuads
/// minimizes `lambda E_shear + E_reg` (the pipeline's energy, `options`) over the seamless maps
/// of `space` that keep the linear functionals `fixed` at their values at `y` (the integers of
/// an integer-grid map: `fixed y = b`), with the foldover-free Newton of the pipeline, from `y`
/// (which must be locally injective: a barrier energy). The constraints are eliminated exactly
/// (`Linear_subspace` with an offset): every iterate keeps them to round-off, and no face's
/// `det J` reaches zero.
/// \param tm the mesh of `space` (its points define the energies; `y` in the same units)
/// \param space the seamless space (its frames are the targets of the frame-alignment term)
/// \param fixed the fixed functionals, one row each, over the `2 * space.free_count()` unknowns
/// \param y the start and, if the energy decreased, the result
/// \param options the energy and the iteration limit
template <class TriangleMesh>
Integer_grid_optimization_report reoptimize_integer_grid_map(const TriangleMesh& tm, const Seamless_space<TriangleMesh>& space,
                                                            const Eigen::SparseMatrix<double, Eigen::RowMajor>& fixed, Eigen::VectorXd& y,
                                                            const Integer_grid_optimization_options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Integer_grid_optimization_report r;
  if(options.max_iterations <= 0 || y.size() != Eigen::Index(2 * space.free_count()) || fixed.cols() != y.size()) return r;
  const Linear_subspace subspace = internal::affine_subspace_through(fixed, y);
  r.fixed_unknowns = std::size_t(y.size()) - subspace.dimension();
  if(subspace.dimension() == 0) return r;
  const bool smooth = options.regularizer == Regularizer::Smoothness;
  const Seamless_problem<TriangleMesh> problem(tm, space, smooth);
  const int it = options.max_iterations;
  const Integer_grid_optimization_report nr = internal::with_pipeline_energy(
    options, [&](const auto& energy) { return internal::minimize_on_affine_subspace(problem, energy, subspace, y, it); });
  const std::size_t fixed_unknowns = r.fixed_unknowns;
  r = nr;
  r.fixed_unknowns = fixed_unknowns;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTEGER_GRID_OPTIMIZATION_H
