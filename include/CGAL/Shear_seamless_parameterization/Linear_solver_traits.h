// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H

#include <Eigen/Sparse>

#if defined(CGAL_SSP_USE_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationSolver
/// A model of `NewtonSolverTraits` on Eigen's `SimplicialLDLT` (AMD ordering): the symbolic
/// analysis is done once for the fixed sparsity pattern, each Newton step is one numeric
/// factorization. Only the lower triangle of the matrix is read.
///
/// \cgalModels `NewtonSolverTraits`
class Eigen_LDLT_solver_traits
{
public:
  /// the matrix type
  typedef Eigen::SparseMatrix<double> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;

  /// analyzes the sparsity pattern of `A`
  bool analyze_pattern(const Matrix& A)
  {
    m_solver.analyzePattern(A);
    return m_solver.info() == Eigen::Success;
  }
  /// factorizes `A` (same pattern as the analyzed one); returns false if `A` is not positive definite
  bool factorize(const Matrix& A)
  {
    m_solver.factorize(A);
    if(m_solver.info() != Eigen::Success) return false;
    return (m_solver.vectorD().array() > 0.).all();
  }
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x)
  {
    x = m_solver.solve(b);
    return m_solver.info() == Eigen::Success && x.allFinite();
  }

private:
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> m_solver;
};

#if defined(CGAL_SSP_USE_CHOLMOD) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgShearSeamlessParameterizationSolver
/// A model of `NewtonSolverTraits` on CHOLMOD's supernodal Cholesky factorization (package
/// libsuitesparse-dev; defined when `CGAL_SSP_USE_CHOLMOD` is). Only the lower triangle is read.
///
/// \cgalModels `NewtonSolverTraits`
class Cholmod_solver_traits
{
public:
  /// the matrix type
  typedef Eigen::SparseMatrix<double> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;

  /// analyzes the sparsity pattern of `A`
  bool analyze_pattern(const Matrix& A)
  {
    m_solver.analyzePattern(A);
    return m_solver.info() == Eigen::Success;
  }
  /// factorizes `A`; returns false if it is not positive definite
  bool factorize(const Matrix& A)
  {
    m_solver.factorize(A);
    return m_solver.info() == Eigen::Success;
  }
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x)
  {
    x = m_solver.solve(b);
    return m_solver.info() == Eigen::Success && x.allFinite();
  }

private:
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> m_solver;
};
#endif

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
