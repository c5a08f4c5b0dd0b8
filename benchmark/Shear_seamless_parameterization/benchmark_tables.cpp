// The paper's Tables 1 and 2 on real meshes: for each mesh, one cross field, cut and initial
// layout, then from that same start the configurations
//   Table 1: iso, iso+shear            (E_iso, lambda E_shear + E_iso)
//   Table 2: mips, mips+shear, smooth+shear
// with lambda = 10, and the paper's columns: model, #tri, theta, tau (Table 1) or k (Table 2),
// iterations, Hessian and solve time per iteration, total optimization time; plus the time of
// the initial part (field, cut, space, layout) and the flipped-face count (must be 0).
//
//   benchmark_tables [MESH ...] [--large] [--max-faces N] [--configs iso,iso+shear,...]
//                    [--max-iterations N] [--markdown F.md] [--json F.json] [--csv F.csv]
//                    [--pictures DIR] [--image-size N]
//                    [--projection clamp|absolute|adaptive|exact|pcg] [--max-step-growth G]
//                    [--energy-tolerance T] [--gradient-tolerance T] [--free-scale] [--history]
//                    [--cg-preconditioner clamp|absolute|adaptive] [--injective-fraction F]
//                    [--shrink-cut-steps on|off] [--cg-injective-stop on|off] [--cg-negative-curvature F]
// (the projection, growth, tolerances and --free-scale set Newton_options, for before/after
// runs of the optimizer; --cg-preconditioner sets the preconditioner's projection of all problems,
// scale invariant or not; --cg-negative-curvature F sets cg_negative_curvature_extension, 0 off;
// --history prints every Newton iteration, " nc" where the CG met negative curvature, "+" where
// the step went along its extension)
//
// Default: every manifold mesh of ../shared/data/meshes with at most 40,000 faces (--large: all).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/png.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
namespace SSP = CGAL::Shear_seamless_parameterization;

