#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "env/world/world.hpp"

namespace peacock::env {

/// What loadWorld() keeps of a world that loaded: its shapes and the warnings sdformat printed.
struct CachedWorld {
  std::vector<Shape> shapes;
  std::string console;  // sdformat's output for a world that loaded (printed again on a hit)
};

/// A cache of loaded worlds on disk, so a process does not pay sdformat's parse (about 70% of
/// a short episode's start-up on the maze) for a world file it has loaded before.
///
/// An entry is exact (every double as its bytes) and keyed by a hash of the world file's bytes,
/// the libsdformat version and the bytes of the running executable: another build, another
/// libsdformat or one changed byte of the world is another key, so an entry never outlives the
/// code and input that made it. Only a world without `<include` or `<mesh` anywhere in its text
/// is cached: its shapes then depend on that one file alone, not on model paths or other files.
/// A missing, truncated or corrupted entry (a checksum guards it) is a miss; writes go to a
/// temporary name and are renamed, so concurrent processes never read half an entry.
class WorldCache {
 public:
  /// The cache in dir; an empty dir disables it (find() misses, store() does nothing).
  explicit WorldCache(std::filesystem::path dir);
  /// The directory from the environment: $PEACOCK_CACHE_DIR when set (set and empty: no
  /// cache), else $XDG_CACHE_HOME/peacock-bench, else $HOME/.cache/peacock-bench, else none.
  static WorldCache fromEnvironment();

  bool enabled() const { return !dir_.empty(); }
  const std::filesystem::path& dir() const { return dir_; }

  /// Whether a world file with these bytes may be cached (it includes no other file).
  static bool cacheable(std::string_view world_bytes);
  /// The entry's key for a world file with these bytes.
  static std::uint64_t keyOf(std::string_view world_bytes);
  /// keyOf() the file's bytes; nullopt when it cannot be read or is not cacheable().
  static std::optional<std::uint64_t> keyOfFile(const std::filesystem::path& world_file);
  /// The entry's file for key.
  std::filesystem::path entryFile(std::uint64_t key) const;

  std::optional<CachedWorld> find(std::uint64_t key) const;
  /// Best effort: a directory that cannot be created or written leaves the cache as it was.
  void store(std::uint64_t key, const CachedWorld& world) const;

  /// The entry's bytes and their inverse (nullopt for anything encode() did not write).
  static std::string encode(const CachedWorld& world);
  static std::optional<CachedWorld> decode(std::string_view bytes);

 private:
  std::filesystem::path dir_;
};

}  // namespace peacock::env
