/* A minimal FMI 2.0 co-simulation master in C99 with glibc only, so that it runs in a Debian
 * root without a C++ runtime (tests/python/test_portability.py runs it there through chroot):
 * whatever that root lacks and the FMU needs shows up as dlopen's message, not as the loader's.
 *
 *   fmu_loader FMU_DIR [GUID]
 *
 * FMU_DIR is an unpacked VirtualHuman.fmu. The loader instantiates the FMU, initializes it,
 * takes 5 steps of 10 ms, reads a few outputs (found by name in modelDescription.xml), checks
 * that every call returned fmi2OK and that the outputs are those of a body standing on its feet,
 * terminates and frees. It prints "name = value" for each output and "fmu_loader: OK" on
 * success (exit 0); otherwise "fmu_loader: FAILED: ..." naming what failed (exit 1). */
#define _XOPEN_SOURCE 700 /* realpath */

#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu/fmi2/fmi2_abi.h"

#define STEPS 5
#define STEP_SIZE 0.01 /* s */
#define GRAVITY 9.81   /* m/s^2 */

/* The outputs read after the steps, in this order (OUT_* index them). */
static const char* const output_names[] = {
    "com.x",         "com.y",         "com.z",         "energy.kinetic", "model.mass",
    "contact.fn[1]", "contact.fn[2]", "contact.fn[3]", "contact.fn[4]",  "contact.fn[5]",
    "contact.fn[6]", "contact.fn[7]", "contact.fn[8]"};
enum {
  OUT_COM_X,
  OUT_COM_Y,
  OUT_COM_Z,
  OUT_KINETIC,
  OUT_MASS,
  OUT_FN1,
  OUT_COUNT = sizeof output_names / sizeof output_names[0]
};

/* The functions the loader calls, resolved with dlsym (member X is fmi2X). */
typedef struct {
  const char* (*GetVersion)(void);
  const char* (*GetTypesPlatform)(void);
  fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                               const fmi2CallbackFunctions*, fmi2Boolean, fmi2Boolean);
  void (*FreeInstance)(fmi2Component);
  fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                fmi2Real);
  fmi2Status (*EnterInitializationMode)(fmi2Component);
  fmi2Status (*ExitInitializationMode)(fmi2Component);
  fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
  fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
  fmi2Status (*Terminate)(fmi2Component);
} Fmi2;

static int failures = 0;

static void fail(const char* format, ...) {
  va_list args;
  va_start(args, format);
  fputs("fmu_loader: FAILED: ", stdout);
  vprintf(format, args);
  fputc('\n', stdout);
  va_end(args);
  ++failures;
}

static const char* status_name(fmi2Status status) {
  static const char* const names[] = {"fmi2OK",    "fmi2Warning", "fmi2Discard",
                                      "fmi2Error", "fmi2Fatal",   "fmi2Pending"};
  return (unsigned)status < sizeof names / sizeof names[0] ? names[status] : "unknown status";
}

/* The FMU's messages are printf formats (a literal % comes doubled). */
static void logger(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
  va_list args;
  (void)environment;
  va_start(args, message);
  printf("fmu_loader: log [%s, %s] %s: ", status_name(status), category ? category : "",
         instance ? instance : "");
  vprintf(message, args);
  fputc('\n', stdout);
  va_end(args);
}

static int check_status(const char* call, fmi2Status status) {
  if (status == fmi2OK) return 1;
  fail("%s returned %s", call, status_name(status));
  return 0;
}

/* ISO C has no conversion from dlsym's void* to a function pointer; POSIX guarantees that the
 * representations agree, so the bytes are copied. */
static int resolve(void* library, const char* name, void* function, size_t size) {
  void* symbol = dlsym(library, name);
  if (symbol == NULL || size != sizeof symbol) {
    fail("dlsym(%s): %s", name, symbol == NULL ? dlerror() : "pointer sizes differ");
    return 0;
  }
  memcpy(function, &symbol, size);
  return 1;
}
#define RESOLVE(library, api, fn) resolve(library, "fmi2" #fn, &(api)->fn, sizeof(api)->fn)

static char* read_file(const char* path) {
  FILE* file = fopen(path, "rb");
  char* text = NULL;
  long size;
  if (file == NULL) return NULL;
  if (fseek(file, 0, SEEK_END) == 0 && (size = ftell(file)) >= 0 && fseek(file, 0, SEEK_SET) == 0 &&
      (text = malloc((size_t)size + 1)) != NULL) {
    if (fread(text, 1, (size_t)size, file) == (size_t)size) {
      text[size] = '\0';
    } else {
      free(text);
      text = NULL;
    }
  }
  fclose(file);
  return text;
}

