// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H

// A NewtonProblem restricted to a linear subspace y = N z of its unknowns: how constraints
// that are not seam constraints (feature curves on iso-lines, real-valued and so outside the
// complex elimination of Seamless_space) enter the optimizer without a penalty.

#include <CGAL/Shear_seamless_parameterization/Linear_subspace.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Shear_seamless_parameterization {

namespace internal {

// lower triangle of A (square), compressed
inline Eigen::SparseMatrix<double> lower_part(const Eigen::SparseMatrix<double>& A)
{
  Eigen::SparseMatrix<double> L = A.triangularView<Eigen::Lower>();
  L.makeCompressed();
  return L;
}

// The number of terms N_ia P_ij N_jb of N^T P N over the lower entries P_ij (i >= j): the size
// of a one-pass reduction plan, and the work of `reduced_lower_pattern()`
inline double reduction_terms(const Eigen::SparseMatrix<double>& P_lower, const Eigen::SparseMatrix<double, Eigen::RowMajor>& N)
{
  double size = 0.;
  const int* N_outer = N.outerIndexPtr();
  for(Eigen::Index j = 0; j < P_lower.outerSize(); ++j)
    for(Eigen::SparseMatrix<double>::InnerIterator it(P_lower, j); it; ++it)
      if(it.row() >= j)
        size += double(N_outer[it.row() + 1] - N_outer[it.row()]) * double(N_outer[j + 1] - N_outer[j]);
  return size;
}

// whether the one-pass plan (and the symbolic pattern) is small enough: rows of N with many
// entries (many crossing iso-lines through cones) make it much larger than P
inline bool one_pass_reduction_pays(double terms, Eigen::Index P_nonzeros)
{
  return terms <= 4. * double(P_nonzeros) + 1e5;
}

// The structure of the lower triangle of N^T P N for the lower triangle `P_lower` of a symmetric
// pattern, found symbolically (values 1, no product, so no entry cancels): (a, b), a >= b, is
// an entry when some P_ij, i >= j, has N_ia N_jb or N_ib N_ja. Each column's rows are counted,
// gathered and sorted: horse.ply (740k entries) 0.066 -> 0.020 s, against Eigen's general
// product N^T (P + P^T) N with its full copy of P. For the short rows of N only (see
// `one_pass_reduction_pays()`): it visits every term.
inline Eigen::SparseMatrix<double> reduced_lower_pattern(const Eigen::SparseMatrix<double>& P_lower,
                                                         const Eigen::SparseMatrix<double, Eigen::RowMajor>& N)
{
  typedef Eigen::SparseMatrix<double, Eigen::RowMajor> Row_matrix;
  const Eigen::Index n = N.cols();
  const int* N_outer = N.outerIndexPtr();
  const int* N_inner = N.innerIndexPtr();
  // f(row, column) for every product term, duplicates included
  auto each_term = [&](auto&& f) {
    for(Eigen::Index j = 0; j < P_lower.outerSize(); ++j)
      for(Eigen::SparseMatrix<double>::InnerIterator it(P_lower, j); it; ++it)
      {
        const Eigen::Index i = it.row();
        if(i < j) continue;
        for(int ka = N_outer[i]; ka < N_outer[i + 1]; ++ka)
          for(int kb = N_outer[j]; kb < N_outer[j + 1]; ++kb)
          {
            const int a = N_inner[ka], b = N_inner[kb];
            f((std::max)(a, b), (std::min)(a, b));
          }
      }
  };
  static_assert(std::is_same<Row_matrix::StorageIndex, int>::value, "int indices");
  std::vector<Eigen::Index> start(std::size_t(n) + 1, 0);
  each_term([&](int, int c) { ++start[std::size_t(c) + 1]; });
  for(Eigen::Index c = 0; c < n; ++c) start[std::size_t(c) + 1] += start[std::size_t(c)];
  const std::size_t terms = std::size_t(start.back());
  std::vector<int> rows(terms);
  std::vector<Eigen::Index> fill(start.begin(), start.end() - 1);
  each_term([&](int r, int c) { rows[std::size_t(fill[std::size_t(c)]++)] = r; });
  // sort and unique each column in place, compacted to the front
  Eigen::Index nnz = 0;
  std::vector<int> outer(std::size_t(n) + 1, 0);
  for(Eigen::Index c = 0; c < n; ++c)
  {
    int* begin = rows.data() + start[std::size_t(c)];
    int* end = rows.data() + start[std::size_t(c) + 1];
    std::sort(begin, end);
    end = std::unique(begin, end);
    for(int* r = begin; r != end; ++r) rows[std::size_t(nnz++)] = *r;
    outer[std::size_t(c) + 1] = int(nnz);
  }
  eigen_assert(nnz <= Eigen::Index(std::numeric_limits<int>::max()));
  Eigen::SparseMatrix<double> R(n, n);
  R.resizeNonZeros(nnz);
  std::copy(outer.begin(), outer.end(), R.outerIndexPtr());
  std::copy(rows.begin(), rows.begin() + nnz, R.innerIndexPtr());
  std::fill(R.valuePtr(), R.valuePtr() + nnz, 1.);
  return R;
}

// What restricting a Hessian pattern P to y = N z needs, independent of the energy: N^T, the
// pattern of N^T P N and the plan of the reduction (see Subspace_problem::build_plan). Problems
// on the same pattern and subspace share one (the layout's Poisson and untangling objectives:
// horse.ply, 0.5 s per build).
struct Subspace_reduction
{
  typedef Eigen::SparseMatrix<double> Matrix;
  // (int: the index type of Eigen's sparse matrices; 16 bytes an entry)
  struct Plan_entry { int from, to; double c; };
  Matrix Nt, pattern;
  std::vector<Plan_entry> plan;
  Eigen::Index plan_nonzeros = 0;
  // where `plan` would be too large (long rows of N): two passes through M = N^T H (H full) in
  // its fixed pattern of `M_nonzeros` entries: `to_M` from H's lower entries into M, then
  // `from_M` from M into the lower triangle of M N
  std::vector<Plan_entry> to_M, from_M;
  Eigen::Index M_nonzeros = 0;
  Matrix source_pattern, N;  // P (its structure) and N, to check a reuse

