// The cost of a communication step with the interaction ports, in the simulation core (what the
// FMU's doStep runs, without the FMI layer): the body holds a load in its hands that a partner
// changes at every step (a box's grip wrench, 25 N per hand with a 5 Hz ripple), stepped at 1,
// 2, 5 and 10 ms, against the same steps with the wrench held constant and with no partner.
// Prints, per step size: microseconds per step, seconds of wall time per simulated second, the
// real-time factor, and CVODE's steps and right-hand sides per simulated second.
//
//   vh_interaction_benchmark [URDF] [--seconds S]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "simulation/cosimulation.hpp"

namespace {

enum class Partner { kNone, kConstant, kChanging };

const char* partnerName(Partner p) {
  switch (p) {
    case Partner::kNone:
      return "no partner";
    case Partner::kConstant:
      return "constant wrench";
    case Partner::kChanging:
      return "changing every step";
  }
  return "";
}

struct Figures {
  double wall = 0.0;  // s
  long steps = 0, cvode_steps = 0, rhs = 0;
};

Figures run(const vh::CoSimulationSettings& settings, Partner partner, double h, double seconds) {
  vh::CoSimulation sim(settings);
  vh::CoSimulationInputs inputs = sim.inputs();
  const long steps = std::lround(seconds / h);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * h;
    if (partner != Partner::kNone) {
      const double ripple = partner == Partner::kChanging ? 2.0 * std::sin(2 * M_PI * 5.0 * t) : 0;
      inputs.interaction.lhand[2] = -25.0 + ripple;
      inputs.interaction.rhand[2] = -25.0 - ripple;
      sim.setInputs(inputs);
    }
    if (!sim.advanceTo(static_cast<double>(k + 1) * h).ok) {
      std::fprintf(stderr, "vh_interaction_benchmark: the step at t = %g s failed\n", t);
      break;
    }
    (void)sim.outputs();  // a master reads the motion outputs after every step
  }
  Figures f;
  f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.steps = steps;
  f.cvode_steps = sim.loop().plant().stats().steps;
  f.rhs = sim.loop().plant().stats().rhs_evaluations;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  vh::CoSimulationSettings settings;
  settings.urdf_path = VH_DEFAULT_URDF;
  settings.control.interaction_feedforward = true;
  double seconds = 2.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = std::stod(argv[++i]);
    } else if (argv[i][0] != '-') {
      settings.urdf_path = argv[i];
    } else {
      std::fprintf(stderr, "usage: vh_interaction_benchmark [URDF] [--seconds S]\n");
      return 2;
    }
  }
  try {
    std::printf("the body holding 25 N in each hand (feedforward on), %g s per run\n", seconds);
    std::printf("%8s  %-21s %10s %12s %9s %12s %10s\n", "step", "partner", "us/step",
                "s wall/sim s", "x real", "CVODE st/s", "rhs/s");
    for (double h : {0.001, 0.002, 0.005, 0.01}) {
      for (Partner p : {Partner::kNone, Partner::kConstant, Partner::kChanging}) {
        const Figures f = run(settings, p, h, seconds);
        std::printf("%6.0f ms  %-21s %10.1f %12.4f %9.1f %12.0f %10.0f\n", h * 1e3, partnerName(p),
                    1e6 * f.wall / static_cast<double>(f.steps), f.wall / seconds, seconds / f.wall,
                    static_cast<double>(f.cvode_steps) / seconds,
                    static_cast<double>(f.rhs) / seconds);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vh_interaction_benchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
