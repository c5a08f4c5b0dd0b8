// The default pipeline in a few lines: read a mesh, parameterize() it, write the map as an OBJ
// file with UVs, and print the distortion the paper reports (shear theta, isometric tau).
//
//   example_default_pipeline [INPUT.off|obj|ply|stl] [OUTPUT.obj]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
namespace SSP = CGAL::Shear_seamless_parameterization;

int main(int argc, char** argv)
{
  // optional, for the whole process: freed Hessians and factorizations are kept and reused
  // instead of being returned to the system and faulted in again (10-25% of the run time)
  SSP::reuse_freed_memory();
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  const std::string output = argc > 2 ? argv[2] : "default_pipeline.obj";

  // read_triangle_mesh() checks what parameterize() needs (a manifold, oriented, connected
  // triangle mesh) and says what is wrong instead of failing later; the report keeps the
  // input's numbering so that the OBJ written below matches the input vertex for vertex.
  Mesh mesh;
  SSP::Read_report read_report;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, SSP::Read_options(), &read_report, &message) != SSP::OK)
  {
    std::cerr << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }

  // A seamless map is discontinuous across the seams, so a UV is stored per face corner:
  // get(uv, h) is the UV of the corner at target(h) in face(h).
  Mesh::Property_map<halfedge_descriptor, Kernel::Point_2> uv =
      mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;

  // The defaults are the paper's: symmetric Dirichlet + 10 * shear, field aligned with sharp edges.
  SSP::Parameterization_options options;
  SSP::Parameterization_report report;
  // OK means a complete, locally injective map (a flipped face would be ERROR_FLIPPED_FACES).
  if(SSP::parameterize(mesh, uv, options, &report) != SSP::OK)
  {
    std::cerr << input << ": " << report.message << "\n";
    return EXIT_FAILURE;
  }

  // The statistics of the paper's tables: theta in degrees (0 = right-angled checkerboard
  // cells), tau >= 1 (1 = isometric), and the faces flipped in UV (0: locally injective).
  std::cout << input << ": " << report.topology.faces << " faces, " << report.field.cones << " cones, "
            << report.cut.seam_edges << " seam edges, " << report.newton.iterations << " Newton iterations\n"
            << "theta mean " << report.distortion.theta_stats.mean << " deg, max " << report.distortion.theta_stats.max
            << "; tau mean " << report.distortion.tau_stats.mean << "; flipped faces " << report.flipped_faces << "\n";

  // The seams tell the writer which corners must keep their own texture vertex ("vt").
  const auto seams = mesh.property_map<Mesh::Edge_index, bool>("e:on_seam").first;
  if(SSP::write_obj_with_uv(output, mesh, mesh.points(), [&](halfedge_descriptor h) { return get(uv, h); },
                            seams, &read_report, &message) != SSP::OK)
  {
    std::cerr << output << ": " << message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << "\n";
  return EXIT_SUCCESS;
}
