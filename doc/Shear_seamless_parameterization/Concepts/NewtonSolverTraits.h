/*!
\ingroup PkgShearSeamlessParameterizationConcepts
\cgalConcept

A sparse symmetric positive definite solver for projected Newton: the sparsity pattern of the
Hessian never changes, so the symbolic analysis is done once and every iteration is one
numeric factorization and one solve. Only the lower triangle of the matrix is passed.

\cgalHasModel `CGAL::Shear_seamless_parameterization::Eigen_LDLT_solver_traits`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Eigen_LLT_solver_traits`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Cholmod_solver_traits<Ordering>`
*/
class NewtonSolverTraits
{
public:
  /// \name Types
  /// @{

  /// `Eigen::SparseMatrix<double>`
  typedef unspecified_type Matrix;
  /// `Eigen::VectorXd`
  typedef unspecified_type Vector;

  /// @}

  /// \name Operations
  /// @{

  /// analyzes the sparsity pattern of `A` (once)
  bool analyze_pattern(const Matrix& A);
  /// factorizes `A`, which has the analyzed pattern; returns false if it is not positive definite
  bool factorize(const Matrix& A);
  /// solves `A x = b` with the last factorization
  bool solve(const Vector& b, Vector& x);

  /// @}
};