  // whether it was built for pattern P (same structure) and this N (same entries): O(nnz)
  bool matches(const Matrix& P, const Matrix& other_N) const
  {
    return same_structure(P, source_pattern) && same_structure(other_N, N) &&
           std::equal(N.valuePtr(), N.valuePtr() + N.nonZeros(), other_N.valuePtr());
  }
  static bool same_structure(const Matrix& a, const Matrix& b)
  {
    if(a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros() || !a.isCompressed() ||
       !b.isCompressed())
      return false;
    return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
  }
};

} // namespace internal

/// \ingroup PkgShearSeamlessParameterizationOptimizer
/// A model of `NewtonProblem`: `Problem` (a `NewtonProblem`, e.g. a `Seamless_objective`) on the
/// subspace `y = N z` of a `Linear_subspace`. Gradient `N^T g`, Hessian `N^T H N` (PSD where `H`
/// is), the step bound and the change norm of `N p`. The Hessian's pattern is fixed (that of
/// `N^T P N` for the problem's pattern `P`), so the solver's analysis is done once.
template <class Problem>
class Subspace_problem
{
public:
  /// `Eigen::SparseMatrix<double>`
  typedef Eigen::SparseMatrix<double> Matrix;
  /// `Eigen::VectorXd`
  typedef Eigen::VectorXd Vector;

