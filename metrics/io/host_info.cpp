#include "metrics/io/host_info.hpp"

#include <cstdlib>
#include <fstream>
#include <string>

#include "env/core/libm_probe.hpp"
#include "env/sensors/embree_scene.hpp"
#include "metrics/io/json_writer.hpp"

namespace peacock::metrics {
namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const std::size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? "" : value;
}

}  // namespace

std::string x86_64Level() {
  // The psABI's levels, by the features that tell them apart (__builtin_cpu_supports names
  // that both GCC and clang know).
  __builtin_cpu_init();
  const bool v2 = __builtin_cpu_supports("sse3") && __builtin_cpu_supports("ssse3") &&
                  __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2") &&
                  __builtin_cpu_supports("popcnt");
  const bool v3 = v2 && __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
                  __builtin_cpu_supports("fma");
  const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                  __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                  __builtin_cpu_supports("avx512vl");
  return v4 ? "x86-64-v4" : v3 ? "x86-64-v3" : v2 ? "x86-64-v2" : "x86-64-v1";
}

HostInfo currentHostInfo() {
  HostInfo host;
  host.cpu_model = cpuModel();
  host.isa_level = x86_64Level();
  const std::string isa = environment(env::EmbreeScene::kIsaVariable);
  host.embree_isa = isa.empty() ? "auto" : isa;
  host.glibc_tunables = environment("GLIBC_TUNABLES");
  host.libm = env::libmIsPinned() ? "pinned (sleef cinz purec)" : "glibc (dispatched by the CPU)";
  return host;
}

void writeHostJson(JsonWriter& json, const HostInfo& host) {
  json.key("host").beginObject();
  json.key("cpu_model").value(host.cpu_model);
  json.key("isa_level").value(host.isa_level);
  json.key("embree_isa").value(host.embree_isa);
  json.key("glibc_tunables").value(host.glibc_tunables);
  json.key("libm").value(host.libm);
  json.endObject();
}

std::string hostSummary(const HostInfo& host) {
  std::string line = host.cpu_model + ", " + host.isa_level + ", embree isa " + host.embree_isa +
                     ", libm " + host.libm;
  if (!host.glibc_tunables.empty()) line += ", GLIBC_TUNABLES=" + host.glibc_tunables;
  return line;
}

}  // namespace peacock::metrics
