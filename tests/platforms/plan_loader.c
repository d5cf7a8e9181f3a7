/* A small FMI co-simulation loader, built for each target platform with that platform's
 * toolchain (tests/platforms/CMakeLists.txt), so that an FMU binary runs where it would run for a
 * user: under wine, under qemu-aarch64, in an old Debian root. It reads a plan (a text file) of
 * what to load, set, step and print, so that the test (tests/python/test_platforms.py) decides
 * the scenario from the model description, and prints the outputs after every step as CSV:
 *
 *   version 2|3            FMI version of the binary
 *   binary PATH            the shared library (.so or .dll)
 *   resources TEXT         FMI 2.0: the resource URI; FMI 3.0: the resource directory
 *   token TEXT             the GUID (FMI 2.0) or instantiation token (FMI 3.0)
 *   real VR VALUE          a Float64 set in initialization mode (one per line)
 *   boolean VR 0|1         a Boolean set in initialization mode
 *   output VR              a Float64 printed after each step (one per line, in order)
 *   step SIZE COUNT        the communication step and how many steps (last line)
 *
 * Exit status 0 when every call returned OK (or Warning), else 1 with the failing call named.
 * The FMI declarations are those of the standard (FMI 2.0.4 section 2.1, FMI 3.0.1 section
 * 2.2), the few a co-simulation run calls. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char* path) {
  return LoadLibraryA(path);
}
static void* symbol(Library library, const char* name) {
  return (void*)GetProcAddress(library, name);
}
#else
#include <dlfcn.h>
typedef void* Library;
static Library open_library(const char* path) {
  return dlopen(path, RTLD_NOW | RTLD_LOCAL);
}
static void* symbol(Library library, const char* name) {
  return dlsym(library, name);
}
#endif

enum { kMaxValues = 256, kMaxText = 4096 };

typedef struct {
  int version;
  char binary[kMaxText], resources[kMaxText], token[kMaxText];
  unsigned int real_vr[kMaxValues], bool_vr[kMaxValues], output_vr[kMaxValues];
  double real_value[kMaxValues];
  int bool_value[kMaxValues];
  int n_real, n_bool, n_output;
  double step;
  long steps;
} Plan;

static int fail(const char* format, ...) {
  va_list args;
  va_start(args, format);
  fprintf(stderr, "plan_loader: ");
  vfprintf(stderr, format, args);
  fprintf(stderr, "\n");
  va_end(args);
  return 1;
}

static int read_plan(const char* path, Plan* plan) {
  FILE* file = fopen(path, "r");
  char line[kMaxText + 64];
  if (!file) return fail("cannot open the plan %s", path);
  memset(plan, 0, sizeof *plan);
  while (fgets(line, sizeof line, file)) {
    char key[32] = "";
    char text[kMaxText] = "";
    unsigned int vr = 0;
    double value = 0.0;
    int flag = 0;
    line[strcspn(line, "\r\n")] = '\0';
    if (sscanf(line, "%31s", key) != 1) continue;
    const char* rest = line + strlen(key) + (line[strlen(key)] == ' ');
    if (strcmp(key, "version") == 0 && sscanf(rest, "%d", &plan->version) == 1) continue;
    if (strcmp(key, "binary") == 0 || strcmp(key, "resources") == 0 || strcmp(key, "token") == 0) {
      snprintf(text, sizeof text, "%s", rest);
      strcpy(key[0] == 'b' ? plan->binary : key[0] == 'r' ? plan->resources : plan->token, text);
      continue;
    }
    if (strcmp(key, "real") == 0 && plan->n_real < kMaxValues &&
        sscanf(rest, "%u %lf", &vr, &value) == 2) {
      plan->real_vr[plan->n_real] = vr;
      plan->real_value[plan->n_real++] = value;
      continue;
    }
    if (strcmp(key, "boolean") == 0 && plan->n_bool < kMaxValues &&
        sscanf(rest, "%u %d", &vr, &flag) == 2) {
      plan->bool_vr[plan->n_bool] = vr;
      plan->bool_value[plan->n_bool++] = flag;
      continue;
    }
    if (strcmp(key, "output") == 0 && plan->n_output < kMaxValues && sscanf(rest, "%u", &vr) == 1) {
      plan->output_vr[plan->n_output++] = vr;
      continue;
    }
    if (strcmp(key, "step") == 0 && sscanf(rest, "%lf %ld", &plan->step, &plan->steps) == 2)
      continue;
    fclose(file);
    return fail("plan %s: cannot read the line '%s'", path, line);
  }
  fclose(file);
  if (plan->version != 2 && plan->version != 3) return fail("plan %s: no version 2 or 3", path);
  if (!plan->binary[0] || plan->step <= 0 || plan->steps <= 0)
    return fail("plan %s: a binary and a step are needed", path);
  return 0;
}

static void print_row(double time, const double* values, int count) {
  printf("%.17g", time);
  for (int k = 0; k < count; ++k) printf(",%.17g", values[k]);
  printf("\n");
}

/* ---- FMI 2.0 ---------------------------------------------------------------------------- */
typedef void* fmi2Component;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending */
typedef void (*fmi2Logger)(void*, const char*, fmi2Status, const char*, const char*, ...);
typedef struct {
  fmi2Logger logger;
  void* (*allocate)(size_t, size_t);
  void (*release)(void*);
  void* step_finished;
  void* environment;
} fmi2Callbacks;

