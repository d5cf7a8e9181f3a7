// Writes modelDescription.xml from the FMU's variable table, with the start values of the
// body in the given URDF (the one packed into the FMU's resources).
//
//   vh_write_model_description URDF OUTPUT.xml
#include <cstdio>
#include <exception>
#include <fstream>

#include "fmu/variable_table.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s URDF OUTPUT.xml\n", argv[0]);
    return 2;
  }
  try {
    vh::CoSimulationSettings settings;
    settings.urdf_path = argv[1];
    const vh::CoSimulation simulation(settings);
    const std::string xml =
        vh::fmu::modelDescriptionXml(vh::fmu::defaultValues(settings.urdf_path, simulation));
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
