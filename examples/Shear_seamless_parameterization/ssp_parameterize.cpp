// ssp_parameterize: the package's main program. Seamless parametrization with low shear
// distortion of a triangle mesh: cross field, cones, cut, initial layout, projected Newton on
// lambda E_shear + E_reg, and the paper's statistics.
//
// Results go to stdout (the table) and to the files asked for; progress goes to stderr.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/png.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/Integer_grid_map.h>
#include <CGAL/Shear_seamless_parameterization/Map_from_corner_uv.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_figures.h>
#include <CGAL/Shear_seamless_parameterization/Rendering/render_quad_mesh.h>
#include <CGAL/Shear_seamless_parameterization/parameterize_components.h>

#include "command_line.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <optional>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_2 Point_2;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Surface_mesh>::edge_descriptor edge_descriptor;

namespace SSP = CGAL::Shear_seamless_parameterization;

// The JSON statistics' format version: 2 = one object with the options, the reading notes, the
// status and one entry per configuration (with per-component entries); 1 was an array of runs.
static const int json_format_version = 2;
static const char* const package_version = "0.1";
static const double max_image_size = 8192;

static void usage(std::ostream& out)
{
  out << "usage: ssp_parameterize [INPUT] [-o OUTPUT.obj] [--energy iso|mips|frame|smooth] [--shear-weight W]\n"
         "                        [--json STATS.json] [--max-iterations N] [--compare] [--quiet] [--repair]\n"
         "                        [--feature-edges detected|polylines|both] [--features iso|align|off]\n"
         "                        [--feature-angle DEG]\n"
         "                        [--field smooth|curvature] [--curvature-weight W] [--merge-cones D] [--input-uv]\n"
         "                        [--checkerboard F.png] [--theta-map F.png] [--uv-layout F.png] [--figure F.png]\n"
         "                        [--image-size N] [--view DX,DY,DZ[,UX,UY,UZ]]\n"
         "                        [--quads QUADS.obj [--quad-size H | --quads-target N]]\n"
         "  INPUT            a mesh (OFF, OBJ, PLY, STL); polygons are triangulated, each connected component\n"
         "                   is parametrized on its own; default: " << SSP_DEFAULT_MESH << "\n"
         "  -o FILE          write the mesh with UVs (v, vt, f v/vt): the input's vertices in the input's order,\n"
         "                   one vt per UV vertex (corners not separated by a seam share it)\n"
         "  --energy E       regularization: iso (symmetric Dirichlet, default), mips, frame, smooth\n"
         "  --shear-weight W weight lambda of the shear energy, >= 0 (default 10; 0 = no shear term)\n"
         "  --json FILE      write the statistics as JSON (also on failure, with the error)\n"
         "  --max-iterations N  Newton iteration limit, >= 0 (default 100; 0 = the initial layout)\n"
         "  --compare        run E_reg alone and lambda E_shear + E_reg from the same start, side by side\n"
         "  --quiet          no progress lines on stderr\n"
         "  --repair         repair non-manifold vertices and edges and remove degenerate faces (CGAL's\n"
         "                   repair functions) instead of refusing such input\n"
         "  --feature-edges S  align the field with the detected sharp edges, the OBJ's l polylines (edges of\n"
         "                   the mesh), or both (default)\n"
         "  --features M     iso: the field is aligned with the feature edges and each is an iso-line of the\n"
         "                   map (u or v constant along it; default; released where no injective layout keeps\n"
         "                   them, reported); align: the field only; off: neither\n"
         "  --feature-angle A  dihedral angle in degrees (0-180) above which an edge is sharp (default 60)\n"
         "  --field F        the cross field: smooth (smoothest, default) or curvature (aligned with the principal\n"
         "                   curvature directions, weight --curvature-weight, nearby cones merged, paper Fig. 11)\n"
         "  --curvature-weight W  weight of the curvature alignment, > 0 (default 1; needs --field curvature)\n"
         "  --merge-cones D  cancel pairs of opposite cones closer than D times the bounding box diagonal, >= 0\n"
         "                   (default 0.05 with --field curvature, 0 = off with --field smooth; with --quads,\n"
         "                   --field smooth and no --merge-cones: the pairs closer than 1.5 quad sizes)\n"
         "  --input-uv       reduce the shear of the map given by the input OBJ's texture coordinates (vt per face\n"
         "                   corner; vertices duplicated along the seams are welded): its seams, cones and frames\n"
         "                   (the rotations of its Jacobians) are kept, it is the start, the energy is frame\n"
         "                   alignment + shear unless --energy says otherwise; the table shows it before and after\n"
         "  --checkerboard F the checkerboard of the map on the surface, cones marked (PNG)\n"
         "  --theta-map F    the shear distortion theta per face, 0-20 degrees, with a color bar (PNG)\n"
         "  --uv-layout F    the UV layout in the plane, faces colored by theta (PNG)\n"
         "  --figure F       side by side: with --compare E_reg alone vs lambda E_shear + E_reg (checkerboards),\n"
         "                   otherwise checkerboard and theta map; theta and tau under each (PNG)\n"
         "  --image-size N   pictures of N x N pixels, 16 to 8192 (default 800)\n"
         "  --view D[,U]     look along direction D (with up vector U) instead of the default view\n"
         "                   (along the axis of least extent, turned 25 and tilted 20 degrees)\n"
         "  --quads F        quantize the map to an integer-grid map and write its quad mesh (OBJ);\n"
         "                   the boundary edges are then iso-lines of the map too, and no cone has\n"
         "                   index 3 (a quad vertex of valence 1; moved to a neighbour), and opposite\n"
         "                   cones closer than 1.5 quad sizes are cancelled (smooth field; see --merge-cones)\n"
         "  --quad-size H    the quads' edge length, in the mesh's units (default: from --quads-target)\n"
         "  --quads-target N about N quads (default 1000)\n"
         "  --quads-png F    a picture of the quad mesh (PNG): its edges on the surface, each quad in\n"
         "                   the heat color of its worst |corner angle - 90| (0 to 20 degrees)\n"
         "  --quad-iterations N  Newton iterations on the rounded map with the integers fixed, the\n"
         "                   energy of the run (default 30; 0 writes the rounded map as it is)\n"
         "  --quad-relaxation N  rounds moving the vertices of quads with a folded corner (scaled\n"
         "                   Jacobian <= 0, at cones of index +1) on the surface (default 10; 0 keeps\n"
         "                   every quad vertex at its integer point of the map)\n";
}

