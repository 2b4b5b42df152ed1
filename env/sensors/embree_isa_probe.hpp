#pragma once

#include <cstdint>

namespace peacock::env {

/// Hashes of one fixed set of rays cast into fixed random scenes, with the Embree device that
/// EmbreeScene::deviceConfig() makes (so PEACOCK_EMBREE_ISA applies to both).
///
/// embreeNativeHitHash() uses Embree's own float triangle intersector, whose hits differ in
/// their last bits from one ISA (and CPU vendor) to another: a forced ISA that changes it has
/// really reached Embree's kernels. exactSceneHitHash() casts the same rays into an
/// EmbreeScene of boxes, cylinders, spheres and a plane: it must not change with the ISA. The
/// emulation test (scripts/host_emulation.sh) checks both.
std::uint64_t embreeNativeHitHash();
std::uint64_t exactSceneHitHash();

}  // namespace peacock::env
