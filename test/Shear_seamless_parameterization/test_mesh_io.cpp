// Reading, checking and writing meshes: CGAL's demo meshes and the shared ones, bad input with
// clear errors, headers that lie about their counts, OBJ records, polygons, orientation,
// components, repairs, the OBJ writer's UV vertices, and a fuzzer.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <CGAL/IO/polygon_soup_io.h>

#include <gtest/gtest.h>

#include "generated_meshes.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iomanip>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace SSP = CGAL::Shear_seamless_parameterization;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

namespace {

const std::string shared_dir = SSP_SHARED_MESH_DIR;
const std::string demo_dir = SSP_DEMO_MESH_DIR;

bool exists(const std::string& f) { return std::ifstream(f).good(); }

std::string write_temp(const std::string& name, const std::string& content)
{
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string file_content(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string demo(const std::string& name) { return demo_dir + "/" + name; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const char* kTetrahedron =
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

struct Obj_content
{
  std::vector<std::string> v, vt, f;
  std::vector<std::vector<std::pair<long, long>>> corners;  // (v, vt) of each f, 1-based
};

Obj_content read_obj_lines(const std::string& path)
{
  Obj_content c;
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line))
  {
    if(line.rfind("v ", 0) == 0) c.v.push_back(line);
    else if(line.rfind("vt ", 0) == 0) c.vt.push_back(line);
    else if(line.rfind("f ", 0) == 0)
    {
      c.f.push_back(line);
      std::istringstream s(line.substr(2));
      std::string t;
      c.corners.emplace_back();
      while(s >> t)
      {
        const std::size_t slash = t.find('/');
        c.corners.back().emplace_back(std::stol(t.substr(0, slash)),
                                      slash == std::string::npos ? 0 : std::stol(t.substr(slash + 1)));
      }
    }
  }
  return c;
}

double signed_volume(const Mesh& m)
{
  double v = 0.;
  for(face_descriptor f : faces(m))
  {
    const halfedge_descriptor h = halfedge(f, m);
    const auto& a = m.point(source(h, m));
    const auto& b = m.point(target(h, m));
    const auto& c = m.point(target(next(h, m), m));
    v += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN)) / 6.;
  }
  return v;
}

long proc_status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key) + 1);
  return -1;
}

// Runs `body` in a child process (a crash cannot take the test runner down), with the address
// space limited to 2 GB more than now, and measures how much its resident memory grew.
struct Isolated_run
{
  bool exited_normally = false;
  int exit_code = -1;
  long peak_growth_kb = -1;
  std::string log;
};

Isolated_run run_isolated(const std::function<void(std::FILE*)>& body)
{
  static int counter = 0;
  const std::string log_path =
      ::testing::TempDir() + "/isolated_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log";
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if(pid == 0)
  {
    std::FILE* log = std::fopen(log_path.c_str(), "w");
    if(log == nullptr) ::_exit(3);
    struct rlimit limit;
    const long vm_kb = proc_status_kb("VmSize:");
    limit.rlim_cur = limit.rlim_max = rlim_t(vm_kb + 2L * 1024 * 1024) * 1024;
    ::setrlimit(RLIMIT_AS, &limit);
    const long rss0 = proc_status_kb("VmRSS:");
    body(log);
    std::fprintf(log, "PEAK_GROWTH_KB %ld\n", proc_status_kb("VmHWM:") - rss0);
    std::fclose(log);
    ::_exit(0);
  }
  Isolated_run r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exited_normally = WIFEXITED(status);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  r.log = file_content(log_path);
  const std::size_t k = r.log.find("PEAK_GROWTH_KB ");
  if(k != std::string::npos) r.peak_growth_kb = std::atol(r.log.c_str() + k + 15);
  std::remove(log_path.c_str());
  return r;
}

// a strip of n quads (as triangles) whose ends are glued with a half twist
std::string moebius_off(int n)
{
  std::ostringstream o;
  o << "OFF\n" << 2 * n << " " << 2 * n << " 0\n";
  const double pi = std::acos(-1.);
  for(int i = 0; i < n; ++i)
  {
    const double t = 2 * pi * i / n;
    for(int s = -1; s <= 1; s += 2)
    {
      const double r = 2. + 0.5 * s * std::cos(t / 2);
      o << r * std::cos(t) << " " << r * std::sin(t) << " " << 0.5 * s * std::sin(t / 2) << "\n";
    }
  }
  for(int i = 0; i < n; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1;
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    o << "3 " << a << " " << c << " " << d << "\n3 " << a << " " << d << " " << b << "\n";
  }
  return o.str();
}

