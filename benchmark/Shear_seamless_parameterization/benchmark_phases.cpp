// Google Benchmark micro-benchmarks of one Newton iteration's phases, on a scaling series of
// one mesh: camelhead (a disk) Loop-subdivided 0, 1 (and, with SSP_BENCHMARK_LEVELS=3, 2)
// times: 22.7k, 90.8k (363k) triangles; energy 10 E_shear + E_iso from the Tutte map.
//   element evaluation (sequential and TBB), assembly (scatter into the fixed pattern),
//   numeric factorization with each solver traits model (symbolic analysis outside the loop;
//   CHOLMOD single-threaded, its default, and threaded),
//   line search (injective step bound + one energy evaluation).
//
//   benchmark_phases [--benchmark_filter=REGEX] [other Google Benchmark flags]

#include "disk_problem.h"

#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef SSP::Weighted_sum<SSP::Shear_energy, SSP::Symmetric_Dirichlet_energy> Energy;

namespace {

const Energy energy({10., 1.});

// one problem per subdivision level, built on first use
ssp_benchmark::Disk_problem& disk(int level)
{
  static std::map<int, std::unique_ptr<ssp_benchmark::Disk_problem>> cache;
  auto& p = cache[level];
  if(!p)
  {
    p = std::make_unique<ssp_benchmark::Disk_problem>();
    std::string message;
    if(!p->build(std::string(SSP_SHARED_MESH_DIR) + "/camelhead.off", level, message))
    {
      std::cerr << "error: " << message << "\n";
      std::exit(EXIT_FAILURE);
    }
  }
  return *p;
}

void set_counters(benchmark::State& state, const ssp_benchmark::Disk_problem& d)
{
  state.counters["faces"] = double(d.problem->face_count());
  state.counters["unknowns"] = double(d.problem->dimension());
}

template <class ConcurrencyTag>
void element_evaluation(benchmark::State& state)
{
  auto& d = disk(int(state.range(0)));
  SSP::Seamless_objective<ssp_benchmark::Mesh, Energy, ConcurrencyTag> objective(*d.problem, energy);
  Eigen::VectorXd g;
  SSP::Seamless_problem<ssp_benchmark::Mesh>::Matrix H;
  for(auto _ : state) benchmark::DoNotOptimize(objective.evaluate(d.y, g, H));
  set_counters(state, d);
}

// evaluation (elements and assembly) of the objective, sequential (parallel = 0) or not
void BM_element_evaluation(benchmark::State& state)
{
  if(state.range(1) != 0) element_evaluation<CGAL::Parallel_if_available_tag>(state);
  else element_evaluation<CGAL::Sequential_tag>(state);
}

// the scatter alone (the element matrices' values do not change its cost)
void BM_assembly(benchmark::State& state)
{
  auto& d = disk(int(state.range(0)));
  SSP::Fixed_pattern_assembler<SSP::Seamless_space<ssp_benchmark::Mesh>> assembler(*d.problem);
  const Eigen::Matrix<double, 6, 1> gx = Eigen::Matrix<double, 6, 1>::Ones();
  const Eigen::Matrix<double, 6, 6> Hx = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::VectorXd g;
  SSP::Seamless_problem<ssp_benchmark::Mesh>::Matrix H;
  for(auto _ : state)
  {
    assembler.begin(g);
    for(std::size_t i = 0; i < d.problem->face_count(); ++i) assembler.add_face(i, d.problem->wedges(i), gx, Hx, g);
    assembler.finish(H, 1e-9);
    benchmark::DoNotOptimize(H.valuePtr());
  }
  set_counters(state, d);
}

template <class Solver>
void BM_factorization(benchmark::State& state)
{
  auto& d = disk(int(state.range(0)));
  Eigen::VectorXd g;
  SSP::Seamless_problem<ssp_benchmark::Mesh>::Matrix H;
  SSP::Seamless_objective<ssp_benchmark::Mesh, Energy> objective(*d.problem, energy);
  objective.evaluate(d.y, g, H);
  Solver solver;
  if(!solver.analyze_pattern(objective.pattern())) { state.SkipWithError("analysis failed"); return; }
  for(auto _ : state)
    if(!solver.factorize(H)) { state.SkipWithError("factorization failed"); return; }
  set_counters(state, d);
  state.counters["nnz"] = double(H.nonZeros());
}

#if defined(CGAL_SSP_USE_CHOLMOD)
// CHOLMOD with the threads of OpenMP and OpenBLAS as the libraries set them (the traits'
// default runs single-threaded): the figure behind that default
struct Cholmod_threaded_solver_traits : SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>
{
  Cholmod_threaded_solver_traits() { set_single_threaded(false); }
};
#endif

void BM_line_search(benchmark::State& state)
{
  auto& d = disk(int(state.range(0)));
  Eigen::VectorXd g, p;
  SSP::Seamless_problem<ssp_benchmark::Mesh>::Matrix H;
  SSP::Seamless_objective<ssp_benchmark::Mesh, Energy> objective(*d.problem, energy);
  objective.evaluate(d.y, g, H);
  SSP::Default_solver_traits solver;
  solver.analyze_pattern(objective.pattern());
  solver.factorize(H);
  solver.solve(-g, p);
  const Eigen::VectorXd x = d.problem->x(d.y), dx = d.problem->x(p);
  for(auto _ : state)
  {
    const double t = SSP::max_injective_step(*d.problem, x, dx, std::numeric_limits<double>::infinity());
    benchmark::DoNotOptimize(objective.energy(d.y + (std::min)(1., 0.9 * t) * p));
  }
  set_counters(state, d);
}

void levels(benchmark::internal::Benchmark* b, bool with_parallel_flag)
{
  const char* env = std::getenv("SSP_BENCHMARK_LEVELS");
  const int n = env ? std::atoi(env) : 2;
  for(int l = 0; l < n; ++l)
  {
    if(with_parallel_flag) { b->Args({l, 0}); b->Args({l, 1}); }
    else b->Args({l});
  }
  b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_element_evaluation)->Apply([](benchmark::internal::Benchmark* b) { levels(b, true); })->ArgNames({"level", "parallel"});
BENCHMARK(BM_assembly)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
BENCHMARK_TEMPLATE(BM_factorization, SSP::Eigen_LDLT_solver_traits)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
BENCHMARK_TEMPLATE(BM_factorization, SSP::Eigen_LLT_solver_traits)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
#if defined(CGAL_SSP_USE_CHOLMOD)
BENCHMARK_TEMPLATE(BM_factorization, SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::METIS>)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
BENCHMARK_TEMPLATE(BM_factorization, SSP::Cholmod_solver_traits<SSP::Cholmod_ordering::AMD>)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
BENCHMARK_TEMPLATE(BM_factorization, Cholmod_threaded_solver_traits)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});
#endif
BENCHMARK(BM_line_search)->Apply([](benchmark::internal::Benchmark* b) { levels(b, false); })->ArgNames({"level"});

int main(int argc, char** argv)
{
  SSP::reuse_freed_memory();  // as the programs do: freed Hessians and factors are reused
  benchmark::Initialize(&argc, argv);
  if(benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