/* The value of attribute `name` in the start tag [tag, end): a plain scan, enough for the
 * model description the FMU's own writer produces (double quotes, no entities in the values
 * looked up here). */
static int attribute(const char* tag, const char* end, const char* name, char* value, size_t size) {
  size_t length = strlen(name);
  const char* p;
  for (p = tag; p + length + 2 < end; ++p) {
    if ((p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\t') && strncmp(p, name, length) == 0 &&
        p[length] == '=' && p[length + 1] == '"') {
      const char* begin = p + length + 2;
      const char* close = memchr(begin, '"', (size_t)(end - begin));
      if (close == NULL || (size_t)(close - begin) >= size) return 0;
      memcpy(value, begin, (size_t)(close - begin));
      value[close - begin] = '\0';
      return 1;
    }
  }
  return 0;
}

/* The value reference of the Real variable `name` (a ScalarVariable whose child is <Real>). */
static int value_reference(const char* xml, const char* name, fmi2ValueReference* reference) {
  const char* tag = xml;
  char text[256];
  while ((tag = strstr(tag, "<ScalarVariable")) != NULL) {
    const char* end = strchr(tag, '>');
    if (end == NULL) break;
    if (attribute(tag + 1, end, "name", text, sizeof text) && strcmp(text, name) == 0) {
      const char* child = end + 1;
      while (*child == ' ' || *child == '\n' || *child == '\r' || *child == '\t') ++child;
      if (strncmp(child, "<Real", 5) != 0 ||
          !attribute(tag + 1, end, "valueReference", text, sizeof text))
        return 0;
      *reference = (fmi2ValueReference)strtoul(text, NULL, 10);
      return 1;
    }
    tag = end;
  }
  return 0;
}

/* fmuResourceLocation is a URI: characters other than RFC 3986's unreserved ones and '/' are
 * percent-encoded. */
static int file_uri(const char* path, char* uri, size_t size) {
  static const char hex[] = "0123456789ABCDEF";
  size_t n = (size_t)snprintf(uri, size, "file://");
  for (; *path != '\0'; ++path) {
    unsigned char c = (unsigned char)*path;
    int plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                strchr("-._~/", c) != NULL;
    if (n + 4 > size) return 0;
    if (plain) {
      uri[n++] = (char)c;
    } else {
      uri[n++] = '%';
      uri[n++] = hex[c >> 4];
      uri[n++] = hex[c & 15];
    }
  }
  uri[n] = '\0';
  return 1;
}

/* The outputs of a body that stands: finite, the CoM at standing height over the feet, barely
 * moving, the model's 70 kg, and the soles carrying its weight. */
static void check_outputs(const fmi2Real value[OUT_COUNT]) {
  double load = 0.0;
  int i;
  for (i = 0; i < OUT_COUNT; ++i)
    if (!isfinite(value[i])) fail("%s = %g is not finite", output_names[i], value[i]);
  for (i = OUT_FN1; i < OUT_COUNT; ++i) load += value[i];
  if (!(value[OUT_COM_Z] >= 0.8 && value[OUT_COM_Z] <= 1.1))
    fail("com.z = %.17g m, not a standing height (0.8 to 1.1 m)", value[OUT_COM_Z]);
  if (!(fabs(value[OUT_COM_X]) <= 0.2 && fabs(value[OUT_COM_Y]) <= 0.2))
    fail("com.x, com.y = %.17g, %.17g m: not over the feet (within 0.2 m of the origin)",
         value[OUT_COM_X], value[OUT_COM_Y]);
  if (!(value[OUT_KINETIC] >= 0.0 && value[OUT_KINETIC] <= 1.0))
    fail("energy.kinetic = %.17g J, outside [0, 1] J for a body standing still",
         value[OUT_KINETIC]);
  if (!(fabs(value[OUT_MASS] - 70.0) <= 1e-6))
    fail("model.mass = %.17g kg, not 70 kg", value[OUT_MASS]);
  if (!(fabs(load - value[OUT_MASS] * GRAVITY) <= 0.1 * value[OUT_MASS] * GRAVITY))
    fail("the soles carry %.17g N in all, not the body's weight %.17g N (within 10 %%)", load,
         value[OUT_MASS] * GRAVITY);
}

static int resolve_all(void* library, Fmi2* api) {
  int ok = 1; /* every missing function is reported, not just the first */
  ok &= RESOLVE(library, api, GetVersion);
  ok &= RESOLVE(library, api, GetTypesPlatform);
  ok &= RESOLVE(library, api, Instantiate);
  ok &= RESOLVE(library, api, FreeInstance);
  ok &= RESOLVE(library, api, SetupExperiment);
  ok &= RESOLVE(library, api, EnterInitializationMode);
  ok &= RESOLVE(library, api, ExitInitializationMode);
  ok &= RESOLVE(library, api, DoStep);
  ok &= RESOLVE(library, api, GetReal);
  ok &= RESOLVE(library, api, Terminate);
  return ok;
}

static void simulate(const Fmi2* fmi, const char* guid, const char* resources,
                     const fmi2ValueReference references[OUT_COUNT]) {
  const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
  fmi2Real value[OUT_COUNT];
  fmi2Component instance;
  int i, ok;

  printf("fmu_loader: fmi2GetVersion = %s, fmi2GetTypesPlatform = %s\n", fmi->GetVersion(),
         fmi->GetTypesPlatform());
  if (strcmp(fmi->GetVersion(), "2.0") != 0) fail("fmi2GetVersion is not 2.0");

  instance = fmi->Instantiate("fmu_loader", fmi2CoSimulation, guid, resources, &callbacks,
                              fmi2False, fmi2False);
  if (instance == NULL) {
    fail("fmi2Instantiate returned NULL (GUID %s, resources %s)", guid, resources);
    return;
  }
  ok = check_status("fmi2SetupExperiment",
                    fmi->SetupExperiment(instance, fmi2False, 0.0, 0.0, fmi2False, 0.0)) &&
       check_status("fmi2EnterInitializationMode", fmi->EnterInitializationMode(instance)) &&
       check_status("fmi2ExitInitializationMode", fmi->ExitInitializationMode(instance));
  /* Communication points as i * h, not a running sum: the FMU compares them with its time. */
  for (i = 0; ok && i < STEPS; ++i)
    ok = check_status("fmi2DoStep", fmi->DoStep(instance, i * STEP_SIZE, STEP_SIZE, fmi2True));
  if (ok && check_status("fmi2GetReal", fmi->GetReal(instance, references, OUT_COUNT, value))) {
    for (i = 0; i < OUT_COUNT; ++i) printf("%s = %.17g\n", output_names[i], value[i]);
    check_outputs(value);
  }
  if (ok) check_status("fmi2Terminate", fmi->Terminate(instance));
  fmi->FreeInstance(instance);
}

int main(int argc, char** argv) {
  /* path holds directory plus the longest suffix appended; uri its percent-encoded form */
  char directory[PATH_MAX], path[PATH_MAX + 64], guid[128], uri[3 * (PATH_MAX + 64) + 8];
  fmi2ValueReference references[OUT_COUNT];
  char* xml;
  void* library;
  Fmi2 fmi;
  int i;

  setvbuf(stdout, NULL, _IOLBF, 0); /* what was printed survives a crash inside the FMU */
  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: %s FMU_DIR [GUID]\n", argv[0]);
    return 2;
  }
  if (realpath(argv[1], directory) == NULL) {
    fail("%s: no such directory", argv[1]);
    return 1;
  }
  snprintf(path, sizeof path, "%s/modelDescription.xml", directory);
  if ((xml = read_file(path)) == NULL) {
    fail("cannot read %s", path);
    return 1;
  }
  if (argc == 3) {
    snprintf(guid, sizeof guid, "%s", argv[2]);
  } else {
    const char* tag = strstr(xml, "<fmiModelDescription");
    const char* end = tag ? strchr(tag, '>') : NULL;
    if (end == NULL || !attribute(tag + 1, end, "guid", guid, sizeof guid)) {
      fail("no guid in %s", path);
      free(xml);
      return 1;
    }
  }
  for (i = 0; i < OUT_COUNT; ++i)
    if (!value_reference(xml, output_names[i], &references[i]))
      fail("no Real variable %s in %s", output_names[i], path);
  free(xml);
  if (failures) return 1;
  snprintf(path, sizeof path, "%s/resources", directory);
  if (!file_uri(path, uri, sizeof uri)) {
    fail("resource path too long: %s", path);
    return 1;
  }

  snprintf(path, sizeof path, "%s/binaries/linux64/VirtualHuman.so", directory);
  library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (library == NULL) {
    fail("dlopen: %s", dlerror());
    return 1;
  }
  printf("fmu_loader: loaded %s\n", path);
  if (resolve_all(library, &fmi)) simulate(&fmi, guid, uri, references);
  if (dlclose(library) != 0) fail("dlclose: %s", dlerror());
  if (failures) return 1;
  printf("fmu_loader: OK\n");
  return 0;
}
