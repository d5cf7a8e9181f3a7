// vh_fmi_fuzzer: random FMI 2.0 or FMI 3.0 call sequences against VirtualHuman's FMI functions
// (or the box's, through its binary), each in a
// forked child with a time limit, checked by a state-machine oracle built from the FMU's
// modelDescription.xml. See tests/fuzz/README.md; tests/fuzz/run is the way to call it.
#include <sys/stat.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fmi3_functions.hpp"
#include "fmi_functions.hpp"
#include "model_description.hpp"
#include "runner.hpp"
#include "session.hpp"
#include "urdf_files.hpp"

#if defined(__SANITIZE_ADDRESS__)
// A child that reads /dev/zero as a URDF must not take the machine's memory: ASan stops it at
// 3 GB of resident memory (a crash, with its report). The environment's ASAN_OPTIONS add to this.
extern "C" const char* __asan_default_options() {
  return "hard_rss_limit_mb=3072";
}
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

namespace {

void usage() {
  std::puts(
      "usage: vh_fmi_fuzzer --model-description FILE --resources DIR [options]\n"
      "  --sequences N     how many sequences (default 100; 1 with --seed alone)\n"
      "  --seed S          the first sequence's seed (default 1); sequence k has seed S + k\n"
      "  --jobs J          children at once (default 1)\n"
      "  --timeout T       seconds per sequence before it counts as a hang (default 20; 120\n"
      "                    under ASan + UBSan, which make a sequence about 30 times slower)\n"
      "  --verbose         print every call with its arguments and status, and the FMU's log\n"
      "  --stats           print how many calls of each function returned each status\n"
      "  --binary FILE     call the functions of this shared library (the packed FMU's\n"
      "                    binaries/linux64/VirtualHuman.so) instead of the linked ones\n"
      "  --fmi3            the FMI 3.0 functions (the model description must be FMI 3.0's)\n"
      "  --out DIR         stderr of failing children and findings.txt (default fuzz-out)\n"
      "  --replay CMD      the command printed to replay a seed (default: this one)");
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_description, resources, binary, out = "fuzz-out", replay;
  vh::fuzz::RunOptions options;
  bool sequences_given = false, seed_given = false, timeout_given = false, verbose = false;
  bool fmi3 = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (arg == "--model-description") {
      model_description = value();
    } else if (arg == "--resources") {
      resources = value();
    } else if (arg == "--sequences") {
      options.sequences = std::atol(value().c_str());
      sequences_given = true;
    } else if (arg == "--seed") {
      options.seed = std::strtoull(value().c_str(), nullptr, 10);
      seed_given = true;
    } else if (arg == "--jobs") {
      options.jobs = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--timeout") {
      options.timeout = std::atof(value().c_str());
      timeout_given = true;
    } else if (arg == "--verbose") {
      verbose = true;
    } else if (arg == "--stats") {
      options.statistics = true;
    } else if (arg == "--fmi3") {
      fmi3 = true;
    } else if (arg == "--binary") {
      binary = value();
    } else if (arg == "--out") {
      out = value();
    } else if (arg == "--replay") {
      replay = value();
    } else if (arg == "--help" || arg == "-h") {
      usage();
      return 0;
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      usage();
      return 2;
    }
  }
  if (model_description.empty() || resources.empty()) {
    usage();
    return 2;
  }
  if (seed_given && !sequences_given) options.sequences = 1;
  // Sequences run about 30 times slower under ASan + UBSan: the same hang is a longer wait.
  if (!timeout_given && kSanitized) options.timeout *= 6.0;
  try {
    vh::fuzz::Context context;
    context.md = vh::fuzz::readModelDescription(model_description);
    context.resources_directory = absolute(resources);
    context.verbose = verbose;
    if (context.md.fmi3 != fmi3)
      throw std::runtime_error(
          model_description + " is " + (context.md.fmi3 ? "FMI 3.0" : "FMI 2.0") +
          "'s, but the functions asked for are " + (fmi3 ? "FMI 3.0" : "FMI 2.0") + "'s (--fmi3)");
    context.fmi3_interface = fmi3;
    if (fmi3)
      context.fmi3 =
          binary.empty() ? vh::fuzz::linkedFunctions3() : vh::fuzz::loadedFunctions3(binary);
    else
      context.fmi =
          binary.empty() ? vh::fuzz::linkedFunctions() : vh::fuzz::loadedFunctions(binary);
    std::filesystem::create_directories(out);
    options.out_directory = absolute(out);
    if (replay.empty()) {
      replay = std::string(argv[0]) + " --model-description " + absolute(model_description) +
               " --resources " + context.resources_directory +
               (binary.empty() ? "" : " --binary " + absolute(binary)) + (fmi3 ? " --fmi3" : "");
    }
    options.replay = replay;
    // Without ASan (which reserves terabytes of address space), 4 GB of address space each.
    options.memory_limit = kSanitized ? 0 : std::size_t{4} << 30;
    context.urdf_files = vh::fuzz::makeUrdfFiles(context.resources_directory);
    std::printf(
        "fuzzing %s (FMI %s, %s), %zu variables, seeds %llu.., %ld sequences, %d jobs, %.0f s "
        "per sequence%s\n",
        binary.empty() ? "the linked FMI functions" : binary.c_str(), fmi3 ? "3.0" : "2.0",
        kSanitized ? "ASan+UBSan" : "no sanitizer", context.md.variables.size(),
        static_cast<unsigned long long>(options.seed), options.sequences, options.jobs,
        options.timeout, verbose ? ", verbose" : "");
    const int code = vh::fuzz::runSequences(context, options);
    vh::fuzz::removeUrdfFiles(context.urdf_files);
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vh_fmi_fuzzer: %s\n", e.what());
    return 2;
  }
}
