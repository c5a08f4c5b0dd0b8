// The first half of the pipeline with its property maps, shared by the test suites: the
// parameterizer's compute_start() up to the field, the seamless space, or the initial layout,
// with the stages' results in maps of the test (Map_use::Output), and the seamless problem.
#ifndef SSP_TEST_PIPELINE_FIXTURE_H
#define SSP_TEST_PIPELINE_FIXTURE_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <random>
#include <string>

namespace ssp_test {

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

inline const std::string& shared_dir()
{
  static const std::string dir = SSP_SHARED_MESH_DIR;
  return dir;
}
inline bool have_shared() { return std::ifstream(shared_dir() + "/README.md").good(); }
// CGAL's demo meshes (libcgal-demo, extracted at configure time): always there for the tests
inline const std::string& demo_dir()
{
  static const std::string dir = SSP_DEMO_MESH_DIR;
  return dir;
}

struct Pipeline
{
  enum Stage { Field, Space, Layout };

  Mesh& m;
  Mesh::Property_map<Mesh::Edge_index, bool> sharp, seam;
  Mesh::Property_map<Mesh::Face_index, double> angle;
  Mesh::Property_map<Mesh::Edge_index, int> matching;
  Mesh::Property_map<Mesh::Vertex_index, int> cone;
  SSP::Cross_field_statistics field_stats;
  SSP::Cut_graph_statistics cut_stats;
  SSP::Seamless_space<Mesh> space;
  SSP::Error_code space_code = SSP::OK;
  std::unique_ptr<SSP::Seamless_problem<Mesh>> problem;
  SSP::Initial_layout_statistics layout_stats;
  SSP::Error_code layout_code = SSP::OK;
  Eigen::VectorXd y;

  SSP::Parameterization_report report;

  Pipeline(Mesh& mesh, Stage stage, bool features = true) : m(mesh)
  {
    sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    seam = m.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    angle = m.add_property_map<Mesh::Face_index, double>("f:angle", 0.).first;
    matching = m.add_property_map<Mesh::Edge_index, int>("e:matching", 0).first;
    cone = m.add_property_map<Mesh::Vertex_index, int>("v:cone", 0).first;
    SSP::Parameterization_options options;
    options.align_to_features = features;
    options.feature_edges = SSP::Feature_edges::Detected;
    SSP::Shear_seamless_parameterizer_3<Mesh> parameterizer(options);
    const auto maps = SSP::Stage_maps<>()
                          .feature_edge_map(sharp, SSP::Map_use::Output)
                          .frame_angle_map(angle)
                          .matching_map(matching)
                          .cone_index_map(cone)
                          .seam_map(seam);
    const SSP::Start_stage last = stage == Field ? SSP::Start_stage::Field
                                : stage == Space ? SSP::Start_stage::Space : SSP::Start_stage::Layout;
    std::string message;
    const SSP::Error_code code = parameterizer.compute_start(m, space, y, report, &message, maps, last);
    field_stats = report.field;
    cut_stats = report.cut;
    layout_stats = report.layout;
    if(stage == Field) { EXPECT_EQ(code, SSP::OK) << message; return; }
    space_code = (stage == Space) ? code : (space.wedge_count() > 0 ? SSP::OK : code);
    if(stage == Space || space_code != SSP::OK) return;
    layout_code = code;
    problem.reset(new SSP::Seamless_problem<Mesh>(m, space));
  }

  int euler() const { return int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m)); }

  // seam residual of T y for a random y
  double random_residual() const
  {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1., 1.);
    Eigen::VectorXd r(Eigen::Index(2 * space.free_count()));
    for(Eigen::Index i = 0; i < r.size(); ++i) r[i] = u(rng);
    return space.seam_residual(space.T() * r);
  }
};

} // namespace ssp_test

#endif
