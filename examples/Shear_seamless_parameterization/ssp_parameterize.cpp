// ssp_parameterize: the package's main program. Seamless parametrization with low shear
// distortion of a triangle mesh: cross field, cones, cut, initial layout, projected Newton on
// lambda E_shear + E_reg, and the paper's statistics.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/png.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_2 Point_2;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;

namespace SSP = CGAL::Shear_seamless_parameterization;

static void usage(std::ostream& out)
{
  out << "usage: ssp_parameterize [INPUT] [-o OUTPUT.obj] [--energy iso|mips|frame|smooth] [--shear-weight W]\n"
         "                        [--json STATS.json] [--max-iterations N] [--compare] [--quiet]\n"
         "                        [--checkerboard F.png] [--theta-map F.png] [--uv-layout F.png] [--figure F.png]\n"
         "                        [--image-size N] [--view DX,DY,DZ[,UX,UY,UZ]]\n"
         "  INPUT            a triangle mesh (OFF, OBJ, PLY, STL); default: " << SSP_DEFAULT_MESH << "\n"
         "  -o FILE          write the mesh with per-corner UVs (v, vt, f v/vt) in the input's order\n"
         "  --energy E       regularization: iso (symmetric Dirichlet, default), mips, frame, smooth\n"
         "  --shear-weight W weight lambda of the shear energy (default 10; 0 = no shear term)\n"
         "  --json FILE      write the statistics as JSON\n"
         "  --max-iterations N  Newton iteration limit (default 100)\n"
         "  --compare        run E_reg alone and lambda E_shear + E_reg from the same start, side by side\n"
         "  --quiet          no per-iteration lines\n"
         "  --checkerboard F the checkerboard of the map on the surface, cones marked (PNG)\n"
         "  --theta-map F    the shear distortion theta per face, 0-20 degrees, with a color bar (PNG)\n"
         "  --uv-layout F    the UV layout in the plane, faces colored by theta (PNG)\n"
         "  --figure F       side by side: with --compare E_reg alone vs lambda E_shear + E_reg (checkerboards),\n"
         "                   otherwise checkerboard and theta map; theta and tau under each (PNG)\n"
         "  --image-size N   pictures of N x N pixels (default 800)\n"
         "  --view D[,U]     look along direction D (with up vector U) instead of the default view\n"
         "                   (along the axis of least extent, turned 25 and tilted 20 degrees)\n";
}

struct Run
{
  std::string label;
  SSP::Parameterization_report report;
};

static std::string json_of(const std::string& input, const Run& run)
{
  const SSP::Parameterization_report& r = run.report;
  auto num = [](double v) {
    std::ostringstream s;
    if(std::isfinite(v)) s << std::setprecision(10) << v; else s << "null";
    return s.str();
  };
  const SSP::Newton_iteration mean = r.newton.mean_times();
  std::ostringstream o;
  o << "{\"mesh\": \"" << input << "\", \"configuration\": \"" << run.label << "\", \"faces\": " << r.topology.faces
    << ", \"vertices\": " << r.topology.vertices << ", \"genus\": " << r.topology.genus
    << ", \"boundary_loops\": " << r.topology.boundary_loops << ", \"cones\": " << r.field.cones
    << ", \"seam_edges\": " << r.cut.seam_edges << ", \"theta_mean\": " << num(r.distortion.theta_stats.mean)
    << ", \"theta_max\": " << num(r.distortion.theta_stats.max) << ", \"tau_mean\": " << num(r.distortion.tau_stats.mean)
    << ", \"k_mean\": " << num(r.distortion.k_stats.mean) << ", \"xi_mean\": " << num(r.distortion.xi_stats.mean)
    << ", \"flipped_faces\": " << r.flipped_faces << ", \"seam_residual\": " << num(r.seam_residual)
    << ", \"iterations\": " << r.newton.iterations << ", \"hessian_seconds_per_iteration\": " << num(mean.hessian_seconds)
    << ", \"solve_seconds_per_iteration\": " << num(mean.solve_seconds) << ", \"line_search_seconds_per_iteration\": " << num(mean.line_search_seconds)
    << ", \"field_seconds\": " << num(r.field_seconds) << ", \"cut_seconds\": " << num(r.cut_seconds)
    << ", \"space_seconds\": " << num(r.space_seconds) << ", \"layout_seconds\": " << num(r.layout_seconds)
    << ", \"optimization_seconds\": " << num(r.optimization_seconds) << ", \"total_seconds\": " << num(r.total_seconds)
    << "}";
  return o.str();
}


