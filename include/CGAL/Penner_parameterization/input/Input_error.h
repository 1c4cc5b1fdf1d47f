// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_INPUT_ERROR_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// is thrown when an input file (mesh, feature list, cones) cannot be used. `what()` is a single line
/// that names the problem and, where there is one, the first offending element; the tool prints it and
/// exits with status 2.
class Input_error : public std::runtime_error
{
public:
  explicit Input_error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_INPUT_ERROR_H
