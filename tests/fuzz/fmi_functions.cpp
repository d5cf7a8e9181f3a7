#include "fmi_functions.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "fmi3_functions.hpp"

namespace vh::fuzz {

namespace {

void* openLibrary(const std::string& path) {
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) throw std::runtime_error("dlopen " + path + ": " + dlerror());
  return library;
}

template <class Pointer>
void loadSymbol(void* library, const std::string& path, const char* symbol, Pointer& pointer) {
  pointer = reinterpret_cast<Pointer>(dlsym(library, symbol));
  if (pointer == nullptr) throw std::runtime_error(path + " does not export " + symbol);
}

}  // namespace

FmiFunctions linkedFunctions() {
  FmiFunctions f;
#define VH_FUZZ_LINKED(name) f.name = &::fmi2##name;
  VH_FUZZ_FMI2_FUNCTIONS(VH_FUZZ_LINKED)
#undef VH_FUZZ_LINKED
  return f;
}

FmiFunctions loadedFunctions(const std::string& path) {
  void* library = openLibrary(path);
  FmiFunctions f;
#define VH_FUZZ_LOADED(name) loadSymbol(library, path, "fmi2" #name, f.name);
  VH_FUZZ_FMI2_FUNCTIONS(VH_FUZZ_LOADED)
#undef VH_FUZZ_LOADED
  return f;
}

Fmi3Functions linkedFunctions3() {
  Fmi3Functions f;
#define VH_FUZZ_LINKED(name) f.name = &::fmi3##name;
  VH_FUZZ_FMI3_FUNCTIONS(VH_FUZZ_LINKED)
#undef VH_FUZZ_LINKED
  return f;
}

Fmi3Functions loadedFunctions3(const std::string& path) {
  void* library = openLibrary(path);
  Fmi3Functions f;
#define VH_FUZZ_LOADED(name) loadSymbol(library, path, "fmi3" #name, f.name);
  VH_FUZZ_FMI3_FUNCTIONS(VH_FUZZ_LOADED)
#undef VH_FUZZ_LOADED
  return f;
}

}  // namespace vh::fuzz
