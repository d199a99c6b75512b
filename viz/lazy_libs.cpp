#define MRKNEE_LAZY_LIBS_IMPL
#include "viz/lazy_libs.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace mrknee::viz::lazy {

namespace {
// The sonames CMake read from the libraries it found (viz/CMakeLists.txt).
void* open(const char* soname) {
  void* h = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!h) throw std::runtime_error(std::string("viz: cannot load ") + soname + ": " + ::dlerror());
  return h;
}
template <class F>
void resolve(void* h, const char* soname, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(h, name));
  if (!f) throw std::runtime_error(std::string("viz: ") + soname + " has no " + name);
}
}  // namespace

namespace {
// One table: open the library once, then resolve each of its functions.
template <class Table, class Fill>
Table load(const char* soname, Fill fill) {
  void* h = open(soname);
  Table t;
  fill(h, soname, t);
  return t;
}
}  // namespace

#define MRKNEE_LAZY_RESOLVE(f) resolve(h, soname, #f, t.f);

const OsMesa& osmesa() {
  static const OsMesa table = load<OsMesa>(MRKNEE_OSMESA_SONAME, [](void* h, const char* soname, OsMesa& t) {
    MRKNEE_OSMESA_FUNCTIONS(MRKNEE_LAZY_RESOLVE)
  });
  return table;
}

const Assimp& assimp() {
  static const Assimp table = load<Assimp>(MRKNEE_ASSIMP_SONAME, [](void* h, const char* soname, Assimp& t) {
    MRKNEE_ASSIMP_FUNCTIONS(MRKNEE_LAZY_RESOLVE)
  });
  return table;
}

}  // namespace mrknee::viz::lazy
