// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs a fuzz target of fuzz_inputs.h on every file of a corpus folder, without libFuzzer, so that the
// committed corpus (and every finding added to it as a regression) is checked by ctest under any
// compiler and under the sanitizers of the CI. Usage: penner_fuzz_corpus TARGET FOLDER
#include "fuzz_inputs.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char** argv)
{
  if (argc != 3) {
    std::cerr << "usage: penner_fuzz_corpus mesh_reader|feature_file|cones_file|field_file FOLDER\n";
    return 1;
  }
  const std::string target = argv[1];
  const penner_fuzz::Target run = penner_fuzz::target_by_name(target);
  if (!run) {
    std::cerr << "unknown target '" << target << "'\n";
    return 1;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(argv[2]))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "no corpus in " << argv[2] << "\n";
    return 1;
  }
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << target << ": " << files.size() << " corpus inputs ran, " << penner_fuzz::accepted() << " read without error\n";
  if (penner_fuzz::accepted() == 0) {
    std::cerr << "no valid input in the corpus was read\n";
    return 1;
  }
  return 0;
}
