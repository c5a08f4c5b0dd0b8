// The first stages only: cross field, cones, cut graph and seamless space, with the results in
// property maps of the caller (Map_use::Output); then the cut as a CGAL::Seam_mesh, whose
// vertices are the UV corners ("wedges") the seamless space has unknowns for.
//
//   example_field_and_seam_mesh [INPUT]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Edge_index, bool> Edge_bool_map;
typedef Mesh::Property_map<Mesh::Vertex_index, bool> Vertex_bool_map;
typedef CGAL::Seam_mesh<Mesh, Edge_bool_map, Vertex_bool_map> Seam_mesh;
namespace SSP = CGAL::Shear_seamless_parameterization;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  Mesh mesh;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, &message) != SSP::OK) { std::cerr << message << "\n"; return EXIT_FAILURE; }

  // Our own maps for the stages' results. Map_use::Output: the pipeline computes the stage
  // and writes its result here (Map_use::Input would mean "given: skip the stage").
  auto angle = mesh.add_property_map<Mesh::Face_index, double>("f:my_field", 0.).first;
  auto matching = mesh.add_property_map<Mesh::Edge_index, int>("e:my_matching", 0).first;
  auto cone = mesh.add_property_map<Mesh::Vertex_index, int>("v:my_cone", 0).first;
  Edge_bool_map seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:my_seam", false).first;
  const auto maps = SSP::Stage_maps<>()
                        .frame_angle_map(angle, SSP::Map_use::Output)
                        .matching_map(matching, SSP::Map_use::Output)
                        .cone_index_map(cone, SSP::Map_use::Output)
                        .seam_map(seam, SSP::Map_use::Output);

  // Stop after the seamless space (Start_stage::Space): no layout, no optimization.
  SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer;
  SSP::Seamless_space<Mesh> space;
  Eigen::VectorXd y;  // stays empty: the layout stage is not run
  SSP::Parameterization_report report;
  if(parameterizer.compute_start(mesh, space, y, report, &message, maps, SSP::Start_stage::Space) != SSP::OK)
  {
    std::cerr << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }

  // The cone indices are in quarter turns and sum to 4 chi (Poincare-Hopf): check it.
  int index_sum = 0, cones = 0;
  for(Mesh::Vertex_index v : vertices(mesh)) { index_sum += get(cone, v); cones += get(cone, v) != 0; }
  const int chi = int(num_vertices(mesh)) - int(num_edges(mesh)) + int(num_faces(mesh));

  // The Seam_mesh needs its own seam maps, all false at first: add_seams() marks our cut in them.
  // Add the seams before anything else uses the Seam_mesh (it caches its vertex count).
  Edge_bool_map seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam_mesh_edge", false).first;
  Vertex_bool_map seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam_mesh_vertex", false).first;
  Seam_mesh seam_mesh(mesh, seam_edges, seam_vertices);
  const std::size_t added = SSP::add_seams(seam_mesh, mesh, seam);

  // A vertex of the Seam_mesh is a vertex of the mesh on one side of the cut: exactly a wedge
  // of the seamless space (its UV is one unknown pair before the seam constraints).
  const std::size_t seam_mesh_vertices = num_vertices(seam_mesh);
  std::cout << input << ": genus " << report.topology.genus << ", " << cones << " cones (index sum " << index_sum
            << " = 4 chi = " << 4 * chi << "), " << report.cut.seam_edges << " seam edges (" << added
            << " added to the Seam_mesh)\n"
            << "Seam_mesh vertices " << seam_mesh_vertices << ", seamless space wedges " << space.wedge_count()
            << ", free unknowns " << 2 * space.free_count() << "\n";
  const bool ok = index_sum == 4 * chi && added == report.cut.seam_edges && seam_mesh_vertices == space.wedge_count();
  std::cout << (ok ? "checks passed" : "CHECK FAILED") << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
