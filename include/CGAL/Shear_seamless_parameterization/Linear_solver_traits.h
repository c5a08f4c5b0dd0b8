// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Sparse>

#include <type_traits>
#include <utility>

#if defined(CGAL_SSP_USE_CHOLMOD)
#include <CGAL/Shear_seamless_parameterization/internal/cholmod_supernodes.h>
#include <CGAL/Shear_seamless_parameterization/internal/single_threaded_blas.h>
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
/// A model of `NewtonSolverTraits` on Eigen's `SimplicialLLT` (AMD ordering), the solver other
/// projected-Newton codes commonly use; `Eigen_LDLT_solver_traits` avoids its square roots.
///
/// \cgalModels `NewtonSolverTraits`
class Eigen_LLT_solver_traits
  : public internal::Eigen_factorization<Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>
{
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

/// \ingroup PkgShearSeamlessParameterizationSolver
/// The fill-reducing ordering of `Cholmod_solver_traits` (and of `Default_solver_traits` when
/// it chooses CHOLMOD). Defined without CHOLMOD too, so that options can name it.
enum class Cholmod_ordering
{
  Default,  ///< CHOLMOD's own choice: AMD, and METIS/NESDIS when AMD's fill is poor
  AMD,      ///< approximate minimum degree only
  METIS     ///< METIS nested dissection only (CHOLMOD built with METIS, as Debian's is)
};

#if defined(CGAL_SSP_USE_CHOLMOD) || defined(DOXYGEN_RUNNING)
namespace internal {

// the ordering CHOLMOD's last analysis selected (Default before one, or for another ordering)
inline Cholmod_ordering cholmod_selected_ordering(const cholmod_common& c)
{
  if(c.selected < 0 || c.selected >= CHOLMOD_MAXMETHODS) return Cholmod_ordering::Default;
  const int o = c.method[c.selected].ordering;
  return o == CHOLMOD_AMD ? Cholmod_ordering::AMD : o == CHOLMOD_METIS ? Cholmod_ordering::METIS : Cholmod_ordering::Default;
}

// puts `ordering` into `c` for the next analysis: one method, or (Default) nmethods = 0, with
// which CHOLMOD chooses itself (AMD, and METIS/NESDIS when AMD's fill is poor)
inline void set_cholmod_ordering(cholmod_common& c, Cholmod_ordering ordering)
{
  c.nmethods = (ordering == Cholmod_ordering::Default) ? 0 : 1;
  if(ordering != Cholmod_ordering::Default) c.method[0].ordering = (ordering == Cholmod_ordering::AMD) ? CHOLMOD_AMD : CHOLMOD_METIS;
  c.postorder = 1;
}

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationSolver
/// A model of `NewtonSolverTraits` on CHOLMOD's supernodal Cholesky factorization (package
/// libsuitesparse-dev; defined when `CGAL_SSP_USE_CHOLMOD` is). Only the lower triangle is read.
/// The supernodal factorization runs in dense BLAS kernels: it pays with an optimized BLAS
/// (OpenBLAS, package libopenblas0-pthread); with the reference BLAS it is slower than
/// `Eigen_LDLT_solver_traits`.
///
/// By default its calls run on one thread: CHOLMOD (SuiteSparse 5.12) runs small loops of the factorization in
/// OpenMP regions of a compiled-in team of 4 threads and OpenBLAS threads each dense kernel,
/// and the supernodes of a surface mesh are too small to gain from it (horse.ply, 97k faces,
/// 2 cores: the layout 11.7 -> 8.6 s, Newton 8.2 -> 6.2 s single-threaded). The caller's
/// OpenMP and OpenBLAS settings are restored after each call (OpenBLAS's thread count is
/// process-wide: two threads factorizing at once may see each other's setting). `set_single_threaded(false)`
/// (e.g. in the constructor of a derived class, since the optimizer default-constructs its
/// solver) leaves the threads to the libraries' own settings.
/// \tparam Ordering the fill-reducing ordering of the symbolic analyses until `set_ordering()`
/// chooses another (it is set in the `cholmod_common` at each analysis, over what a derived
/// class put there)
///
/// \cgalModels `NewtonSolverTraits`
template <Cholmod_ordering Ordering = Cholmod_ordering::Default>
class Cholmod_solver_traits
  : public internal::Eigen_factorization<internal::Supernodal_llt<double>>
{
  typedef internal::Eigen_factorization<internal::Supernodal_llt<double>> Base;

public:
  /// sets the fill-reducing ordering of the next `analyze_pattern()` (the template parameter
  /// gives the first one). METIS's nested dissection costs more to compute than AMD and gives
  /// a sparser factor on large meshes: it pays over many factorizations of one pattern (a
  /// Newton run), AMD over a few (the initial layout's).
  void set_ordering(Cholmod_ordering ordering) { m_ordering = ordering; }
  /// see `set_ordering()`
  Cholmod_ordering ordering() const { return m_ordering; }
  /// the ordering the last analysis used (CHOLMOD's choice with `Cholmod_ordering::Default`);
  /// `Cholmod_ordering::Default` before an analysis or for another one (NESDIS, given)
  Cholmod_ordering last_ordering() const
  {
    // (Eigen's cholmod() is not const)
    return internal::cholmod_selected_ordering(const_cast<Cholmod_solver_traits*>(this)->m_solver.cholmod());
  }
  /// whether the analysis, factorizations and solves run on the calling thread only (OpenMP
  /// regions and OpenBLAS kernels included; default: true)
  void set_single_threaded(bool single) { m_single_threaded = single; }
  /// see `set_single_threaded()`
  bool single_threaded() const { return m_single_threaded; }
  /// the number of threads OpenBLAS was set to during the last `factorize()` (0: OpenBLAS is
  /// not the BLAS of this process, or nothing was factorized yet)
  int blas_threads_of_last_factorization() const { return m_blas_threads; }
  /// whether the symbolic analysis merges the supernodes of the factor into larger ones than
  /// CHOLMOD's defaults do (default: true): up to 16 columns always, up to 64 with fewer than
  /// 80% explicit zeros, up to 128 with fewer than 20%, larger ones with fewer than 10%
  /// (CHOLMOD's `nrelax` 16/64/128, `zrelax` 0.8/0.2/0.1; it is set at each analysis, over
  /// what a derived class put into the `cholmod_common`). CHOLMOD runs small loops of each supernode in an
  /// OpenMP region, and each region costs a system call even on one thread: with fewer
  /// supernodes a Newton iteration of horse.ply (97k faces) factorizes in 0.21 instead of
  /// 0.29 s. `false`: CHOLMOD's own settings. Takes effect at the next `analyze_pattern()`.
  void set_relaxed_supernodes(bool relaxed) { m_relaxed = relaxed; }
  /// see `set_relaxed_supernodes()`
  bool relaxed_supernodes() const { return m_relaxed; }
  /// the number of supernodes of the factor of the last analysis (0 before one)
  std::size_t supernode_count() const { return this->m_solver.supernode_count(); }
  /// the entries the factor stores, explicit zeros of the merged supernodes included (0 before
  /// an analysis)
  std::size_t factor_entries() const { return this->m_solver.factor_entries(); }

  /// analyzes the pattern of `A` (the fill-reducing ordering and the supernodes)
  bool analyze_pattern(const Matrix& A)
  {
    cholmod_common& c = this->m_solver.cholmod();
    internal::set_cholmod_ordering(c, m_ordering);
    internal::set_supernode_amalgamation(c, m_relaxed);
    internal::Single_threaded_blas_scope scope(m_single_threaded);
    return Base::analyze_pattern(A);
  }
  /// factorizes `A` (same pattern as the analyzed one)
  bool factorize(const Matrix& A)
  {
    internal::Single_threaded_blas_scope scope(m_single_threaded);
    m_blas_threads = internal::openblas_threads();
    return Base::factorize(A);
  }
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x)
  {
    internal::Single_threaded_blas_scope scope(m_single_threaded);
    return Base::solve(b, x);
  }

private:
  Cholmod_ordering m_ordering = Ordering;
  bool m_single_threaded = true;
  bool m_relaxed = true;
  int m_blas_threads = 0;
};
#endif

/// \ingroup PkgShearSeamlessParameterizationSolver
/// The default model of `NewtonSolverTraits`: the faster of the above for the size at hand,
/// chosen in `analyze_pattern()`. Measured on 2 cores with OpenBLAS, seconds per Newton
/// iteration of the pipeline (10 shear + iso) in the solves, LDLT (AMD) vs CHOLMOD supernodal
/// (METIS, single-threaded, relaxed supernodes): elephant 5.6k faces 0.007 vs 0.010, knot1
/// 6.4k 0.015 vs 0.013, holes 8.3k 0.013 vs 0.014, fertility 9k 0.027 vs 0.019,
/// mech-holes-shark 10.2k 0.034 vs 0.024, fandisk 12.9k 0.043 vs 0.021, mannequin-devil
/// 25.9k 0.057 vs 0.042, beetle 38.7k 0.108 vs 0.079; with the hinge terms of the smoothness
/// energy (about 15 entries per row) rocker-arm 5k 0.031 vs 0.015, knot1 0.037 vs 0.018.
/// (The crossing was at 60k unknowns while CHOLMOD ran threaded, at 10k with CHOLMOD's own
/// supernodes.) So CHOLMOD with METIS (when available) where `prefers_supernodal()`, LDLT
/// otherwise.
///
/// \cgalModels `NewtonSolverTraits`
class Default_solver_traits
{
public:
  /// the matrix type
  typedef Eigen::SparseMatrix<double> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;

  /// the number of unknowns from which the supernodal factorization is used
  static Eigen::Index threshold() { return 8000; }
  /// whether the supernodal factorization is chosen for `A`: from `threshold()` unknowns on,
  /// or for dense patterns (hinge terms: 15 entries per row) from 50k non-zeros on
  static bool prefers_supernodal(const Matrix& A)
  {
    return A.rows() >= threshold() || (A.nonZeros() >= 50000 && A.nonZeros() >= 12 * A.rows());
  }
  /// whether the supernodal (CHOLMOD) factorization was chosen
  bool uses_cholmod() const { return m_cholmod; }
  /// whether CHOLMOD's calls run single-threaded (default: true; see
  /// `Cholmod_solver_traits::set_single_threaded()`; no effect without CHOLMOD)
  void set_single_threaded(bool single)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    m_supernodal.set_single_threaded(single);
#else
    (void)single;
#endif
  }

  /// see `Cholmod_solver_traits::set_relaxed_supernodes()` (no effect without CHOLMOD)
  void set_relaxed_supernodes(bool relaxed)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    m_supernodal.set_relaxed_supernodes(relaxed);
#else
    (void)relaxed;
#endif
  }
  /// sets the ordering of CHOLMOD's next analysis (default `Cholmod_ordering::METIS`; see
  /// `Cholmod_solver_traits::set_ordering()`; the simplicial factorization always uses AMD; no
  /// effect without CHOLMOD)
  void set_ordering(Cholmod_ordering ordering)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    m_supernodal.set_ordering(ordering);