std::vector<std::string> demo_files()
{
  std::vector<std::string> files;
  if(DIR* d = ::opendir(demo_dir.c_str()))
  {
    while(dirent* e = ::readdir(d))
    {
      const std::string name = e->d_name;
      if(name.size() > 4) files.push_back(name);
    }
    ::closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string binary_stl_of(const Mesh& m)
{
  std::string s(80, ' ');
  const std::uint32_t n = std::uint32_t(num_faces(m));
  s.append(reinterpret_cast<const char*>(&n), 4);
  for(face_descriptor f : faces(m))
  {
    float v[12] = {0, 0, 1};
    int k = 3;
    for(auto x : CGAL::vertices_around_face(halfedge(f, m), m))
      for(int d = 0; d < 3; ++d) v[k++] = float(m.point(x)[d]);
    s.append(reinterpret_cast<const char*>(v), 48);
    s.append(2, '\0');
  }
  return s;
}

std::string binary_ply_of(const Mesh& m, bool big_endian)
{
  std::ostringstream o;
  o << "ply\nformat " << (big_endian ? "binary_big_endian" : "binary_little_endian") << " 1.0\nelement vertex "
    << num_vertices(m) << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << num_faces(m)
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string s = o.str();
  auto put_bytes = [&](const void* p, std::size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if(big_endian) std::reverse(b.begin(), b.end());
    s += b;
  };
  for(auto v : vertices(m))
    for(int d = 0; d < 3; ++d)
    {
      const float x = float(m.point(v)[d]);
      put_bytes(&x, 4);
    }
  for(face_descriptor f : faces(m))
  {
    s += char(3);
    for(auto x : CGAL::vertices_around_face(halfedge(f, m), m))
    {
      const std::int32_t i = std::int32_t(std::size_t(x));
      put_bytes(&i, 4);
    }
  }
  return s;
}

std::string big_endian_32(std::uint32_t x)
{
  std::string s(4, '\0');
  for(int i = 0; i < 4; ++i) s[std::size_t(i)] = char((x >> (24 - 8 * i)) & 0xff);
  return s;
}

std::string binary_off_of(const Mesh& m)
{
  std::string s = "OFF BINARY\n" + big_endian_32(std::uint32_t(num_vertices(m))) +
                  big_endian_32(std::uint32_t(num_faces(m))) + big_endian_32(0);
  for(auto v : vertices(m))
    for(int d = 0; d < 3; ++d)
    {
      const float x = float(m.point(v)[d]);
      std::uint32_t b;
      std::memcpy(&b, &x, 4);
      s += big_endian_32(b);
    }
  for(face_descriptor f : faces(m))
  {
    s += big_endian_32(3);
    for(auto x : CGAL::vertices_around_face(halfedge(f, m), m)) s += big_endian_32(std::uint32_t(std::size_t(x)));
    s += big_endian_32(0);
  }
  return s;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// basics and named errors

TEST(Read_triangle_mesh, tetrahedron_and_topology)
{
  Mesh m;
  std::string msg;
  SSP::Mesh_topology t;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet.off", kTetrahedron), m, &msg, &t), SSP::OK) << msg;
  EXPECT_EQ(t.vertices, 4u);
  EXPECT_EQ(t.faces, 4u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundary_loops, 0u);
  EXPECT_EQ(t.components, 1u);
}

TEST(Read_triangle_mesh, rejects_bad_input_with_named_problems)
{
  struct Case { const char* name; const char* content; SSP::Error_code code; const char* says; };
  const Case cases[] = {
    {"collinear.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", SSP::ERROR_DEGENERATE_FACE, "face 0"},
    {"repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 1\n", SSP::ERROR_DEGENERATE_FACE, "repeated vertex"},
    {"fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
     SSP::ERROR_NON_MANIFOLD_EDGE, "between vertices 0 and 1"},
    {"bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n",
     SSP::ERROR_NON_MANIFOLD_VERTEX, "vertex 0"},
    {"two.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n",
     SSP::ERROR_MULTIPLE_COMPONENTS, "2 components"},
    {"garbage.off", "this is not a mesh\n", SSP::ERROR_CANNOT_READ_FILE, "not a readable mesh"},
    {"empty.off", "OFF\n0 0 0\n", SSP::ERROR_EMPTY_MESH, "no face"},
    {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", SSP::ERROR_CANNOT_READ_FILE, "refers to vertex 3"},
    {"short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", SSP::ERROR_CANNOT_READ_FILE, "3 vertices and 1 faces"},
    {"truncated.off", "OFF\n3 1 0\n0 0 0             \n1 0 0             \n", SSP::ERROR_CANNOT_READ_FILE,
     "line 5: vertex 2 of 3: expected coordinate 1, found the end of the file"},
    {"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", SSP::ERROR_CANNOT_READ_FILE, "not a finite"},
    {"word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", SSP::ERROR_CANNOT_READ_FILE, "line 4"},
    {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", SSP::ERROR_CANNOT_READ_FILE, "line 4"},
    {"nothing.obj", "hello world\n", SSP::ERROR_CANNOT_READ_FILE, "no OBJ record"},
    {"bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n1\n2\n",
     SSP::ERROR_CANNOT_READ_FILE, "x, y and z"},
    {"mesh.xyz", "0 0 0\n", SSP::ERROR_CANNOT_READ_FILE, "unknown extension"},
  };
  for(const Case& c : cases)
  {
    Mesh m;
    std::string msg;
    EXPECT_EQ(SSP::read_triangle_mesh(write_temp(c.name, c.content), m, &msg), c.code) << c.name << ": " << msg;
    EXPECT_TRUE(contains(msg, c.says)) << c.name << ": " << msg;
    EXPECT_EQ(msg.rfind(SSP::get_error_message(c.code), 0), 0u) << c.name << ": " << msg;
    EXPECT_EQ(num_faces(m), 0u) << c.name;
  }
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh("/nonexistent/x.off", m, &msg), SSP::ERROR_CANNOT_READ_FILE);
  EXPECT_TRUE(contains(msg, "/nonexistent/x.off")) << msg;
}

// The options that switch the fixes off give back the old errors.
TEST(Read_triangle_mesh, options_off_reject_polygons_and_inconsistent_orientation)
{
  SSP::Read_options strict;
  strict.triangulate = false;
  strict.orient = false;
  SSP::Read_report report;
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(write_temp("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), m,
                                    strict, &report, &msg),
            SSP::ERROR_NON_TRIANGLE_FACE);
  EXPECT_TRUE(contains(msg, "face 0 (line 7) has 4 vertices")) << msg;
  EXPECT_EQ(SSP::read_triangle_mesh(
                write_temp("flipped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n"), m, strict,
                &report, &msg),
            SSP::ERROR_INCONSISTENT_ORIENTATION);
  EXPECT_TRUE(contains(msg, "between vertices 1 and 2")) << msg;
  EXPECT_EQ(num_faces(m), 0u);
}

// ---------------------------------------------------------------------------------------------
// defect 1: header counts are checked against the file size before anything is reserved

TEST(Read_triangle_mesh, huge_header_counts_fail_fast_without_allocating)
{
  const std::string eight = file_content(demo("eight.off"));
  ASSERT_FALSE(eight.empty()) << "demo mesh eight.off not found in " << demo_dir;
  const std::size_t counts = eight.find("315 634 0");
  ASSERT_NE(counts, std::string::npos);
  std::string lie = eight;
  lie.replace(counts, 9, "315 1000000000 0");

  // binary STL and PLY whose counts lie, a vertex count that lies, a face with 1e9 vertices
  std::string stl(84, '\0');
  const std::uint32_t n = 1000000000u;
  std::memcpy(&stl[80], &n, 4);
  stl += std::string(50, '\0');
  std::string solid_stl = stl;  // binary, but its header starts with "solid" as some exporters write
  solid_stl.replace(0, 12, "solid binary");
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1000000000\nproperty list uchar int vertex_indices\n"
                          "end_header\n" + std::string(36, '\0') + std::string("\3\0\0\0\0\1\0\0\0\2\0\0\0", 13);
  const std::string ascii_ply = "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n0 0 0\n";
  const std::string big_face = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n";
  const std::string binary_off = std::string("OFF BINARY\n") + std::string("\x7f\xff\xff\xff\0\0\0\1\0\0\0\0", 12);
  struct Case { std::string name, content; std::vector<std::string> says; };
  const std::vector<Case> cases = {
    {"eight_lie.off", lie, {"1000000000 faces", "bytes", std::to_string(lie.size())}},
    {"lie.stl", stl, {"1000000000 triangles", std::to_string(stl.size()) + " bytes"}},
    {"lie_solid.stl", solid_stl, {"1000000000 triangles", "read as ASCII"}},
    {"lie.ply", ply, {"1000000000 face", "bytes"}},
    {"lie_ascii.ply", ascii_ply, {"2000000000 vertex", "bytes"}},
    {"big_face.off", big_face, {"1000000000 vertices", "bytes"}},
    {"lie_binary.off", binary_off, {"2147483647 vertices", "bytes"}},
  };
  for(const Case& c : cases)
  {
    const std::string path = write_temp(c.name, c.content);
    const Isolated_run run = run_isolated([&](std::FILE* log) {
      Mesh m;
      std::string msg;
      const auto start = std::chrono::steady_clock::now();
      const SSP::Error_code code = SSP::read_triangle_mesh(path, m, SSP::Read_options(), nullptr, &msg);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(log, "CODE %d\nSECONDS %g\nMESSAGE %s\n", int(code), seconds, msg.c_str());
    });
    ASSERT_TRUE(run.exited_normally) << c.name << ": " << run.exit_code << "\n" << run.log;
    EXPECT_TRUE(contains(run.log, "CODE " + std::to_string(int(SSP::ERROR_CANNOT_READ_FILE)))) << c.name << run.log;
    for(const std::string& s : c.says) EXPECT_TRUE(contains(run.log, s)) << c.name << ": " << s << "\n" << run.log;
    const std::size_t k = run.log.find("SECONDS ");
    ASSERT_NE(k, std::string::npos);
    EXPECT_LT(std::atof(run.log.c_str() + k + 8), 1.0) << c.name;
    EXPECT_GE(run.peak_growth_kb, 0) << c.name;
    EXPECT_LT(run.peak_growth_kb, 100 * 1024) << c.name << ": resident memory grew by " << run.peak_growth_kb << " KB";
    if(c.name == "eight_lie.off")
      std::cout << "[ measured ] eight.off with '315 1000000000 0': " << run.log.substr(run.log.find("SECONDS"))
                << std::endl;
  }
}

// ---------------------------------------------------------------------------------------------
// defect 2: isolated vertices are reported and keep their numbers in the OBJ output

TEST(Read_triangle_mesh, isolated_vertices_are_reported_and_keep_their_numbers_in_the_obj)
{
  // vertex 2 is referenced by no face
  const char* off = "OFF\n5 2 0\n0 0 0\n1 0 0\n9 9 9\n0 1 0\n1 1 0\n3 0 1 3\n3 1 4 3\n";
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("unref.off", off), m, SSP::Read_options(), &report, &msg), SSP::OK);
  EXPECT_EQ(num_vertices(m), 4u);
  EXPECT_EQ(report.input_vertices, 5u);
  EXPECT_EQ(report.isolated_vertices, 1u);
  ASSERT_EQ(report.vertices_not_in_mesh.size(), 1u);
  EXPECT_EQ(report.vertices_not_in_mesh[0].index, 2u);
  EXPECT_EQ(report.vertices_not_in_mesh[0].point[0], 9.);
  ASSERT_FALSE(report.notes.empty());
  EXPECT_TRUE(contains(report.notes[0], "1 isolated vertex")) << report.notes[0];
  EXPECT_TRUE(contains(msg, "isolated")) << msg;
  auto idx = m.property_map<Mesh::Vertex_index, std::size_t>("v:input_index").first;
  const std::size_t expected[] = {0, 1, 3, 4};
  const double xs[] = {0, 1, 0, 1};
  int i = 0;
  for(auto v : vertices(m))
  {
    EXPECT_EQ(get(idx, v), expected[i]);
    EXPECT_EQ(m.point(v).x(), xs[i]);
    ++i;
  }
  // the OBJ has all five vertices in input order; the faces use the input numbers
  const std::string out = ::testing::TempDir() + "/unref.obj";
  auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  auto uv = [&](halfedge_descriptor h) { return Kernel::Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()); };
  SSP::Obj_write_report written;
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, &report, &msg, &written), SSP::OK) << msg;
  EXPECT_TRUE(written.input_numbering);
  EXPECT_EQ(written.unused_vertices, 1u);
  const Obj_content obj = read_obj_lines(out);
  ASSERT_EQ(obj.v.size(), 5u);
  EXPECT_EQ(obj.v[2], "v 9 9 9");
  ASSERT_EQ(obj.corners.size(), 2u);
  EXPECT_EQ(obj.corners[0][0].first, 1);
  EXPECT_EQ(obj.corners[0][1].first, 2);
  EXPECT_EQ(obj.corners[0][2].first, 4);
  EXPECT_EQ(obj.corners[1][1].first, 5);
  // read back: the same five vertices, the isolated one again isolated
  Mesh back;
  SSP::Read_report back_report;
  ASSERT_EQ(SSP::read_triangle_mesh(out, back, SSP::Read_options(), &back_report), SSP::OK);
  EXPECT_EQ(back_report.input_vertices, 5u);
  EXPECT_EQ(back_report.isolated_vertices, 1u);
}

TEST(Read_triangle_mesh, demo_meshes_with_isolated_vertices)
{
  // prim.off: 3 unused vertices and quads; cube-ouvert.off: 1 unused vertex
  struct Row { const char* file; std::size_t V, isolated; };
  for(const Row& r : {Row{"prim.off", 11, 3}, Row{"cube-ouvert.off", 9, 1}})
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(demo(r.file), m, SSP::Read_options(), &report, &msg), SSP::OK) << r.file << msg;
    EXPECT_EQ(report.input_vertices, r.V) << r.file;
    EXPECT_EQ(report.isolated_vertices, r.isolated) << r.file;
    EXPECT_EQ(num_vertices(m) + r.isolated, r.V) << r.file;
    const std::string out = ::testing::TempDir() + "/" + r.file + ".obj";
    auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
    auto uv = [&](halfedge_descriptor h) { return Kernel::Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).z()); };
    ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, &report), SSP::OK);
    EXPECT_EQ(read_obj_lines(out).v.size(), r.V) << r.file;
  }
}

// ---------------------------------------------------------------------------------------------
// defect 3: OBJ with polylines, groups, materials, normals, texture coordinates

TEST(Read_triangle_mesh, obj_with_polylines_groups_normals_and_relative_indices)
{
  const char* obj =
      "# a square of two cells\n"
      "mtllib cells.mtl\n"
      "o cells\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "v 5 5 5 1.0\n"          // isolated, with a w
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\n"
      "g left\nusemtl red\ns 1\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\n"  // a quad
      "g right\ns off\n"
      "f 2//1 5//1 6//1\n"
      "f -6/1 -2/2 \\\n -5/3\n"     // relative indices (2, 6, 3), continued on the next line
      "l 1 2 5 6\n"                  // three mesh edges
      "l 4/1 5/2\n"                  // 4-5 is no mesh edge
      "curv 0.0 1.0 1 2\n";          // an unknown (free-form) record
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("cells.obj", obj), m, SSP::Read_options(), &report, &msg), SSP::OK)
      << msg;
  EXPECT_EQ(report.format, "OBJ");
  EXPECT_EQ(report.input_vertices, 7u);
  EXPECT_EQ(report.input_faces, 3u);
  EXPECT_EQ(report.input_polylines, 2u);
  EXPECT_EQ(report.isolated_vertices, 1u);
  EXPECT_EQ(report.triangulated_faces, 1u);
  EXPECT_EQ(num_faces(m), 4u);
  EXPECT_EQ(num_vertices(m), 6u);
  EXPECT_EQ(report.feature_edges, 3u);
  EXPECT_EQ(report.feature_segments_not_edges, 1u);
  const auto feature = m.property_map<edge_descriptor, bool>("e:user_feature");
  ASSERT_TRUE(feature.second);
  const auto idx = m.property_map<vertex_descriptor, std::size_t>("v:input_index").first;
  std::set<std::pair<std::size_t, std::size_t>> marked;
  for(edge_descriptor e : edges(m))
    if(get(feature.first, e))
    {
      std::size_t a = get(idx, source(halfedge(e, m), m)), b = get(idx, target(halfedge(e, m), m));
      marked.insert(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    }
  const std::set<std::pair<std::size_t, std::size_t>> expected = {{0, 1}, {1, 4}, {4, 5}};
  EXPECT_EQ(marked, expected);
  std::string notes;
  for(const std::string& n : report.notes) notes += n + "\n";
  EXPECT_TRUE(contains(notes, "4 texture coordinates (vt), 1 normals (vn) ignored")) << notes;
  EXPECT_TRUE(contains(notes, "unknown OBJ records")) << notes;
  EXPECT_TRUE(contains(notes, "3 feature edges")) << notes;
  EXPECT_TRUE(contains(notes, "1 polyline segment joins")) << notes;
  // off: the polylines are ignored, and said so
  SSP::Read_options no_lines;
  no_lines.read_feature_polylines = false;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("cells.obj", obj), m, no_lines, &report, &msg), SSP::OK);
  EXPECT_EQ(report.feature_edges, 0u);
  EXPECT_TRUE(contains(msg, "polylines (l records) ignored")) << msg;
}

