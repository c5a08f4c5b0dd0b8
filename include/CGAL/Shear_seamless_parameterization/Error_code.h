// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ERROR_CODE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ERROR_CODE_H

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationEnums
/// The result of the package's algorithms. `get_error_message()` gives its text.
enum Error_code
{
  OK = 0,                            ///< success
  ERROR_CANNOT_READ_FILE,            ///< the file does not exist or cannot be parsed
  ERROR_EMPTY_MESH,                  ///< no face
  ERROR_NON_TRIANGLE_FACE,           ///< a face is not a triangle
  ERROR_NON_MANIFOLD_EDGE,           ///< an edge has more than two incident faces
  ERROR_NON_MANIFOLD_VERTEX,         ///< the faces around a vertex do not form one fan
  ERROR_INCONSISTENT_ORIENTATION,    ///< two neighbouring faces have opposite orientations
  ERROR_DEGENERATE_FACE,             ///< a face has (numerically) zero area or a repeated vertex
  ERROR_MULTIPLE_COMPONENTS,         ///< the mesh has more than one connected component
  ERROR_NOT_A_TOPOLOGICAL_DISK,      ///< a disk was expected (one boundary loop, genus 0)
  ERROR_SOLVER_FAILED,               ///< a sparse factorization or solve failed
  ERROR_FLIPPED_FACES,               ///< the map has faces with non-positive Jacobian determinant
  ERROR_CANNOT_WRITE_FILE,           ///< an output file could not be written
  ERROR_WRONG_PARAMETER,             ///< a parameter is out of its range
  ERROR_INVALID_CONES,               ///< given cone indices break Poincare-Hopf (sum != 4 chi) or are unrealizable
  ERROR_INVALID_CUT,                 ///< given seams do not cut the mesh into one disk through every cone
  ERROR_INVALID_FIELD,               ///< a given field (frame angles, matchings) is not finite or inconsistent
  ERROR_INVALID_START_MAP,           ///< a given start map is not seamless, not finite or has flipped faces
  ERROR_CANCELLED                    ///< a visitor asked to stop
};

/// \ingroup PkgShearSeamlessParameterizationEnums
/// returns the message of an error code (never a null pointer).
inline const char* get_error_message(int code)
{
  static const char* const messages[] = {
    "Success",
    "Cannot read the input file",
    "The mesh has no face",
    "The mesh has a face that is not a triangle",
    "The mesh has an edge with more than two incident faces (non-manifold edge)",
    "The mesh has a non-manifold vertex",
    "Neighbouring faces of the mesh have inconsistent orientations",
    "The mesh has a degenerate face (zero area or repeated vertex)",
    "The mesh has more than one connected component",
    "The mesh is not a topological disk",
    "A sparse linear solve failed",
    "The map has flipped (inverted or degenerate) faces",
    "Cannot write the output file",
    "A parameter is out of range",
    "The given cone indices are inconsistent (their sum must be 4 times the Euler characteristic)",
    "The given seams do not cut the mesh into one topological disk through every cone",
    "The given cross field (frame angles or matchings) is not finite or inconsistent",
    "The given start map is not seamless, not finite or has flipped faces",
    "Cancelled"};
  static_assert(sizeof(messages) / sizeof(messages[0]) == ERROR_CANCELLED + 1,
                "the message table must have one entry per Error_code");
  if(code < 0 || code > ERROR_CANCELLED) return "Unknown error";
  return messages[code];
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_ERROR_CODE_H
