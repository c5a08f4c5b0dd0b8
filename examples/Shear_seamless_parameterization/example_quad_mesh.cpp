// From a triangle mesh to a quad mesh: parameterize() with the options a quad mesh needs, then
// quantize the seamless map to an integer-grid map and extract its quads, written as an OBJ
// file, with the quality of the quads (corner angles, scaled Jacobian).
//
//   example_quad_mesh [INPUT.off|obj|ply|stl] [QUADS.obj] [TARGET_QUADS]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Integer_grid_map.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
namespace SSP = CGAL::Shear_seamless_parameterization;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const std::string output = argc > 2 ? argv[2] : "quad_mesh.obj";
  Mesh mesh;
  SSP::Read_report read_report;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, SSP::Read_options(), &read_report, &message) != SSP::OK)
  {
    std::cerr << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }

  // The quad size: about 1000 quads (or Integer_grid_options::quad_size, in the mesh's units).
  SSP::Integer_grid_options grid;
  if(argc > 3)
  {
    char* end = nullptr;
    const long n = std::strtol(argv[3], &end, 10);
    if(end == argv[3] || *end != '\0' || n <= 0)
    {
      std::cerr << "TARGET_QUADS must be a positive integer (it is " << argv[3] << ")\n";
      return EXIT_FAILURE;
    }
    grid.target_quads = std::size_t(n);
  }

  // What a quad mesh asks of the map, for that quad size: the boundary on iso-lines, no cone of
  // index 3 (a quad vertex of valence 1), and no +1/-1 pair of cones closer than 1.5 quad sizes
  // (the rounding could not keep their order); the rest are the paper's defaults.
  const SSP::Parameterization_options options = SSP::parameterization_options_for_quads(mesh, grid);
  Mesh::Property_map<halfedge_descriptor, Kernel::Point_2> uv =
      mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report report;
  if(SSP::parameterize(mesh, uv, options, &report) != SSP::OK)
  {
    std::cerr << input << ": " << report.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << ": " << report.field.cones << " cones (" << report.field.merged_cone_pairs
            << " nearby pairs cancelled), theta " << report.distortion.theta_stats.mean << " deg\n";

  // Quantization (the integers rounded in the seamless space, the energy minimized again with
  // them fixed), extraction of the unit cells, and the OBJ, written only if the quad mesh is
  // valid (manifold, with the input's genus; irregular vertices at the cones).
  SSP::Quad_mesh_output quads;
  if(!SSP::write_quads_of_seamless_map(mesh, uv, output, grid, quads, message))
  {
    std::cerr << input << ": no quad mesh: " << message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << quads.summary() << "wrote " << output << "\n";
  return EXIT_SUCCESS;
}
