// The outside project of the CTest package_find_package: parameterizes a mesh (the OFF/OBJ/PLY
// file given as argument, else a generated bumpy open grid) with the installed package and
// prints its build configuration. Exit code 0 when the map has no flipped face.
//
//   ssp_package_app [MESH]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Shear_seamless_parameterization.h>
#include <CGAL/Shear_seamless_parameterization/Build_configuration.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SSP = CGAL::Shear_seamless_parameterization;

// an n x n grid of squares, two triangles each, over a bump: a disk with a curved interior
static void make_grid(Mesh& mesh, int n)
{
  std::vector<Vertex> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double x = double(i) / n, y = double(j) / n;
      v.push_back(mesh.add_vertex(Kernel::Point_3(x, y, 0.3 * std::exp(-8. * ((x - .5) * (x - .5) + (y - .5) * (y - .5))))));
    }
  auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

int main(int argc, char** argv)
{
  const SSP::Build_configuration configuration = SSP::build_configuration();
  std::cout << configuration.to_string() << "\n";
#ifdef SSP_EXPECTED_VERSION
  if(configuration.version != SSP_EXPECTED_VERSION)
  {
    std::cerr << "error: the header says version " << configuration.version << ", the CMake package "
              << SSP_EXPECTED_VERSION << "\n";
    return EXIT_FAILURE;
  }
#endif

  Mesh mesh;
  std::string name = "generated 12x12 grid";
  if(argc > 1)
  {
    name = argv[1];
    if(!CGAL::IO::read_polygon_mesh(name, mesh) || !CGAL::is_triangle_mesh(mesh))
    {
      std::cerr << "error: cannot read the triangle mesh " << name << "\n";
      return EXIT_FAILURE;
    }
  }
  else
    make_grid(mesh, 12);

  auto uv_map = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  SSP::Parameterization_options options;
  SSP::Parameterization_report report;
  const SSP::Error_code code = SSP::parameterize(mesh, uv_map, options, &report);
  std::cout << name << ": " << report.topology.faces << " faces, " << report.field.cones << " cones, "
            << report.newton.iterations << " Newton iterations, theta " << report.distortion.theta_stats.mean
            << " degrees, " << report.flipped_faces << " flipped faces: " << report.message << "\n";
  if(code != SSP::OK || report.flipped_faces != 0)
  {
    std::cerr << "error: " << report.message << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
