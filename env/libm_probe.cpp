#include "env/libm_probe.hpp"

#include <dlfcn.h>

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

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

void* lookup(void* where, const char* name) {
  void* symbol = dlsym(where, name);
  if (symbol == nullptr) throw std::runtime_error(std::string("libm probe: no symbol ") + name);
  return symbol;
}

// xorshift64: the arguments are the same on every run and host.
double nextUniform(std::uint64_t& state) {
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
}

void mix(std::uint64_t& hash, double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  hash = (hash ^ bits) * 1099511628211ull;  // FNV-1a over whole words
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
  for (const char* name : kUnary) {
    if (lookup(RTLD_DEFAULT, name) == lookup(glibcLibm(), name)) return false;
  }
  for (const char* name : kBinary) {
    if (lookup(RTLD_DEFAULT, name) == lookup(glibcLibm(), name)) return false;
  }
  return true;
}

std::uint64_t libmProbeHash(LibmSource source) {
  void* where = source == LibmSource::glibc ? glibcLibm() : RTLD_DEFAULT;
  constexpr int kArguments = 200000;  // enough that glibc's FMA and SSE2 variants disagree
  std::uint64_t hash = 1469598103934665603ull;
  std::uint64_t state = 88172645463325252ull;
  for (const char* name : kUnary) {
    const auto f = reinterpret_cast<Unary>(lookup(where, name));
    for (int i = 0; i < kArguments; ++i) mix(hash, f(argumentFor(name, nextUniform(state))));
  }
  for (const char* name : kBinary) {
    const auto f = reinterpret_cast<Binary>(lookup(where, name));
    for (int i = 0; i < kArguments; ++i) {
      const double x = 10.0 * nextUniform(state);
      const double y = 10.0 * nextUniform(state) - 5.0;
      mix(hash, f(x, y));
    }
  }
  return hash;
}

}  // namespace peacock::env
