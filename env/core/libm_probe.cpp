#include "env/core/libm_probe.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "env/core/probe_hash.hpp"

namespace peacock::env {
namespace {

using Unary = double (*)(double);
using Binary = double (*)(double, double);

constexpr std::array<const char*, 10> kUnary = {"sin",  "cos", "tan", "atan",  "asin",
                                                "acos", "exp", "log", "expm1", "log2"};
constexpr std::array<const char*, 2> kBinary = {"atan2", "pow"};

void* glibcLibm() {
  static void* handle = dlopen("libm.so.6", RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error("libm probe: cannot open libm.so.6");
  return handle;
}

// The scope a shared library such as OctoMap resolves sin, exp, ... in: the main program and
// what it loaded at start (LD_PRELOAD included). Not RTLD_DEFAULT: called from a Python extension
// that holds the pinned definitions itself, RTLD_DEFAULT found the extension's own and called
// the process pinned while OctoMap, FCL and OMPL were calling glibc's.
void* programScope() {
  static void* handle = dlopen(nullptr, RTLD_NOW);
  if (handle == nullptr) throw std::runtime_error("libm probe: cannot open the program's scope");
  return handle;
}

void* lookup(void* where, const char* name) {
  void* symbol = dlsym(where, name);
  if (symbol == nullptr) throw std::runtime_error(std::string("libm probe: no symbol ") + name);
  return symbol;
}

// An argument range each function is accurate and finite on.
double argumentFor(const std::string& name, double u) {
  if (name == "asin" || name == "acos") return 2.0 * u - 1.0;
  if (name == "log" || name == "log2") return 1e-3 + 1e3 * u;
  if (name == "exp" || name == "expm1") return 40.0 * u - 20.0;
  return 20.0 * u - 10.0;
}

}  // namespace

bool libmIsPinned() {
  const auto pinned = [](const char* name) {
    return lookup(programScope(), name) != lookup(glibcLibm(), name);
  };
  return std::all_of(kUnary.begin(), kUnary.end(), pinned) &&
         std::all_of(kBinary.begin(), kBinary.end(), pinned);
}

std::uint64_t libmProbeHash(LibmSource source) {
  void* where = source == LibmSource::glibc ? glibcLibm() : programScope();
  constexpr int kArguments = 200000;  // enough that glibc's FMA and SSE2 variants disagree
  ProbeHash hash;
  ProbeRandom random(88172645463325252ull);
  for (const char* name : kUnary) {
    const auto f = reinterpret_cast<Unary>(lookup(where, name));
    for (int i = 0; i < kArguments; ++i) hash.add(f(argumentFor(name, random.uniform())));
  }
  for (const char* name : kBinary) {
    const auto f = reinterpret_cast<Binary>(lookup(where, name));
    for (int i = 0; i < kArguments; ++i) {
      const double x = random.uniform(0.0, 10.0);
      const double y = random.uniform(-5.0, 5.0);
      hash.add(f(x, y));
    }
  }
  return hash.value();
}

}  // namespace peacock::env
