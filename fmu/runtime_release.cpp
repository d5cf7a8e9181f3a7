// What unloading VirtualHuman.so must release itself. The C++ runtime is linked into the library
// (-static-libstdc++, hidden), and its exception handling allocates an emergency pool at load time
// (GCC 12: 72,704 bytes, malloc'd by a static initializer of eh_alloc.cc) that nothing frees: a
// shared libstdc++ is never unloaded. An importer that loads and unloads the library for every
// instance (fmpy's FMU2Slave does) would lose the pool on every load. GCC's
// __gnu_cxx::__freeres() (there for valgrind) frees it; it is called here by the library's last
// destructor, after its static objects are destroyed (at dlclose, or at exit).
#include <dlfcn.h>

namespace __gnu_cxx {
void __freeres();  // libstdc++ (libsupc++/eh_alloc.cc)
}  // namespace __gnu_cxx

namespace {

// Priority 101 runs after the destructors without a priority and after the static objects'
// (__cxa_finalize, called from crtbegin's destructor, which has none). Only this library's own
// copy of the pool is freed: with libstdc++ linked statically the call binds inside the library
// (the symbol is hidden, --exclude-libs), which the address check confirms. Were libstdc++ shared
// (the sanitizer build), __freeres would be the process's, whose pool outlives this library.
__attribute__((destructor(101))) void releaseStaticCxxRuntime() {
  Dl_info self{};
  Dl_info runtime{};
  if (dladdr(reinterpret_cast<void*>(&releaseStaticCxxRuntime), &self) != 0 &&
      dladdr(reinterpret_cast<void*>(&__gnu_cxx::__freeres), &runtime) != 0 &&
      self.dli_fbase == runtime.dli_fbase)
    __gnu_cxx::__freeres();
}

}  // namespace
