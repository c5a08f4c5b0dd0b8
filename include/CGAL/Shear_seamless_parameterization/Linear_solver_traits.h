// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Sparse>

#if defined(CGAL_SSP_USE_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// The shared body of the models over an Eigen sparse Cholesky solver: analyze once, factorize
// each iteration, solve.
template <class EigenSolver>
class Eigen_factorization
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::VectorXd Vector;

  bool analyze_pattern(const Matrix& A)
  {
    m_solver.analyzePattern(A);
    return m_solver.info() == Eigen::Success;
  }
  bool factorize(const Matrix& A)
  {
    m_solver.factorize(A);
    return m_solver.info() == Eigen::Success;
  }
  bool solve(const Vector& b, Vector& x)
  {
    x = m_solver.solve(b);
    return m_solver.info() == Eigen::Success && x.allFinite();
  }

protected:
  EigenSolver m_solver;
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationSolver
/// A model of `NewtonSolverTraits` on Eigen's `SimplicialLDLT` (AMD ordering): the symbolic
/// analysis is done once for the fixed sparsity pattern, each Newton step is one numeric
/// factorization. Only the lower triangle of the matrix is read.
///
/// \cgalModels `NewtonSolverTraits`
class Eigen_LDLT_solver_traits
  : public internal::Eigen_factorization<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>>
{
public:
  /// factorizes `A` (same pattern as the analyzed one); returns false if `A` is not positive
  /// definite (LDLT succeeds on indefinite matrices: the signs of D tell)
  bool factorize(const Matrix& A)
  {
    m_solver.factorize(A);
    return m_solver.info() == Eigen::Success && (m_solver.vectorD().array() > 0.).all();
  }
};

/// \ingroup PkgShearSeamlessParameterizationSolver
/// An adapter that makes any `CGAL::Eigen_solver_traits` (a model of CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d`) a model of `NewtonSolverTraits`, so the solvers a
/// CGAL user already configured can be plugged in. CGAL's traits redo the symbolic analysis in
/// every `factor()` and need their own matrix type: the matrix is copied each iteration, so
/// this is slower than `Eigen_LDLT_solver_traits`; it is there for compatibility.
/// \tparam CgalSolverTraits a `CGAL::Eigen_solver_traits` whose solver reads the lower
///         triangle of a symmetric matrix (e.g. over `Eigen::SimplicialLDLT`)
/// \cgalModels `NewtonSolverTraits`
template <class CgalSolverTraits =
              CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>>
class Cgal_solver_traits_adapter
{
public:
  /// the matrix type
  typedef Eigen::SparseMatrix<double> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;

  /// does nothing: CGAL's traits analyze in `factor()`
  bool analyze_pattern(const Matrix&) { return true; }
  /// copies `A` into CGAL's matrix type and factorizes it
  bool factorize(const Matrix& A)
  {
    m_A = typename CgalSolverTraits::Matrix(A);
    typename CgalSolverTraits::NT D;
    return m_traits.factor(m_A, D);
  }
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x)
  {
    typename CgalSolverTraits::Vector B(std::size_t(b.size())), X(std::size_t(b.size()));
    for(Eigen::Index i = 0; i < b.size(); ++i) B[i] = b[i];
    if(!m_traits.linear_solver(B, X)) return false;
    x.resize(b.size());
    for(Eigen::Index i = 0; i < b.size(); ++i) x[i] = X[i];
    return x.allFinite();
  }

private:
  CgalSolverTraits m_traits;
  typename CgalSolverTraits::Matrix m_A;
};

#if defined(CGAL_SSP_USE_CHOLMOD) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgShearSeamlessParameterizationSolver
/// A model of `NewtonSolverTraits` on CHOLMOD's supernodal Cholesky factorization (package
/// libsuitesparse-dev; defined when `CGAL_SSP_USE_CHOLMOD` is). Only the lower triangle is read.
///
/// \cgalModels `NewtonSolverTraits`
class Cholmod_solver_traits
  : public internal::Eigen_factorization<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>
{
};
#endif

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