  /// wraps `problem` (kept by reference) on `subspace` (kept by reference). `shared`: the
  /// reduction of another `Subspace_problem` (its `reduction()`), used when it was built for the
  /// same pattern and the same `N` (an objective with other energies on the same
  /// `Seamless_problem` and subspace; checked entry by entry), else ignored
  Subspace_problem(Problem& problem, const Linear_subspace& subspace,
                   std::shared_ptr<const internal::Subspace_reduction> shared = nullptr)
    : m_problem(problem), m_subspace(subspace)
  {
    const Matrix& P = problem.pattern();
    if(shared && shared->matches(P, subspace.N))
    {
      m_reduction = std::move(shared);
      return;
    }
    auto r = std::make_shared<internal::Subspace_reduction>();
    r->Nt = subspace.N.transpose();
    r->source_pattern = P;
    r->source_pattern.makeCompressed();
    r->N = subspace.N;
    r->N.makeCompressed();
    m_building = r.get();
    // N by rows, and whether the one-pass plan pays: for the pattern and for the plan
    const Eigen::SparseMatrix<double, Eigen::RowMajor> N_rows(subspace.N);
    const bool one_pass = internal::one_pass_reduction_pays(internal::reduction_terms(P, N_rows), P.nonZeros());
    if(one_pass)
      r->pattern = internal::reduced_lower_pattern(P, N_rows);
    else
    {
      // long rows of N: the general product (it sums N^T P first) is cheaper than every term
      Matrix ones = P;
      for(Eigen::Index k = 0; k < ones.nonZeros(); ++k) ones.valuePtr()[k] = 1.;
      r->pattern = reduce(ones);
    }
    build_plan(P, N_rows, one_pass, *r);
    m_building = nullptr;
    m_reduction = std::move(r);
  }

  /// returns the reduction of the pattern to the subspace, to share with another
  /// `Subspace_problem` on the same pattern and subspace
  std::shared_ptr<const internal::Subspace_reduction> reduction() const { return m_reduction; }

