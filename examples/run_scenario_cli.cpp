// Runs one of the paper's scenarios in closed loop and writes its time series as CSV.
//
//   vh_run_scenario front|right|ground|palm|upright [--no-constraint] [--duration S]
//                   [--out FILE] [--record-qp FILE] [--urdf FILE] [--rtol R] [--atol A]
//                   [--qp-solver active-set|slsqp] [--levels paper|extended]
//
// --levels extended: the scenario's own task levels, beyond the paper's (palm: the hands'
// orientations in the bound; upright: CoM > waist > hands); paper (the default): the paper's two
// levels.
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "multibody/urdf_loader.hpp"
#include "simulation/scenario.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || !vh::scenarioFromName(argv[1])) {
    std::fprintf(stderr,
                 "usage: %s front|right|ground|palm|upright [--no-constraint] [--duration S] "
                 "[--out FILE] [--record-qp FILE] [--urdf FILE] [--rtol R] [--atol A] "
                 "[--qp-solver active-set|slsqp] [--levels paper|extended]\n",
                 argv[0]);
    return 2;
  }
  vh::ScenarioOptions options;
  options.scenario = *vh::scenarioFromName(argv[1]);
  std::string out_path, qp_path, urdf = VH_DEFAULT_URDF;
  vh::PlantSimulatorOptions integration;
  bool extended_levels = false;
  vh::QpEngine qp_engine = vh::ControllerParameters().qp_engine;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--no-constraint") {
      options.constraint = false;
    } else if (arg == "--duration" && has_value) {
      options.duration = std::stod(argv[++i]);
    } else if (arg == "--out" && has_value) {
      out_path = argv[++i];
    } else if (arg == "--record-qp" && has_value) {
      qp_path = argv[++i];
    } else if (arg == "--urdf" && has_value) {
      urdf = argv[++i];
    } else if (arg == "--rtol" && has_value) {
      integration.integrator.rtol = std::stod(argv[++i]);
    } else if (arg == "--atol" && has_value) {
      integration.integrator.atol = std::stod(argv[++i]);
    } else if (arg == "--qp-solver" && has_value) {
      const std::string name = argv[++i];
      if (!vh::qpEngineFromName(name, qp_engine)) {
        std::fprintf(stderr, "%s: --qp-solver '%s': expected active-set or slsqp\n", argv[0],
                     name.c_str());
        return 2;
      }
    } else if (arg == "--levels" && has_value) {
      const std::string name = argv[++i];
      if (name != "paper" && name != "extended") {
        std::fprintf(stderr, "%s: --levels '%s': expected paper or extended\n", argv[0],
                     name.c_str());
        return 2;
      }
      extended_levels = name == "extended";
    } else {
      std::fprintf(stderr, "%s: unknown or incomplete option '%s'\n", argv[0], arg.c_str());
      return 2;
    }
  }
  try {
    const vh::Plant plant(vh::loadUrdfModel(urdf), vh::PlantParameters());
    vh::ControllerParameters control =
        vh::scenarioControllerParameters(options.scenario, extended_levels);
    control.qp_engine = qp_engine;
    vh::ClosedLoop loop(plant, control, integration);
    std::ofstream qp_file;
    if (!qp_path.empty()) {
      qp_file.open(qp_path, std::ios::binary);
      options.qp_record = &qp_file;
    }
    const vh::ScenarioResult result = vh::runScenario(loop, options);
    if (out_path.empty()) {
      vh::writeScenarioCsv(result, std::cout);
    } else {
      std::ofstream out(out_path);
      vh::writeScenarioCsv(result, out);
    }
    if (!result.ok) {
      std::fprintf(stderr, "%s: integration failed: %s\n", argv[0], result.message.c_str());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}
