// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_COMPLEX_POISSON_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_COMPLEX_POISSON_H

// The field-aligned Poisson system of the initial layout in complex form.
//
// The energy sum_f w_f ||J_f - A_f||^2 with J_f = (G_f X_f)^T (X_f: the 3 corner UVs, one row
// per corner) is, in the complex corner UVs z = u + i v,
//   w_f (z^H K_f z - 2 Re(z^H c_f) + ||A_f||^2),   K_f = G_f^T G_f (real 3x3),
//   c_f(a) = (G_f^T A_f^T)(a, 0) + i (G_f^T A_f^T)(a, 1),
// since ||J||^2 = u^T K u + v^T K v and <J, A> = sum_a u_a g_a0 + v_a g_a1. The wedges are
// complex-linear in the free unknowns (Seamless_space::terms(): z_w = sum c_t y_t), so the
// energy is a Hermitian quadratic form in the complex y, H y = b with
//   H = sum_f w_f T_f^H K_f T_f,   b = sum_f w_f T_f^H c_f.
// The real system the generic assembler builds (2m unknowns) is exactly this one realified;
// the complex one has half the unknowns and a quarter of the entries, and its supernodal
// factorization is ~5x faster (horse, 48k complex unknowns: 0.23 s against 1.4 s).

#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>

#include <Eigen/Sparse>
#if defined(CGAL_SSP_USE_CHOLMOD)
#include <CGAL/Shear_seamless_parameterization/internal/cholmod_supernodes.h>
#include <CGAL/Shear_seamless_parameterization/internal/single_threaded_blas.h>
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <array>
#include <complex>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

template <class TriangleMesh>
class Complex_poisson_system
{
public:
  typedef std::complex<double> Complex;
  typedef Eigen::SparseMatrix<Complex> Matrix;  // the Hermitian H (both triangles; the solvers read the lower one)

  explicit Complex_poisson_system(const Seamless_problem<TriangleMesh>& problem) : m_problem(problem)
  {
    const auto& space = problem.space();
    const std::size_t n = space.free_count(), nw = space.wedge_count(), nf = problem.face_count();
    // T in complex form (wedges x free unknowns) and its adjoint
    std::vector<Eigen::Triplet<Complex>> t;
    for(std::size_t w = 0; w < nw; ++w)
      for(const auto& term : space.terms(w)) t.emplace_back(int(w), int(term.first), term.second);
    m_T.resize(Eigen::Index(nw), Eigen::Index(n));
    m_T.setFromTriplets(t.begin(), t.end());
    m_T.makeCompressed();
    m_T_adjoint = m_T.adjoint();
    // the wedge Laplacian L = sum_f w_f K_f: a fixed pattern (every face's 9 entries, zero or
    // not, so that H = T^H L T has the same pattern for every weight set), positions recorded
    std::vector<Eigen::Triplet<Complex>> l;
    l.reserve(9 * nf);
    for(std::size_t i = 0; i < nf; ++i)
      for(std::size_t a : problem.wedges(i))
        for(std::size_t c : problem.wedges(i)) l.emplace_back(int(a), int(c), Complex(1.));
    m_L.resize(Eigen::Index(nw), Eigen::Index(nw));
    m_L.setFromTriplets(l.begin(), l.end());
    m_L.makeCompressed();
    auto position = [&](std::size_t row, std::size_t col) {
      const int* begin = m_L.innerIndexPtr() + m_L.outerIndexPtr()[col];
      const int* end = m_L.innerIndexPtr() + m_L.outerIndexPtr()[col + 1];
      return std::size_t(std::lower_bound(begin, end, int(row)) - m_L.innerIndexPtr());
    };
    m_K.resize(nf);
    m_c.resize(nf);
    m_position.resize(nf);
    for(std::size_t i = 0; i < nf; ++i)
    {
      const Eigen::Matrix<double, 2, 3>& G = problem.triangle(i).G();
      m_K[i] = G.transpose() * G;
      const Eigen::Matrix<double, 3, 2> g = G.transpose() * problem.frame(i).transpose();
      const auto& w = problem.wedges(i);
      for(int a = 0; a < 3; ++a)
      {
        m_c[i][std::size_t(a)] = Complex(g(a, 0), g(a, 1));
        for(int c = 0; c < 3; ++c) m_position[i][std::size_t(3 * a + c)] = position(w[std::size_t(a)], w[std::size_t(c)]);
      }
    }
  }

