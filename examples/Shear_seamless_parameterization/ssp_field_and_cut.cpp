// ssp_field_and_cut: the first half of the pipeline on one mesh, written out to look at.
//
//   ssp_field_and_cut INPUT [-o PREFIX] [--feature-angle DEG] [--no-features] [--curvature W]
//
// computes the smoothest cross field (aligned with sharp features and the boundary), the
// matchings and cones, the cut graph and the seamless space, prints their statistics, and
// writes three OBJ files Blender or MeshLab can show over the mesh:
//   PREFIX_field.obj  the cross of every face as two line segments through its centroid
//   PREFIX_seams.obj  the seam edges as line segments
//   PREFIX_cones.obj  the cones as points (vertex color would need PLY; the index is in a comment)

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>

#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>

#include "command_line.h"

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef Surface_mesh::Vertex_index vertex_descriptor;
typedef Surface_mesh::Edge_index edge_descriptor;
typedef Surface_mesh::Face_index face_descriptor;

namespace SSP = CGAL::Shear_seamless_parameterization;

static bool write_atomically(const std::string& name, const std::string& content)
{
  return SSP::write_text_file(name, content) == SSP::OK;
}

static int run(int argc, char** argv)
{
  std::string input = SSP_DEFAULT_MESH, prefix = "field";
  double feature_angle = 60.;
  bool features = true;
  SSP::Cross_field_options options;
  try
  {
    ssp_cli::Arguments args(argc, argv);
    while(args.next())
    {
      const std::string& a = args.current();
      if(a == "-h" || a == "--help")
      {
        std::cout << "usage: ssp_field_and_cut [INPUT] [-o PREFIX] [--feature-angle DEG] [--no-features] [--curvature W]\n"
                     "  -o PREFIX          write PREFIX_field.obj, PREFIX_seams.obj, PREFIX_cones.obj (default: field)\n"
                     "  --feature-angle D  an edge is sharp when its dihedral angle exceeds D degrees, 0 to 180 (default 60)\n"
                     "  --no-features      do not align the field with sharp edges\n"
                     "  --curvature W      weight of the principal-curvature alignment, >= 0 (default 0)\n";
        return EXIT_SUCCESS;
      }
      else if(a == "-o") prefix = args.value();
      else if(a == "--feature-angle") feature_angle = ssp_cli::parse_double(a, args.value(), 0., 180.);
      else if(a == "--no-features") features = false;
      else if(a == "--curvature") options.curvature_alignment_weight = ssp_cli::parse_double(a, args.value(), 0., 1e12);
      else args.take_input(input);
    }
    ssp_cli::Output_files outputs;
    outputs.add("-o", prefix + "_field.obj");
    outputs.add("-o", prefix + "_seams.obj");
    outputs.add("-o", prefix + "_cones.obj");
    outputs.check({input});
  }
  catch(const ssp_cli::Usage_error& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  Surface_mesh sm;
  std::string message;
  SSP::Mesh_topology topo;
  if(SSP::read_triangle_mesh(input, sm, &message, &topo) != SSP::OK)
  {
    std::cerr << "error: " << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }
  // The parameterizer's first stages, up to the seamless space; the results go to property
  // maps of the mesh, as CGAL users expect.
  auto sharp = sm.add_property_map<edge_descriptor, bool>("e:sharp", false).first;
  auto angle = sm.add_property_map<face_descriptor, double>("f:frame_angle", 0.).first;
  auto matching = sm.add_property_map<edge_descriptor, int>("e:matching", 0).first;
  auto cone = sm.add_property_map<vertex_descriptor, int>("v:cone_index", 0).first;
  auto seam = sm.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  SSP::Parameterization_options po;
  po.field = options;
  po.align_to_features = features;
  po.feature_angle = feature_angle;
  po.feature_edges = SSP::Feature_edges::Detected;
  SSP::Shear_seamless_parameterizer_3<Surface_mesh> parameterizer(po);
  SSP::Seamless_space<Surface_mesh> space;
  Eigen::VectorXd y;
  SSP::Parameterization_report report;
  const auto maps = SSP::Stage_maps<>().feature_edge_map(sharp, SSP::Map_use::Output).frame_angle_map(angle)
                                      .matching_map(matching).cone_index_map(cone).seam_map(seam);
  if(parameterizer.compute_start(sm, space, y, report, &message, maps, SSP::Start_stage::Space) != SSP::OK)
  {
    std::cerr << "error: " << message << "\n";
    return EXIT_FAILURE;
  }
  std::size_t n_sharp = 0;
  for(edge_descriptor e : edges(sm)) n_sharp += get(sharp, e);
  const SSP::Cross_field_statistics& fs = report.field;
  const SSP::Cut_graph_statistics& cs = report.cut;

  std::cout << "mesh            " << input << ": " << topo.faces << " faces, genus " << topo.genus << ", "
            << topo.boundary_loops << " boundary loops\n"
            << "sharp edges     " << n_sharp << " (dihedral angle > " << feature_angle << " degrees)\n"
            << "field           " << fs.constrained_faces << " faces constrained, " << fs.field_seconds << " s\n"
            << "cones           " << fs.cones << ", indices sum to " << fs.index_sum << " quarter turns (4 chi = "
            << 4 * topo.euler_characteristic << ")\n"
            << "cut             " << cs.seam_edges << " seam edges (" << cs.loop_edges << " on handle loops, "
            << cs.cone_path_edges << " on cone paths, " << cs.sharp_seam_edges << " sharp), " << cs.seconds << " s\n"
            << "seamless space  " << space.wedge_count() << " UV corners, " << space.free_count()
            << " free complex unknowns, T has " << space.nonzeros() << " non-zeros, " << space.seconds() << " s\n";

  // Files to look at.
  std::ostringstream field, seams, cones;
  std::size_t nverts = 0;
  for(face_descriptor f : faces(sm))
  {
    const auto h = halfedge(f, sm);
    const auto& p0 = sm.point(source(h, sm));
    const auto& p1 = sm.point(target(h, sm));
    const auto& p2 = sm.point(target(next(h, sm), sm));
    const Eigen::Vector3d a(p0.x(), p0.y(), p0.z()), b(p1.x(), p1.y(), p1.z()), c(p2.x(), p2.y(), p2.z());
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const Eigen::Vector3d e1 = (b - a).normalized(), e2 = n.normalized().cross(e1);
    const Eigen::Vector3d g = (a + b + c) / 3.;
    const double len = 0.35 * std::sqrt(0.5 * n.norm());
    const double t = get(angle, f);
    for(int k = 0; k < 2; ++k)
    {
      const double phi = t + k * M_PI / 2.;
      const Eigen::Vector3d d = len * (std::cos(phi) * e1 + std::sin(phi) * e2);
      field << "v " << (g - d).transpose() << "\nv " << (g + d).transpose() << "\nl " << nverts + 1 << " "
            << nverts + 2 << "\n";
      nverts += 2;
    }
  }
  std::size_t ns = 0;
  for(edge_descriptor e : edges(sm))
  {
    if(!get(seam, e)) continue;
    const auto& p = sm.point(source(halfedge(e, sm), sm));
    const auto& q = sm.point(target(halfedge(e, sm), sm));
    seams << "v " << p << "\nv " << q << "\nl " << 2 * ns + 1 << " " << 2 * ns + 2 << "\n";
    ++ns;
  }
  std::size_t nc = 0;
  for(vertex_descriptor v : vertices(sm))
    if(get(cone, v) != 0) { cones << "# index " << get(cone, v) << "\nv " << sm.point(v) << "\np " << ++nc << "\n"; }
  if(!write_atomically(prefix + "_field.obj", field.str()) || !write_atomically(prefix + "_seams.obj", seams.str()) ||
     !write_atomically(prefix + "_cones.obj", cones.str()))
  {
    std::cerr << "error: cannot write " << prefix << "_*.obj\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote           " << prefix << "_field.obj, " << prefix << "_seams.obj, " << prefix << "_cones.obj\n";
  return EXIT_SUCCESS;
}

int main(int argc, char** argv) { return ssp_cli::run_guarded(&run, argc, argv); }