namespace {

struct Configuration
{
  std::string name;
  SSP::Regularizer regularizer;
  double shear_weight;
  int table;
};

const std::vector<Configuration> all_configurations = {
    {"iso", SSP::Regularizer::Symmetric_Dirichlet, 0., 1},
    {"iso+shear", SSP::Regularizer::Symmetric_Dirichlet, 10., 1},
    {"mips", SSP::Regularizer::MIPS, 0., 2},
    {"mips+shear", SSP::Regularizer::MIPS, 10., 2},
    {"smooth+shear", SSP::Regularizer::Smoothness, 10., 2}};

struct Row
{
  std::string model, configuration, status = "ok";
  int table = 0;
  std::size_t faces = 0, cones = 0, flipped = 0, wound = 0;
  int iterations = 0;
  double theta = 0., tau = 0., k = 0., xi = 0., hessian = 0., solve = 0., line_search = 0., total = 0., init = 0.;
  double seam_residual = 0.;
  double initial_energy = 0., final_energy = 0.;       // normalized units: comparable across runs of a mesh
  double field = 0., cut = 0., space = 0., layout = 0.;  // the parts of init
  std::string stop;
};

std::string basename_of(const std::string& path)
{
  const std::size_t s = path.find_last_of('/');
  std::string b = (s == std::string::npos) ? path : path.substr(s + 1);
  const std::size_t d = b.find_last_of('.');
  return d == std::string::npos ? b : b.substr(0, d);
}

std::vector<std::string> default_meshes()
{
  std::vector<std::string> files;
  const std::string dir = SSP_SHARED_MESH_DIR;
  if(DIR* d = opendir(dir.c_str()))
  {
    while(dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      for(const char* ext : {".off", ".obj", ".ply", ".stl"})
        if(n.size() > 4 && n.compare(n.size() - 4, 4, ext) == 0) files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  if(std::isfinite(v)) s << std::fixed << std::setprecision(digits) << v; else s << "nan";
  return s.str();
}

std::string json_number(double v)
{
  std::ostringstream s;
  if(std::isfinite(v)) s << std::setprecision(8) << v; else s << "null";
  return s.str();
}

std::string markdown(const std::vector<Row>& rows, int table)
{
  std::ostringstream o;
  o << (table == 1 ? "Table 1 (E_iso, lambda E_shear + E_iso)\n\n" : "Table 2 (E_conf, lambda E_shear + E_conf, lambda E_shear + E_smooth)\n\n");
  o << "| model | #tri | config | theta | " << (table == 1 ? "tau" : "k") << " | it | Hess s | solve s | total s | init s | flipped |\n"
    << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Row& r : rows)
  {
    if(r.table != table) continue;
    if(r.status != "ok")
    {
      o << "| " << r.model << " | " << r.faces << " | " << r.configuration << " | " << r.status << " | | | | | | | |\n";
      continue;
    }
    o << "| " << r.model << " | " << r.faces << " | " << r.configuration << " | " << fixed(r.theta, 2) << " | "
      << (table == 1 ? fixed(r.tau, 3) : fixed(r.k, 3)) << " | " << r.iterations << " | " << fixed(r.hessian, 3) << " | "
      << fixed(r.solve, 3) << " | " << fixed(r.total, 2) << " | " << fixed(r.init, 2) << " | " << r.flipped << " |\n";
  }
  return o.str();
}


} // namespace

int main(int argc, char** argv)
{
  SSP::reuse_freed_memory();  // as the programs do: freed Hessians and factors are reused
  std::vector<std::string> meshes;
  std::vector<Configuration> configurations = all_configurations;
  std::string md_file, json_file, csv_file, picture_dir;
  std::size_t max_faces = 40000;
  int max_iterations = 100, image_size = 600;
  SSP::Newton_options newton = SSP::Parameterization_options().newton;
  bool history = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "error: " << a << " needs a value\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "--large") max_faces = std::size_t(-1);
    else if(a == "--max-faces") max_faces = std::size_t(std::atol(value().c_str()));
    else if(a == "--max-iterations") max_iterations = std::atoi(value().c_str());
    else if(a == "--markdown") md_file = value();
    else if(a == "--json") json_file = value();
    else if(a == "--csv") csv_file = value();
    else if(a == "--pictures") picture_dir = value();
    else if(a == "--image-size") image_size = std::atoi(value().c_str());
    else if(a == "--projection")
    {
      const std::string v = value();
      if(v == "clamp") newton.projection = SSP::Hessian_projection::Clamp;
      else if(v == "absolute") newton.projection = SSP::Hessian_projection::Absolute;
      else if(v == "adaptive") newton.projection = SSP::Hessian_projection::Adaptive;
      else if(v == "exact") newton.projection = SSP::Hessian_projection::Exact_when_definite;
      else if(v == "pcg") newton.projection = SSP::Hessian_projection::Preconditioned_exact;
      else { std::cerr << "error: unknown projection " << v << "\n"; return EXIT_FAILURE; }
    }
    else if(a == "--cg-preconditioner")
    {
      // both the preconditioner of scale-invariant problems and of the others
      const std::string v = value();
      if(v == "clamp") newton.cg_preconditioner = SSP::Hessian_projection::Clamp;
      else if(v == "absolute") newton.cg_preconditioner = SSP::Hessian_projection::Absolute;
      else if(v == "adaptive") newton.cg_preconditioner = SSP::Hessian_projection::Adaptive;
      else { std::cerr << "error: unknown preconditioner " << v << " (clamp, absolute or adaptive)\n"; return EXIT_FAILURE; }
      newton.scale_invariant_cg_preconditioner = newton.cg_preconditioner;
    }
    else if(a == "--injective-fraction") newton.injective_step_fraction = std::atof(value().c_str());
    else if(a == "--shrink-cut-steps") newton.shrink_cut_steps = value() == "on";
    else if(a == "--cg-injective-stop") newton.cg_stop_at_injective_bound = value() == "on";
    else if(a == "--cg-negative-curvature") newton.cg_negative_curvature_extension = std::atof(value().c_str());
    else if(a == "--history") history = true;
    else if(a == "--free-scale") newton.fix_scale = false;
    else if(a == "--max-step-growth") newton.max_step_growth = std::atof(value().c_str());
    else if(a == "--energy-tolerance") newton.energy_tolerance = std::atof(value().c_str());
    else if(a == "--gradient-tolerance") newton.gradient_tolerance = std::atof(value().c_str());
    else if(a == "--configs")
    {
      configurations.clear();
      std::stringstream list(value());
      std::string name;
      while(std::getline(list, name, ','))
      {
        auto it = std::find_if(all_configurations.begin(), all_configurations.end(), [&](const Configuration& c) { return c.name == name; });
        if(it == all_configurations.end()) { std::cerr << "error: unknown configuration " << name << "\n"; return EXIT_FAILURE; }
        configurations.push_back(*it);
      }
    }
    else if(a == "-h" || a == "--help")
    {
      std::cout << "usage: benchmark_tables [MESH ...] [--large] [--max-faces N] [--configs iso,iso+shear,mips,mips+shear,smooth+shear]\n"
                   "                        [--max-iterations N] [--markdown F.md] [--json F.json] [--csv F.csv] [--pictures DIR] [--image-size N]\n"
                   "                        [--projection clamp|absolute|adaptive|exact|pcg] [--max-step-growth G] [--energy-tolerance T]\n"
                   "                        [--gradient-tolerance T] [--free-scale] [--history]\n"
                   "                        [--cg-preconditioner clamp|absolute|adaptive] [--injective-fraction F]\n"
                   "                        [--shrink-cut-steps on|off] [--cg-injective-stop on|off] [--cg-negative-curvature F]\n";
      return EXIT_SUCCESS;
    }
    else meshes.push_back(a);
  }
  const bool explicit_meshes = !meshes.empty();
  if(!explicit_meshes) meshes = default_meshes();
  if(meshes.empty()) { std::cerr << "error: no meshes (is " << SSP_SHARED_MESH_DIR << " there?)\n"; return EXIT_FAILURE; }