static void fmi2_log(void* env, const char* name, fmi2Status status, const char* category,
                     const char* message, ...) {
  (void)env;
  va_list args;
  va_start(args, message);
  fprintf(stderr, "[%s %d %s] ", name, status, category);
  vfprintf(stderr, message, args);
  fprintf(stderr, "\n");
  va_end(args);
}

/* name##Fn is the function's pointer type (typedefs below: a macro argument holds no commas). */
#define LOAD(name)                                  \
  name##Fn name = (name##Fn)symbol(library, #name); \
  if (!name) return fail("%s does not export %s", plan->binary, #name)
#define CHECK(call)                                                 \
  do {                                                              \
    int status_ = (call);                                           \
    if (status_ > 1) return fail("%s returned %d", #call, status_); \
  } while (0)

typedef fmi2Component (*fmi2InstantiateFn)(const char*, int, const char*, const char*,
                                           const fmi2Callbacks*, int, int);
typedef fmi2Status (*fmi2SetupExperimentFn)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*fmi2EnterInitializationModeFn)(fmi2Component);
typedef fmi2Status (*fmi2ExitInitializationModeFn)(fmi2Component);
typedef fmi2Status (*fmi2SetRealFn)(fmi2Component, const unsigned int*, size_t, const double*);
typedef fmi2Status (*fmi2SetBooleanFn)(fmi2Component, const unsigned int*, size_t, const int*);
typedef fmi2Status (*fmi2GetRealFn)(fmi2Component, const unsigned int*, size_t, double*);
typedef fmi2Status (*fmi2DoStepFn)(fmi2Component, double, double, int);
typedef fmi2Status (*fmi2TerminateFn)(fmi2Component);
typedef void (*fmi2FreeInstanceFn)(fmi2Component);

static int run_fmi2(Library library, const Plan* plan) {
  LOAD(fmi2Instantiate);
  LOAD(fmi2SetupExperiment);
  LOAD(fmi2EnterInitializationMode);
  LOAD(fmi2ExitInitializationMode);
  LOAD(fmi2SetReal);
  LOAD(fmi2SetBoolean);
  LOAD(fmi2GetReal);
  LOAD(fmi2DoStep);
  LOAD(fmi2Terminate);
  LOAD(fmi2FreeInstance);
  const fmi2Callbacks callbacks = {fmi2_log, calloc, free, NULL, NULL};
  fmi2Component c = fmi2Instantiate("loader", 1 /* fmi2CoSimulation */, plan->token,
                                    plan->resources, &callbacks, 0, 0);
  if (!c) return fail("fmi2Instantiate returned NULL");
  double values[kMaxValues];
  CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
  CHECK(fmi2EnterInitializationMode(c));
  CHECK(fmi2SetReal(c, plan->real_vr, (size_t)plan->n_real, plan->real_value));
  CHECK(fmi2SetBoolean(c, plan->bool_vr, (size_t)plan->n_bool, plan->bool_value));
  CHECK(fmi2ExitInitializationMode(c));
  for (long k = 0; k < plan->steps; ++k) {
    CHECK(fmi2DoStep(c, (double)k * plan->step, plan->step, 1));
    CHECK(fmi2GetReal(c, plan->output_vr, (size_t)plan->n_output, values));
    print_row((double)(k + 1) * plan->step, values, plan->n_output);
  }
  CHECK(fmi2Terminate(c));
  fmi2FreeInstance(c);
  return 0;
}

/* ---- FMI 3.0 ---------------------------------------------------------------------------- */
typedef void* fmi3Instance;
typedef int fmi3Status;
typedef void (*fmi3Logger)(void*, fmi3Status, const char*, const char*);

static void fmi3_log(void* env, fmi3Status status, const char* category, const char* message) {
  (void)env;
  fprintf(stderr, "[%d %s] %s\n", status, category, message);
}

typedef fmi3Instance (*fmi3InstantiateCoSimulationFn)(const char*, const char*, const char*,
                                                      unsigned char, unsigned char, unsigned char,
                                                      unsigned char, const unsigned int*, size_t,
                                                      void*, fmi3Logger, void*);
typedef fmi3Status (*fmi3EnterInitializationModeFn)(fmi3Instance, unsigned char, double, double,
                                                    unsigned char, double);
typedef fmi3Status (*fmi3ExitInitializationModeFn)(fmi3Instance);
typedef fmi3Status (*fmi3SetFloat64Fn)(fmi3Instance, const unsigned int*, size_t, const double*,
                                       size_t);
typedef fmi3Status (*fmi3SetBooleanFn)(fmi3Instance, const unsigned int*, size_t,
                                       const unsigned char*, size_t);
typedef fmi3Status (*fmi3GetFloat64Fn)(fmi3Instance, const unsigned int*, size_t, double*, size_t);
typedef fmi3Status (*fmi3DoStepFn)(fmi3Instance, double, double, unsigned char, unsigned char*,
                                   unsigned char*, unsigned char*, double*);
typedef fmi3Status (*fmi3TerminateFn)(fmi3Instance);
typedef void (*fmi3FreeInstanceFn)(fmi3Instance);

static int run_fmi3(Library library, const Plan* plan) {
  LOAD(fmi3InstantiateCoSimulation);
  LOAD(fmi3EnterInitializationMode);
  LOAD(fmi3ExitInitializationMode);
  LOAD(fmi3SetFloat64);
  LOAD(fmi3SetBoolean);
  LOAD(fmi3GetFloat64);
  LOAD(fmi3DoStep);
  LOAD(fmi3Terminate);
  LOAD(fmi3FreeInstance);
  fmi3Instance c = fmi3InstantiateCoSimulation("loader", plan->token, plan->resources, 0, 0, 0, 0,
                                               NULL, 0, NULL, fmi3_log, NULL);
  if (!c) return fail("fmi3InstantiateCoSimulation returned NULL");
  unsigned char flags[kMaxValues];
  double values[kMaxValues];
  for (int k = 0; k < plan->n_bool; ++k) flags[k] = plan->bool_value[k] != 0;
  CHECK(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0));
  CHECK(fmi3SetFloat64(c, plan->real_vr, (size_t)plan->n_real, plan->real_value,
                       (size_t)plan->n_real));
  CHECK(fmi3SetBoolean(c, plan->bool_vr, (size_t)plan->n_bool, flags, (size_t)plan->n_bool));
  CHECK(fmi3ExitInitializationMode(c));
  for (long k = 0; k < plan->steps; ++k) {
    unsigned char event = 0, terminate = 0, early = 0;
    double last = 0.0;
    CHECK(fmi3DoStep(c, (double)k * plan->step, plan->step, 1, &event, &terminate, &early, &last));
    if (terminate) return fail("fmi3DoStep asked to terminate at step %ld", k);
    CHECK(
        fmi3GetFloat64(c, plan->output_vr, (size_t)plan->n_output, values, (size_t)plan->n_output));
    print_row((double)(k + 1) * plan->step, values, plan->n_output);
  }
  CHECK(fmi3Terminate(c));
  fmi3FreeInstance(c);
  return 0;
}

int main(int argc, char** argv) {
  static Plan plan;
  if (argc != 2) return fail("usage: plan_loader PLAN");
  if (read_plan(argv[1], &plan)) return 1;
  Library library = open_library(plan.binary);
  if (!library) {
#ifdef _WIN32
    return fail("cannot load %s (error %lu)", plan.binary, (unsigned long)GetLastError());
#else
    return fail("cannot load %s: %s", plan.binary, dlerror());
#endif
  }
  return plan.version == 2 ? run_fmi2(library, &plan) : run_fmi3(library, &plan);
}