// The format variants the readers know give the same tetrahedron.
TEST(Read_triangle_mesh, format_variants_give_the_same_mesh)
{
  const double P[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Mesh tet;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet_ref.off", kTetrahedron), tet), SSP::OK);
  const std::vector<std::pair<std::string, std::string>> files = {
    {"coff.off", "COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0 0 255 0 255\n0 1 0 0 0 255\n0 0 1 9 9 9\n"
                 "3 0 2 1 1 0 0\n3 0 1 3\n3 0 3 2 0.5 0.5 0.5 1\n3 1 2 3\n"},
    {"noff.off", "NOFF\n4 4 0\n0 0 0 0 0 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
    {"stoff.off", "STCOFF\n4 4 0\n0 0 0 0 0 1 1 1 1\n1 0 0 1 0 1 1 1 1\n0 1 0 0 1 1 1 1 1\n0 0 1 1 1 1 1 1 1\n"
                  "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
    {"4off.off", "4OFF\n4 4 0\n0 0 0 2\n2 0 0 2\n0 2 0 2\n0 0 2 2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
    {"noff_dim.off", "nOFF\n3\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
    {"nokeyword.off", "4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
    {"crlf.off", "# comment\r\nOFF # keyword\r\n# counts next\r\n4 4 0\r\n0 0 0 # a vertex\r\n\r\n1 0 0\r\n0 1 0\r\n"
                 "0 0 1\r\n# faces\r\n3 0 2 1\r\n3 0 1 3\r\n3 0 3 2\r\n3 1 2 3\r\n"},
    {"binary.off", binary_off_of(tet)},
    {"tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1/1 2/1 4/1\nf -4//1 -1//1 -2//1\nf 2 3 4\n"},
    {"tet.ply", "ply\nformat ascii 1.0\ncomment x\nobj_info y\nelement vertex 4\nproperty double x\nproperty double y\n"
                "property double z\nproperty uchar red\nelement face 4\nproperty list uchar int vertex_indices\n"
                "property int label\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                "0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n3 0 2 1 7\n3 0 1 3 7\n3 0 3 2 7\n3 1 2 3 7\n0 1\n"},
    {"tet_le.ply", binary_ply_of(tet, false)},
    {"tet_be.ply", binary_ply_of(tet, true)},
    {"tet_binary.stl", binary_stl_of(tet)},
    {"tet.stl", "solid tet\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                "FACET NORMAL -1 0 0\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 0 0 1\nVERTEX 0 1 0\nENDLOOP\nENDFACET\n"
                "facet normal 1 1 1\n  outer loop\n    vertex 1 0 0\n    vertex 0 1 0\n    vertex 0 0 1\n  endloop\n"
                " endfacet\nendsolid tet\n"},
  };
  for(const auto& f : files)
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(write_temp(f.first, f.second), m, SSP::Read_options(), &report, &msg), SSP::OK)
        << f.first << ": " << msg;
    EXPECT_EQ(num_vertices(m), 4u) << f.first;
    EXPECT_EQ(num_faces(m), 4u) << f.first;
    EXPECT_EQ(report.reoriented_faces, 0u) << f.first;
    EXPECT_NEAR(signed_volume(m), 1. / 6., 1e-12) << f.first;
    std::set<std::array<double, 3>> points, expected;
    for(auto v : vertices(m)) points.insert({m.point(v).x(), m.point(v).y(), m.point(v).z()});
    for(const auto& p : P) expected.insert({p[0], p[1], p[2]});
    EXPECT_EQ(points, expected) << f.first;
  }
}

// Every OFF, PLY and STL demo mesh gives the soup CGAL's reader gives (the readers are ours).
TEST(Read_triangle_mesh, demo_meshes_read_like_cgal_reads_them)
{
  const std::vector<std::string> files = demo_files();
  ASSERT_GT(files.size(), 100u) << "demo meshes not found in " << demo_dir;
  std::size_t compared = 0;
  for(const std::string& f : files)
  {
    std::vector<Kernel::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    if(!CGAL::IO::read_polygon_soup(demo(f), points, polygons, CGAL::parameters::verbose(false))) continue;
    SSP::internal::Polygon_soup soup;
    std::string error;
    ASSERT_TRUE(SSP::internal::read_polygon_soup_file(demo(f), soup, error)) << f << ": " << error;
    ASSERT_EQ(soup.points.size(), points.size()) << f;
    ASSERT_EQ(soup.polygons.size(), polygons.size()) << f;
    if(f.size() > 4 && f.substr(f.size() - 4) == ".stl") continue;  // welded: same counts suffice
    for(std::size_t i = 0; i < points.size(); ++i)
      for(int k = 0; k < 3; ++k)
        ASSERT_NEAR(soup.points[i][std::size_t(k)], points[i][k], 1e-6 * (1 + std::abs(points[i][k]))) << f << " " << i;
    for(std::size_t i = 0; i < polygons.size(); ++i) ASSERT_EQ(soup.polygons[i], polygons[i]) << f << " face " << i;
    ++compared;
  }
  EXPECT_GT(compared, 100u);
}

// Every demo mesh reads, or fails with a named reason; the valid ones are valid input.
TEST(Read_triangle_mesh, every_demo_mesh_reads_or_names_its_problem)
{
  std::size_t ok = 0, failed = 0, repaired = 0;
  std::map<std::string, std::size_t> reasons;
  for(const std::string& f : demo_files())
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    const SSP::Error_code code = SSP::read_triangle_mesh(demo(f), m, SSP::Read_options(), &report, &msg);
    if(code == SSP::OK)
    {
      ++ok;
      EXPECT_EQ(SSP::check_input(m, &msg, nullptr, true), SSP::OK) << f << ": " << msg;
      EXPECT_EQ(report.components, report.topology.components) << f;
      EXPECT_LE(num_vertices(m), report.input_vertices) << f;  // triangulating adds no vertex
    }
    else
    {
      ++failed;
      ++reasons[SSP::get_error_message(code)];
      EXPECT_GT(msg.size(), std::strlen(SSP::get_error_message(code)) + 2) << f << ": " << msg;
      if(code == SSP::ERROR_EMPTY_MESH) continue;  // b9.ply: a point cloud
      // everything else is repaired on request
      EXPECT_TRUE(contains(msg, "--repair")) << f << ": " << msg;
      SSP::Read_options repair;
      repair.repair = true;
      ASSERT_EQ(SSP::read_triangle_mesh(demo(f), m, repair, &report, &msg), SSP::OK) << f << ": " << msg;
      ++repaired;
      std::cout << "[ repaired ] " << f << ": " << msg << std::endl;
      EXPECT_EQ(SSP::check_input(m, &msg, nullptr, true), SSP::OK) << f << ": " << msg;
    }
  }
  std::cout << "[ measured ] demo meshes: " << ok << " read, " << failed << " refused (" << repaired
            << " of them read with Read_options::repair)";
  for(const auto& r : reasons) std::cout << "; " << r.second << " x " << r.first;
  std::cout << std::endl;
  EXPECT_GT(ok, 120u);
}

// ---------------------------------------------------------------------------------------------
// defect 4: polygons are triangulated (no vertex added) and written back as polygons

TEST(Read_triangle_mesh, polygons_are_triangulated_without_new_vertices)
{
  struct Row { const char* file; std::size_t V, F, polygons, triangles; };
  // triangles = sum over faces of (corners - 2), from the files
  const Row rows[] = {{"cube_quad.off", 8, 6, 6, 12},     {"cube_poly.off", 8, 7, 5, 12},
                      {"torus_quad.off", 25, 25, 25, 50}, {"mpi.off", 90, 52, 39, 0},
                      {"3torus.off", 19, 23, 23, 46},     {"double-torus-example.off", 231, 220, 220, 0}};
  for(const Row& r : rows)
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(demo(r.file), m, SSP::Read_options(), &report, &msg), SSP::OK) << r.file << msg;
    EXPECT_EQ(num_vertices(m), r.V) << r.file;
    EXPECT_EQ(report.input_faces, r.F) << r.file;
    EXPECT_EQ(report.triangulated_faces, r.polygons) << r.file;
    if(r.triangles > 0) EXPECT_EQ(num_faces(m), r.triangles) << r.file;
    EXPECT_EQ(SSP::check_input(m, &msg), SSP::OK) << r.file << ": " << msg;
    // every triangle knows its input face; an n-gon gives n - 2 triangles
    const auto input_face = m.property_map<face_descriptor, std::size_t>("f:input_face");
    ASSERT_TRUE(input_face.second);
    std::vector<std::size_t> count(r.F, 0);
    for(face_descriptor f : faces(m))
    {
      ASSERT_LT(get(input_face.first, f), r.F) << r.file;
      ++count[get(input_face.first, f)];
    }
    SSP::internal::Polygon_soup soup;
    std::string error;
    ASSERT_TRUE(SSP::internal::read_polygon_soup_file(demo(r.file), soup, error)) << error;
    for(std::size_t f = 0; f < r.F; ++f) EXPECT_EQ(count[f], soup.polygons[f].size() - 2) << r.file << " face " << f;
  }
}

// Non-convex polygons (stars) of 12, 400 and 3000 vertices, with collinear vertices on their
// edges: n - 2 proper triangles each (the largest as a fan, said so), quickly.
TEST(Read_triangle_mesh, large_non_convex_polygons_are_triangulated_quickly)
{
  for(int n : {12, 400, 3000})
  {
    std::ostringstream o;
    o << std::setprecision(17) << "OFF\n" << 2 * n << " 1 0\n";
    const double pi = std::acos(-1.);
    for(int i = 0; i < n; ++i)
    {
      const double r = i % 2 ? 1. : 3.;
      const double t0 = 2 * pi * i / n, t1 = 2 * pi * (i + 1) / n;
      const double r1 = (i + 1) % 2 ? 1. : 3.;
      o << r * std::cos(t0) << " " << r * std::sin(t0) << " 0\n";
      // the midpoint of the edge to the next corner: a vertex on a straight line
      o << 0.5 * (r * std::cos(t0) + r1 * std::cos(t1)) << " " << 0.5 * (r * std::sin(t0) + r1 * std::sin(t1)) << " 0\n";
    }
    o << 2 * n;
    for(int i = 0; i < 2 * n; ++i) o << " " << i;
    o << "\n";
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    const auto start = std::chrono::steady_clock::now();
    const SSP::Error_code code =
        SSP::read_triangle_mesh(write_temp("star.off", o.str()), m, SSP::Read_options(), &report, &msg);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.) << n;
    if(n <= 500)
    {
      ASSERT_EQ(code, SSP::OK) << n << ": " << msg;
      EXPECT_EQ(num_faces(m), std::size_t(2 * n - 2)) << n;
      EXPECT_EQ(num_vertices(m), std::size_t(2 * n)) << n;
      EXPECT_NEAR(signed_volume(m), 0., 1e-9);
      // planar, so the triangles tile the star: their areas add up to its area
      double area = 0.;
      for(face_descriptor f : faces(m))
      {
        const halfedge_descriptor h = halfedge(f, m);
        const auto a = m.point(source(h, m)), b = m.point(target(h, m)), c = m.point(target(next(h, m), m));
        const double z = CGAL::cross_product(b - a, c - a).z();
        EXPECT_GT(z, 0.) << n;
        area += 0.5 * z;
      }
      double star = 0.;
      for(int i = 0; i < n; ++i)
      {
        const double r = i % 2 ? 1. : 3., r1 = (i + 1) % 2 ? 1. : 3.;
        star += 0.5 * r * r1 * std::sin(2 * pi / n);
      }
      EXPECT_NEAR(area, star, 1e-9 * star) << n;
    }
    else  // a fan from vertex 0 makes flat triangles with the midpoints: refused, or said
      EXPECT_TRUE(code == SSP::OK ? contains(msg, "cut as fans") : code == SSP::ERROR_DEGENERATE_FACE) << msg;
  }
}

TEST(Write_obj_with_uv, polygons_are_written_back_unless_a_seam_runs_inside)
{
  Mesh m;
  SSP::Read_report report;
  ASSERT_EQ(SSP::read_triangle_mesh(demo("cube_quad.off"), m, SSP::Read_options(), &report), SSP::OK);
  ASSERT_EQ(num_faces(m), 12u);
  // every cube face its own chart: seams on the 12 cube edges, the diagonals are no seams
  auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  const auto input_face = m.property_map<face_descriptor, std::size_t>("f:input_face").first;
  for(edge_descriptor e : edges(m))
    put(seam, e, get(input_face, face(halfedge(e, m), m)) != get(input_face, face(opposite(halfedge(e, m), m), m)));
  auto uv = [&](halfedge_descriptor h) {
    // project onto the plane of the face's input quad
    const std::size_t q = get(input_face, face(h, m));
    const auto& p = m.point(target(h, m));
    return Kernel::Point_2(10. * double(q) + (q < 2 ? p.y() : p.x()), q < 2 ? p.z() : (q < 4 ? p.z() : p.y()));
  };
  const std::string out = ::testing::TempDir() + "/cube_quad_uv.obj";
  SSP::Obj_write_report written;
  std::string msg;
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, &report, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.polygons, 6u);
  EXPECT_EQ(written.polygons_split, 0u);
  EXPECT_EQ(written.texture_vertices, 24u);  // 6 charts x 4 corners
  Obj_content obj = read_obj_lines(out);
  ASSERT_EQ(obj.f.size(), 6u);
  for(const auto& c : obj.corners) EXPECT_EQ(c.size(), 4u);
  EXPECT_EQ(obj.vt.size(), 24u);
  // the input's quads again, in input order, with their vertices (rotation aside)
  const std::string input = file_content(demo("cube_quad.off"));
  EXPECT_TRUE(contains(input, "4  0 3 7 4"));
  {
    std::vector<long> first;
    for(const auto& c : obj.corners[0]) first.push_back(c.first - 1);
    std::vector<long> expect = {0, 3, 7, 4};
    std::rotate(first.begin(), std::find(first.begin(), first.end(), 0L), first.end());
    EXPECT_EQ(first, expect);
  }
  // a seam along the diagonal of quad 0 (different UVs on its two sides): its two triangles
  face_descriptor f0;
  for(face_descriptor f : faces(m))
    if(get(input_face, f) == 0) f0 = f;
  halfedge_descriptor diagonal;
  for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f0, m), m))
    if(!is_border(opposite(h, m), m) && get(input_face, face(opposite(h, m), m)) == 0) diagonal = h;
  put(seam, edge(diagonal, m), true);
  const face_descriptor shifted = face(diagonal, m);
  auto uv2 = [&](halfedge_descriptor h) {
    const Kernel::Point_2 p = uv(h);
    return face(h, m) == shifted ? Kernel::Point_2(p.x() + 100., p.y()) : p;
  };
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv2, seam, &report, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.polygons, 5u);
  EXPECT_EQ(written.polygons_split, 1u);
  obj = read_obj_lines(out);
  EXPECT_EQ(obj.f.size(), 7u);
  EXPECT_EQ(obj.vt.size(), 26u);  // 5 quads x 4, and the two triangles of quad 0 x 3
  Mesh back;
  ASSERT_EQ(SSP::read_triangle_mesh(out, back, SSP::Read_options(), nullptr), SSP::OK);
  EXPECT_EQ(num_vertices(back), 8u);
  EXPECT_EQ(num_faces(back), 12u);
}