  std::vector<Row> rows;
  const auto t_all = std::chrono::steady_clock::now();
  for(const std::string& file : meshes)
  {
    Mesh m;
    std::string message;
    Row base;
    base.model = basename_of(file);
    if(SSP::read_triangle_mesh(file, m, &message) != SSP::OK)
    {
      std::cerr << base.model << ": skipped: " << message << "\n";
      continue;
    }
    base.faces = num_faces(m);
    if(base.faces > max_faces && !explicit_meshes)
    {
      std::cerr << base.model << ": skipped: " << base.faces << " faces (more than " << max_faces << "; --large runs it)\n";
      continue;
    }
    SSP::Parameterization_options options;
    options.newton = newton;
    options.newton.max_iterations = max_iterations;
    SSP::Parameterization_report start;
    SSP::Seamless_space<Mesh> space;
    Eigen::VectorXd y0;
    const SSP::Error_code code = SSP::compute_seamless_start(m, options, space, y0, start, &message);
    base.init = start.field_seconds + start.cut_seconds + start.space_seconds + start.layout_seconds;
    base.field = start.field_seconds;
    base.cut = start.cut_seconds;
    base.space = start.space_seconds;
    base.layout = start.layout_seconds;
    base.cones = start.field.cones;
    if(code != SSP::OK)
    {
      std::cerr << base.model << ": no start: " << message << "\n";
      for(const Configuration& c : configurations)
      {
        Row r = base;
        r.configuration = c.name;
        r.table = c.table;
        r.status = "no start";
        rows.push_back(r);
      }
      continue;
    }
    const auto cone = m.property_map<vertex_descriptor, int>("v:cone_index").first;
    const SSP::Seamless_problem<Mesh> faces_only(m, space);
    std::unique_ptr<SSP::Seamless_problem<Mesh>> with_hinges;
    std::map<std::string, Eigen::VectorXd> results;
    std::map<std::string, SSP::Distortion_report> distortions;
    for(const Configuration& c : configurations)
    {
      SSP::Parameterization_options o = options;
      o.regularizer = c.regularizer;
      o.shear_weight = c.shear_weight;
      if(c.regularizer == SSP::Regularizer::Smoothness && !with_hinges)
        with_hinges = std::make_unique<SSP::Seamless_problem<Mesh>>(m, space, true);
      const SSP::Seamless_problem<Mesh>& problem = (c.regularizer == SSP::Regularizer::Smoothness) ? *with_hinges : faces_only;
      Eigen::VectorXd y = y0, x;
      SSP::Parameterization_report rep;
      const SSP::Error_code rc = SSP::optimize_and_measure(m, problem, cone, o, y, x, rep);
      Row r = base;
      r.configuration = c.name;
      r.table = c.table;
      if(rc != SSP::OK) r.status = SSP::get_error_message(rc);
      r.theta = rep.distortion.theta_stats.mean;
      r.tau = rep.distortion.tau_stats.mean;
      r.k = rep.distortion.k_stats.mean;
      r.xi = rep.distortion.xi_stats.mean;
      r.flipped = rep.flipped_faces;
      r.wound = rep.wound_vertices;
      r.seam_residual = rep.seam_residual;
      r.iterations = rep.newton.iterations;
      r.stop = rep.newton.stop_reason;
      r.initial_energy = rep.newton.initial_energy;
      r.final_energy = rep.newton.final_energy;
      const SSP::Newton_iteration_times mean = rep.newton_timings.mean();
      r.hessian = mean.hessian_seconds;
      r.solve = mean.solve_seconds;
      r.line_search = mean.line_search_seconds;
      r.total = rep.optimization_seconds;
      rows.push_back(r);
      if(history)  // one line per Newton iteration, to see how it converged
        for(const SSP::Newton_iteration& h : rep.newton.history)
          std::cerr << "  " << c.name << " it " << h.iteration << ": E " << std::setprecision(12) << h.energy << std::setprecision(4)
                    << " |g| " << h.gradient_norm << " step " << h.step << " max_step " << h.max_step << " decrement "
                    << h.newton_decrement << " ratio " << h.model_ratio << (h.exact_hessian ? " exact" : (h.exact_hessian_tried ? " exact-failed" : ""))
                    << (h.absolute_projection ? " abs" : "") << (h.cg_iterations ? " cg " + std::to_string(h.cg_iterations) : "") << (h.cg_stopped_at_injective_bound ? " (bound)" : "") << (h.cg_negative_curvature ? " nc" : "") << (h.negative_curvature_step ? "+" : "") << "\n";
      results[c.name] = x;
      distortions[c.name] = rep.distortion;
      std::cerr << r.model << " (" << r.faces << " faces, " << r.cones << " cones, init " << fixed(r.init, 2) << " s) "
                << c.name << ": theta " << fixed(r.theta, 2) << " tau " << fixed(r.tau, 3) << " k " << fixed(r.k, 3) << ", "
                << r.iterations << " its (" << r.stop << "), E " << json_number(r.final_energy) << ", " << fixed(r.total, 2)
                << " s, flipped " << r.flipped << "\n";
    }
    // pictures: E_reg alone vs lambda E_shear + E_reg, same view and checker size, per table
    if(!picture_dir.empty())
    {
      auto uv = m.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:benchmark_uv").first;
      auto render_mesh_of = [&](const Eigen::VectorXd& x) {
        for(auto h : halfedges(m))
          if(!is_border(h, m)) put(uv, h, Kernel::Point_2(x[Eigen::Index(2 * space.wedge(h))], x[Eigen::Index(2 * space.wedge(h) + 1)]));
        return SSP::make_render_mesh(m, uv, cone);
      };
      for(const auto& pair : std::vector<std::pair<std::string, std::string>>{{"iso", "iso+shear"}, {"mips", "mips+shear"}})
      {
        if(!results.count(pair.first) || !results.count(pair.second)) continue;
        const SSP::Render_mesh a = render_mesh_of(results[pair.first]), b = render_mesh_of(results[pair.second]);
        SSP::Figure_options fo;
        fo.width = fo.height = image_size;
        fo.view = SSP::Orthographic_view::fitting(b);
        fo.checker_size = SSP::checker_size(b, fo);
        auto caption = [&](const std::string& name) {
          const auto& d = distortions[name];
          return std::vector<std::string>{name, "THETA " + fixed(d.theta_stats.mean, 2) + "  " +
                                                    (pair.first == "iso" ? "TAU " + fixed(d.tau_stats.mean, 3) : "K " + fixed(d.k_stats.mean, 3))};
        };
        const SSP::Rgb_image figure = SSP::side_by_side(
            {SSP::render_checkerboard(a, fo), SSP::render_checkerboard(b, fo), SSP::render_theta_map(a, fo), SSP::render_theta_map(b, fo)},
            {caption(pair.first), caption(pair.second), {"THETA " + pair.first}, {"THETA " + pair.second}});
        const std::string name = picture_dir + "/" + base.model + "_" + pair.first + ".png";
        if(SSP::write_png(name, figure) != SSP::OK) std::cerr << "error: cannot write " << name << "\n";
        else std::cerr << "wrote " << name << "\n";
      }
      m.remove_property_map(uv);
    }
  }
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();