  /// returns `dim(z)`
  std::size_t dimension() const { return m_subspace.dimension(); }
  /// returns the Hessian's pattern (lower triangle)
  const Matrix& pattern() const { return m_reduction->pattern; }
  /// returns the energy at `N z`
  double energy(const Vector& z) const { return m_problem.energy(m_subspace.y(z)); }
  /// returns the energy at `N z`, its gradient and Hessian in `z`
  double evaluate(const Vector& z, Vector& gradient, Matrix& hessian, Eigenvalue_filter filter, double regularization)
  {
    const double e = m_problem.evaluate(m_subspace.y(z), m_g, m_H, filter, regularization);
    // outside the domain (a flipped face of a barrier energy) the problem fills no derivatives
    if(!(e < std::numeric_limits<double>::infinity())) return e;
    gradient = reduction_data().Nt * m_g;
    hessian = reduce(m_H);
    return e;
  }
  /// same, with the exact Hessian (when `Problem` has `evaluate_with_exact()`; else it
  /// evaluates twice)
  double evaluate_with_exact(const Vector& z, Vector& gradient, Matrix& hessian, Matrix& exact_hessian,
                             Eigenvalue_filter filter, double regularization)
  {
    const Vector y = m_subspace.y(z);
    double e = 0.;
    if constexpr(internal::has_evaluate_with_exact<std::decay_t<Problem>>::value)
      e = m_problem.evaluate_with_exact(y, m_g, m_H, m_H_exact, filter, regularization);
    else
    {
      Vector g_exact;
      m_problem.evaluate(y, g_exact, m_H_exact, Eigenvalue_filter::None, regularization);
      e = m_problem.evaluate(y, m_g, m_H, filter, regularization);
    }
    if(!(e < std::numeric_limits<double>::infinity())) return e;
    gradient = reduction_data().Nt * m_g;
    hessian = reduce(m_H);
    exact_hessian = reduce(m_H_exact);
    return e;
  }
  /// returns the largest valid step along `p` (in `z`) from `z`
  double max_step(const Vector& z, const Vector& p, double t_max) const
  {
    return m_problem.max_step(m_subspace.y(z), m_subspace.direction(p), t_max);
  }
  /// returns the norm of the change `N p`
  double change_norm(const Vector& p) const { return m_problem.change_norm(m_subspace.direction(p)); }
  /// returns whether the problem is scale invariant (on a linear subspace, when the problem is;
  /// never on an affine one: scaling `z` does not scale `y`)
  bool scale_invariant() const
  {
    if(m_subspace.is_affine()) return false;
    if constexpr(internal::has_scale_invariance<std::decay_t<Problem>>::value)
      return m_problem.scale_invariant();
    else
      return false;
  }

private:
  // The plan of N^T H N for H in the problem's fixed pattern: each entry (i, j) of H's lower
  // triangle adds H_ij N_ia N_jb to entry (a, b) of the result and, off the diagonal, the same
  // to (b, a): the lower triangle gets it once, twice on its diagonal. Precomputed once, a
  // reduction is then one pass over the plan instead of a general sparse product per
  // evaluation (fandisk, 698 iso-line edges: 87 -> 74 ms per Newton iteration).
  typedef internal::Subspace_reduction::Plan_entry Plan_entry;
  // the reduction in use: the one being built (in the constructor), else the shared one
  const internal::Subspace_reduction& reduction_data() const { return m_building != nullptr ? *m_building : *m_reduction; }
  // N: the subspace's N by rows; one_pass: `one_pass_reduction_pays()` for H_pattern and N
  void build_plan(const Matrix& H_pattern, const Eigen::SparseMatrix<double, Eigen::RowMajor>& N, bool one_pass,
                  internal::Subspace_reduction& r)
  {
    std::vector<Plan_entry>& plan = r.plan;
    const Matrix& reduced = r.pattern;
    plan.clear();
    r.plan_nonzeros = H_pattern.nonZeros();
    // a plan much larger than H (long rows of N: many crossing iso-lines through cones) costs
    // more to build and to run than two passes through N^T H: build those instead
    if(!one_pass)
    {
      build_two_pass_plan(H_pattern, N, r);
      return;
    }
    auto position = [&](int a, int b, Eigen::Index& at) {  // of (max, min) in reduced
      const int row = (std::max)(a, b), col = (std::min)(a, b);
      const int* begin = reduced.innerIndexPtr() + reduced.outerIndexPtr()[col];
      const int* end = reduced.innerIndexPtr() + reduced.outerIndexPtr()[col + 1];
      const int* pos = std::lower_bound(begin, end, row);
      if(pos == end || *pos != row) return false;
      at = Eigen::Index(pos - reduced.innerIndexPtr());
      return true;
    };
    // reserved at an upper bound (|N_i| |N_j| per entry): grown by doubling, the copies of each
    // new block were a tenth of cheese.off's layout; the unused tail of the reservation is never
    // touched, so it costs no physical memory
    auto row_length = [&N](Eigen::Index i) { return std::size_t(N.outerIndexPtr()[i + 1] - N.outerIndexPtr()[i]); };
    std::size_t bound = 0;
    for(Eigen::Index col = 0; col < H_pattern.outerSize(); ++col)
      for(Eigen::Index k = H_pattern.outerIndexPtr()[col]; k < H_pattern.outerIndexPtr()[col + 1]; ++k)
        if(H_pattern.innerIndexPtr()[k] >= col) bound += row_length(H_pattern.innerIndexPtr()[k]) * row_length(col);
    plan.reserve(bound);
    for(Eigen::Index col = 0; col < H_pattern.outerSize(); ++col)
      for(Eigen::Index k = H_pattern.outerIndexPtr()[col]; k < H_pattern.outerIndexPtr()[col + 1]; ++k)
      {
        const Eigen::Index i = H_pattern.innerIndexPtr()[k], j = col;  // lower: i >= j
        if(i < j) continue;
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ia(N, i); ia; ++ia)
          for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator jb(N, j); jb; ++jb)
          {
            // H_ij N_ia N_jb at (a, b), and for i != j the transposed entry H_ji = H_ij at (b, a)
            Eigen::Index at = 0;
            const double c = ia.value() * jb.value();
            const int a = int(ia.col()), b = int(jb.col());
            // a diagonal entry of H gives R_ab = R_ba: the lower one once (visited as (a, b) and (b, a))
            if(i == j && a < b) continue;
            if(i != j && a == b) { if(position(a, b, at)) plan.push_back({int(k), int(at), 2. * c}); continue; }
            if(position(a, b, at)) plan.push_back({int(k), int(at), c});
          }
      }
  }

  // The plan in two passes through M = N^T H: H's lower entry k at (i, j) is H_ij = H_ji, so
  // it adds N_ia H_ij to M_aj and, off the diagonal, N_ja H_ij to M_ai; then M_aj adds
  // M_aj N_jb to R_ab for a >= b. About 2 nnz(H) r + nnz(M) r / 2 entries for rows of N of r
  // entries (H's lower triangle), against nnz(H) r^2 for the one-pass plan. cheese.off, 5417 iso-line edges
  // through 1310 cones: the general products took 0.1 s per Newton iteration.
  void build_two_pass_plan(const Matrix& H_pattern, const Eigen::SparseMatrix<double, Eigen::RowMajor>& N,
                           internal::Subspace_reduction& r)
  {
    const Eigen::Index n = H_pattern.rows();
    // H full, each value the index of its lower entry (exact in a double below 2^53)
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(std::size_t(2 * H_pattern.nonZeros()));
    for(Eigen::Index col = 0; col < H_pattern.outerSize(); ++col)
      for(Eigen::Index k = H_pattern.outerIndexPtr()[col]; k < H_pattern.outerIndexPtr()[col + 1]; ++k)
      {
        const Eigen::Index i = H_pattern.innerIndexPtr()[k];
        if(i < col) continue;
        t.emplace_back(int(i), int(col), double(k));
        if(i != col) t.emplace_back(int(col), int(i), double(k));
      }
    Matrix H_index(n, n);
    H_index.setFromTriplets(t.begin(), t.end(), [](double a, double) { return a; });
    t.clear();
    t.shrink_to_fit();
    // M's pattern: |N|^T |H| (no cancellation)
    Matrix H_ones = H_index, Nt_abs = r.Nt;
    for(Eigen::Index k = 0; k < H_ones.nonZeros(); ++k) H_ones.valuePtr()[k] = 1.;
    for(Eigen::Index k = 0; k < Nt_abs.nonZeros(); ++k) Nt_abs.valuePtr()[k] = std::abs(Nt_abs.valuePtr()[k]);
    Matrix M = Nt_abs * H_ones;
    M.makeCompressed();
    auto position = [](const Matrix& A, Eigen::Index row, Eigen::Index col, Eigen::Index& at) {
      const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[col];
      const int* end = A.innerIndexPtr() + A.outerIndexPtr()[col + 1];
      const int* pos = std::lower_bound(begin, end, int(row));
      if(pos == end || *pos != int(row)) return false;
      at = Eigen::Index(pos - A.innerIndexPtr());
      return true;
    };
    std::vector<Plan_entry> to_M, from_M;
    // reserved at upper bounds, as in build_plan()
    auto row_length = [&N](Eigen::Index i) { return std::size_t(N.outerIndexPtr()[i + 1] - N.outerIndexPtr()[i]); };
    std::size_t to_bound = 0, from_bound = 0;
    for(Eigen::Index j = 0; j < H_index.outerSize(); ++j)
      for(Matrix::InnerIterator it(H_index, j); it; ++it) to_bound += row_length(it.row());
    for(Eigen::Index j = 0; j < M.outerSize(); ++j)
      from_bound += std::size_t(M.outerIndexPtr()[j + 1] - M.outerIndexPtr()[j]) * row_length(j);
    to_M.reserve(to_bound);
    from_M.reserve(from_bound);
    for(Eigen::Index j = 0; j < H_index.outerSize(); ++j)
      for(Matrix::InnerIterator it(H_index, j); it; ++it)
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator ia(N, it.row()); ia; ++ia)
        {
          Eigen::Index at = 0;
          if(position(M, ia.col(), j, at)) to_M.push_back({int(it.value()), int(at), ia.value()});
        }
    const Matrix& reduced = r.pattern;
    for(Eigen::Index j = 0; j < M.outerSize(); ++j)
      for(Eigen::Index k = M.outerIndexPtr()[j]; k < M.outerIndexPtr()[j + 1]; ++k)
      {
        const Eigen::Index a = M.innerIndexPtr()[k];
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator jb(N, j); jb; ++jb)
        {
          Eigen::Index at = 0;
          if(a >= jb.col() && position(reduced, a, jb.col(), at)) from_M.push_back({int(k), int(at), jb.value()});
        }
      }
    r.to_M = std::move(to_M);
    r.from_M = std::move(from_M);
    r.M_nonzeros = M.nonZeros();
  }

  // lower triangle of N^T H N, H given by its lower triangle, written into reduced's pattern
  Matrix reduce(const Matrix& H_lower) const
  {
    const internal::Subspace_reduction& r = reduction_data();
    const std::vector<Plan_entry>& plan = r.plan;
    const Matrix& reduced = r.pattern;
    if(!plan.empty() && H_lower.nonZeros() == r.plan_nonzeros && H_lower.isCompressed())
    {
      Matrix out = reduced;
      double* v = out.valuePtr();
      for(Eigen::Index k = 0; k < out.nonZeros(); ++k) v[k] = 0.;
      const double* h = H_lower.valuePtr();
      for(const Plan_entry& e : plan) v[e.to] += e.c * h[e.from];
      return out;
    }
    if(!r.to_M.empty() && H_lower.nonZeros() == r.plan_nonzeros && H_lower.isCompressed())
    {
      // M's values in a buffer kept between evaluations (cheese: some 8 MB, a fresh mapping
      // and its page faults every Newton iteration otherwise)
      std::vector<double>& m = m_M_values;
      m.assign(std::size_t(r.M_nonzeros), 0.);
      const double* h = H_lower.valuePtr();
      for(const Plan_entry& e : r.to_M) m[std::size_t(e.to)] += e.c * h[e.from];
      Matrix out = reduced;
      double* v = out.valuePtr();
      for(Eigen::Index k = 0; k < out.nonZeros(); ++k) v[k] = 0.;
      for(const Plan_entry& e : r.from_M) v[e.to] += e.c * m[std::size_t(e.from)];
      return out;
    }
    const Matrix H = H_lower.template selfadjointView<Eigen::Lower>();
    Matrix R = internal::lower_part(Matrix(r.Nt * H * m_subspace.N));
    if(reduced.nonZeros() == 0) return R;  // building the pattern (long rows of N)
    // the product's structure can lose entries that cancel: scatter into the fixed pattern
    Matrix out = reduced;
    for(Eigen::Index k = 0; k < out.nonZeros(); ++k) out.valuePtr()[k] = 0.;
    for(Eigen::Index c = 0; c < R.outerSize(); ++c)
    {
      const int* begin = out.innerIndexPtr() + out.outerIndexPtr()[c];
      const int* end = out.innerIndexPtr() + out.outerIndexPtr()[c + 1];
      for(Matrix::InnerIterator it(R, c); it; ++it)
      {
        const int* pos = std::lower_bound(begin, end, int(it.row()));
        if(pos != end && *pos == int(it.row())) out.valuePtr()[pos - out.innerIndexPtr()] = it.value();
      }
    }
    return out;
  }

  Problem& m_problem;
  const Linear_subspace& m_subspace;
  std::shared_ptr<const internal::Subspace_reduction> m_reduction;
  internal::Subspace_reduction* m_building = nullptr;
  Vector m_g;
  Matrix m_H, m_H_exact;
  mutable std::vector<double> m_M_values;  // the two-pass reduction's M (see reduce())
};

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_SUBSPACE_PROBLEM_H
