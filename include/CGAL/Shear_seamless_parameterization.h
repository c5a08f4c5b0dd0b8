// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_H

/// \file Shear_seamless_parameterization.h
/// The umbrella header: includes every public header of the package.

#include <CGAL/Shear_seamless_parameterization/Build_configuration.h>
#include <CGAL/Shear_seamless_parameterization/Error_code.h>
#include <CGAL/Shear_seamless_parameterization/check_input.h>
#include <CGAL/Shear_seamless_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Shear_seamless_parameterization/IO/write_obj_with_uv.h>
#include <CGAL/Shear_seamless_parameterization/Triangle_jacobian.h>
#include <CGAL/Shear_seamless_parameterization/distortion.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Energy_element.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/MIPS_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Shear_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Frame_alignment_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Scaled_jacobian_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Smoothness_energy.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Weighted_sum.h>
#include <CGAL/Shear_seamless_parameterization/Cross_field.h>
#include <CGAL/Shear_seamless_parameterization/Cross_field_with_cones.h>
#include <CGAL/Shear_seamless_parameterization/Cut_graph.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_space.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_problem.h>
#include <CGAL/Shear_seamless_parameterization/Fixed_pattern_assembler.h>
#include <CGAL/Shear_seamless_parameterization/Seamless_objective.h>
#include <CGAL/Shear_seamless_parameterization/Line_search.h>
#include <CGAL/Shear_seamless_parameterization/Layout_check.h>
#include <CGAL/Shear_seamless_parameterization/Jacobian_invariants.h>
#include <CGAL/Shear_seamless_parameterization/Newton_visitor.h>
#include <CGAL/Shear_seamless_parameterization/Linear_solver_traits.h>
#include <CGAL/Shear_seamless_parameterization/Newton_optimizer.h>
#include <CGAL/Shear_seamless_parameterization/Initial_layout.h>
#include <CGAL/Shear_seamless_parameterization/Energies/Untangling_energy.h>
#include <CGAL/Shear_seamless_parameterization/Stage_maps.h>
#include <CGAL/Shear_seamless_parameterization/Parameterization_options.h>
#include <CGAL/Shear_seamless_parameterization/Shear_seamless_parameterizer_3.h>
#include <CGAL/Shear_seamless_parameterization/parameterize.h>
#include <CGAL/Shear_seamless_parameterization/Map_from_corner_uv.h>

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_H
