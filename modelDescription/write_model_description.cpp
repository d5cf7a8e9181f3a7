// Writes modelDescription.xml from the FMU's variable table, with the start values of the
// body in the given URDF (the one packed into the FMU's resources): FMI 2.0's, or with --fmi3
// FMI 3.0's.
//
//   vh_write_model_description [--fmi3] URDF OUTPUT.xml
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include "fmu/variable_table.hpp"

int main(int argc, char** argv) {
  const bool fmi3 = argc == 4 && std::string(argv[1]) == "--fmi3";
  if (fmi3) {
    --argc;
    ++argv;
  }
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s [--fmi3] URDF OUTPUT.xml\n", argv[0]);
    return 2;
  }
  try {
    vh::CoSimulationSettings settings;
    settings.urdf_path = argv[1];
    const vh::CoSimulation simulation(settings);
    const vh::fmu::FmuValues start = vh::fmu::defaultValues(settings.urdf_path, simulation);
    const std::string xml =
        fmi3 ? vh::fmu::modelDescriptionXml3(start) : vh::fmu::modelDescriptionXml(start);
    std::ofstream out(argv[2], std::ios::binary);
    out << xml;
    if (!out) {
      std::fprintf(stderr, "%s: cannot write %s\n", argv[0], argv[2]);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
