// An energy of your own: an ARAP-like face energy, the sum of (sigma_i - 1)^2 over the
// singular values of J. In 2D, sigma_1 + sigma_2 = sqrt(|J|_F^2 + 2 det J) when det J > 0, so
//   E(J) = |J|_F^2 - 2 sqrt(|J|_F^2 + 2 det J) + 2,
// a function phi(F, D) of two invariants, F = |J|_F^2 and D = det J. The kit gives each
// invariant's value, gradient and (constant) Hessian in vec(J); compose() applies the chain
// rule, so the energy only states phi's partial derivatives. E is +infinity for det J <= 0,
// where it is not defined; but it stays finite as det J -> 0+, so it is no barrier: alone
// (10 shear + ARAP) it leaves the nearly degenerate faces of the start as they are (tau max
// ~1e7 on elephant.off). So it is combined with the symmetric Dirichlet barrier below.
//
//   example_custom_energy [INPUT]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Energies/check_derivatives.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Jacobian_invariants.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

namespace SSP = CGAL::Shear_seamless_parameterization;

// a model of SeamlessEnergy (a face energy)
struct Arap_energy
{
  static constexpr SSP::Element_kind kind = SSP::Element_kind::Face;
  static constexpr int dimension = 4;
  static constexpr bool is_scale_invariant = false;
  typedef Eigen::Matrix2d Input;
  typedef SSP::Face_data Element_data;  // no per-face data needed (Face_data: the face's frame)
  typedef Eigen::Matrix<double, 4, 1> Gradient;
  typedef Eigen::Matrix<double, 4, 4> Hessian;

  double evaluate(const Eigen::Matrix2d& J, const Element_data&, Gradient* g, Hessian* H) const
  {
    const SSP::Vector4 v = SSP::vec(J);
    const SSP::Invariant<4> q[2] = {SSP::invariant_frobenius(v), SSP::invariant_det(v)};
    const double F = q[0].value, D = q[1].value, S = F + 2. * D;  // S = (sigma_1 + sigma_2)^2
    if(!(D > 0.))  // outside the domain: +infinity and zero derivatives, never NaN
    {
      if(g != nullptr) g->setZero();
      if(H != nullptr) H->setZero();
      return std::numeric_limits<double>::infinity();
    }
    const double r = std::sqrt(S), r3 = S * r;
    const Eigen::Vector2d dphi(1. - 1. / r, -2. / r);   // d phi / dF, d phi / dD
    Eigen::Matrix2d hphi;                                // the second partials of phi
    hphi << 0.5 / r3, 1. / r3, 1. / r3, 2. / r3;
    SSP::compose<4, 2>(q, dphi, hphi, g, H);
    return F - 2. * r + 2.;
  }
  // (value(), gradient() and hessian() of the concept, from evaluate())
  double value(const Input& J, const Element_data& d) const { return evaluate(J, d, nullptr, nullptr); }
  Gradient gradient(const Input& J, const Element_data& d) const { Gradient g; evaluate(J, d, &g, nullptr); return g; }
  Hessian hessian(const Input& J, const Element_data& d) const { Gradient g; Hessian H; evaluate(J, d, &g, &H); return H; }
};

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy, Arap_energy> Energy;

int main(int argc, char** argv)
{
  // 1. Before using it: its derivatives against finite differences at a few points (det J > 0).
  const Arap_energy arap;
  for(const Eigen::Matrix2d& J : {Eigen::Matrix2d((Eigen::Matrix2d() << 1., 0., 0., 1.).finished()),
                                  Eigen::Matrix2d((Eigen::Matrix2d() << 2., 0.3, -0.1, 0.5).finished()),
                                  Eigen::Matrix2d((Eigen::Matrix2d() << 0.2, -1.5, 0.9, 0.4).finished())})
  {
    const SSP::Derivative_check c = SSP::check_derivatives(arap, J);
    std::cout << "E = " << c.value << ": gradient error " << c.gradient_error << ", Hessian error " << c.hessian_error << "\n";
    if(!c.passed()) return EXIT_FAILURE;
  }

  // 2. Use it: 10 shear + iso + ARAP, a compile-time sum with run-time weights, given to the class.
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  Mesh mesh;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, &message) != SSP::OK) { std::cerr << message << "\n"; return EXIT_FAILURE; }
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Shear_seamless_parameterizer_3<Mesh, Energy> parameterizer(SSP::Parameterization_options(), Energy({10., 1., 1.}));
  SSP::Parameterization_report r;
  if(parameterizer.parameterize(mesh, uv, SSP::Stage_maps<>(), &r) != SSP::OK)
  { std::cerr << input << ": " << r.message << "\n"; return EXIT_FAILURE; }
  std::cout << input << ": shear + iso + ARAP, " << r.newton.iterations << " Newton iterations (" << r.newton.stop_reason
            << "), theta " << r.distortion.theta_stats.mean << " deg, tau " << r.distortion.tau_stats.mean << " (max "
            << r.distortion.tau_stats.max << "), "
            << r.flipped_faces << " flipped faces\n";
  return r.distortion.tau_stats.max < 100. ? EXIT_SUCCESS : EXIT_FAILURE;
}
