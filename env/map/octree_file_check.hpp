#pragma once

#include <cstdint>
#include <filesystem>

namespace peacock::env {

/// The two OctoMap file formats the harness writes: .ot (AbstractOcTree::write, log-odds per
/// node: OccupancyMap::serialized(), snapshot.ot) and .bt (OcTree::writeBinary, two bits per
/// child: map.bt).
enum class OctreeFormat { full, binary };

/// Largest OctoMap file read back (map.bt, snapshot.ot): the maze's maps are well under 1 MiB.
inline constexpr std::uintmax_t kMaxOctreeFileBytes = 1ull << 30;

/// Checks an OctoMap OcTree file completely before OctoMap reads it. OctoMap trusts its
/// input: a truncated file makes it read uninitialised bytes as child flags, and an edited
/// one can nest nodes below the tree's 16 levels, recursing without bound. Checked: a regular
/// file of at most kMaxOctreeFileBytes; the header (first line, "id OcTree", "size N",
/// "res R" with R > 0 finite, "data"); then the node stream walked to its end: no node below
/// depth 16, every log-odds finite (.ot), exactly N nodes and no byte left over. Throws
/// InputError naming the file and what is wrong (field "size", "res", "id" or "data").
void checkOctreeFile(const std::filesystem::path& file, OctreeFormat format);

}  // namespace peacock::env