// ---------------------------------------------------------------------------------------------
// defect 5: inconsistent orientation is fixed, closed meshes face outward; non-orientable stays an error

TEST(Read_triangle_mesh, inconsistent_orientation_is_fixed_and_closed_meshes_face_outward)
{
  struct Row { const char* file; bool closed; };
  for(const Row& r : {Row{"tet-shuffled.off", true}, Row{"cube-shuffled.off", true}, Row{"cube4-shuffled.off", true},
                      Row{"blobby-shuffled.off", true}, Row{"oblong-shuffled.off", false}})
  {
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    // before: refused
    SSP::Read_options strict;
    strict.orient = false;
    EXPECT_EQ(SSP::read_triangle_mesh(demo(r.file), m, strict, &report, &msg), SSP::ERROR_INCONSISTENT_ORIENTATION)
        << r.file << ": " << msg;
    ASSERT_EQ(SSP::read_triangle_mesh(demo(r.file), m, SSP::Read_options(), &report, &msg), SSP::OK)
        << r.file << ": " << msg;
    EXPECT_GT(report.reoriented_faces, 0u) << r.file;
    EXPECT_LT(report.reoriented_faces, report.input_faces) << r.file;
    EXPECT_TRUE(contains(msg, "reoriented")) << msg;
    EXPECT_EQ(SSP::check_input(m, &msg), SSP::OK) << r.file << ": " << msg;
    if(r.closed) EXPECT_GT(signed_volume(m), 0.) << r.file;
  }
  // the reoriented blobby is blobby.off (same vertices and faces, consistent input)
  Mesh a, b;
  ASSERT_EQ(SSP::read_triangle_mesh(demo("blobby.off"), a), SSP::OK);
  ASSERT_EQ(SSP::read_triangle_mesh(demo("blobby-shuffled.off"), b), SSP::OK);
  EXPECT_EQ(num_faces(a), num_faces(b));
  EXPECT_NEAR(signed_volume(a), signed_volume(b), 1e-9 * std::abs(signed_volume(a)));
}

TEST(Read_triangle_mesh, non_orientable_surface_is_an_error_unless_repaired)
{
  const std::string path = write_temp("moebius.off", moebius_off(12));
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(path, m, SSP::Read_options(), &report, &msg), SSP::ERROR_INCONSISTENT_ORIENTATION);
  EXPECT_TRUE(contains(msg, "not orientable")) << msg;
  EXPECT_TRUE(contains(msg, "--repair")) << msg;
  SSP::Read_options repair;
  repair.repair = true;
  ASSERT_EQ(SSP::read_triangle_mesh(path, m, repair, &report, &msg), SSP::OK) << msg;
  EXPECT_GT(report.repaired, 0u);
  EXPECT_GT(report.duplicated_vertices, 0u);
  EXPECT_EQ(num_faces(m), 24u);
  EXPECT_EQ(SSP::check_input(m, &msg), SSP::OK) << msg;
}

// ---------------------------------------------------------------------------------------------
// defect 6: several components are read (and counted); check_input() still wants one

