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

// writes one CSV row per iteration (with the phases' times) and keeps the times
struct Csv_visitor : SSP::Newton_timing_visitor
{
  std::ostream& csv;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  explicit Csv_visitor(std::ostream& out) : csv(out) {}
  bool iteration_done(const SSP::Newton_iteration& it, const SSP::Newton_iteration_times& times)
  {
    SSP::Newton_timing_visitor::iteration_done(it, times);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    csv << it.iteration << "," << std::setprecision(6) << t << "," << std::setprecision(12) << it.energy << ","
        << std::setprecision(6) << it.gradient_norm << "," << it.step << "," << times.hessian_seconds << ","
        << times.solve_seconds << "," << times.line_search_seconds << "\n";
    return true;
  }
};

template <class Solver, class ConcurrencyTag>
static int run(const SSP::Seamless_problem<Mesh>& problem, Eigen::VectorXd y, int max_iterations, std::ostream& csv,
               const std::string& label)
{
  SSP::Newton_options o;
  o.max_iterations = max_iterations;
  o.energy_tolerance = 1e-9;
  SSP::Newton_optimizer<Energy, Solver> newton(o);
  SSP::Seamless_objective<Mesh, Energy, ConcurrencyTag> objective(problem, Energy({1.}));
  csv << "iteration,seconds,energy,gradient_norm,step,hessian_seconds,solve_seconds,line_search_seconds\n";
  csv << "0,0," << std::setprecision(12) << objective.energy(y) << ",,,,,\n";
  Csv_visitor visitor(csv);
  const SSP::Newton_report r = newton.minimize(objective, y, visitor);
  const SSP::Newton_iteration_times mean = visitor.timings.mean();
  std::cerr << label << ": " << r.iterations << " iterations (" << r.stop_reason << "), E " << std::setprecision(8)
            << r.initial_energy << " -> " << r.final_energy << ", analysis " << std::setprecision(3)
            << visitor.timings.analysis_seconds << " s, per iteration: Hessian " << mean.hessian_seconds << " s, solve " << mean.solve_seconds
            << " s, line search " << mean.line_search_seconds << " s; total " << r.total_seconds << " s; flipped "
            << SSP::count_flipped_faces(problem, problem.x(y)) << "\n";
  return r.code == SSP::OK ? EXIT_SUCCESS : EXIT_FAILURE;
}

template <class Solver>
static int run(const SSP::Seamless_problem<Mesh>& problem, const Eigen::VectorXd& y, int max_iterations, std::ostream& csv,
               const std::string& label, bool sequential)
{
  return sequential ? run<Solver, CGAL::Sequential_tag>(problem, y, max_iterations, csv, label)
                    : run<Solver, CGAL::Parallel_if_available_tag>(problem, y, max_iterations, csv, label);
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
  std::cerr << input << " (subdivided " << subdivide << "x): " << num_faces(disk.mesh) << " triangles, " << num_vertices(disk.mesh)
            << " vertices; Tutte map " << disk.tutte_seconds << " s\n";
  const SSP::Seamless_problem<Mesh>& problem = *disk.problem;
  const Eigen::VectorXd& y = disk.y;

  std::ofstream file;
  if(!csv_name.empty()) file.open(csv_name);
  std::ostream& csv = csv_name.empty() ? std::cout : file;
  if(solver == "default") return run<SSP::Default_solver_traits>(problem, y, max_iterations, csv, solver, sequential);
  if(solver == "ldlt") return run<SSP::Eigen_LDLT_solver_traits>(problem, y, max_iterations, csv, solver, sequential);
  if(solver == "llt") return run<SSP::Eigen_LLT_solver_traits>(problem, y, max_iterations, csv, solver, sequential);
#if defined(CGAL_SSP_USE_CHOLMOD)
  if(solver == "cholmod") return run<SSP::Cholmod_solver_traits<>>(problem, y, max_iterations, csv, solver, sequential);
  if(solver == "cholmod-metis")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>>(problem, y, max_iterations, csv, solver, sequential);
  if(solver == "cholmod-amd")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::AMD>>(problem, y, max_iterations, csv, solver, sequential);
#endif
  std::cerr << "error: unknown or unavailable solver '" << solver << "'\n";
  return EXIT_FAILURE;
}
