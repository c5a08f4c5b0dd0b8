// Head-to-head mode: our projected Newton on the plain problem other optimizers solve, so that
// convergence-versus-time curves can be laid over theirs on the same mesh. A disk-topology
// mesh, no cones, free boundary, a Tutte initial map (uniform weights, boundary on a circle by
// arc length), pure symmetric Dirichlet (area-weighted mean, minimum 4). One CSV line per
// iteration: iteration, elapsed seconds (since the start of the optimization, symbolic analysis
// included), energy, gradient norm, step, and the time of each phase.
//
//   benchmark_head_to_head [MESH] [--subdivide N] [--solver default|ldlt|llt|cholmod|cholmod-metis|cholmod-amd]
//                          [--max-iterations N] [--csv FILE] [--sequential]
//
// Default: camelhead.off subdivided once (Loop) = 90,816 triangles, the reference mesh.

#include "disk_problem.h"

#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

typedef ssp_benchmark::Mesh Mesh;
namespace SSP = CGAL::Shear_seamless_parameterization;

typedef SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy> Energy;

template <class Solver>
static int run(const SSP::Seamless_problem<Mesh>& problem, Eigen::VectorXd y, int max_iterations, std::ostream& csv,
               const std::string& label)
{
  SSP::Newton_options o;
  o.max_iterations = max_iterations;
  o.energy_tolerance = 1e-9;
  SSP::Newton_optimizer<Energy, Solver> newton(o);
  const Energy E({1.});
  const auto t0 = std::chrono::steady_clock::now();
  csv << "iteration,seconds,energy,gradient_norm,step,hessian_seconds,solve_seconds,line_search_seconds\n";
  csv << "0,0," << std::setprecision(12) << problem.energy(E, y) << ",,,,,\n";
  auto callback = [&](const SSP::Newton_iteration& it) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    csv << it.iteration << "," << std::setprecision(6) << t << "," << std::setprecision(12) << it.energy << ","
        << std::setprecision(6) << it.gradient_norm << "," << it.step << "," << it.hessian_seconds << ","
        << it.solve_seconds << "," << it.line_search_seconds << "\n";
    return true;
  };
  const SSP::Newton_report r = newton.minimize(problem, E, y, callback);
  const SSP::Newton_iteration mean = r.mean_times();
  std::cerr << label << ": " << r.iterations << " iterations (" << r.stop_reason << "), E " << std::setprecision(8)
            << r.initial_energy << " -> " << r.final_energy << ", analysis " << std::setprecision(3)
            << r.analysis_seconds << " s, per iteration: Hessian " << mean.hessian_seconds << " s, solve " << mean.solve_seconds
            << " s, line search " << mean.line_search_seconds << " s; total " << r.total_seconds << " s; flipped "
            << problem.flipped_faces(problem.x(y)) << "\n";
  return r.code == SSP::OK ? EXIT_SUCCESS : EXIT_FAILURE;
}

int main(int argc, char** argv)
{
  std::string input = std::string(SSP_SHARED_MESH_DIR) + "/camelhead.off", solver = "ldlt", csv_name;
  int subdivide = -1, max_iterations = 100;
  bool sequential = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "error: " << a << " needs a value\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "--subdivide") subdivide = std::atoi(value().c_str());
    else if(a == "--solver") solver = value();
    else if(a == "--max-iterations") max_iterations = std::atoi(value().c_str());
    else if(a == "--csv") csv_name = value();
    else if(a == "--sequential") sequential = true;
    else if(a == "-h" || a == "--help")
    {
      std::cout << "usage: benchmark_head_to_head [MESH] [--subdivide N] [--solver default|ldlt|llt|cholmod|cholmod-metis|cholmod-amd]\n"
                   "                              [--max-iterations N] [--csv FILE] [--sequential]\n";
      return EXIT_SUCCESS;
    }
    else input = a;
  }
  if(subdivide < 0) subdivide = (argc == 1 || input.find("camelhead.off") != std::string::npos) ? 1 : 0;

  ssp_benchmark::Disk_problem disk;
  std::string message;
  if(!disk.build(input, subdivide, message)) { std::cerr << "error: " << input << ": " << message << "\n"; return EXIT_FAILURE; }
  disk.problem->set_parallel(!sequential);
  std::cerr << input << " (subdivided " << subdivide << "x): " << num_faces(disk.mesh) << " triangles, " << num_vertices(disk.mesh)
            << " vertices; Tutte map " << disk.tutte_seconds << " s\n";
  const SSP::Seamless_problem<Mesh>& problem = *disk.problem;
  const Eigen::VectorXd& y = disk.y;

  std::ofstream file;
  if(!csv_name.empty()) file.open(csv_name);
  std::ostream& csv = csv_name.empty() ? std::cout : file;
  if(solver == "default") return run<SSP::Default_solver_traits>(problem, y, max_iterations, csv, solver);
  if(solver == "ldlt") return run<SSP::Eigen_LDLT_solver_traits>(problem, y, max_iterations, csv, solver);
  if(solver == "llt") return run<SSP::Eigen_LLT_solver_traits>(problem, y, max_iterations, csv, solver);
#if defined(CGAL_SSP_USE_CHOLMOD)
  if(solver == "cholmod") return run<SSP::Cholmod_solver_traits<>>(problem, y, max_iterations, csv, solver);
  if(solver == "cholmod-metis")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>>(problem, y, max_iterations, csv, solver);
  if(solver == "cholmod-amd")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::AMD>>(problem, y, max_iterations, csv, solver);
#endif
  std::cerr << "error: unknown or unavailable solver '" << solver << "'\n";
  return EXIT_FAILURE;
}
