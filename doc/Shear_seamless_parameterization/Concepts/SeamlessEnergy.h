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

What the optimizer requires is `kind`, `Element_data`, `Input` and `evaluate()`; the other
members are optional and used when present: `element_data()` makes the per-element data from
what the problem knows of the element (`Face_context`, `Hinge_context`; without it the data is
default-constructed), and `projected_hessian()` replaces the optimizer's eigen-decomposition
clamp of the exact Hessian (with `Hessian_projection::Clamp`). An optional constant
`static constexpr bool is_scale_invariant` tells whether \f$E(sJ) = E(J)\f$ for \f$s > 0\f$
(MIPS, shear, smoothness; an energy without it is taken as not invariant): for a scale-invariant
energy (a `Weighted_sum` whose terms of nonzero weight all are) the optimizer fixes the map's
scale (`Newton_options::fix_scale`). A `Weighted_sum` of models is
itself accepted everywhere a model is (it projects the sum, not each term). The chain-rule kit
to write one is in `Jacobian_invariants.h`, and `check_derivatives()` checks it against finite
differences; the manual's examples page shows a new energy end to end.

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
  /// (optional) returns the data of a face (for a face energy; `Hinge_context` for a hinge energy)
  Element_data element_data(const Face_context& context) const;
  /// (optional) returns a positive semi-definite approximation of the Hessian (e.g. in closed
  /// form), used instead of clamping the exact one's eigenvalues
  Hessian projected_hessian(const Input& x, const Element_data& data) const;

  /// @}
};
