// Time of the first half of the pipeline (cross field, matchings and cones, cut graph, seamless
// space) on real meshes, against the cost of one numeric sparse Cholesky factorization of the
// 2V x 2V cotangent Laplacian of the same mesh (Eigen SimplicialLDLT, AMD ordering), the unit
// the issue measures it in. Prints a Markdown table.
//
//   benchmark_field_cut [MESH ...]   (default: the 40k-100k-face shared meshes)

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <Eigen/Sparse>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
namespace SSP = CGAL::Shear_seamless_parameterization;

static double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// best of `repeats` numeric factorizations of the 2V x 2V cotangent Laplacian (+ tiny shift)
static double cholesky_seconds(const Mesh& m, int repeats)
{
  std::vector<Eigen::Triplet<double>> t;
  for(auto f : faces(m))
  {
    auto h = halfedge(f, m);
    for(int k = 0; k < 3; ++k, h = next(h, m))
    {
      const auto& a = m.point(source(h, m));
      const auto& b = m.point(target(h, m));
      const auto& c = m.point(target(next(h, m), m));  // opposite corner of edge (a, b)
      const Eigen::Vector3d u(a.x() - c.x(), a.y() - c.y(), a.z() - c.z()), v(b.x() - c.x(), b.y() - c.y(), b.z() - c.z());
      const double w = 0.5 * u.dot(v) / u.cross(v).norm();
      const int i = int(source(h, m)), j = int(target(h, m));
      for(int d = 0; d < 2; ++d)
      {
        t.emplace_back(2 * i + d, 2 * i + d, w);
        t.emplace_back(2 * j + d, 2 * j + d, w);
        t.emplace_back(2 * i + d, 2 * j + d, -w);
        t.emplace_back(2 * j + d, 2 * i + d, -w);
      }
    }
  }
  const int n = 2 * int(num_vertices(m));
  for(int i = 0; i < n; ++i) t.emplace_back(i, i, 1e-8);
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.analyzePattern(L);
  double best = 1e300;
  for(int r = 0; r < repeats; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    solver.factorize(L);
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

int main(int argc, char** argv)
{
  SSP::reuse_freed_memory();  // as the programs do: freed Hessians and factors are reused
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* f : {"boot.obj", "mountain.obj", "armadillo.off", "bunny00.off", "botijo.obj",
                         "refined_elephant.off", "horse.ply"})
      files.push_back(std::string(SSP_SHARED_MESH_DIR) + "/" + f);
  std::printf("| mesh | #faces | cones | seam edges | field s (its) | cones s | cut s | space s | total s | 1 Cholesky s | total / Cholesky |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const std::string& file : files)
  {
    Mesh m;
    std::string msg;
    if(SSP::read_triangle_mesh(file, m, &msg) != SSP::OK)
    {
      std::cerr << file << ": " << msg << "\n";
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer;
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y;
    SSP::Parameterization_report report;
    const SSP::Error_code code = parameterizer.compute_start(m, space, y, report, &msg, SSP::Stage_maps<>(), SSP::Start_stage::Space);
    const SSP::Cross_field_statistics& fs = report.field;
    const SSP::Cut_graph_statistics& cs = report.cut;
    const double total = seconds_since(t0);
    const double chol = cholesky_seconds(m, 3);
    const std::string name = file.substr(file.find_last_of('/') + 1);
    std::printf("| %s | %zu | %zu | %zu | %.3f (%d) | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |%s\n", name.c_str(),
                std::size_t(num_faces(m)), fs.cones, cs.seam_edges, fs.field_seconds, fs.power_iterations, fs.matching_seconds, cs.seconds,
                space.seconds(), total, chol, total / chol, code == SSP::OK ? "" : " (space failed)");
  }
  return EXIT_SUCCESS;
}