int main(int argc, char** argv)
{
  std::string input = SSP_DEFAULT_MESH, output, json, energy = "iso";
  std::string checkerboard_png, theta_png, layout_png, figure_png;
  int image_size = 800;
  std::vector<double> view;
  double shear_weight = 10.;
  int max_iterations = 100;
  bool compare = false, quiet = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> std::string {
      if(i + 1 >= argc) { std::cerr << "error: " << a << " needs " << what << "\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "-h" || a == "--help") { usage(std::cout); return EXIT_SUCCESS; }
    else if(a == "-o") output = value("a file name");
    else if(a == "--json") json = value("a file name");
    else if(a == "--energy") energy = value("iso, mips or frame");
    else if(a == "--shear-weight") shear_weight = std::atof(value("a number").c_str());
    else if(a == "--max-iterations") max_iterations = std::atoi(value("a number").c_str());
    else if(a == "--compare") compare = true;
    else if(a == "--checkerboard") checkerboard_png = value("a file name");
    else if(a == "--theta-map") theta_png = value("a file name");
    else if(a == "--uv-layout") layout_png = value("a file name");
    else if(a == "--figure") figure_png = value("a file name");
    else if(a == "--image-size") image_size = std::atoi(value("a number").c_str());
    else if(a == "--view")
    {
      std::stringstream list(value("three or six numbers"));
      std::string item;
      while(std::getline(list, item, ',')) view.push_back(std::atof(item.c_str()));
      const bool ok = (view.size() == 3 || view.size() == 6) && std::hypot(view[0], view[1], view[2]) > 0.;
      if(!ok) { std::cerr << "error: --view needs DX,DY,DZ or DX,DY,DZ,UX,UY,UZ with a non-zero direction\n"; return EXIT_FAILURE; }
    }
    else if(a == "--quiet") quiet = true;
    else if(!a.empty() && a[0] == '-') { std::cerr << "error: unknown option " << a << "\n"; usage(std::cerr); return EXIT_FAILURE; }
    else input = a;
  }
  SSP::Parameterization_options options;
  if(energy == "iso") options.regularizer = SSP::Regularizer::Symmetric_Dirichlet;
  else if(energy == "mips") options.regularizer = SSP::Regularizer::MIPS;
  else if(energy == "frame") options.regularizer = SSP::Regularizer::Frame_alignment;
  else if(energy == "smooth") options.regularizer = SSP::Regularizer::Smoothness;
  else { std::cerr << "error: unknown energy '" << energy << "' (iso, mips, frame or smooth)\n"; return EXIT_FAILURE; }
  if(image_size < 16 || image_size > 8192)
  {
    std::cerr << "error: the image size must be between 16 and 8192 pixels\n";
    return EXIT_FAILURE;
  }
  if(!(shear_weight >= 0.) || max_iterations < 0)
  {
    std::cerr << "error: the shear weight and the iteration limit must be non-negative\n";
    return EXIT_FAILURE;
  }
  options.newton.max_iterations = max_iterations;
  if(!quiet)
    options.progress = [](const SSP::Newton_iteration& it) {
      std::cout << "  it " << std::setw(3) << it.iteration << "  E " << std::setprecision(10) << it.energy
                << "  |g| " << std::setprecision(3) << it.gradient_norm << "  step " << it.step
                << "  hess " << it.hessian_seconds << " s  solve " << it.solve_seconds << " s  ls "
                << it.line_search_seconds << " s" << std::endl;
      return true;
    };

  Surface_mesh sm;
  std::string message;
  if(SSP::read_triangle_mesh(input, sm, &message) != SSP::OK)
  {
    std::cerr << "error: " << input << ": " << message << "\n";
    return EXIT_FAILURE;
  }
  auto corner_uv = sm.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;

  const std::string reg = (energy == "iso") ? "iso" : (energy == "mips" ? "MIPS" : energy);
  std::vector<Run> runs;
  Surface_mesh copy;  // the E_reg-alone run of --compare
  if(compare)
  {
    copy = sm;
    auto uv0 = copy.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
    SSP::Parameterization_options alone = options;
    alone.shear_weight = 0.;
    Run a{reg, {}};
    if(!quiet) std::cout << reg << ":\n";
    SSP::parameterize(copy, uv0, alone, &a.report);
    runs.push_back(a);
  }
  Run main_run{shear_weight > 0. ? reg + "+shear" : reg, {}};
  if(!quiet && compare) std::cout << main_run.label << ":\n";
  const SSP::Error_code code = SSP::parameterize(sm, corner_uv, options, &main_run.report);
  runs.push_back(main_run);
  if(code != SSP::OK)
  {
    std::cerr << "error: " << input << ": " << main_run.report.message << "\n";
    return EXIT_FAILURE;
  }

  const SSP::Parameterization_report& r = main_run.report;
  std::cout << "mesh        " << input << ": " << r.topology.faces << " faces, genus " << r.topology.genus << ", "
            << r.topology.boundary_loops << " boundary loops\n"
            << "field       " << r.field.cones << " cones, " << r.field.constrained_faces << " faces aligned to features/boundary\n"
            << "cut         " << r.cut.seam_edges << " seam edges, " << r.seam_wedges << " UV corners\n"
            << "layout      flipped after Poisson " << r.layout.flipped_after_poisson << ", after stiffening "
            << r.layout.flipped_after_stiffening << ", after untangling " << r.layout.flipped_after_untangling << "\n\n";
  std::cout << "| configuration | theta | tau | k | xi | it | Hess s/it | solve s/it | total s | flipped |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Run& run : runs)
  {
    const auto& q = run.report;
    const SSP::Newton_iteration mean = q.newton.mean_times();
    std::cout << std::fixed << "| " << run.label << " | " << std::setprecision(2) << q.distortion.theta_stats.mean
              << " | " << std::setprecision(3) << q.distortion.tau_stats.mean << " | " << q.distortion.k_stats.mean
              << " | " << q.distortion.xi_stats.mean << " | " << q.newton.iterations << " | " << mean.hessian_seconds << " | "
              << mean.solve_seconds << " | " << std::setprecision(2) << q.total_seconds << " | " << q.flipped_faces << " |\n";
  }
  std::cout << "\nseam residual " << std::scientific << std::setprecision(2) << r.seam_residual << std::fixed
            << ", times: field " << std::setprecision(3) << r.field_seconds << " s, cut " << r.cut_seconds
            << " s, space " << r.space_seconds << " s, layout " << r.layout_seconds << " s, Newton "
            << r.optimization_seconds << " s\n";

  if(!output.empty())
  {
    auto uv = [&](halfedge_descriptor h) { return get(corner_uv, h); };
    if(SSP::write_obj_with_uv(output, sm, sm.points(), uv) != SSP::OK)
    {
      std::cerr << "error: cannot write " << output << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << output << "\n";
  }
  // pictures
  std::vector<std::string> written = {output};
  auto fail = [&](const std::string& what) {
    std::cerr << "error: cannot write " << what << "\n";
    for(const std::string& f : written) if(!f.empty()) std::remove(f.c_str());
    return EXIT_FAILURE;
  };
  if(!checkerboard_png.empty() || !theta_png.empty() || !layout_png.empty() || !figure_png.empty())
  {
    SSP::Figure_options fo;
    fo.width = fo.height = image_size;
    auto render_mesh_of = [](const Surface_mesh& mesh) {
      const auto uv = mesh.property_map<halfedge_descriptor, Point_2>("h:uv").first;
      const auto cones = mesh.property_map<Surface_mesh::Vertex_index, int>("v:cone_index").first;
      return SSP::make_render_mesh(mesh, uv, cones);
    };
    const SSP::Render_mesh rm = render_mesh_of(sm);
    fo.view = SSP::Orthographic_view::fitting(rm);
    if(!view.empty())
    {
      const Eigen::Vector3d d(view[0], view[1], view[2]);
      const Eigen::Vector3d up = view.size() == 6 ? Eigen::Vector3d(view[3], view[4], view[5]) : fo.view->up;
      fo.view = SSP::Orthographic_view::looking_along(d, up, fo.view->center);
    }
    const std::vector<std::pair<std::string, SSP::Rgb_image (*)(const SSP::Render_mesh&, const SSP::Figure_options&)>> pictures = {
        {checkerboard_png, &SSP::render_checkerboard}, {theta_png, &SSP::render_theta_map}, {layout_png, &SSP::render_uv_layout}};
    for(const auto& p : pictures)
    {
      if(p.first.empty()) continue;
      if(SSP::write_png(p.first, p.second(rm, fo)) != SSP::OK) return fail(p.first);
      written.push_back(p.first);
      std::cout << "wrote " << p.first << "\n";
    }
    if(!figure_png.empty())
    {
      auto caption = [](const Run& run) {
        const auto& d = run.report.distortion;
        return std::vector<std::string>{run.label, "THETA " + SSP::internal::format_fixed(d.theta_stats.mean, 2) +
                                                       "  TAU " + SSP::internal::format_fixed(d.tau_stats.mean, 3)};
      };
      SSP::Rgb_image figure;
      if(compare)
      {
        // same view and the same checker size for both
        const SSP::Render_mesh alone = render_mesh_of(copy);
        fo.checker_size = SSP::checker_size(rm, fo);
        figure = SSP::side_by_side({SSP::render_checkerboard(alone, fo), SSP::render_checkerboard(rm, fo)},
                                   {caption(runs[0]), caption(runs[1])});
      }
      else
        figure = SSP::side_by_side({SSP::render_checkerboard(rm, fo), SSP::render_theta_map(rm, fo)},
                                   {caption(main_run), {"THETA PER FACE (DEGREES)"}});
      if(SSP::write_png(figure_png, figure) != SSP::OK) return fail(figure_png);
      written.push_back(figure_png);
      std::cout << "wrote " << figure_png << "\n";
    }
  }
  if(!json.empty())
  {
    std::string text = "[";
    for(std::size_t i = 0; i < runs.size(); ++i) text += (i ? ",\n " : "") + json_of(input, runs[i]);
    text += "]";
    if(SSP::write_text_file(json, text + "\n") != SSP::OK)
    {
      return fail(json);
    }
    std::cout << "wrote " << json << "\n";
  }
  return EXIT_SUCCESS;
}
