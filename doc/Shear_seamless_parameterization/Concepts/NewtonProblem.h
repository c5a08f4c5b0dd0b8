/*!
\ingroup PkgShearSeamlessParameterizationConcepts
\cgalConcept

What `Newton_optimizer::minimize()` minimizes: a smooth energy of `n` unknowns with a Hessian of
fixed sparsity pattern, and a bound on the step that keeps the iterate valid (the foldover-free
line search). `Seamless_objective` (an energy over a `Seamless_problem`) is the package's
model; a user's model can be any other problem with these members (see the test
`Newton_optimizer.minimizes_a_user_problem`).

\cgalHasModel `CGAL::Shear_seamless_parameterization::Seamless_objective`
*/
class NewtonProblem
{
public:
  /// \name Types
  /// @{

  /// `Eigen::SparseMatrix<double>` (the lower triangle is filled and read)
  typedef unspecified_type Matrix;
  /// `Eigen::VectorXd`
  typedef unspecified_type Vector;

  /// @}

  /// \name Operations
  /// @{

  /// returns the number of unknowns `n`
  std::size_t dimension() const;
  /// returns the sparsity pattern of the Hessian (lower triangle, compressed, constant): the
  /// optimizer's solver analyzes it once
  const Matrix& pattern() const;
  /// returns the energy at `y`, `+infinity` where it is not defined (never NaN)
  double energy(const Vector& y) const;
  /// returns the energy at `y` and writes its gradient and its Hessian (in `pattern()`), with the
  /// negative eigenvalues of its parts treated by `filter`, plus `regularization` times the mean
  /// diagonal on the diagonal
  double evaluate(const Vector& y, Vector& gradient, Matrix& hessian,
                  Eigenvalue_filter filter, double regularization);
  /// returns the largest step `t <= t_max` along `p` from `y` before the iterate becomes invalid
  /// (`+infinity` if every step is valid); used when `Newton_options::foldover_free` is set
  double max_step(const Vector& y, const Vector& p, double t_max) const;
  /// returns the norm of a change `p` of the unknowns in the problem's natural coordinates (for
  /// `Newton_options::step_tolerance`: `|change(t p)| <= tol |change(y)|`)
  double change_norm(const Vector& p) const;
  /// (optional) same as `evaluate()`, and writes the exact Hessian (no filter) into
  /// `exact_hessian`, from the same element evaluation; used by
  /// `Hessian_projection::Preconditioned_exact` (without it the problem is evaluated twice)
  double evaluate_with_exact(const Vector& y, Vector& gradient, Matrix& hessian, Matrix& exact_hessian,
                             Eigenvalue_filter filter, double regularization);
  /// (optional) returns whether the energy is invariant to scaling the unknowns (`E(s y) = E(y)`
  /// for `s > 0`); then `Newton_optimizer` keeps the largest unknown fixed
  /// (`Newton_options::fix_scale`). A problem without this member is taken as not invariant.
  bool scale_invariant() const;

  /// @}
};