TEST(Read_triangle_mesh, several_components_are_read_and_counted)
{
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(demo("blobby_3cc.off"), m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  EXPECT_EQ(report.components, 3u);
  EXPECT_EQ(report.topology.components, 3u);
  EXPECT_EQ(report.topology.faces, 3417u);
  EXPECT_TRUE(contains(msg, "3 connected components")) << msg;
  EXPECT_EQ(SSP::check_input(m, &msg), SSP::ERROR_MULTIPLE_COMPONENTS);
  EXPECT_EQ(SSP::check_input(m, &msg, nullptr, true), SSP::OK) << msg;
  // asked for one component: refused, as the old signature does
  SSP::Read_options one;
  one.allow_several_components = false;
  EXPECT_EQ(SSP::read_triangle_mesh(demo("blobby_3cc.off"), m, one, &report, &msg), SSP::ERROR_MULTIPLE_COMPONENTS);
  EXPECT_TRUE(contains(msg, "3 components")) << msg;
  EXPECT_EQ(SSP::read_triangle_mesh(demo("blobby_3cc.off"), m, &msg), SSP::ERROR_MULTIPLE_COMPONENTS);
  // summed genus: two tori side by side
  const std::string two_tori = write_temp("tori.off", [] {
    Mesh t;
    ssp_test::make_torus(t, 2., 0.5, 12, 8);
    std::ostringstream o;
    o << "OFF\n" << 2 * num_vertices(t) << " " << 2 * num_faces(t) << " 0\n";
    for(int copy = 0; copy < 2; ++copy)
      for(auto v : vertices(t)) o << t.point(v).x() + 10. * copy << " " << t.point(v).y() << " " << t.point(v).z() << "\n";
    for(int copy = 0; copy < 2; ++copy)
      for(auto f : faces(t))
      {
        o << "3";
        for(auto v : CGAL::vertices_around_face(halfedge(f, t), t)) o << " " << std::size_t(v) + copy * num_vertices(t);
        o << "\n";
      }
    return o.str();
  }());
  ASSERT_EQ(SSP::read_triangle_mesh(two_tori, m, SSP::Read_options(), &report, &msg), SSP::OK) << msg;
  EXPECT_EQ(report.components, 2u);
  EXPECT_EQ(report.topology.genus, 2);
}

// ---------------------------------------------------------------------------------------------
// defect 7: non-manifold and degenerate input is repaired on request, and the error names the option

TEST(Read_triangle_mesh, repair_option_fixes_non_manifold_and_degenerate_input)
{
  struct Case { const char* name; std::string content; SSP::Error_code code; std::size_t faces_after; };
  const std::vector<Case> cases = {
    {"fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
     SSP::ERROR_NON_MANIFOLD_EDGE, 3},
    {"bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n",
     SSP::ERROR_NON_MANIFOLD_VERTEX, 2},
    // a cap: vertex 2 lies on the edge 0-1 of the triangle (2 0 1); flipping 0-1 removes it
    {"cap.off", "OFF\n5 4 0\n0 0 0\n2 0 0\n1 0 0\n1 1 0\n1 -1 0\n3 2 0 1\n3 0 2 3\n3 2 1 3\n3 1 0 4\n",
     SSP::ERROR_DEGENERATE_FACE, 4},
    // a needle: vertices 3 and 0 are 1e-9 apart
    {"needle.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n1e-9 0 0\n0.5 -1 0\n3 0 1 2\n3 0 3 1\n3 3 4 1\n3 0 4 3\n",
     SSP::ERROR_DEGENERATE_FACE, 2},
    {"repeated.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n3 1 1 3\n", SSP::ERROR_DEGENERATE_FACE,
     2},
    // the same point twice, and a face given twice
    {"duplicates.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n1 0 0\n3 0 1 2\n3 4 3 2\n3 0 1 2\n",
     SSP::ERROR_NON_MANIFOLD_VERTEX, 2},
  };
  SSP::Read_options repair;
  repair.repair = true;
  for(const Case& c : cases)
  {
    const std::string path = write_temp(c.name, c.content);
    Mesh m;
    SSP::Read_report report;
    std::string msg;
    EXPECT_EQ(SSP::read_triangle_mesh(path, m, SSP::Read_options(), &report, &msg), c.code) << c.name << ": " << msg;
    EXPECT_TRUE(contains(msg, "Read_options::repair")) << c.name << ": " << msg;
    EXPECT_TRUE(contains(msg, "--repair")) << c.name << ": " << msg;
    ASSERT_EQ(SSP::read_triangle_mesh(path, m, repair, &report, &msg), SSP::OK) << c.name << ": " << msg;
    EXPECT_GT(report.repaired, 0u) << c.name;
    EXPECT_TRUE(contains(msg, "repair: ")) << c.name << ": " << msg;
    EXPECT_EQ(num_faces(m), c.faces_after) << c.name;
    EXPECT_EQ(SSP::check_input(m, &msg, nullptr, true), SSP::OK) << c.name << ": " << msg;
    // the OBJ still holds every input vertex
    auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
    auto uv = [&](halfedge_descriptor h) { return Kernel::Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()); };
    const std::string out = ::testing::TempDir() + "/repaired_" + c.name + ".obj";
    SSP::Obj_write_report written;
    ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, &report, &msg, &written), SSP::OK) << msg;
    EXPECT_TRUE(written.input_numbering) << c.name;
    EXPECT_GE(written.vertices, report.input_vertices) << c.name;
  }
}

TEST(Read_triangle_mesh, shared_nonmanifold_mesh_is_rejected_and_repaired_on_request)
{
  const std::string f = shared_dir + "/nonmanifold/dragon_vrip_res4.ply";
  if(!exists(f)) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(f, m, &msg), SSP::ERROR_NON_MANIFOLD_EDGE) << msg;
  EXPECT_TRUE(contains(msg, "803 edges")) << msg;  // the README counts 803
  EXPECT_TRUE(contains(msg, "--repair")) << msg;
  SSP::Read_options repair;
  repair.repair = true;
  SSP::Read_report report;
  ASSERT_EQ(SSP::read_triangle_mesh(f, m, repair, &report, &msg), SSP::OK) << msg;
  std::cout << "[ measured ] dragon_vrip_res4 repaired: " << num_vertices(m) << " V, " << num_faces(m) << " F, "
            << report.components << " components; " << msg << std::endl;
  EXPECT_EQ(report.isolated_vertices, 2u);  // the README counts 2 unreferenced vertices
  EXPECT_GT(report.repaired, 0u);
  EXPECT_TRUE(contains(msg, "non-manifold edges")) << msg;
  EXPECT_EQ(SSP::check_input(m, &msg, nullptr, true), SSP::OK) << msg;
}

TEST(Read_triangle_mesh, shared_every_manifold_mesh_reads_with_its_documented_topology)
{
  if(!exists(shared_dir + "/README.md")) GTEST_SKIP() << "shared meshes not found at " << shared_dir;
  struct Row { const char* file; std::size_t V, F; int genus; std::size_t loops; };
  // from ../shared/data/meshes/README.md
  const Row rows[] = {
    {"eight.off", 315, 634, 2, 0}, {"helmet.off", 496, 1000, 3, 0}, {"hand_lowres.obj", 810, 1602, 0, 1},
    {"spot_low_resolution.obj", 829, 1654, 0, 0}, {"sh1.stl", 1643, 3290, 2, 0},
    {"couplingdown.off", 1841, 3714, 9, 0}, {"torus.obj", 2304, 4608, 1, 0},
    {"rocker-arm2500.obj", 2500, 5000, 1, 0}, {"elephant.off", 2775, 5558, 3, 0},
    {"knot1.off", 3200, 6400, 1, 0}, {"holes.off", 4291, 8288, 0, 7}, {"fertility.off", 4494, 9000, 4, 0},
    {"mech-holes-shark.off", 5246, 10192, 0, 4}, {"decimated-max.obj", 5272, 10540, 0, 0},
    {"fandisk.off", 6475, 12946, 0, 0}, {"cheese.off", 8629, 17786, 133, 0},
    {"cup_input_simple_10000.off", 10000, 20004, 2, 0}, {"camelhead.off", 11381, 22704, 0, 1},
    {"mannequin-devil.off", 12977, 25888, 0, 1}, {"holes3.obj", 15370, 30748, 3, 0},
    {"beetle.off", 19887, 38656, 0, 11}, {"boot.obj", 19931, 39906, 12, 0},
    {"mountain.obj", 25600, 50562, 0, 1}, {"armadillo.off", 26002, 52000, 0, 0},
    {"bunny00.off", 37706, 75408, 0, 0}, {"botijo.obj", 41158, 82332, 5, 0},
    {"refined_elephant.off", 44460, 88928, 3, 0}, {"horse.ply", 48485, 96966, 0, 0}};
  for(const Row& r : rows)
  {
    Mesh m;
    std::string msg;
    SSP::Mesh_topology t;
    ASSERT_EQ(SSP::read_triangle_mesh(shared_dir + "/" + r.file, m, &msg, &t), SSP::OK) << r.file << ": " << msg;
    EXPECT_EQ(t.vertices, r.V) << r.file;
    EXPECT_EQ(t.faces, r.F) << r.file;
    EXPECT_EQ(t.genus, r.genus) << r.file;
    EXPECT_EQ(t.boundary_loops, r.loops) << r.file;
    EXPECT_EQ(msg.rfind("Success", 0), 0u) << r.file;
    EXPECT_FALSE(contains(msg, "reoriented")) << r.file << ": " << msg;  // consistent, one component
    EXPECT_FALSE(contains(msg, "triangulated")) << r.file << ": " << msg;
  }
}

// ---------------------------------------------------------------------------------------------
// defect 8: one vt per UV vertex

namespace {

// files named like the temporary files of write_file_atomically() for `path`
std::size_t temporaries_of(const std::string& path)
{
  const std::string folder = SSP::internal::parent_folder(path), prefix = "." + SSP::internal::file_name(path) + ".";
  std::size_t n = 0;
  if(DIR* d = ::opendir(folder.c_str()))
  {
    while(const dirent* e = ::readdir(d)) n += std::string(e->d_name).rfind(prefix, 0) == 0;
    ::closedir(d);
  }
  return n;
}

} // namespace