#endif
    m_ordering = ordering;
  }
  /// see `set_ordering()`
  Cholmod_ordering ordering() const { return m_ordering; }
  /// the ordering of the last analysis if CHOLMOD was chosen for it, else
  /// `Cholmod_ordering::Default` (see `Cholmod_solver_traits::last_ordering()`)
  Cholmod_ordering last_ordering() const
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod) return m_supernodal.last_ordering();
#endif
    return Cholmod_ordering::Default;
  }

  /// the supernodes of the last analysis when CHOLMOD was chosen, else 0
  std::size_t supernode_count() const
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod) return m_supernodal.supernode_count();
#endif
    return 0;
  }

  /// chooses the solver by the size of `A` and analyzes the pattern
  bool analyze_pattern(const Matrix& A)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    m_cholmod = prefers_supernodal(A);
    if(m_cholmod) return m_supernodal.analyze_pattern(A);
#endif
    return m_simplicial.analyze_pattern(A);
  }
  /// factorizes `A` (same pattern as the analyzed one)
  bool factorize(const Matrix& A)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod) return m_supernodal.factorize(A);
#endif
    return m_simplicial.factorize(A);
  }
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod) return m_supernodal.solve(b, x);
#endif
    return m_simplicial.solve(b, x);
  }

private:
  bool m_cholmod = false;
  Cholmod_ordering m_ordering = Cholmod_ordering::METIS;
  Eigen_LDLT_solver_traits m_simplicial;
#if defined(CGAL_SSP_USE_CHOLMOD)
  Cholmod_solver_traits<Cholmod_ordering::METIS> m_supernodal;
#endif
};

namespace internal {

template <class SolverTraits, class = void>
struct Has_set_ordering : std::false_type {};
template <class SolverTraits>
struct Has_set_ordering<SolverTraits, std::void_t<decltype(std::declval<SolverTraits&>().set_ordering(Cholmod_ordering::AMD))>>
  : std::true_type {};

// `solver.set_ordering(ordering)` for the solver traits that have it (the CHOLMOD-based ones
// and Default_solver_traits, or a user's model that adds it); nothing for the others
template <class SolverTraits>
void set_ordering_if_supported(SolverTraits& solver, Cholmod_ordering ordering)
{
  if constexpr(Has_set_ordering<SolverTraits>::value) solver.set_ordering(ordering);
  else (void)solver, (void)ordering;
}

} // namespace internal

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_LINEAR_SOLVER_TRAITS_H
