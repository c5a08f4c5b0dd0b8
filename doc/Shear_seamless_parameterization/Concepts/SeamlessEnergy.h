/*!
\ingroup PkgShearSeamlessParameterizationConcepts
\cgalConcept

An energy of the package: a function of the Jacobian of one face (`kind == Element_kind::Face`,
`dimension == 4`, input `Eigen::Matrix2d`, data `Face_data`) or of the two Jacobians of a hinge
(`kind == Element_kind::Hinge`, `dimension == 8`, input `Jacobian_pair`, data `Hinge_data`).
Derivatives are with respect to the column stack \f$\mathrm{vec}(J) = (J_{00}, J_{10}, J_{01},
J_{11})\f$ (and its concatenation for hinges). Where the energy is not defined (for example
\f$\det J \le 0\f$ for barrier energies) `evaluate()` returns \f$+\infty\f$ and zero
derivatives, never NaN.

\cgalHasModel `CGAL::Shear_seamless_parameterization::Symmetric_Dirichlet_energy`
\cgalHasModel `CGAL::Shear_seamless_parameterization::MIPS_energy`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Shear_energy`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Frame_alignment_energy`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Scaled_jacobian_energy`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Smoothness_energy`
*/
class SeamlessEnergy
{
public:
  /// \name Types
  /// @{

  /// the input: `Eigen::Matrix2d` for a face energy, `Jacobian_pair` for a hinge energy
  typedef unspecified_type Input;
  /// `Face_data` or `Hinge_data`
  typedef unspecified_type Element_data;
  /// `Eigen::Matrix<double, dimension, 1>`
  typedef unspecified_type Gradient;
  /// `Eigen::Matrix<double, dimension, dimension>`
  typedef unspecified_type Hessian;

  /// @}

  /// \name Constants
  /// @{

  /// `Element_kind::Face` or `Element_kind::Hinge`
  static constexpr Element_kind kind = unspecified;
  /// 4 for a face energy, 8 for a hinge energy
  static constexpr int dimension = unspecified;
  /// whether `E(sJ) = E(J)` for every `s > 0`
  static constexpr bool is_scale_invariant = unspecified;

  /// @}

  /// \name Operations
  /// @{

  /// returns the value and writes the gradient and the exact Hessian where the pointers are not null
  double evaluate(const Input& x, const Element_data& data, Gradient* gradient, Hessian* hessian) const;
  /// returns the value
  double value(const Input& x, const Element_data& data) const;
  /// returns the gradient
  Gradient gradient(const Input& x, const Element_data& data) const;
  /// returns the exact Hessian
  Hessian hessian(const Input& x, const Element_data& data) const;
  /// returns the Hessian with its negative eigenvalues clamped to zero
  Hessian projected_hessian(const Input& x, const Element_data& data) const;

  /// @}
};
