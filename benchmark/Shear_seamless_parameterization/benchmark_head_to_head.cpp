// Head-to-head mode: our projected Newton on the plain problem other optimizers solve, so that
// convergence-versus-time curves can be laid over theirs on the same mesh. A disk-topology
// mesh, no cones, free boundary, a Tutte initial map (uniform weights, boundary on a circle by
// arc length), pure symmetric Dirichlet (area-weighted mean, minimum 4). One CSV line per
// iteration: iteration, elapsed seconds (since the start of the optimization, symbolic analysis
// included), energy, gradient norm, step, and the time of each phase.
//
// The timed run stops at the common target E_min (1 + gap) (gap = 1e-6 by default), the energy
// every optimizer compared is run to. E_min is given (--target-energy) or found first by an
// untimed reference run of the same optimizer, continued to |g| <= 1e-11 |g0| (or 300
// iterations). The summary line gives the iterations and the seconds to the target.
//
//   benchmark_head_to_head [MESH] [--subdivide N] [--solver default|ldlt|llt|cholmod|cholmod-metis|cholmod-amd]
//                          [--max-iterations N] [--csv FILE] [--sequential]
//                          [--target-energy E] [--gap G] [--no-target]
//                          [--projection clamp|absolute|adaptive|exact|pcg] [--max-step-growth G]
//                          [--shrink-cut-steps on|off] [--cg-negative-curvature F]
//
// The Newton options are the pipeline's (Parameterization_options::newton: CG on the exact
// Hessian, step growth 16, cut steps shrunk, the negative-curvature extension 4), with the
// iteration limit 100 and the energy tolerance 1e-9; the flags set them one by one.
//
// Default: camelhead.off subdivided once (Loop) = 90,816 triangles, the reference mesh,
// and the package's Default_solver_traits (the pipeline's: CHOLMOD with METIS from 8000
// unknowns; it was Eigen's SimplicialLDLT, which takes 1.03 s per solve there against 0.3 s).

#include "disk_problem.h"

#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>

typedef ssp_benchmark::Mesh Mesh;
namespace SSP = CGAL::Shear_seamless_parameterization;

typedef SSP::Weighted_sum<SSP::Symmetric_Dirichlet_energy> Energy;

struct Run_settings
{
  SSP::Newton_options newton;
  double target_energy = -1.;  // < 0: found by a reference run (unless no_target)
  double gap = 1e-6;
  bool no_target = false;
};

// writes one CSV row per iteration (with the phases' times), keeps the times, and stops the run
// once the energy is at most `target` (the time to the target is then the time of that row)
struct Csv_visitor : SSP::Newton_timing_visitor
{
  std::ostream* csv;
  double target;
  double seconds_to_target = -1.;
  int iterations_to_target = -1;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  Csv_visitor(std::ostream* out, double target_energy) : csv(out), target(target_energy) {}
  bool iteration_done(const SSP::Newton_iteration& it, const SSP::Newton_iteration_times& times)
  {
    SSP::Newton_timing_visitor::iteration_done(it, times);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(csv)
      *csv << it.iteration << "," << std::setprecision(6) << t << "," << std::setprecision(12) << it.energy << ","
           << std::setprecision(6) << it.gradient_norm << "," << it.step << "," << times.hessian_seconds << ","
           << times.solve_seconds << "," << times.line_search_seconds << "\n";
    if(it.energy <= target)
    {
      seconds_to_target = t;
      iterations_to_target = it.iteration;
      return false;
    }
    return true;
  }
};

template <class Solver, class ConcurrencyTag>
static int run(const SSP::Seamless_problem<Mesh>& problem, Eigen::VectorXd y, const Run_settings& settings, std::ostream& csv,
               const std::string& label)
{
  SSP::Seamless_objective<Mesh, Energy, ConcurrencyTag> objective(problem, Energy({1.}));
  double target = -std::numeric_limits<double>::infinity();
  if(!settings.no_target)
  {
    double e_min = settings.target_energy;
    if(e_min < 0.)
    {
      // the reference minimum: the same optimizer, untimed, run on to a gradient 1e-11 of the first
      SSP::Newton_options ro = settings.newton;
      ro.max_iterations = 300;
      ro.gradient_tolerance = 1e-11;
      ro.energy_tolerance = 0.;
      ro.step_tolerance = 0.;
      SSP::Newton_optimizer<Energy, Solver> reference(ro);
      Eigen::VectorXd y_ref = y;
      Csv_visitor quiet(nullptr, target);
      const SSP::Newton_report r = reference.minimize(objective, y_ref, quiet);
      e_min = r.final_energy;
      std::cerr << label << ": reference minimum E_min " << std::setprecision(15) << e_min << " after " << r.iterations
                << " iterations (" << r.stop_reason << ")\n";
    }
    target = e_min * (1. + settings.gap);
  }
  SSP::Newton_optimizer<Energy, Solver> newton(settings.newton);
  csv << "iteration,seconds,energy,gradient_norm,step,hessian_seconds,solve_seconds,line_search_seconds\n";
  csv << "0,0," << std::setprecision(12) << objective.energy(y) << ",,,,,\n";
  Csv_visitor visitor(&csv, target);
  const SSP::Newton_report r = newton.minimize(objective, y, visitor);
  const SSP::Newton_iteration_times mean = visitor.timings.mean();
  std::cerr << label << ": " << r.iterations << " iterations (" << r.stop_reason << "), E " << std::setprecision(12)
            << r.initial_energy << " -> " << r.final_energy << ", analysis " << std::setprecision(3)
            << visitor.timings.analysis_seconds << " s, per iteration: Hessian " << mean.hessian_seconds << " s, solve " << mean.solve_seconds
            << " s, line search " << mean.line_search_seconds << " s; total " << r.total_seconds << " s; flipped "
            << SSP::count_flipped_faces(problem, problem.x(y)) << "\n";
  if(!settings.no_target)
  {
    if(visitor.iterations_to_target > 0)
      std::cerr << label << ": target E_min (1 + " << settings.gap << ") reached after " << visitor.iterations_to_target
                << " iterations, " << visitor.seconds_to_target << " s\n";
    else
      std::cerr << label << ": target E_min (1 + " << settings.gap << ") NOT reached\n";
  }
  return r.code == SSP::OK ? EXIT_SUCCESS : EXIT_FAILURE;
}

