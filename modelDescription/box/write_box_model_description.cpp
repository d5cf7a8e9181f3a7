// Writes the Box FMU's modelDescription.xml from its variable table (fmu/box/box_variables.cpp):
// FMI 2.0's with --fmi2, FMI 3.0's with --fmi3.
//
//   vh_write_box_model_description --fmi2|--fmi3 OUTPUT.xml
#include <cstdio>
#include <fstream>
#include <string>

#include "fmu/box/box_variables.hpp"

int main(int argc, char** argv) {
  const std::string flag = argc == 3 ? argv[1] : "";
  if (flag != "--fmi2" && flag != "--fmi3") {
    std::fprintf(stderr, "usage: %s --fmi2|--fmi3 OUTPUT.xml\n", argv[0]);
    return 2;
  }
  std::ofstream out(argv[2], std::ios::binary);
  out << vh::fmu::box::modelDescriptionXml(flag == "--fmi3" ? 3 : 2);
  if (!out) {
    std::fprintf(stderr, "%s: cannot write %s\n", argv[0], argv[2]);
    return 1;
  }
  return 0;
}