TEST(Write_file_atomically, a_failure_after_the_temporary_file_exists_changes_nothing)
{
  const std::string out = ::testing::TempDir() + "/atomic_target.txt";
  ASSERT_EQ(SSP::write_text_file(out, "old content\n"), SSP::OK);
  ::chmod(out.c_str(), 0640);
  // the writer fails half way: the old file stays, no temporary is left
  std::string msg;
  EXPECT_EQ(SSP::write_file_atomically(out, [](std::FILE* f) { std::fputs("half", f); return false; }, &msg),
            SSP::ERROR_CANNOT_WRITE_FILE);
  EXPECT_FALSE(msg.empty());
  EXPECT_EQ(file_content(out), "old content\n");
  EXPECT_EQ(temporaries_of(out), 0u);
  // the writer throws: the exception goes on, nothing changes, nothing is left
  EXPECT_THROW(SSP::write_file_atomically(out, [](std::FILE* f) -> bool { std::fputs("half", f); throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(file_content(out), "old content\n");
  EXPECT_EQ(temporaries_of(out), 0u);
  // success replaces the content and keeps the mode of the replaced file
  ASSERT_EQ(SSP::write_text_file(out, "new\n"), SSP::OK);
  EXPECT_EQ(file_content(out), "new\n");
  struct stat st;
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(temporaries_of(out), 0u);
}

TEST(Write_file_atomically, refuses_folders_links_special_files_and_too_long_names)
{
  const std::string dir = ::testing::TempDir() + "/atomic_refusals";
  ::mkdir(dir.c_str(), 0755);
  const std::string target = dir + "/target.txt", link = dir + "/link.txt", fifo = dir + "/fifo", sub = dir + "/sub";
  ASSERT_EQ(SSP::write_text_file(target, "keep\n"), SSP::OK);
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  ::mkdir(sub.c_str(), 0755);
  for(const std::string& p : {link, fifo, sub, dir + "/no/such/folder/x.txt", dir + "/" + std::string(250, 'n')})
  {
    EXPECT_FALSE(SSP::output_path_problem(p).empty()) << p;
    std::string msg;
    EXPECT_EQ(SSP::write_text_file(p, "x"), SSP::ERROR_CANNOT_WRITE_FILE) << p;
  }
  struct stat st;
  EXPECT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(file_content(target), "keep\n");
  EXPECT_TRUE(SSP::output_path_problem(dir + "/" + std::string(200, 'n')).empty());
}

TEST(Read_triangle_mesh, folders_fifos_and_propertyless_ply_elements_are_refused)
{
  const std::string dir = ::testing::TempDir() + "/a_folder.off";
  ::mkdir(dir.c_str(), 0755);
  const std::string fifo = ::testing::TempDir() + "/a_fifo.off";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  Mesh m;
  std::string msg;
  EXPECT_EQ(SSP::read_triangle_mesh(dir, m, &msg), SSP::ERROR_CANNOT_READ_FILE);
  EXPECT_TRUE(contains(msg, "folder")) << msg;
  EXPECT_EQ(SSP::read_triangle_mesh(fifo, m, &msg), SSP::ERROR_CANNOT_READ_FILE);  // must not block
  EXPECT_TRUE(contains(msg, "regular file")) << msg;
  // an element without properties and a huge count (it took no bytes: a loop of 9e18)
  const std::string ply = write_temp("junk.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                     "property float y\nproperty float z\nelement junk 9000000000000000000\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(SSP::read_triangle_mesh(ply, m, &msg), SSP::ERROR_CANNOT_READ_FILE);
  EXPECT_TRUE(contains(msg, "without properties")) << msg;
}

TEST(Write_obj_with_uv, per_corner_uvs_and_no_half_written_file)
{
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet2.off", kTetrahedron), m), SSP::OK);
  const std::string out = ::testing::TempDir() + "/tet_uv.obj";
  std::remove(out.c_str());
  auto uv = [&](Mesh::Halfedge_index h) { return Kernel::Point_2(double(std::size_t(h)), -double(std::size_t(h))); };
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv), SSP::OK);
  const Obj_content obj = read_obj_lines(out);
  EXPECT_EQ(obj.v.size(), 4u);
  EXPECT_EQ(obj.vt.size(), 12u);  // every corner has its own UV
  EXPECT_EQ(obj.f.size(), 4u);
  for(const std::string& f : obj.f) EXPECT_TRUE(contains(f, "/"));
  EXPECT_EQ(temporaries_of(out), 0u);
  // an unwritable target leaves nothing behind
  const std::string bad = "/nonexistent_dir/x.obj";
  EXPECT_EQ(SSP::write_obj_with_uv(bad, m, m.points(), uv), SSP::ERROR_CANNOT_WRITE_FILE);
  EXPECT_FALSE(exists(bad));
  auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  std::string msg;
  EXPECT_EQ(SSP::write_obj_with_uv(bad, m, m.points(), uv, seam, nullptr, &msg), SSP::ERROR_CANNOT_WRITE_FILE);
  EXPECT_FALSE(msg.empty());
  EXPECT_FALSE(exists(bad));
}

TEST(Write_obj_with_uv, one_vt_per_uv_vertex)
{
  // a 6 x 6 square, UV = (x, y): one chart, one vt per vertex (the old writer: one per corner)
  Mesh m;
  ssp_test::make_square(m, 6);
  auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
  auto uv = [&](halfedge_descriptor h) { return Kernel::Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()); };
  const std::string out = ::testing::TempDir() + "/square_uv.obj";
  SSP::Obj_write_report written;
  std::string msg;
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, nullptr, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.texture_vertices, num_vertices(m));
  EXPECT_EQ(read_obj_lines(out).vt.size(), num_vertices(m));
  EXPECT_FALSE(written.input_numbering);  // no report: the order of vertices(m)
  // the overload without seams merges exactly equal UVs of adjacent corners too
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv), SSP::OK);
  EXPECT_EQ(read_obj_lines(out).vt.size(), num_vertices(m));
  // a seam along the middle column, the right half moved: the 7 seam vertices get two vt each
  for(edge_descriptor e : edges(m))
  {
    const auto& a = m.point(source(halfedge(e, m), m));
    const auto& b = m.point(target(halfedge(e, m), m));
    put(seam, e, std::abs(a.x() - 0.5) < 1e-12 && std::abs(b.x() - 0.5) < 1e-12);
  }
  auto right = [&](halfedge_descriptor h) {
    double cx = 0.;
    for(auto v : CGAL::vertices_around_face(h, m)) cx += m.point(v).x() / 3.;
    return cx > 0.5;
  };
  auto uv2 = [&](halfedge_descriptor h) {
    const Kernel::Point_2 p = uv(h);
    return right(h) ? Kernel::Point_2(p.x() + 2., p.y()) : p;
  };
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv2, seam, nullptr, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.texture_vertices, num_vertices(m) + 7);
  // a seam the UVs do not show (equal on both sides) is still a seam: never merged across
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv, seam, nullptr, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.texture_vertices, num_vertices(m) + 7);
  // no seam claimed but the UVs differ: kept apart, no UV moves
  for(edge_descriptor e : edges(m)) put(seam, e, false);
  ASSERT_EQ(SSP::write_obj_with_uv(out, m, m.points(), uv2, seam, nullptr, &msg, &written), SSP::OK) << msg;
  EXPECT_EQ(written.texture_vertices, num_vertices(m) + 7);
  // every corner's vt is the UV it was given
  const Obj_content obj = read_obj_lines(out);
  std::vector<std::pair<double, double>> vts;
  for(const std::string& l : obj.vt)
  {
    std::istringstream s(l.substr(3));
    double x, y;
    s >> x >> y;
    vts.emplace_back(x, y);
  }
  std::size_t k = 0;
  for(face_descriptor f : faces(m))
  {
    std::size_t j = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const auto& c = obj.corners[k][j++];
      const Kernel::Point_2 p = uv2(h);
      EXPECT_EQ(vts[std::size_t(c.second - 1)].first, p.x());
      EXPECT_EQ(vts[std::size_t(c.second - 1)].second, p.y());
    }
    ++k;
  }
}

// ---------------------------------------------------------------------------------------------
// defect 9: deterministic fuzzing of small valid files

namespace {

std::vector<std::pair<std::string, std::string>> fuzz_seeds()
{
  Mesh cube;
  ssp_test::make_cube(cube, 1);
  std::ostringstream off, obj, ply, stl;
  off << "OFF\n# a cube\n" << num_vertices(cube) << " " << num_faces(cube) << " 0\n";
  obj << "# a cube of quads\nmtllib cube.mtl\no cube\n"
         "v -1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv 1 -1 -1\nv -1 -1 1\nv -1 1 1\nv 1 1 1\nv 1 -1 1\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\ng all\nusemtl m\ns 1\n"
         "f 1/1/1 4/2/1 8/3/1 5/4/1\nf 4//1 3//1 7//1 8//1\nf 3/1 2/2 6/3 7/4\nf 2 1 5 6\n"
         "f 5/1/1 8/2/1 7/3/1 6/4/1\nf -8 -7 -6 -5\nl 1 2 3\nl 1 7\n";
  ply << "ply\nformat ascii 1.0\ncomment a cube\nelement vertex " << num_vertices(cube)
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << num_faces(cube)
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  stl << "solid cube\n";
  for(auto v : vertices(cube))
  {
    const auto& p = cube.point(v);
    off << p << "\n";
    ply << p << "\n";
  }
  for(face_descriptor f : faces(cube))
  {
    off << "3";
    ply << "3";
    stl << "facet normal 0 0 1\n outer loop\n";
    for(auto x : CGAL::vertices_around_face(halfedge(f, cube), cube))
    {
      off << " " << std::size_t(x);
      ply << " " << std::size_t(x);
      stl << "  vertex " << cube.point(x) << "\n";
    }
    off << "\n";
    ply << "\n";
    stl << " endloop\nendfacet\n";
  }
  stl << "endsolid cube\n";
  return {{"fuzz.off", off.str()},
          {"fuzz.obj", obj.str()},
          {"fuzz.ply", ply.str()},
          {"fuzz.stl", stl.str()},
          {"fuzz_binary.stl", binary_stl_of(cube)},
          {"fuzz_binary.off", binary_off_of(cube)},
          {"fuzz_le.ply", binary_ply_of(cube, false)},
          {"fuzz_be.ply", binary_ply_of(cube, true)}};
}

std::string mutate(const std::string& in, std::mt19937& rng, std::string& what)
{
  std::vector<std::string> lines;
  {
    std::size_t s = 0;
    for(std::size_t i = 0; i <= in.size(); ++i)
      if(i == in.size() || in[i] == '\n')
      {
        lines.push_back(in.substr(s, i - s));
        s = i + 1;
      }
  }
  auto pick = [&](std::size_t n) { return std::size_t(rng() % (n == 0 ? 1 : n)); };
  auto join = [&]() {
    std::string r;
    for(std::size_t i = 0; i < lines.size(); ++i) r += lines[i] + (i + 1 < lines.size() ? "\n" : "");
    return r;
  };
  static const char* const numbers[] = {"0", "-1", "1000000000", "4294967295", "4294967296", "2147483648",
                                        "99999999999999999999", "1e308", "-1e308", "nan", "inf", "3.5", "",
                                        "18446744073709551615", "255", "65535"};
  std::string out = in;
  switch(rng() % 9)
  {
  case 0:
    what = "delete a line";
    if(!lines.empty()) lines.erase(lines.begin() + std::ptrdiff_t(pick(lines.size())));
    out = join();
    break;
  case 1:
    what = "duplicate a line";
    if(!lines.empty())
    {
      const std::size_t i = pick(lines.size());
      lines.insert(lines.begin() + std::ptrdiff_t(i), lines[i]);
    }
    out = join();
    break;
  case 2:
    what = "swap two lines";
    if(lines.size() > 1) std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
    out = join();
    break;
  case 3:
  case 4:
  {
    what = "change a number";
    // a run of digits somewhere (often a count in a header: bias to the first 200 bytes)
    std::vector<std::size_t> starts;
    for(std::size_t i = 0; i < out.size(); ++i)
      if(std::isdigit(static_cast<unsigned char>(out[i])) && (i == 0 || !std::isdigit(static_cast<unsigned char>(out[i - 1]))))
        starts.push_back(i);
    if(starts.empty()) break;
    std::size_t s = starts[rng() % 2 ? pick((std::min<std::size_t>)(starts.size(), 12)) : pick(starts.size())];
    std::size_t e = s;
    while(e < out.size() && (std::isdigit(static_cast<unsigned char>(out[e])) || out[e] == '.')) ++e;
    const std::string by = numbers[pick(sizeof(numbers) / sizeof(numbers[0]))];
    what += " to '" + by + "'";
    out.replace(s, e - s, by);
    break;
  }
  case 5:
  {
    what = "insert garbage bytes";
    std::string g;
    for(std::size_t i = 0, n = 1 + pick(16); i < n; ++i) g += char(rng() % 256);
    out.insert(pick(out.size() + 1), g);
    break;
  }
  case 6:
    what = "overwrite bytes";
    for(std::size_t i = 0, n = 1 + pick(8); i < n && !out.empty(); ++i) out[pick(out.size())] = char(rng() % 256);
    break;
  case 7:
    what = "truncate";
    out.resize(pick(out.size() + 1));
    break;
  default:
    what = "overwrite a binary count";
    if(out.size() >= 84)
    {
      const std::uint32_t v[] = {0u, 1u, 13u, 1000000000u, 0xffffffffu, 0x7fffffffu};
      const std::size_t at = out.compare(0, 3, "ply") == 0 ? out.find("end_header\n") + 11 + pick(8)
                             : out.compare(0, 3, "OFF") == 0 ? 11 + pick(out.size() - 11) : 80;
      if(at + 4 <= out.size()) std::memcpy(&out[at], &v[pick(6)], 4);
    }
    break;
  }
  return out;
}

} // namespace

