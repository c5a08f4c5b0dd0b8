// Prescribed cones: choose where the singularities of the map go, then check in the resulting
// UVs that they are there. Here 8 cones of index +1 (a quarter turn each, cone angle 3 pi / 2)
// at 8 vertices spread over a genus-0 mesh: the indices must sum to 4 chi = 8 (Poincare-Hopf).
//
//   example_user_cones [INPUT (closed, genus 0)]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SSP = CGAL::Shear_seamless_parameterization;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/blobby.off");
  Mesh mesh;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, &message) != SSP::OK) { std::cerr << message << "\n"; return EXIT_FAILURE; }

  // 8 vertices far from each other (farthest-point sampling), each a cone of index +1.
  auto cone = mesh.add_property_map<Vertex, int>("v:my_cones", 0).first;
  std::vector<double> distance(num_vertices(mesh), 1e300);
  Vertex farthest = *vertices(mesh).begin();
  for(int k = 0; k < 8; ++k)
  {
    put(cone, farthest, 1);
    for(Vertex v : vertices(mesh))
      distance[v] = std::min(distance[v], CGAL::squared_distance(mesh.point(v), mesh.point(farthest)));
    for(Vertex v : vertices(mesh)) if(distance[v] > distance[farthest]) farthest = v;
  }

  // Map_use::Input: the cones are given. The pipeline computes the smoothest cross field with
  // exactly these cones (and refuses cones that break Poincare-Hopf, with a sentence saying why).
  Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> uv =
      mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_report report;
  if(SSP::parameterize(mesh, uv, SSP::Stage_maps<>().cone_index_map(cone, SSP::Map_use::Input),
                       SSP::Parameterization_options(), &report) != SSP::OK)
  {
    std::cerr << input << ": " << report.message << "\n";
    return EXIT_FAILURE;
  }

  // Check in the UVs themselves: the UV angles around a vertex of index k sum to 2 pi - k pi / 2
  // (a seamless map rotates by quarter turns across the seams, so cones are quantized).
  std::vector<double> angle_sum(num_vertices(mesh), 0.);
  for(Mesh::Halfedge_index h : halfedges(mesh))
  {
    if(is_border(h, mesh)) continue;
    const Kernel::Vector_2 a = get(uv, next(h, mesh)) - get(uv, h), b = get(uv, prev(h, mesh)) - get(uv, h);
    angle_sum[target(h, mesh)] += std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a * b);
  }
  int wrong = 0, found = 0;
  for(Vertex v : vertices(mesh))
  {
    const int index = int(std::lround((2. * CGAL_PI - angle_sum[v]) / (CGAL_PI / 2.)));
    found += index != 0;
    wrong += index != get(cone, v);
  }
  std::cout << input << ": " << found << " cones in the UVs, " << wrong << " differ from the 8 given; "
            << report.flipped_faces << " flipped faces; theta " << report.distortion.theta_stats.mean << " deg, tau "
            << report.distortion.tau_stats.mean << "\n";
  return wrong == 0 && report.flipped_faces == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
