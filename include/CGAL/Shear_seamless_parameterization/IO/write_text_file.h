// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_TEXT_FILE_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_TEXT_FILE_H

#include <CGAL/Shear_seamless_parameterization/Error_code.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationIO
/// writes `content` to `filename` through `filename + ".tmp"` and a rename, so that on failure
/// no output file (and no half-written one) is left behind (statistics as JSON, CSV, Markdown).
/// \return `OK` or `ERROR_CANNOT_WRITE_FILE`
inline Error_code write_text_file(const std::string& filename, const std::string& content)
{
  const std::string tmp = filename + ".tmp";
  {
    std::ofstream out(tmp);
    if(!(out << content) || !out.flush())
    {
      out.close();
      std::remove(tmp.c_str());
      return ERROR_CANNOT_WRITE_FILE;
    }
  }
  if(std::rename(tmp.c_str(), filename.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    return ERROR_CANNOT_WRITE_FILE;
  }
  return OK;
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_IO_WRITE_TEXT_FILE_H