TEST(Read_triangle_mesh, fuzzed_files_read_or_fail_with_a_named_error)
{
  const auto seeds = fuzz_seeds();
  // every seed is valid (the quad of the OBJ is triangulated, its polyline read)
  for(const auto& s : seeds)
  {
    Mesh m;
    std::string msg;
    ASSERT_EQ(SSP::read_triangle_mesh(write_temp(s.first, s.second), m, SSP::Read_options(), nullptr, &msg), SSP::OK)
        << s.first << ": " << msg;
  }
  // SSP_FUZZ_ITERATIONS=N runs N mutations per seed file (default 60, a fraction of a second)
  const int per_seed = std::getenv("SSP_FUZZ_ITERATIONS") ? std::atoi(std::getenv("SSP_FUZZ_ITERATIONS")) : 60;
  const auto start = std::chrono::steady_clock::now();
  const Isolated_run run = run_isolated([&](std::FILE* log) {
    std::mt19937 rng(std::getenv("SSP_FUZZ_SEED") ? unsigned(std::atoi(std::getenv("SSP_FUZZ_SEED"))) : 20260110u);
    std::size_t ok = 0, errors = 0;
    double slowest = 0.;
    for(const auto& s : seeds)
      for(int i = 0; i < per_seed; ++i)
      {
        std::string what;
        std::string content = mutate(s.second, rng, what);
        if(rng() % 4 == 0)
        {
          std::string more;
          content = mutate(content, rng, more);
          what += ", " + more;
        }
        const std::string name = std::to_string(i) + "_" + s.first;
        const std::string path = write_temp(name, content);
        std::fprintf(log, "CASE %s: %s\n", name.c_str(), what.c_str());
        std::fflush(log);
        Mesh m;
        std::string msg;
        SSP::Read_report report;
        SSP::Read_options options;
        options.repair = (i % 3 == 0);
        SSP::Error_code code = SSP::ERROR_WRONG_PARAMETER;
        const auto t0 = std::chrono::steady_clock::now();
        try
        {
          code = SSP::read_triangle_mesh(path, m, options, &report, &msg);
        }
        catch(const std::exception& e)
        {
          std::fprintf(log, "FAIL %s: exception %s\n", name.c_str(), e.what());
          continue;
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        slowest = (std::max)(slowest, seconds);
        if(seconds > 1.) std::fprintf(log, "FAIL %s: %g s\n", name.c_str(), seconds);
        const std::string prefix = SSP::get_error_message(code);
        if(msg.compare(0, prefix.size(), prefix) != 0)
          std::fprintf(log, "FAIL %s: message '%s' does not start with '%s'\n", name.c_str(), msg.c_str(), prefix.c_str());
        if(code == SSP::OK)
        {
          ++ok;
          std::string check;
          if(SSP::check_input(m, &check, nullptr, true) != SSP::OK)
            std::fprintf(log, "FAIL %s: read OK but check_input says %s\n", name.c_str(), check.c_str());
          // and the OBJ writer takes it
          auto seam = m.add_property_map<edge_descriptor, bool>("e:on_seam", false).first;
          auto uv = [&](halfedge_descriptor h) { return Kernel::Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()); };
          if(SSP::write_obj_with_uv(path + ".obj", m, m.points(), uv, seam, &report) != SSP::OK)
            std::fprintf(log, "FAIL %s: the OBJ writer failed\n", name.c_str());
          std::remove((path + ".obj").c_str());
        }
        else
        {
          ++errors;
          if(msg.size() <= prefix.size() + 2)
            std::fprintf(log, "FAIL %s: the error '%s' names nothing\n", name.c_str(), msg.c_str());
          if(num_faces(m) != 0) std::fprintf(log, "FAIL %s: the mesh is not empty after an error\n", name.c_str());
        }
        std::remove(path.c_str());
      }
    std::fprintf(log, "SUMMARY %zu read, %zu refused, slowest %g s\n", ok, errors, slowest);
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(run.exited_normally) << "the fuzzer crashed (" << run.exit_code << "); last lines of its log:\n"
                                   << run.log.substr(run.log.size() > 2000 ? run.log.size() - 2000 : 0);
  std::istringstream lines(run.log);
  std::string line;
  while(std::getline(lines, line))
  {
    EXPECT_NE(line.rfind("FAIL", 0), 0u) << line;
    if(line.rfind("SUMMARY", 0) == 0) std::cout << "[ measured ] fuzzer: " << line.substr(8) << ", "
                                                << seconds << " s, peak memory growth " << run.peak_growth_kb
                                                << " KB" << std::endl;
  }
  EXPECT_TRUE(contains(run.log, "SUMMARY"));
  EXPECT_LT(run.peak_growth_kb, 100 * 1024);
  EXPECT_LT(seconds, 20. * per_seed / 60.);
}

// ---------------------------------------------------------------------------------------------

TEST(Face_jacobians, identity_map_of_a_planar_mesh)
{
  const char* off = "OFF\n4 2 0\n0 0 0\n2 0 0\n0 1 0\n2 1 0\n3 0 1 2\n3 1 3 2\n";
  Mesh m;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("plane.off", off), m), SSP::OK);
  auto uv = m.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  for(auto v : vertices(m)) put(uv, v, Kernel::Point_2(m.point(v).x(), m.point(v).y()));
  std::vector<Eigen::Matrix2d> J;
  std::vector<double> areas;
  SSP::face_jacobians(m, m.points(), uv, J, areas);
  ASSERT_EQ(J.size(), 2u);
  for(std::size_t i = 0; i < 2; ++i)
  {
    // J maps the face basis to UV; for the identity map it is a rotation
    EXPECT_NEAR((J[i].transpose() * J[i] - Eigen::Matrix2d::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(J[i].determinant(), 1, 1e-12);
    EXPECT_NEAR(areas[i], 1.0, 1e-12);
    EXPECT_NEAR(SSP::shear_distortion(J[i]), 0.0, 1e-6);  // rotation: no shear... of the axes
  }
}

// ---------------------------------------------------------------------------------------------
// Texture coordinates kept per corner (Read_options::read_texture_coordinates, issue 11)

namespace {

// every corner of `m` has the UV that the file gives its (input face, input vertex)
void expect_corner_uvs(const Mesh& m, const std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>>& uv)
{
  const auto input_uv = m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv");
  ASSERT_TRUE(input_uv.second);
  const auto vi = m.property_map<vertex_descriptor, std::size_t>("v:input_index").first;
  const auto fi = m.property_map<face_descriptor, std::size_t>("f:input_face").first;
  std::size_t checked = 0;
  for(face_descriptor f : faces(m))
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m), m))
    {
      const auto key = std::make_pair(get(fi, f), get(vi, target(h, m)));
      const auto it = uv.find(key);
      ASSERT_TRUE(it != uv.end()) << "face " << key.first << " vertex " << key.second;
      EXPECT_EQ(get(input_uv.first, h).x(), it->second.first) << "face " << key.first << " vertex " << key.second;
      EXPECT_EQ(get(input_uv.first, h).y(), it->second.second) << "face " << key.first << " vertex " << key.second;
      ++checked;
    }
  EXPECT_EQ(checked, 3 * num_faces(m));
}

SSP::Read_options with_uv()
{
  SSP::Read_options o;
  o.read_texture_coordinates = true;
  return o;
}

} // namespace