template <class Solver>
static int run(const SSP::Seamless_problem<Mesh>& problem, const Eigen::VectorXd& y, const Run_settings& settings,
               std::ostream& csv, const std::string& label, bool sequential)
{
  return sequential ? run<Solver, CGAL::Sequential_tag>(problem, y, settings, csv, label)
                    : run<Solver, CGAL::Parallel_if_available_tag>(problem, y, settings, csv, label);
}

int main(int argc, char** argv)
{
  SSP::reuse_freed_memory();  // as the programs do: freed Hessians and factors are reused
  std::string input = std::string(SSP_SHARED_MESH_DIR) + "/camelhead.off", solver = "default", csv_name;
  int subdivide = -1;
  bool sequential = false;
  Run_settings settings;
  // the pipeline's settings (it ran with its own, without the extension, until session 28)
  settings.newton = SSP::Parameterization_options().newton;
  settings.newton.max_iterations = 100;
  settings.newton.energy_tolerance = 1e-9;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "error: " << a << " needs a value\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "--subdivide") subdivide = std::atoi(value().c_str());
    else if(a == "--solver") solver = value();
    else if(a == "--max-iterations") settings.newton.max_iterations = std::atoi(value().c_str());
    else if(a == "--target-energy") settings.target_energy = std::atof(value().c_str());
    else if(a == "--gap") settings.gap = std::atof(value().c_str());
    else if(a == "--no-target") settings.no_target = true;
    else if(a == "--max-step-growth") settings.newton.max_step_growth = std::atof(value().c_str());
    else if(a == "--cg-negative-curvature") settings.newton.cg_negative_curvature_extension = std::atof(value().c_str());
    else if(a == "--shrink-cut-steps")
    {
      const std::string v = value();
      if(v != "on" && v != "off") { std::cerr << "error: --shrink-cut-steps takes on or off\n"; return EXIT_FAILURE; }
      settings.newton.shrink_cut_steps = v == "on";
    }
    else if(a == "--projection")
    {
      const std::string v = value();
      if(v == "clamp") settings.newton.projection = SSP::Hessian_projection::Clamp;
      else if(v == "absolute") settings.newton.projection = SSP::Hessian_projection::Absolute;
      else if(v == "adaptive") settings.newton.projection = SSP::Hessian_projection::Adaptive;
      else if(v == "exact") settings.newton.projection = SSP::Hessian_projection::Exact_when_definite;
      else if(v == "pcg") settings.newton.projection = SSP::Hessian_projection::Preconditioned_exact;
      else { std::cerr << "error: unknown projection " << v << "\n"; return EXIT_FAILURE; }
    }
    else if(a == "--csv") csv_name = value();
    else if(a == "--sequential") sequential = true;
    else if(a == "-h" || a == "--help")
    {
      std::cout << "usage: benchmark_head_to_head [MESH] [--subdivide N] [--solver default|ldlt|llt|cholmod|cholmod-metis|cholmod-amd]\n"
                   "                              [--max-iterations N] [--csv FILE] [--sequential]\n"
                   "                              [--target-energy E] [--gap G] [--no-target]\n"
                   "                              [--projection clamp|absolute|adaptive|exact|pcg] [--max-step-growth G]\n"
                   "                              [--shrink-cut-steps on|off] [--cg-negative-curvature F]\n";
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
  if(solver == "default") return run<SSP::Default_solver_traits>(problem, y, settings, csv, solver, sequential);
  if(solver == "ldlt") return run<SSP::Eigen_LDLT_solver_traits>(problem, y, settings, csv, solver, sequential);
  if(solver == "llt") return run<SSP::Eigen_LLT_solver_traits>(problem, y, settings, csv, solver, sequential);
#if defined(CGAL_SSP_USE_CHOLMOD)
  if(solver == "cholmod") return run<SSP::Cholmod_solver_traits<>>(problem, y, settings, csv, solver, sequential);
  if(solver == "cholmod-metis")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>>(problem, y, settings, csv, solver, sequential);
  if(solver == "cholmod-amd")
    return run<SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::AMD>>(problem, y, settings, csv, solver, sequential);
#endif
  std::cerr << "error: unknown or unavailable solver '" << solver << "'\n";
  return EXIT_FAILURE;
}
