#pragma once

#include <cstdint>

namespace peacock::env {

/// Whether this process's sin, exp, pow, ... (as a shared library such as OMPL looks them up)
/// are the pinned ones of env/core/pinned_libm.cpp rather than glibc's CPU-dispatched ones.
bool libmIsPinned();

/// Which implementation libmProbeHash() evaluates.
enum class LibmSource {
  process,  // what the process resolves (pinned when libmIsPinned())
  glibc,    // glibc's own libm.so.6, whose variants GLIBC_TUNABLES can mask
};

/// A hash of sin, cos, tan, atan, atan2, asin, acos, exp, log, pow, expm1 and log2 over fixed
/// pseudo-random arguments. Under GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA glibc's hash
/// changes on an FMA host and the process's must not: the emulation test's proof that the
/// masking reaches glibc and that the harness does not depend on it.
std::uint64_t libmProbeHash(LibmSource source);

}  // namespace peacock::env