// The energies of --energy: option value, table label, regularizer.
struct Energy_choice
{
  const char* name;
  const char* label;
  SSP::Regularizer regularizer;
};
static const Energy_choice energies[] = {{"iso", "iso", SSP::Regularizer::Symmetric_Dirichlet},
                                         {"mips", "MIPS", SSP::Regularizer::MIPS},
                                         {"frame", "frame", SSP::Regularizer::Frame_alignment},
                                         {"smooth", "smooth", SSP::Regularizer::Smoothness}};
static const Energy_choice* find_energy(const std::string& name)
{
  for(const Energy_choice& e : energies)
    if(name == e.name) return &e;
  return nullptr;
}

struct Run
{
  std::string label;
  SSP::Components_report report;
};

// A JSON string: escaped, and valid UTF-8 (a byte that starts no valid sequence, as in a
// path in another encoding, becomes U+FFFD).
static std::string json_string(const std::string& s)
{
  std::ostringstream o;
  o << '"';
  for(std::size_t i = 0; i < s.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if(c >= 0x80)
    {
      const std::size_t n = (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
      bool valid = n > 0 && i + n <= s.size();
      for(std::size_t k = 1; valid && k < n; ++k) valid = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
      if(valid)
      {
        o << s.substr(i, n);
        i += n - 1;
      }
      else
        o << "\\ufffd";
      continue;
    }
    switch(c)
    {
      case '"': o << "\\\""; break;
      case '\\': o << "\\\\"; break;
      case '\n': o << "\\n"; break;
      case '\r': o << "\\r"; break;
      case '\t': o << "\\t"; break;
      default:
        if(c < 0x20) o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec << std::setfill(' ');
        else o << c;
    }
  }
  o << '"';
  return o.str();
}

static std::string json_number(double v)
{
  std::ostringstream s;
  if(std::isfinite(v)) s << std::setprecision(10) << v; else s << "null";
  return s.str();
}

static std::string json_of(const SSP::Parameterization_report& r)
{
  const SSP::Newton_iteration_times mean = r.newton_timings.mean();
  std::ostringstream o;
  o << "\"status\": " << json_string(r.code == SSP::OK ? "ok" : "error") << ", \"error_code\": " << int(r.code)
    << ", \"message\": " << json_string(r.message) << ", \"faces\": " << r.topology.faces
    << ", \"vertices\": " << r.topology.vertices << ", \"genus\": " << r.topology.genus
    << ", \"boundary_loops\": " << r.topology.boundary_loops << ", \"cones\": " << r.field.cones
    << ", \"merged_cone_pairs\": " << r.field.merged_cone_pairs << ", \"seam_edges\": " << r.cut.seam_edges << ", \"uv_vertices\": " << r.seam_wedges
    << ", \"feature_edges\": " << r.iso_lines.feature_edges << ", \"iso_line_edges\": " << r.iso_lines.constrained_edges
    << ", \"iso_line_skipped_edges\": " << r.iso_lines.misaligned_edges + r.iso_lines.corner_conflicts
    << ", \"iso_line_released_curves\": " << r.iso_lines.released_curves
    << ", \"iso_line_released_for_layout\": " << r.iso_lines.released_for_layout
    << ", \"theta_mean\": " << json_number(r.distortion.theta_stats.mean)
    << ", \"theta_max\": " << json_number(r.distortion.theta_stats.max) << ", \"tau_mean\": " << json_number(r.distortion.tau_stats.mean)
    << ", \"k_mean\": " << json_number(r.distortion.k_stats.mean) << ", \"xi_mean\": " << json_number(r.distortion.xi_stats.mean)
    << ", \"flipped_faces\": " << r.flipped_faces << ", \"wound_vertices\": " << r.wound_vertices
    << ", \"seam_residual\": " << json_number(r.seam_residual)
    << ", \"iterations\": " << r.newton.iterations << ", \"stop_reason\": " << json_string(r.newton.stop_reason)
    << ", \"initial_energy\": " << json_number(r.newton.initial_energy) << ", \"final_energy\": " << json_number(r.newton.final_energy)
    << ", \"hessian_seconds_per_iteration\": " << json_number(mean.hessian_seconds)
    << ", \"solve_seconds_per_iteration\": " << json_number(mean.solve_seconds) << ", \"line_search_seconds_per_iteration\": " << json_number(mean.line_search_seconds)
    << ", \"field_seconds\": " << json_number(r.field_seconds) << ", \"cut_seconds\": " << json_number(r.cut_seconds)
    << ", \"space_seconds\": " << json_number(r.space_seconds) << ", \"layout_seconds\": " << json_number(r.layout_seconds)
    << ", \"optimization_seconds\": " << json_number(r.optimization_seconds) << ", \"total_seconds\": " << json_number(r.total_seconds);
  return o.str();
}

struct Program
{
  // options
  std::string input = SSP_DEFAULT_MESH, output, json, energy = "iso", feature_edges = "both", features = "iso", field = "smooth";
  std::string checkerboard_png, theta_png, layout_png, figure_png;
  int image_size = 800;
  std::vector<double> view;
  double shear_weight = 10., feature_angle = 60.;
  int max_iterations = 100;
  bool compare = false, quiet = false, repair = false, input_uv = false;
  double curvature_weight = -1., merge_cones = -1.;  // -1: the default of the field
  bool merge_cones_given = false;                     // --merge-cones (then --quads adds no merge of its own)
  std::string quads_obj;             // --quads
  std::string quads_png;             // --quads-png
  SSP::Integer_grid_options quad_options;
  std::optional<SSP::Quad_mesh_output> quad_result;  // of --quads, for the JSON
  // results
  bool have_given_map = false;
  SSP::Distortion_report given_map;  // the map given with --input-uv, measured as the results are
  std::vector<std::string> read_notes;
  std::vector<Run> runs;
  std::vector<std::string> written;

  void parse(int argc, char** argv)
  {
    ssp_cli::Arguments args(argc, argv);
    bool energy_given = false;
    while(args.next())
    {
      const std::string& a = args.current();
      if(a == "-o") output = args.value();
      else if(a == "--json") json = args.value();
      else if(a == "--energy")
      {
        energy = args.value();
        energy_given = true;
        if(find_energy(energy) == nullptr)
          throw ssp_cli::Usage_error("--energy: unknown energy '" + energy + "' (iso, mips, frame or smooth)");
      }
      else if(a == "--shear-weight") shear_weight = ssp_cli::parse_double(a, args.value(), 0., 1e15);
      else if(a == "--max-iterations") max_iterations = int(ssp_cli::parse_integer(a, args.value(), 0, 1000000));
      else if(a == "--feature-edges")
      {
        feature_edges = args.value();
        if(feature_edges != "detected" && feature_edges != "polylines" && feature_edges != "both")
          throw ssp_cli::Usage_error("--feature-edges: '" + feature_edges + "' is not detected, polylines or both");
      }
      else if(a == "--features")
      {
        features = args.value();
        if(features != "iso" && features != "align" && features != "off")
          throw ssp_cli::Usage_error("--features: '" + features + "' is not iso, align or off");
      }
      else if(a == "--feature-angle") feature_angle = ssp_cli::parse_double(a, args.value(), 0., 180.);
      else if(a == "--field")
      {
        field = args.value();
        if(field != "smooth" && field != "curvature")
          throw ssp_cli::Usage_error("--field: '" + field + "' is not smooth or curvature");
      }
      else if(a == "--curvature-weight") curvature_weight = ssp_cli::parse_double(a, args.value(), 1e-12, 1e12);
      else if(a == "--merge-cones") { merge_cones = ssp_cli::parse_double(a, args.value(), 0., 10.); merge_cones_given = true; }
      else if(a == "--input-uv") input_uv = true;
      else if(a == "--compare") compare = true;
      else if(a == "--repair") repair = true;
      else if(a == "--checkerboard") checkerboard_png = args.value();
      else if(a == "--theta-map") theta_png = args.value();
      else if(a == "--uv-layout") layout_png = args.value();
      else if(a == "--figure") figure_png = args.value();
      else if(a == "--image-size") image_size = int(ssp_cli::parse_integer(a, args.value(), 16, (long long)max_image_size));
      else if(a == "--view")
      {
        view = ssp_cli::parse_list(a, args.value(), {3, 6});
        if(!(std::hypot(view[0], view[1], view[2]) > 0.)) throw ssp_cli::Usage_error("--view: the direction is zero");
      }
      else if(a == "--quiet") quiet = true;
      else if(a == "--quads") quads_obj = args.value();
      else if(a == "--quads-png") quads_png = args.value();
      else if(a == "--quad-size") quad_options.quad_size = ssp_cli::parse_double(a, args.value(), 1e-300, 1e300);
      else if(a == "--quads-target") quad_options.target_quads = std::size_t(ssp_cli::parse_integer(a, args.value(), 1, 100000000));
      else if(a == "--quad-iterations") quad_options.optimization.max_iterations = int(ssp_cli::parse_integer(a, args.value(), 0, 100000));
      else if(a == "--quad-relaxation") quad_options.relaxation.max_rounds = int(ssp_cli::parse_integer(a, args.value(), 0, 100000));
      else args.take_input(input);
    }
    if(curvature_weight > 0. && field != "curvature")
      throw ssp_cli::Usage_error("--curvature-weight is the weight of --field curvature; add --field curvature");
    if(field == "curvature")
    {
      if(curvature_weight < 0.) curvature_weight = 1.;
      if(merge_cones < 0.) merge_cones = 0.05;
    }
    else
    {
      curvature_weight = 0.;
      if(merge_cones < 0.) merge_cones = 0.;
    }
    if(input_uv)
    {
      if(field != "smooth" || merge_cones > 0.)
        throw ssp_cli::Usage_error("--input-uv keeps the cones and frames of the given map: --field, --curvature-weight and "
                                   "--merge-cones do not apply");
      if(compare) throw ssp_cli::Usage_error("--input-uv and --compare together are not supported");
      if(!energy_given) energy = "frame";
    }
    if(compare && !(shear_weight > 0.))
      throw ssp_cli::Usage_error("--compare runs E_reg alone against lambda E_shear + E_reg; it needs --shear-weight > 0");
    // every output is checked before any computation
    ssp_cli::Output_files outputs;
    outputs.add("-o", output);
    outputs.add("--json", json);
    outputs.add("--checkerboard", checkerboard_png);
    outputs.add("--theta-map", theta_png);
    outputs.add("--uv-layout", layout_png);
    outputs.add("--figure", figure_png);
    outputs.add("--quads", quads_obj);
    outputs.add("--quads-png", quads_png);
    if(!quads_png.empty() && quads_obj.empty()) throw ssp_cli::Usage_error("--quads-png draws the quad mesh of --quads: give --quads too");
    outputs.check({input});
  }

  std::string regularizer_label() const { return find_energy(energy)->label; }

  void log(const std::string& line) const
  {
    if(!quiet) std::cerr << line << std::endl;
  }

  std::string json_text(const std::string& error) const
  {
    std::ostringstream o;
    o << "{\"format\": \"ssp_parameterize statistics\", \"format_version\": " << json_format_version
      << ", \"package_version\": " << json_string(package_version) << ", \"input\": " << json_string(input)
      << ",\n \"options\": {\"energy\": " << json_string(energy) << ", \"shear_weight\": " << json_number(shear_weight)
      << ", \"max_iterations\": " << max_iterations << ", \"compare\": " << (compare ? "true" : "false")
      << ", \"repair\": " << (repair ? "true" : "false") << ", \"feature_edges\": " << json_string(feature_edges)
      << ", \"features\": " << json_string(features) << ", \"feature_angle\": " << json_number(feature_angle) << ", \"field\": " << json_string(field)
      << ", \"curvature_weight\": " << json_number(curvature_weight) << ", \"merge_cones\": " << json_number(merge_cones)
      << ", \"input_uv\": " << (input_uv ? "true" : "false") << ", \"output\": " << json_string(output)
      << ", \"image_size\": " << image_size << "},\n \"status\": " << json_string(error.empty() ? "ok" : "error")
      << ", \"error\": " << json_string(error) << ",\n \"given_map\": ";
    if(have_given_map)
      o << "{\"theta_mean\": " << json_number(given_map.theta_stats.mean) << ", \"theta_max\": " << json_number(given_map.theta_stats.max)
        << ", \"tau_mean\": " << json_number(given_map.tau_stats.mean) << ", \"k_mean\": " << json_number(given_map.k_stats.mean)
        << ", \"xi_mean\": " << json_number(given_map.xi_stats.mean) << ", \"flipped_faces\": " << given_map.flipped_faces << "}";
    else
      o << "null";
    o << ",\n \"input_notes\": [";
    for(std::size_t i = 0; i < read_notes.size(); ++i) o << (i ? ", " : "") << json_string(read_notes[i]);
    o << "],\n \"runs\": [";
    for(std::size_t i = 0; i < runs.size(); ++i)
    {
      const Run& run = runs[i];
      o << (i ? ",\n  " : "\n  ") << "{\"configuration\": " << json_string(run.label) << ", "
        << json_of(run.report.combined) << ", \"components\": [";
      for(std::size_t c = 0; c < run.report.components.size(); ++c)
        o << (c ? ", " : "") << "{\"area\": " << json_number(run.report.areas[c]) << ", "
          << json_of(run.report.components[c]) << "}";
      o << "]}";
    }
    o << "],\n \"quads\": ";
    if(quad_result)
    {
      const SSP::Quad_mesh_output& q = *quad_result;
      o << "{\"ok\": " << (q.grid.ok && q.extraction.ok() ? "true" : "false") << ", \"quad_size\": " << json_number(q.grid.quad_size)
        << ", \"quantizations\": " << q.grid.attempts << ", \"smoothness_fallback\": " << (q.grid.smoothness_fallback ? "true" : "false")
        << ", \"first_pass_quantizations\": " << q.grid.first_pass_attempts
        << ", \"rounding_moves\": " << q.grid.rounding_moves
        << ", \"flipped_faces\": " << q.grid.flipped_faces << ", \"quads\": " << q.extraction.quads << ", \"vertices\": "
        << q.extraction.vertices << ", \"irregular_vertices\": " << q.extraction.irregular_vertices.size()
        << ", \"valences_off_cones\": " << q.grid.valences_off_cones
        << ", \"genus\": " << q.extraction.genus << ", \"closed\": " << (q.extraction.closed ? "true" : "false")
        << ", \"reoptimization_iterations\": " << q.grid.optimization.iterations << ", \"reoptimization_kept\": "
        << (q.grid.optimization.kept ? "true" : "false") << ", \"energy_rounded\": " << json_number(q.grid.optimization.initial_energy)
        << ", \"energy_reoptimized\": " << json_number(q.grid.optimization.final_energy)
        << ", \"relaxation\": {\"folded_corners_before\": " << q.grid.relaxation.folded_corners_before
        << ", \"folded_corners_after\": " << q.grid.relaxation.folded_corners_after << ", \"moved_vertices\": "
        << q.grid.relaxation.moved_vertices << ", \"rounds\": " << q.grid.relaxation.rounds << ", \"seconds\": "
        << json_number(q.grid.relaxation.seconds) << "}, \"seconds\": "
        << json_number(q.grid.seconds) << ", \"quality\": " << (q.extraction.quads > 0 ? q.quality.to_json() : std::string("null")) << "}";
    }
    else
      o << "null";
    o << "}\n";
    return o.str();
  }

  // ends the program on failure and writes the JSON with the error. Outputs already written are
  // complete files of this run and stay (removing them would also lose what they replaced);
  // every output is written atomically, so none is ever half-written.
  int fail(const std::string& error)
  {
    std::cerr << "error: " << error << "\n";
    for(const std::string& f : written) std::cerr << "kept " << f << " (written before the failure, complete)\n";
    if(!json.empty() && SSP::write_text_file(json, json_text(error)) == SSP::OK)
      std::cerr << "wrote " << json << " (with the error)\n";
    return EXIT_FAILURE;
  }

  int run()
  {
    SSP::Parameterization_options options;
    options.regularizer = find_energy(energy)->regularizer;
    options.shear_weight = shear_weight;
    options.feature_edges = feature_edges == "detected" ? SSP::Feature_edges::Detected
                          : feature_edges == "polylines" ? SSP::Feature_edges::User : SSP::Feature_edges::Detected_and_user;
    options.align_to_features = features != "off";
    options.feature_iso_lines = features == "iso";
    // the rounded map is re-optimized with the run's energy
    quad_options.optimization.regularizer = options.regularizer;
    quad_options.optimization.shear_weight = options.shear_weight;
    options.feature_angle = feature_angle;
    options.newton.max_iterations = max_iterations;
    options.field.curvature_alignment_weight = curvature_weight;
    options.field.cone_merge_distance = merge_cones;
    if(!quiet)
    {
      options.log = [this](const std::string& line) { log(line); };
      options.progress = [](const SSP::Newton_iteration& it) {
        std::ostringstream o;
        o << "  it " << std::setw(3) << it.iteration << "  E " << std::setprecision(10) << it.energy << "  |g| "
          << std::setprecision(3) << it.gradient_norm << "  step " << it.step;
        std::cerr << o.str() << std::endl;
        return true;
      };
    }

    Surface_mesh sm;
    SSP::Read_options read_options;
    read_options.repair = repair;
    read_options.read_texture_coordinates = input_uv;
    read_options.weld_vertices = input_uv;  // the layout with vertices duplicated along the seams
    SSP::Read_report read_report;
    std::string message;
    log("reading " + input);
    if(SSP::read_triangle_mesh(input, sm, read_options, &read_report, &message) != SSP::OK)
      return fail(input + ": " + message);
    read_notes = read_report.notes;
    // for a quad mesh: the boundary on iso-lines, no cone of index 3 (a quad vertex of valence 1:
    // sh1.stl's spikes) and, unless --merge-cones says otherwise, the opposite cones closer than
    // 1.5 quad sizes cancelled (parameterization_options_for_quads())
    if(!quads_obj.empty()) options = SSP::parameterization_options_for_quads(sm, quad_options, options, merge_cones_given ? 0. : 1.5);
    for(const std::string& note : read_notes) log("input: " + note);
    auto corner_uv = sm.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;

    const std::string reg = regularizer_label();
    if(input_uv)
    {
      const auto given = sm.property_map<halfedge_descriptor, Point_2>("h:input_uv");
      if(!given.second)
      {
        std::string why;
        for(const std::string& note : read_notes)
          if(note.find("texture") != std::string::npos || note.find("vt") != std::string::npos) why += "; " + note;
        return fail(input + ": --input-uv: the mesh has no texture coordinates (vt) at every face corner, so there is "
                    "no given map" + why);
      }
      if(read_report.components > 1)
        return fail(input + ": --input-uv: the mesh has " + std::to_string(read_report.components) +
                    " connected components; a given map is reduced on a mesh of one component only");
      given_map = SSP::measure_corner_uv_distortion(sm, given.first);
      have_given_map = true;
      log("given map: theta " + SSP::internal::format_fixed(given_map.theta_stats.mean, 2) + ", " +
          std::to_string(given_map.flipped_faces) + " flipped faces");
      if(given_map.flipped_faces > 0)
        return fail(input + ": --input-uv: the given map has " + std::to_string(given_map.flipped_faces) + " of " +
                    std::to_string(given_map.face_count) + " triangles flipped or degenerate in UV (det J <= 0); the "
                    "start must be locally injective (it is not untangled)");
      const std::string label = shear_weight > 0. ? reg + "+shear" : reg;
      runs.push_back(Run{label, {}});
      SSP::Components_report& cr = runs.back().report;
      cr.components.resize(1);
      SSP::parameterize(sm, corner_uv, SSP::Stage_maps<>().start_uv_map(given.first), options, &cr.components[0]);
      cr.combined = cr.components[0];
      cr.areas.push_back(0.);
      for(auto f : faces(sm))
      {
        const auto h = halfedge(f, sm);
        cr.areas.back() += SSP::Triangle_jacobian(sm.point(source(h, sm)), sm.point(target(h, sm)),
                                                  sm.point(target(next(h, sm), sm))).area();
      }
      return report_and_write(sm, Surface_mesh(), read_report);
    }
    Surface_mesh copy;  // the E_reg-alone run of --compare
    if(compare)
    {
      copy = sm;
      auto uv0 = copy.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
      SSP::Parameterization_options alone = options;
      alone.shear_weight = 0.;
      log(reg + ":");
      runs.push_back(Run{reg, {}});
      SSP::parameterize_each_component(copy, uv0, alone, &runs.back().report);
      const SSP::Parameterization_report& a = runs.back().report.combined;
      if(a.code != SSP::OK) return fail(input + ": " + reg + " alone: " + a.message);
    }
    const std::string label = shear_weight > 0. ? reg + "+shear" : reg;
    if(compare) log(label + ":");
    runs.push_back(Run{label, {}});
    SSP::parameterize_each_component(sm, corner_uv, options, &runs.back().report);
    return report_and_write(sm, copy, read_report);
  }

  // the table and the outputs of the last run
  int report_and_write(Surface_mesh& sm, const Surface_mesh& copy, const SSP::Read_report& read_report)
  {
    std::string message;
    const auto corner_uv = sm.property_map<halfedge_descriptor, Point_2>("h:uv").first;
    const Run& main_run = runs.back();
    const SSP::Parameterization_report& r = main_run.report.combined;
    if(r.code != SSP::OK && r.code != SSP::ERROR_FLIPPED_FACES) return fail(input + ": " + r.message);

    const std::size_t n_components = main_run.report.components.size();
    std::cout << "mesh        " << input << ": " << r.topology.faces << " faces";
    if(n_components > 1) std::cout << " in " << n_components << " components";
    std::cout << ", genus " << r.topology.genus << ", " << r.topology.boundary_loops << " boundary loops\n";
    for(const std::string& note : read_notes) std::cout << "input       " << note << "\n";
    if(have_given_map)
      std::cout << "given map   " << r.field.cones << " cones, " << r.cut.seam_edges << " seam edges (kept), projection residual "
                << std::scientific << std::setprecision(2) << r.start_map.residual << std::fixed << "\n";
    else
      std::cout << "field       " << r.field.cones << " cones, " << r.field.constrained_faces << " faces aligned to features/boundary"
                << (field == "curvature" ? ", curvature-aligned (weight " + SSP::internal::format("%g", curvature_weight) + ")" : std::string())
                << (merge_cones > 0. || r.field.merged_cone_pairs > 0 ? ", " + std::to_string(r.field.merged_cone_pairs) + " nearby cone pairs merged" : std::string())
                << "\n";
    std::cout << "cut         " << r.cut.seam_edges << " seam edges, " << r.seam_wedges << " UV vertices\n";
    if(r.iso_lines.feature_edges > 0)
      std::cout << "iso-lines   " << r.iso_lines.constrained_edges << " of " << r.iso_lines.feature_edges
                << " feature edges (not aligned with the field " << r.iso_lines.misaligned_edges << ", at acute corners "
                << r.iso_lines.corner_conflicts << ", curves released " << r.iso_lines.released_curves
                << ", released for the layout " << r.iso_lines.released_for_layout << ")\n";
    std::cout << "layout      flipped after Poisson " << r.layout.flipped_after_poisson << ", after stiffening "
              << r.layout.flipped_after_stiffening << ", after untangling " << r.layout.flipped_after_untangling
              << (r.wound_vertices > 0 ? "; " + std::to_string(r.wound_vertices) + " wound vertices (angle sums off the cones' by "
                                         "full turns: flip-free but not locally injective there)" : std::string())
              << "\n\n";
    std::cout << "| configuration | theta | tau | k | xi | it | Hess s/it | solve s/it | total s | flipped |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    auto row = [](const std::string& label, const SSP::Parameterization_report& q) {
      const SSP::Newton_iteration_times mean = q.newton_timings.mean();
      std::cout << std::fixed << "| " << label << " | " << std::setprecision(2) << q.distortion.theta_stats.mean
                << " | " << std::setprecision(3) << q.distortion.tau_stats.mean << " | " << q.distortion.k_stats.mean
                << " | " << q.distortion.xi_stats.mean << " | " << q.newton.iterations << " | " << mean.hessian_seconds << " | "
                << mean.solve_seconds << " | " << std::setprecision(2) << q.total_seconds << " | " << q.flipped_faces << " |\n";
    };
    if(have_given_map)
      std::cout << std::fixed << "| given map | " << std::setprecision(2) << given_map.theta_stats.mean << " | "
                << std::setprecision(3) << given_map.tau_stats.mean << " | " << given_map.k_stats.mean << " | "
                << given_map.xi_stats.mean << " | - | - | - | - | " << given_map.flipped_faces << " |\n";
    for(const Run& run : runs)
    {
      row(run.label, run.report.combined);
      if(run.report.components.size() > 1)
        for(std::size_t c = 0; c < run.report.components.size(); ++c)
          row(run.label + " component " + std::to_string(c + 1), run.report.components[c]);
    }
    std::cout << "\nstopped     " << (r.newton.stop_reason[0] ? r.newton.stop_reason : "(no optimization)") << "\n";
    std::cout << "seam residual " << std::scientific << std::setprecision(2) << r.seam_residual << std::fixed
              << ", times: field " << std::setprecision(3) << r.field_seconds << " s, cut " << r.cut_seconds
              << " s, space " << r.space_seconds << " s, layout " << r.layout_seconds << " s, Newton "
              << r.optimization_seconds << " s\n";
    if(r.code != SSP::OK) return fail(input + ": " + r.message);

    if(!output.empty())
    {
      const auto seam = sm.property_map<edge_descriptor, bool>("e:on_seam").first;
      if(SSP::write_obj_with_uv(output, sm, sm.points(), [&](halfedge_descriptor h) { return get(corner_uv, h); },
                                seam, &read_report, &message) != SSP::OK)
        return fail("-o " + output + ": " + message);
      written.push_back(output);
      std::cout << "wrote " << output << "\n";
    }
    if(!quads_obj.empty())
    {
      SSP::Quad_mesh_output quads;
      Surface_mesh quad_mesh;
      quads.grid = SSP::quad_mesh_from_seamless_map(sm, corner_uv, quad_mesh, quad_options, &quads.extraction);
      if(quads.grid.ok) quads.quality = SSP::quad_quality(quad_mesh);
      quad_result = quads;
      std::cout << quads.summary();
      if(!quads.grid.ok) return fail("--quads " + quads_obj + ": " + quads.grid.message);
      if(SSP::write_quad_mesh_obj(quads_obj, quad_mesh, &message) != SSP::OK) return fail("--quads " + quads_obj + ": " + message);
      written.push_back(quads_obj);
      std::cout << "wrote " << quads_obj << "\n";
      if(!quads_png.empty())
      {
        log("quad mesh picture");
        SSP::Figure_options fo;
        fo.width = fo.height = image_size;
        fo.feature_color = SSP::Rgb(20, 20, 20);
        fo.feature_line_width = 1.;
        const SSP::Render_mesh rq = SSP::make_quad_render_mesh(quad_mesh);
        fo.view = SSP::Orthographic_view::fitting(rq);
        if(!view.empty())  // as the other pictures
        {
          const Eigen::Vector3d d(view[0], view[1], view[2]);
          const Eigen::Vector3d up = view.size() == 6 ? Eigen::Vector3d(view[3], view[4], view[5]) : fo.view->up;
          fo.view = SSP::Orthographic_view::looking_along(d, up, fo.view->center);
        }
        if(SSP::write_png(quads_png, SSP::render_quad_mesh(rq, fo), &message) != SSP::OK) return fail("--quads-png " + quads_png + ": " + message);
        written.push_back(quads_png);
        std::cout << "wrote " << quads_png << "\n";
      }
    }
    if(!checkerboard_png.empty() || !theta_png.empty() || !layout_png.empty() || !figure_png.empty())
    {
      const std::string error = write_pictures(sm, copy);
      if(!error.empty()) return fail(error);
    }
    if(!json.empty())
    {
      if(SSP::write_text_file(json, json_text(""), &message) != SSP::OK) return fail("--json " + json + ": " + message);
      std::cout << "wrote " << json << "\n";
    }
    return EXIT_SUCCESS;
  }

  // the pictures; returns an error sentence or ""
  std::string write_pictures(const Surface_mesh& sm, const Surface_mesh& copy)
  {
    log("pictures");
    SSP::Figure_options fo;
    fo.width = fo.height = image_size;
    auto render_mesh_of = [this](const Surface_mesh& mesh) {
      const auto uv = mesh.property_map<halfedge_descriptor, Point_2>("h:uv").first;
      const auto cones = mesh.property_map<Surface_mesh::Vertex_index, int>("v:cone_index").first;
      SSP::Render_mesh r = SSP::make_render_mesh(mesh, uv, cones);
      // with --features iso the feature curves are drawn (they are iso-lines: paper Figs. 9-10)
      const auto sharp = mesh.property_map<Surface_mesh::Edge_index, bool>("e:sharp");
      if(features == "iso" && sharp.second) SSP::set_feature_edges(r, mesh, sharp.first);
      return r;
    };
    const SSP::Render_mesh rm = render_mesh_of(sm);
    fo.view = SSP::Orthographic_view::fitting(rm);
    if(!view.empty())
    {
      const Eigen::Vector3d d(view[0], view[1], view[2]);
      const Eigen::Vector3d up = view.size() == 6 ? Eigen::Vector3d(view[3], view[4], view[5]) : fo.view->up;
      fo.view = SSP::Orthographic_view::looking_along(d, up, fo.view->center);
    }
    std::string message;
    // the checkerboard and the theta map are drawn once, for their files and for the figure
    SSP::Rgb_image checkerboard, theta_map;
    const bool figure_of_one_map = !figure_png.empty() && !compare;
    if(!checkerboard_png.empty() || figure_of_one_map) checkerboard = SSP::render_checkerboard(rm, fo);
    if(!theta_png.empty() || figure_of_one_map) theta_map = SSP::render_theta_map(rm, fo);
    auto write = [&](const std::string& file, const SSP::Rgb_image& image) {
      if(file.empty()) return true;
      if(SSP::write_png(file, image, &message) != SSP::OK) return false;
      written.push_back(file);
      std::cout << "wrote " << file << "\n";
      return true;
    };
    if(!write(checkerboard_png, checkerboard)) return checkerboard_png + ": " + message;
    if(!write(theta_png, theta_map)) return theta_png + ": " + message;
    if(!layout_png.empty() && !write(layout_png, SSP::render_uv_layout(rm, fo))) return layout_png + ": " + message;
    if(!figure_png.empty())
    {
      auto caption = [](const Run& run) {
        const auto& d = run.report.combined.distortion;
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
        figure = SSP::side_by_side({checkerboard, theta_map}, {caption(runs.back()), {"THETA PER FACE (DEGREES)"}});
      if(!write(figure_png, figure)) return figure_png + ": " + message;
    }
    return "";
  }
};

int main(int argc, char** argv)
{
  // freed Hessians and factors are kept for the next allocation (horse.ply 11.2 -> 9.1 s)
  SSP::reuse_freed_memory();
  for(int i = 1; i < argc; ++i)
    if(std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help")
    {
      usage(std::cout);
      return EXIT_SUCCESS;
    }
  Program program;
  try
  {
    program.parse(argc, argv);
  }
  catch(const ssp_cli::Usage_error& e)
  {
    std::cerr << "error: " << e.what() << "\n(ssp_parameterize --help lists the options)\n";
    return 2;
  }
  try
  {
    return program.run();
  }
  catch(const std::bad_alloc&)
  {
    return program.fail("out of memory");
  }
  catch(const std::exception& e)
  {
    return program.fail(std::string("unexpected failure: ") + e.what());
  }
}
