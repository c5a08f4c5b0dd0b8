// A start map from an OBJ file: reduce the shear of a seamless map made elsewhere. The map
// here is this package's initial layout (no optimization), written with write_obj_with_uv() and
// read back with its texture coordinates, as a map from another tool would be. Its seams,
// field and cones are taken from the map itself; then the shear is optimized from there.
//
//   example_start_from_obj [INPUT] [MAP.obj]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Mesh::Property_map<halfedge_descriptor, Kernel::Point_2> UV_map;
namespace SSP = CGAL::Shear_seamless_parameterization;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  const std::string map_file = argc > 2 ? argv[2] : "start_map.obj";
  std::string message;
  double theta_start = 0.;

  // 1. Make a seamless map and write it: the initial layout only (optimize = false).
  {
    Mesh mesh;
    SSP::Read_report read_report;
    if(SSP::read_triangle_mesh(input, mesh, SSP::Read_options(), &read_report, &message) != SSP::OK)
    { std::cerr << message << "\n"; return EXIT_FAILURE; }
    UV_map uv = mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
    SSP::Parameterization_options layout_only;
    layout_only.optimize = false;
    SSP::Parameterization_report r;
    if(SSP::parameterize(mesh, uv, layout_only, &r) != SSP::OK) { std::cerr << r.message << "\n"; return EXIT_FAILURE; }
    theta_start = r.distortion.theta_stats.mean;
    std::cout << "map written: theta " << theta_start << " deg, tau " << r.distortion.tau_stats.mean << "\n";
    const auto seams = mesh.property_map<Mesh::Edge_index, bool>("e:on_seam").first;
    if(SSP::write_obj_with_uv(map_file, mesh, mesh.points(), [&](halfedge_descriptor h) { return get(uv, h); }, seams,
                              &read_report, &message) != SSP::OK)
    { std::cerr << message << "\n"; return EXIT_FAILURE; }
  }

  // 2. Read it back with its texture coordinates: "h:input_uv" holds the vt of every corner.
  Mesh mesh;
  SSP::Read_options with_uv;
  with_uv.read_texture_coordinates = true;
  if(SSP::read_triangle_mesh(map_file, mesh, with_uv, nullptr, &message) != SSP::OK)
  { std::cerr << message << "\n"; return EXIT_FAILURE; }
  const auto start = mesh.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv");
  if(!start.second) { std::cerr << map_file << " has no texture coordinates\n"; return EXIT_FAILURE; }

  // 3. Optimize from it. The start is projected onto the seamless maps of its own cut (the OBJ
  // keeps 17 digits, so the residual is round-off); a start with flipped faces is refused.
  UV_map uv = mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report r;
  if(SSP::parameterize(mesh, uv, SSP::Stage_maps<>().start_uv_map(start.first), SSP::Parameterization_options(), &r) !=
     SSP::OK)
  { std::cerr << r.message << "\n"; return EXIT_FAILURE; }
  std::cout << "start map: " << r.cut.seam_edges << " seam edges, " << r.field.cones << " cones, projection residual "
            << r.start_map.residual << "\n"
            << "optimized: theta " << r.distortion.theta_stats.mean << " deg, tau " << r.distortion.tau_stats.mean << ", "
            << r.newton.iterations << " Newton iterations, " << r.flipped_faces << " flipped faces\n";
  return r.start_map.residual < 1e-9 && r.distortion.theta_stats.mean < theta_start ? EXIT_SUCCESS : EXIT_FAILURE;
}
