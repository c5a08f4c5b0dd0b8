// Solver traits of your own: a model of NewtonSolverTraits over Eigen's SimplicialLLT that
// counts its factorizations. The Hessian's sparsity pattern never changes during a run, so the
// concept splits the work: analyze_pattern() once, then factorize() + solve() per Newton step.
// The check: the same iterations as with the default traits (a direct solver: same steps).
//
//   example_custom_solver [INPUT]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace SSP = CGAL::Shear_seamless_parameterization;

class Counting_LLT_traits
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::VectorXd Vector;
  // The pipeline default-constructs its own solvers (the layout, the optimizer and the
  // untangling blocks have one each), so the counters are shared by all instances.
  static inline int analyses = 0, factorizations = 0;

  bool analyze_pattern(const Matrix& A)  // only the lower triangle of A is passed
  {
    ++analyses;
    m_llt.analyzePattern(A);
    return m_llt.info() == Eigen::Success;
  }
  bool factorize(const Matrix& A)  // must fail on a matrix that is not positive definite: LLT does
  {
    ++factorizations;
    m_llt.factorize(A);
    return m_llt.info() == Eigen::Success;
  }
  bool solve(const Vector& b, Vector& x)
  {
    x = m_llt.solve(b);
    return m_llt.info() == Eigen::Success && x.allFinite();
  }

private:
  Eigen::SimplicialLLT<Matrix, Eigen::Lower> m_llt;  // Eigen::Lower: read the lower triangle
};

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

template <class Parameterizer>
SSP::Parameterization_report run(const std::string& input)
{
  Mesh mesh;
  SSP::Parameterization_report r;
  if(SSP::read_triangle_mesh(input, mesh, &r.message) != SSP::OK) { r.code = SSP::ERROR_CANNOT_READ_FILE; return r; }
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  Parameterizer().parameterize(mesh, uv, SSP::Stage_maps<>(), &r);
  return r;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  // CGAL::Default for the energy: the one the options choose (iso + 10 shear).
  const SSP::Parameterization_report mine = run<SSP::Shear_seamless_parameterizer_3<Mesh, CGAL::Default, Counting_LLT_traits>>(input);
  const SSP::Parameterization_report def = run<SSP::Shear_seamless_parameterizer_3<Mesh>>(input);
  if(mine.code != SSP::OK || def.code != SSP::OK) { std::cerr << mine.message << " / " << def.message << "\n"; return EXIT_FAILURE; }
  std::cout << "Counting_LLT_traits: " << mine.newton.iterations << " Newton iterations, final energy "
            << mine.newton.final_energy << ", " << Counting_LLT_traits::analyses << " analyses and "
            << Counting_LLT_traits::factorizations << " factorizations (layout and optimizer), "
            << mine.optimization_seconds << " s\n"
            << "Default_solver_traits: " << def.newton.iterations << " Newton iterations, final energy "
            << def.newton.final_energy << ", " << def.optimization_seconds << " s\n";
  const bool same = mine.newton.iterations == def.newton.iterations &&
                    std::abs(mine.newton.final_energy - def.newton.final_energy) <= 1e-8 * std::abs(def.newton.final_energy);
  return same ? EXIT_SUCCESS : EXIT_FAILURE;
}
