// Given seams: keep the cut of one run and optimize another energy on it. Run 1 (the default
// energy, symmetric Dirichlet + shear) hands its seams out (Map_use::Output); run 2 reads them
// (Map_use::Input: no cut graph is computed) and minimizes MIPS + shear (conformal + shear).
// The check: run 2's UVs are continuous across every edge that is not one of the given seams.
//
//   example_user_seams [INPUT]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> UV_map;
namespace SSP = CGAL::Shear_seamless_parameterization;

// prints a run's distortion: theta (shear, degrees), tau (isometric) and k (conformal: 0 is best)
void print(const char* name, const SSP::Parameterization_report& r)
{
  std::cout << name << ": " << r.cut.seam_edges << " seam edges, theta " << r.distortion.theta_stats.mean << " deg, tau "
            << r.distortion.tau_stats.mean << ", k " << r.distortion.k_stats.mean << ", " << r.flipped_faces
            << " flipped faces\n";
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  Mesh mesh;
  std::string message;
  if(SSP::read_triangle_mesh(input, mesh, &message) != SSP::OK) { std::cerr << message << "\n"; return EXIT_FAILURE; }
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:my_seams", false).first;
  UV_map uv1 = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv1").first;
  UV_map uv2 = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv2").first;

  SSP::Parameterization_report r1, r2;
  if(SSP::parameterize(mesh, uv1, SSP::Stage_maps<>().seam_map(seam, SSP::Map_use::Output),
                       SSP::Parameterization_options(), &r1) != SSP::OK)
  { std::cerr << "run 1: " << r1.message << "\n"; return EXIT_FAILURE; }

  // The same seams as input; the field (and so the cones the seams pass through) is computed
  // again, deterministically. Seams that do not cut the mesh into a disk through every cone
  // would be refused (ERROR_INVALID_CUT).
  SSP::Parameterization_options mips;
  mips.regularizer = SSP::Regularizer::MIPS;
  if(SSP::parameterize(mesh, uv2, SSP::Stage_maps<>().seam_map(seam, SSP::Map_use::Input), mips, &r2) != SSP::OK)
  { std::cerr << "run 2: " << r2.message << "\n"; return EXIT_FAILURE; }
  print("run 1, iso + shear ", r1);
  print("run 2, MIPS + shear", r2);

  // The two corners of each endpoint of an interior edge (one in each face) are the same wedge
  // unless the edge is a seam: their UVs are then bit-identical. So a UV jump marks a seam.
  std::size_t jumps = 0, jumps_off_seam = 0;
  for(Mesh::Edge_index e : edges(mesh))
  {
    if(is_border(e, mesh)) continue;
    const Mesh::Halfedge_index h = halfedge(e, mesh), o = opposite(h, mesh);
    // target(h) is the corner h in face(h) and prev(o) in face(o); source(h) is prev(h) and o
    const bool jump = get(uv2, h) != get(uv2, prev(o, mesh)) || get(uv2, prev(h, mesh)) != get(uv2, o);
    jumps += jump;
    jumps_off_seam += jump && !get(seam, e);
  }
  std::cout << "run 2: " << jumps << " edges with a UV jump, " << jumps_off_seam << " of them not a given seam\n";
  const bool ok = jumps_off_seam == 0 && r2.cut.seam_edges == r1.cut.seam_edges;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
