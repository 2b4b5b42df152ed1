#pragma once

#include <string>

namespace peacock::metrics {

/// The machine a run used. Results do not depend on it (docs/determinism.md); it is
/// recorded so that a reader, and `suite compare`, can tell when two results came from different
/// hosts.
struct HostInfo {
  std::string cpu_model;       // /proc/cpuinfo's "model name", or "unknown"
  std::string isa_level;       // the highest x86-64 micro-architecture level the CPU has
  std::string embree_isa;      // PEACOCK_EMBREE_ISA if set, else "auto" (Embree picks by the CPU)
  std::string glibc_tunables;  // GLIBC_TUNABLES, "" when unset
  std::string libm;            // which implementation sin, exp, ... resolve to in this process

  bool operator==(const HostInfo&) const = default;
};

HostInfo currentHostInfo();

class JsonWriter;
/// Writes `"host": {...}` into an open JSON object.
void writeHostJson(JsonWriter& json, const HostInfo& host);

/// One line: "AMD EPYC, x86-64-v4, embree isa auto, libm pinned (sleef cinz purec)".
std::string hostSummary(const HostInfo& host);

/// The x86-64 level ("x86-64-v1" to "x86-64-v4") from the CPU's feature flags.
std::string x86_64Level();

}  // namespace peacock::metrics
