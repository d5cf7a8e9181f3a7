#include "fmi_functions.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace vh::fuzz {

FmiFunctions linkedFunctions() {
  FmiFunctions f;
#define VH_FUZZ_LINKED(name) f.name = &::fmi2##name;
  VH_FUZZ_FMI2_FUNCTIONS(VH_FUZZ_LINKED)
#undef VH_FUZZ_LINKED
  return f;
}

FmiFunctions loadedFunctions(const std::string& path) {
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) throw std::runtime_error("dlopen " + path + ": " + dlerror());
  FmiFunctions f;
#define VH_FUZZ_LOADED(name)                                                 \
  f.name = reinterpret_cast<decltype(f.name)>(dlsym(library, "fmi2" #name)); \
  if (f.name == nullptr) throw std::runtime_error(path + " does not export fmi2" #name);
  VH_FUZZ_FMI2_FUNCTIONS(VH_FUZZ_LOADED)
#undef VH_FUZZ_LOADED
  return f;
}

}  // namespace vh::fuzz