  // H and b for the face weights problem.weight(i) * factor[i]: L and the wedge right-hand
  // side by a scatter, then H = T^H L T and b = T^H c (the sparse products accumulate the
  // long expressions of meshes with many cones and handles without storing per-face blocks)
  void assemble(const std::vector<double>& factor, Eigen::VectorXcd& b)
  {
    std::fill(m_L.valuePtr(), m_L.valuePtr() + m_L.nonZeros(), Complex(0.));
    Eigen::VectorXcd c = Eigen::VectorXcd::Zero(m_L.rows());
    Complex* values = m_L.valuePtr();
    for(std::size_t i = 0; i < m_problem.face_count(); ++i)
    {
      const double w = m_problem.weight(i) * factor[i];
      const auto& wedges = m_problem.wedges(i);
      for(int a = 0; a < 3; ++a)
      {
        c[Eigen::Index(wedges[std::size_t(a)])] += w * m_c[i][std::size_t(a)];
        for(int k = 0; k < 3; ++k) values[m_position[i][std::size_t(3 * a + k)]] += w * m_K[i](a, k);
      }
    }
    const Matrix LT = m_L * m_T;
    m_H = m_T_adjoint * LT;
    b = m_T_adjoint * c;
  }

  const Matrix& matrix() const { return m_H; }

private:
  const Seamless_problem<TriangleMesh>& m_problem;
  Matrix m_T, m_T_adjoint, m_L, m_H;
  std::vector<Eigen::Matrix3d> m_K;
  std::vector<std::array<Complex, 3>> m_c;
  std::vector<std::array<std::size_t, 9>> m_position;
};

// Cholesky factorization of a complex Hermitian positive definite matrix (lower triangle):
// CHOLMOD's supernodal one from `threshold()` unknowns when CHOLMOD is available (ordering:
// `set_ordering()`, METIS by default), Eigen's SimplicialLDLT (AMD) otherwise. Analyze once,
// factorize per weight set.
class Complex_cholesky
{
public:
  typedef std::complex<double> Complex;
  typedef Eigen::SparseMatrix<Complex> Matrix;

  static Eigen::Index threshold() { return 10000; }

  Complex_cholesky()
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    set_supernode_amalgamation(m_supernodal.cholmod(), true);  // see cholmod_supernodes.h
#endif
  }

  bool uses_cholmod() const { return m_cholmod; }
  // the ordering of the next analysis (METIS until set; Default: CHOLMOD's own choice)
  void set_ordering(Cholmod_ordering ordering) { m_ordering = ordering; }
  // the ordering of the last analysis if CHOLMOD was chosen for it, else Default
  Cholmod_ordering last_ordering() const
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod) return cholmod_selected_ordering(const_cast<Complex_cholesky*>(this)->m_supernodal.cholmod());
#endif
    return Cholmod_ordering::Default;
  }

  bool analyze_pattern(const Matrix& A)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    m_cholmod = A.rows() >= threshold();
    if(m_cholmod)
    {
      set_cholmod_ordering(m_supernodal.cholmod(), m_ordering);
      Single_threaded_blas_scope scope;  // see single_threaded_blas.h
      m_supernodal.analyzePattern(A);
      return m_supernodal.info() == Eigen::Success;
    }
#endif
    m_simplicial.analyzePattern(A);
    return m_simplicial.info() == Eigen::Success;
  }
  bool factorize(const Matrix& A)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod)
    {
      Single_threaded_blas_scope scope;
      m_supernodal.factorize(A);
      return m_supernodal.info() == Eigen::Success;
    }
#endif
    m_simplicial.factorize(A);
    return m_simplicial.info() == Eigen::Success && (m_simplicial.vectorD().real().array() > 0.).all();
  }
  bool solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x)
  {
#if defined(CGAL_SSP_USE_CHOLMOD)
    if(m_cholmod)
    {
      Single_threaded_blas_scope scope;
      x = m_supernodal.solve(b);
      return m_supernodal.info() == Eigen::Success && x.allFinite();
    }
#endif
    x = m_simplicial.solve(b);
    return m_simplicial.info() == Eigen::Success && x.allFinite();
  }

private:
  bool m_cholmod = false;
  Cholmod_ordering m_ordering = Cholmod_ordering::METIS;
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> m_simplicial;
#if defined(CGAL_SSP_USE_CHOLMOD)
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> m_supernodal;
#endif
};

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_COMPLEX_POISSON_H
