// The files the fuzzer names in model.urdf: the FMU's own URDF and copies of it (accepted), and
// paths the FMU must refuse at fmi2SetString (missing, a directory, /dev/zero, a FIFO, a
// 100 MB file, links to those), made once per run in a temporary directory; plus randomly
// damaged copies of the URDF, made per sequence (accepted or not: the oracle does not know).
#pragma once

#include <string>
#include <vector>

#include "prng.hpp"

namespace vh::fuzz {

struct UrdfFiles {
  std::string directory;  // the temporary directory; removed by removeUrdfFiles
  std::string original;   // the URDF in the FMU's resources
  std::string original_text;
  std::vector<std::string> same_body;  // readable copies and links of the original
  std::vector<std::string> refused;    // what fmi2SetString must refuse
  // Readable files that are no URDF (empty, /proc files of size 0): accepted or refused by
  // fmi2SetString, and if accepted, refused by fmi2ExitInitializationMode.
  std::vector<std::string> not_urdf;
};

// Throws std::runtime_error if the directory or a file cannot be made.
UrdfFiles makeUrdfFiles(const std::string& resources_directory);
void removeUrdfFiles(const UrdfFiles& files);

// Writes a damaged copy of the original (bits flipped, ranges deleted, duplicated or
// overwritten, numbers replaced by odd ones, truncated) as `name` in the directory and returns
// its path. No larger than 1.5 times the original.
std::string writeDamagedUrdf(const UrdfFiles& files, Prng& prng, const std::string& name);

}  // namespace vh::fuzz
