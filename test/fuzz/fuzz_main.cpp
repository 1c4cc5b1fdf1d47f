// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The libFuzzer driver of the targets of fuzz_inputs.h. One binary serves them all (the environment
// variable PENNER_FUZZ_TARGET names the target), so that the sanitized build compiles the package's
// readers once rather than once per target. Run by scripts/fuzz.sh.
#include "fuzz_inputs.h"

#include <cstdio>
#include <cstdlib>

namespace {
penner_fuzz::Target target = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  const char* name = std::getenv("PENNER_FUZZ_TARGET");
  target = penner_fuzz::target_by_name(name ? name : "");
  if (!target) {
    std::fprintf(stderr, "penner_fuzz: set PENNER_FUZZ_TARGET to mesh_reader, feature_file, cones_file or field_file\n");
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return target(data, size);
}