TEST(Read_triangle_mesh, obj_texture_coordinates_are_kept_per_corner)
{
  // two quads and a hexagon, v/vt/vn, v/vt and relative indices; the right quad is a chart
  // of its own (its own vt on the shared edge: a seam), the third face is reversed
  const char* obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "v 3 0 0\nv 4 0.5 0\nv 4 1.5 0\nv 3 2 0\nv 2 1.5 0\n"
      "vt 0 0\nvt 0.5 0\nvt 0.5 0.5\nvt 0 0.5\n"          // 1-4: left quad
      "vt 0.6 0\nvt 0.9 0\nvt 0.9 0.5\nvt 0.6 0.5\n"      // 5-8: right quad
      "vt 0.25 0.6\nvt 0.2 0.65\nvt 0.2 0.75 1\nvt 0.25 0.8\nvt 0.3 0.75\n"  // 9-13: hexagon (w ignored)
      "vn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
      "f 2/5 5/6 6/7 3/8\n"
      "f 6/-3 11/-2 10/-1 9/12 8/11 7/10\n"      // clockwise: reoriented (vt 11 12 13 12 11 10)
      "f 5/6 7/9 6/7\n";
  const std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> expected = {
      {{0, 0}, {0, 0}},      {{0, 1}, {0.5, 0}},   {{0, 2}, {0.5, 0.5}}, {{0, 3}, {0, 0.5}},
      {{1, 1}, {0.6, 0}},    {{1, 4}, {0.9, 0}},   {{1, 5}, {0.9, 0.5}}, {{1, 2}, {0.6, 0.5}},
      {{2, 5}, {0.2, 0.75}}, {{2, 10}, {0.25, 0.8}}, {{2, 9}, {0.3, 0.75}}, {{2, 8}, {0.25, 0.8}},
      {{2, 7}, {0.2, 0.75}}, {{2, 6}, {0.2, 0.65}},
      {{3, 4}, {0.9, 0}},    {{3, 6}, {0.25, 0.6}}, {{3, 5}, {0.9, 0.5}}};
  Mesh m;
  SSP::Read_report report;
  std::string msg;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("uv.obj", obj), m, with_uv(), &report, &msg), SSP::OK) << msg;
  EXPECT_TRUE(report.has_corner_uv);
  EXPECT_TRUE(report.texture_coordinates_on_every_face);
  EXPECT_EQ(report.faces_without_texture_coordinates, 0u);
  EXPECT_EQ(report.input_texture_coordinates, 13u);
  EXPECT_EQ(report.distinct_texture_coordinates, 13u);
  EXPECT_EQ(report.triangulated_faces, 3u);
  EXPECT_EQ(report.reoriented_faces, 1u);
  EXPECT_EQ(num_faces(m), 2u + 2u + 4u + 1u);
  expect_corner_uvs(m, expected);
  EXPECT_TRUE(contains(msg, "13 texture coordinates (vt) kept per face corner in h:input_uv")) << msg;
  EXPECT_TRUE(contains(msg, "1 normals (vn) ignored")) << msg;
  EXPECT_FALSE(contains(msg, "texture coordinates (vt), ")) << msg;
  // the default: no map, the vt counted and ignored as before
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("uv.obj", obj), m, SSP::Read_options(), &report, &msg), SSP::OK);
  EXPECT_FALSE(report.has_corner_uv);
  EXPECT_FALSE((m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv").second));
  EXPECT_TRUE(contains(msg, "13 texture coordinates (vt), 1 normals (vn) ignored")) << msg;
  // faces reoriented to face outward (a closed tetrahedron, three faces inside out): corners follow
  const char* tet =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.3 0.3\nvt 0.1 0.2\nvt 0.4 0.1\n"
      "f 1/1 2/2 3/3\nf 1/1 4/4 2/2\nf 1/5 3/6 4/4\nf 2/2 3/3 4/4\n";  // the last one outward
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet_uv.obj", tet), m, with_uv(), &report, &msg), SSP::OK) << msg;
  EXPECT_EQ(report.reoriented_faces, 3u);
  EXPECT_EQ(report.distinct_texture_coordinates, 6u);
  expect_corner_uvs(m, {{{0, 0}, {0, 0}}, {{0, 1}, {1, 0}}, {{0, 2}, {0, 1}},
                        {{1, 0}, {0, 0}}, {{1, 3}, {0.3, 0.3}}, {{1, 1}, {1, 0}},
                        {{2, 0}, {0.1, 0.2}}, {{2, 2}, {0.4, 0.1}}, {{2, 3}, {0.3, 0.3}},
                        {{3, 1}, {1, 0}}, {{3, 3}, {0.3, 0.3}}, {{3, 2}, {0, 1}}});
  // repair: a repeated consecutive vertex is dropped with its vt
  const char* rep = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 2/2 3/3\n";
  SSP::Read_options repair = with_uv();
  repair.repair = true;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("rep_uv.obj", rep), m, repair, &report, &msg), SSP::OK) << msg;
  expect_corner_uvs(m, {{{0, 0}, {0, 0}}, {{0, 1}, {1, 0}}, {{0, 2}, {0, 1}}});
}

TEST(Read_triangle_mesh, bad_texture_coordinates_are_refused_with_their_line)
{
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";
  struct Case { const char* name; std::string body; const char* part; };
  const std::vector<Case> cases = {
      {"vt_range.obj", "f 1/1 2/2 3/3\nf 2/2 4/5 3/3\n", "line 9: face 1 refers to texture coordinate 5 (vt, 1-based), but the file has 3"},
      {"vt_relative.obj", "f 1/1 2/2 3/-4\n", "line 8: face 0: the relative texture coordinate index -4"},
      {"vt_syntax.obj", "f 1/1 2/x 3/3\n", "line 8: face 0: expected a texture coordinate index"},
      {"vt_nan.obj", "vt nan 0\nf 1/1 2/2 3/4\n", "line 8: texture coordinate 4 (vt, 1-based) is not a finite number"},
      {"vt_inf.obj", "vt 0 1e999\nf 1/1 2/2 3/4\n", "line 8: a texture coordinate (vt) needs numbers"},
      {"vt_text.obj", "vt u v\nf 1/1 2/2 3/4\n", "line 8: a texture coordinate (vt) needs numbers"},
  };
  for(const Case& c : cases)
  {
    Mesh m;
    std::string msg;
    SSP::Read_report report;
    const std::string path = write_temp(c.name, head + c.body);
    EXPECT_EQ(SSP::read_triangle_mesh(path, m, with_uv(), &report, &msg), SSP::ERROR_CANNOT_READ_FILE) << c.name;
    EXPECT_TRUE(contains(msg, c.part)) << c.name << ": " << msg;
    EXPECT_EQ(num_faces(m), 0u);
    // without the option the vt are ignored, as before
    EXPECT_EQ(SSP::read_triangle_mesh(path, m, SSP::Read_options(), &report, &msg), SSP::OK) << c.name << ": " << msg;
  }
  // a face without vt: no map, and a note that says which face
  Mesh m;
  std::string msg;
  SSP::Read_report report;
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("vt_missing.obj", head + "f 1/1 2/2 3/3\nf 2 4 3\n"), m, with_uv(),
                                    &report, &msg), SSP::OK) << msg;
  EXPECT_FALSE(report.has_corner_uv);
  EXPECT_FALSE(report.texture_coordinates_on_every_face);
  EXPECT_EQ(report.faces_without_texture_coordinates, 1u);
  EXPECT_FALSE((m.property_map<halfedge_descriptor, Kernel::Point_2>("h:input_uv").second));
  EXPECT_TRUE(contains(msg, "no corner UVs kept (h:input_uv): 1 face has no vt index at every corner, the first is face 1 (line 9)"))
      << msg;
  // OFF: nothing to keep, and said so
  ASSERT_EQ(SSP::read_triangle_mesh(write_temp("tet_uv.off", kTetrahedron), m, with_uv(), &report, &msg), SSP::OK);
  EXPECT_FALSE(report.has_corner_uv);
  EXPECT_TRUE(contains(msg, "only OBJ files")) << msg;
}

// reuse_freed_memory() in a fresh process (it changes the allocator of the whole process, and
// what it finds depends on what the process allocated before: the test binary runs itself with
// a filter for the checks below): the heap has grown by its pad of 1 GiB at once (address
// space); a 16 MiB block comes from the heap (glibc's default maps a block this large on its
// own), is not trimmed away when freed, and serves the next allocation of that size without
// the heap growing or a mapping.
TEST(Memory, reuse_freed_memory_keeps_freed_blocks_in_the_heap)
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's allocator ignores mallopt()";
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
  if(sizeof(void*) < 8) GTEST_SKIP() << "64-bit glibc only";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if(child == 0)
  {
    setenv("SSP_MEMORY_CHECKS", "1", 1);
    execl("/proc/self/exe", "test_mesh_io", "--gtest_filter=Memory.checks_in_a_fresh_process", static_cast<char*>(nullptr));
    std::_Exit(99);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "failed checks (bits): 1 mallopt refused, 2 no heap pad, "
                                       "4 the block was mapped, 8 the heap was trimmed, 16 the freed block was not "
                                       "reused (99: the test binary could not run itself)";
#elif !defined(__GLIBC__)
  EXPECT_FALSE(SSP::reuse_freed_memory());  // nothing to set elsewhere
#else
  GTEST_SKIP() << "glibc older than 2.33 (no mallinfo2)";
#endif
}

// the checks of the test above, in the process it starts (skipped otherwise); the exit code
// says which failed
TEST(Memory, checks_in_a_fresh_process)
{
  if(std::getenv("SSP_MEMORY_CHECKS") == nullptr) GTEST_SKIP() << "run by Memory.reuse_freed_memory_keeps_freed_blocks_in_the_heap";
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
  int failures = 0;
  if(!SSP::reuse_freed_memory()) failures |= 1;
  const struct mallinfo2 before = mallinfo2();
  if(before.arena < (std::size_t(1) << 30)) failures |= 2;  // the pad: the heap grew by 1 GiB
  const std::size_t size = std::size_t(16) << 20;
  char* volatile block = static_cast<char*>(std::malloc(size));
  for(std::size_t k = 0; k < size; k += 4096) block[k] = 1;
  const struct mallinfo2 in_use = mallinfo2();
  if(in_use.hblkhd != before.hblkhd) failures |= 4;  // from the heap, not a mapping of its own
  std::free(block);
  const struct mallinfo2 freed = mallinfo2();
  if(freed.arena < in_use.arena) failures |= 8;       // not trimmed back to the system
  char* volatile again = static_cast<char*>(std::malloc(size));
  again[0] = 1;
  const struct mallinfo2 reused = mallinfo2();
  if(reused.arena != freed.arena || reused.hblkhd != freed.hblkhd) failures |= 16;  // served by what was freed
  std::free(again);
  std::_Exit(failures);
#endif
}
