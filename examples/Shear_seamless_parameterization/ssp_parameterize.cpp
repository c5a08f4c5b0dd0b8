// ssp_parameterize: the package's main program.
//
// Current stage (foundation): parameterizes a disk-topology mesh with CGAL's LSCM and prints
// the paper's distortion measures (theta, tau, k) of that map: the baseline the seamless,
// shear-reduced pipeline has to beat. Later stages replace LSCM by the full pipeline.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <CGAL/Shear_seamless_parameterization.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;

namespace SSP = CGAL::Shear_seamless_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;

static void usage(std::ostream& out)
{
  out << "usage: ssp_parameterize [INPUT] [-o OUTPUT.obj]\n"
         "  INPUT  a disk-topology triangle mesh (OFF, OBJ, PLY, STL); default: "
      << SSP_DEFAULT_MESH << "\n"
         "  -o     write the mesh with per-corner UVs as OBJ\n"
         "Prints the area-weighted shear (theta, degrees), isometric (tau) and conformal (k)\n"
         "distortion of CGAL's LSCM map of the mesh (the baseline of the seamless pipeline).\n";
}

static void print_row(const char* name, const SSP::Distortion_statistics& s, int precision)
{
  std::cout << "  " << std::left << std::setw(8) << name << std::right << std::fixed
            << std::setprecision(precision) << std::setw(10) << s.mean << std::setw(12) << s.max
            << "\n";
}

int main(int argc, char** argv)
{
  std::string input = SSP_DEFAULT_MESH, output;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "-h" || a == "--help") { usage(std::cout); return EXIT_SUCCESS; }
    else if(a == "-o" && i + 1 < argc) output = argv[++i];
    else if(!a.empty() && a[0] == '-') { std::cerr << "error: unknown option " << a << "\n"; usage(std::cerr); return EXIT_FAILURE; }
    else input = a;
  }

  Surface_mesh sm;
  std::string message;
  SSP::Mesh_topology topo;
  SSP::Error_code code = SSP::read_triangle_mesh(input, sm, &message, &topo);
  if(code != SSP::OK)
  {
    std::cerr << "error: " << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }
  if(topo.boundary_loops != 1 || topo.genus != 0)
  {
    std::cerr << "error: " << input << ": " << SSP::get_error_message(SSP::ERROR_NOT_A_TOPOLOGICAL_DISK)
              << " (genus " << topo.genus << ", " << topo.boundary_loops
              << " boundary loops); this stage of the program parameterizes disks only\n";
    return EXIT_FAILURE;
  }

  auto uvmap = sm.add_property_map<vertex_descriptor, Point_2>("v:uv").first;
  const halfedge_descriptor bhd = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  const auto t0 = std::chrono::steady_clock::now();
  typedef SMP::LSCM_parameterizer_3<Surface_mesh> LSCM;
  const SMP::Error_code smp_code = SMP::parameterize(sm, LSCM(), bhd, uvmap);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(smp_code != SMP::OK)
  {
    std::cerr << "error: LSCM failed (CGAL Surface_mesh_parameterization error " << int(smp_code) << ")\n";
    return EXIT_FAILURE;
  }

  // Scale the map so that the total UV area equals the surface area (paper, Sec. 6): tau
  // depends on scale, theta and k do not.
  std::vector<Eigen::Matrix2d> J;
  std::vector<double> areas;
  SSP::face_jacobians(sm, sm.points(), uvmap, J, areas);
  double surface_area = 0., uv_area = 0.;
  for(std::size_t i = 0; i < J.size(); ++i)
  {
    surface_area += areas[i];
    uv_area += areas[i] * J[i].determinant();
  }
  const double s = (uv_area > 0.) ? std::sqrt(surface_area / uv_area) : 1.;
  for(auto v : vertices(sm)) put(uvmap, v, Point_2(s * get(uvmap, v).x(), s * get(uvmap, v).y()));
  for(auto& j : J) j *= s;

  const SSP::Distortion_report r = SSP::measure_distortion(J, areas);
  std::cout << "mesh      " << input << "\n"
            << "faces     " << topo.faces << " (vertices " << topo.vertices << ", disk)\n"
            << "map       CGAL LSCM (two pinned border vertices), " << std::fixed << std::setprecision(3)
            << seconds << " s, scaled to the surface area\n"
            << "flipped   " << r.flipped_faces << "\n"
            << "  measure       mean         max\n";
  print_row("theta", r.theta_stats, 3);
  print_row("tau", r.tau_stats, 4);
  print_row("k", r.k_stats, 4);
  if(r.flipped_faces > 0)
  {
    // LSCM is not locally injective on curved disks: give the measures on the faces it keeps
    // oriented too, so tau and k say something.
    std::vector<Eigen::Matrix2d> Jp;
    std::vector<double> ap;
    for(std::size_t i = 0; i < J.size(); ++i)
      if(J[i].determinant() > 0.) { Jp.push_back(J[i]); ap.push_back(areas[i]); }
    const SSP::Distortion_report rp = SSP::measure_distortion(Jp, ap);
    std::cout << "  on the " << Jp.size() << " unflipped faces:\n";
    print_row("theta", rp.theta_stats, 3);
    print_row("tau", rp.tau_stats, 4);
    print_row("k", rp.k_stats, 4);
  }

  if(!output.empty())
  {
    auto corner_uv = [&](halfedge_descriptor h) { return get(uvmap, target(h, sm)); };
    if(SSP::write_obj_with_uv(output, sm, sm.points(), corner_uv) != SSP::OK)
    {
      std::cerr << "error: cannot write " << output << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "wrote     " << output << "\n";
  }
  return EXIT_SUCCESS;
}
