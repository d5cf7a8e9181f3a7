/* A host in C (no C++ runtime in the process) that loads the FMU's shared library, runs one
 * instance through instantiate, setupExperiment, enter/exitInitializationMode, one doStep,
 * terminate and freeInstance, and unloads the library again, COUNT times:
 *
 *     vh_load_loop LIBRARY RESOURCE_URI GUID COUNT
 *
 * With the library loaded it checks that no C++ runtime came along (libstdc++ or libgcc_s in
 * /proc/self/maps); after each dlclose, that the library is gone from the process (dlopen with
 * RTLD_NOLOAD), so that every iteration is a fresh load. tests/python/test_fmu_binaries.py runs it
 * under valgrind to count the bytes each load loses. Exit status 0 when every check and call
 * succeeded. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu/fmi2/fmi2_abi.h"

typedef fmi2Component (*InstantiateFn)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                       const fmi2CallbackFunctions*, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstanceFn)(fmi2Component);
typedef fmi2Status (*SetupExperimentFn)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                        fmi2Real);
typedef fmi2Status (*ComponentFn)(fmi2Component);
typedef fmi2Status (*DoStepFn)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

static void logger(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
  (void)environment;
  if (status == fmi2OK) return;
  fprintf(stderr, "%s [%d] %s: %s\n", instance, (int)status, category, message);
}

/* dlsym's object pointer into a function pointer without the cast ISO C leaves undefined. */
static int symbol(void* library, const char* name, void* function, size_t size) {
  void* address = dlsym(library, name);
  if (!address) {
    fprintf(stderr, "vh_load_loop: %s: %s\n", name, dlerror());
    return 0;
  }
  memcpy(function, &address, size);
  return 1;
}

#define SYMBOL(library, name, variable) symbol(library, name, &variable, sizeof variable)

/* 1 when no C++ runtime is mapped into the process. */
static int no_cxx_runtime(void) {
  FILE* maps = fopen("/proc/self/maps", "r");
  if (!maps) return 1; /* nothing to check against */
  char line[4096];
  int clean = 1;
  while (fgets(line, sizeof line, maps))
    if (strstr(line, "libstdc++") || strstr(line, "libgcc_s")) {
      fprintf(stderr, "vh_load_loop: a C++ runtime is loaded: %s", line);
      clean = 0;
      break;
    }
  fclose(maps);
  return clean;
}

static int cycle(const char* path, const char* resources, const char* guid, int index) {
  void* library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    fprintf(stderr, "vh_load_loop: %s\n", dlerror());
    return 0;
  }
  InstantiateFn instantiate;
  FreeInstanceFn free_instance;
  SetupExperimentFn setup_experiment;
  ComponentFn enter_initialization, exit_initialization, terminate;
  DoStepFn do_step;
  int ok = no_cxx_runtime() && SYMBOL(library, "fmi2Instantiate", instantiate) &&
           SYMBOL(library, "fmi2FreeInstance", free_instance) &&
           SYMBOL(library, "fmi2SetupExperiment", setup_experiment) &&
           SYMBOL(library, "fmi2EnterInitializationMode", enter_initialization) &&
           SYMBOL(library, "fmi2ExitInitializationMode", exit_initialization) &&
           SYMBOL(library, "fmi2DoStep", do_step) && SYMBOL(library, "fmi2Terminate", terminate);
  if (ok) {
    const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    char name[32];
    snprintf(name, sizeof name, "loop%d", index);
    fmi2Component c =
        instantiate(name, fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c) {
      fprintf(stderr, "vh_load_loop: fmi2Instantiate failed\n");
      ok = 0;
    } else {
      ok = setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
           enter_initialization(c) == fmi2OK && exit_initialization(c) == fmi2OK &&
           do_step(c, 0.0, 0.01, fmi2True) == fmi2OK && terminate(c) == fmi2OK;
      if (!ok) fprintf(stderr, "vh_load_loop: an FMI call failed in iteration %d\n", index);
      free_instance(c);
    }
  }
  if (dlclose(library) != 0) {
    fprintf(stderr, "vh_load_loop: dlclose: %s\n", dlerror());
    return 0;
  }
  void* still = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  if (still) {
    fprintf(stderr, "vh_load_loop: %s is still loaded after dlclose\n", path);
    dlclose(still);
    return 0;
  }
  return ok;
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: vh_load_loop LIBRARY RESOURCE_URI GUID COUNT\n");
    return 2;
  }
  const int count = atoi(argv[4]);
  for (int i = 0; i < count; ++i)
    if (!cycle(argv[1], argv[2], argv[3], i)) return 1;
  printf("vh_load_loop: %d loads and unloads\n", count);
  return 0;
}