  std::ostringstream md;
  md << markdown(rows, 1) << "\n" << markdown(rows, 2) << "\nTimes in seconds; Hess and solve per Newton iteration; total = optimization; init = field + cut + space + initial layout (shared by the configurations of a mesh). Whole run: "
     << fixed(total_seconds, 1) << " s.\n";
  std::cout << md.str();
  std::ostringstream js, csv;
  js << "[";
  csv << "model,faces,cones,table,configuration,status,theta,tau,k,xi,iterations,stop,hessian_seconds_per_iteration,"
         "solve_seconds_per_iteration,line_search_seconds_per_iteration,optimization_seconds,init_seconds,flipped_faces,seam_residual,"
         "initial_energy,final_energy,field_seconds,cut_seconds,space_seconds,layout_seconds,wound_vertices\n";
  for(std::size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    js << (i ? ",\n " : "") << "{\"model\": \"" << r.model << "\", \"faces\": " << r.faces << ", \"cones\": " << r.cones
       << ", \"table\": " << r.table << ", \"configuration\": \"" << r.configuration << "\", \"status\": \"" << r.status
       << "\", \"theta\": " << json_number(r.theta) << ", \"tau\": " << json_number(r.tau) << ", \"k\": " << json_number(r.k)
       << ", \"xi\": " << json_number(r.xi) << ", \"iterations\": " << r.iterations << ", \"stop\": \"" << r.stop
       << "\", \"hessian_seconds_per_iteration\": " << json_number(r.hessian) << ", \"solve_seconds_per_iteration\": "
       << json_number(r.solve) << ", \"line_search_seconds_per_iteration\": " << json_number(r.line_search)
       << ", \"optimization_seconds\": " << json_number(r.total) << ", \"init_seconds\": " << json_number(r.init)
       << ", \"flipped_faces\": " << r.flipped << ", \"seam_residual\": " << json_number(r.seam_residual)
       << ", \"initial_energy\": " << json_number(r.initial_energy) << ", \"final_energy\": " << json_number(r.final_energy)
       << ", \"field_seconds\": " << json_number(r.field) << ", \"cut_seconds\": " << json_number(r.cut)
       << ", \"space_seconds\": " << json_number(r.space) << ", \"layout_seconds\": " << json_number(r.layout)
       << ", \"wound_vertices\": " << r.wound << "}";
    csv << r.model << "," << r.faces << "," << r.cones << "," << r.table << "," << r.configuration << "," << r.status << ","
        << json_number(r.theta) << "," << json_number(r.tau) << "," << json_number(r.k) << "," << json_number(r.xi) << ","
        << r.iterations << "," << r.stop << "," << json_number(r.hessian) << "," << json_number(r.solve) << ","
        << json_number(r.line_search) << "," << json_number(r.total) << "," << json_number(r.init) << "," << r.flipped << ","
        << json_number(r.seam_residual) << "," << std::setprecision(12) << r.initial_energy << "," << r.final_energy << ","
        << json_number(r.field) << "," << json_number(r.cut) << "," << json_number(r.space) << "," << json_number(r.layout) << "," << r.wound << "\n";
  }
  js << "]\n";
  bool ok = true;
  if(!md_file.empty()) ok = SSP::write_text_file(md_file, md.str()) == SSP::OK && ok;
  if(!json_file.empty()) ok = SSP::write_text_file(json_file, js.str()) == SSP::OK && ok;
  if(!csv_file.empty()) ok = SSP::write_text_file(csv_file, csv.str()) == SSP::OK && ok;
  if(!ok) { std::cerr << "error: cannot write an output file\n"; return EXIT_FAILURE; }
  std::size_t flipped = 0;
  for(const Row& r : rows) flipped += r.flipped;
  return flipped == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
