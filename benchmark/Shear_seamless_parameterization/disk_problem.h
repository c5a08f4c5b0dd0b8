// The plain free-boundary problem other optimizers solve, shared by the benchmarks: a
// disk-topology mesh (optionally Loop-subdivided), no seam, zero field (so the seamless space
// is the identity but for one pinned vertex), and a Tutte initial map (CGAL's barycentric
// mapping, boundary on a circle by arc length).

#ifndef SSP_BENCHMARK_DISK_PROBLEM_H
#define SSP_BENCHMARK_DISK_PROBLEM_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Layout_check.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace ssp_benchmark {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

struct Disk_problem
{
  Mesh mesh;
  CGAL::Shear_seamless_parameterization::Seamless_space<Mesh> space;
  std::unique_ptr<CGAL::Shear_seamless_parameterization::Seamless_problem<Mesh>> problem;
  Eigen::VectorXd y;  // the Tutte map
  double tutte_seconds = 0.;

  // reads `file`, subdivides it `subdivisions` times and builds the problem; false with a
  // message if the mesh cannot be read, is not a disk, or the Tutte map fails
  bool build(const std::string& file, int subdivisions, std::string& message)
  {
    namespace SSP = CGAL::Shear_seamless_parameterization;
    namespace SMP = CGAL::Surface_mesh_parameterization;
    typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
    typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
    typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
    typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
    if(SSP::read_triangle_mesh(file, mesh, &message) != SSP::OK) return false;
    if(subdivisions > 0) CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(subdivisions));
    std::vector<halfedge_descriptor> border_cycles;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(mesh, std::back_inserter(border_cycles));
    const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
    if(border_cycles.size() != 1 || chi != 1)
    {
      message = "not a topological disk (" + std::to_string(border_cycles.size()) + " border loops, Euler characteristic " +
                std::to_string(chi) + ")";
      return false;
    }
    auto tutte = mesh.add_property_map<vertex_descriptor, Kernel::Point_2>("v:tutte").first;
    const auto t0 = std::chrono::steady_clock::now();
    if(SMP::parameterize(mesh, SMP::Barycentric_mapping_parameterizer_3<Mesh>(), border_cycles.front(), tutte) != SMP::OK)
    {
      message = "the Tutte map failed";
      return false;
    }
    tutte_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto seam = mesh.add_property_map<edge_descriptor, bool>("e:seam", false).first;
    auto angle = mesh.add_property_map<face_descriptor, double>("f:angle", 0.).first;
    auto matching = mesh.add_property_map<edge_descriptor, int>("e:matching", 0).first;
    if(space.build(mesh, seam, angle, matching) != SSP::OK) { message = space.message(); return false; }
    problem = std::make_unique<SSP::Seamless_problem<Mesh>>(mesh, space);
    // y from the Tutte map: every wedge but the pinned one is one free unknown
    std::vector<Kernel::Point_2> wedge_uv(space.wedge_count());
    for(auto h : halfedges(mesh))
      if(!is_border(h, mesh)) wedge_uv[space.wedge(h)] = get(tutte, target(h, mesh));
    std::size_t pinned = 0;
    for(std::size_t w = 0; w < space.wedge_count(); ++w) if(space.terms(w).empty()) pinned = w;
    y.resize(Eigen::Index(problem->dimension()));
    for(std::size_t w = 0; w < space.wedge_count(); ++w)
      for(const auto& t : space.terms(w))
      {
        y[Eigen::Index(2 * t.first)] = (wedge_uv[w].x() - wedge_uv[pinned].x()) / t.second.real();
        y[Eigen::Index(2 * t.first + 1)] = (wedge_uv[w].y() - wedge_uv[pinned].y()) / t.second.real();
      }
    if(SSP::count_flipped_faces(*problem, problem->x(y)) != 0) { message = "the Tutte map has flipped faces"; return false; }
    return true;
  }
};

} // namespace ssp_benchmark

#endif // SSP_BENCHMARK_DISK_PROBLEM_H
