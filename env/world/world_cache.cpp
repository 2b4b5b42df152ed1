#include "env/world/world_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <utility>

#include <sdf/sdf_config.h>

namespace peacock::env {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic = "peacock-world-cache/1\n";

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 14695981039346656037ULL) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

std::optional<std::string> readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) return std::nullopt;
  return bytes;
}

// The hash of the running executable's bytes, read once: a rebuilt binary has another.
const std::optional<std::uint64_t>& executableHash() {
  static const std::optional<std::uint64_t> hash = []() -> std::optional<std::uint64_t> {
    const std::optional<std::string> bytes = readAll("/proc/self/exe");
    if (!bytes || bytes->empty()) return std::nullopt;
    // FNV-1a over 8-byte words (the tail byte-wise): a fingerprint, 8x fewer multiplies over
    // the few MB of the binary than byte-wise.
    std::uint64_t h = 14695981039346656037ULL;
    std::size_t i = 0;
    for (; i + 8 <= bytes->size(); i += 8) {
      std::uint64_t word = 0;
      std::memcpy(&word, bytes->data() + i, 8);
      h = (h ^ word) * 1099511628211ULL;
    }
    return fnv1a(std::string_view(*bytes).substr(i), h);
  }();
  return hash;
}

class Writer {
 public:
  template <class T>
  void raw(const T& value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void text(const std::string& s) {
    raw(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  bool raw(T& value) {
    if (in_.size() < sizeof(T)) return false;
    std::memcpy(&value, in_.data(), sizeof(T));
    in_.remove_prefix(sizeof(T));
    return true;
  }
  bool text(std::string& s) {
    std::uint64_t size = 0;
    if (!raw(size) || size > in_.size()) return false;
    s.assign(in_.data(), static_cast<std::size_t>(size));
    in_.remove_prefix(static_cast<std::size_t>(size));
    return true;
  }
  bool done() const { return in_.empty(); }

 private:
  std::string_view in_;
};

template <class Matrix>
void writeDoubles(Writer& w, const Matrix& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) w.raw(m.data()[i]);
}

template <class Matrix>
bool readDoubles(Reader& r, Matrix& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (!r.raw(m.data()[i])) return false;
  }
  return true;
}

}  // namespace

WorldCache::WorldCache(fs::path dir) : dir_(std::move(dir)) {}

WorldCache WorldCache::fromEnvironment() {
  if (!executableHash()) return WorldCache({});
  if (const char* dir = std::getenv("PEACOCK_CACHE_DIR")) return WorldCache(fs::path(dir));
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return WorldCache(fs::path(xdg) / "peacock-bench");
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return WorldCache(fs::path(home) / ".cache" / "peacock-bench");
  }
  return WorldCache({});
}

bool WorldCache::cacheable(std::string_view world_bytes) {
  // Even an include inside a comment counts: the test has to be obviously conservative. A
  // mesh is another file too (and its triangles would make a large entry).
  return world_bytes.find("<include") == std::string_view::npos &&
         world_bytes.find("<mesh") == std::string_view::npos;
}

std::uint64_t WorldCache::keyOf(std::string_view world_bytes) {
  std::uint64_t h = fnv1a(kMagic);
  h = fnv1a(SDF_VERSION_FULL, h);
  const std::uint64_t exe = executableHash().value_or(0);
  h = fnv1a(std::string_view(reinterpret_cast<const char*>(&exe), sizeof(exe)), h);
  return fnv1a(world_bytes, h);
}

std::optional<std::uint64_t> WorldCache::keyOfFile(const fs::path& world_file) {
  const std::optional<std::string> bytes = readAll(world_file);
  if (!bytes || !cacheable(*bytes)) return std::nullopt;
  return keyOf(*bytes);
}

fs::path WorldCache::entryFile(std::uint64_t key) const {
  char name[32];
  std::snprintf(name, sizeof(name), "world-%016llx.bin", static_cast<unsigned long long>(key));
  return dir_ / name;
}

std::optional<CachedWorld> WorldCache::find(std::uint64_t key) const {
  if (!enabled()) return std::nullopt;
  const std::optional<std::string> bytes = readAll(entryFile(key));
  if (!bytes) return std::nullopt;
  return decode(*bytes);
}

void WorldCache::store(std::uint64_t key, const CachedWorld& world) const {
  if (!enabled()) return;
  for (const Shape& s : world.shapes)
    if (s.type == ShapeType::mesh) return;  // not encoded: cacheable() keeps meshes out
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return;
  const fs::path file = entryFile(key);
  fs::path tmp = file;
  tmp += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::string bytes = encode(world);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      return;
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) fs::remove(tmp, ec);
}

std::string WorldCache::encode(const CachedWorld& world) {
  Writer w;
  w.bytes() += kMagic;
  w.raw(static_cast<std::uint64_t>(world.shapes.size()));
  for (const Shape& s : world.shapes) {
    w.text(s.model);
    w.text(s.link);
    w.text(s.collision);
    w.raw(static_cast<std::uint8_t>(s.type));
    writeDoubles(w, s.pose.matrix());
    writeDoubles(w, s.box_size);
    w.raw(s.radius);
    w.raw(s.length);
    writeDoubles(w, s.plane_normal);
    writeDoubles(w, s.plane_size);
  }
  w.text(world.console);
  w.raw(fnv1a(w.bytes()));  // checksum of everything before it
  return std::move(w.bytes());
}

std::optional<CachedWorld> WorldCache::decode(std::string_view bytes) {
  constexpr std::size_t kChecksum = sizeof(std::uint64_t);
  if (bytes.size() < kMagic.size() + kChecksum || !bytes.starts_with(kMagic)) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - kChecksum);
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + body.size(), kChecksum);
  if (checksum != fnv1a(body)) return std::nullopt;
  Reader r(body.substr(kMagic.size()));
  CachedWorld world;
  std::uint64_t count = 0;
  if (!r.raw(count)) return std::nullopt;
  for (std::uint64_t i = 0; i < count; ++i) {
    Shape s;
    std::uint8_t type = 0;
    if (!r.text(s.model) || !r.text(s.link) || !r.text(s.collision) || !r.raw(type) ||
        type > static_cast<std::uint8_t>(ShapeType::plane) || !readDoubles(r, s.pose.matrix()) ||
        !readDoubles(r, s.box_size) || !r.raw(s.radius) || !r.raw(s.length) ||
        !readDoubles(r, s.plane_normal) || !readDoubles(r, s.plane_size)) {
      return std::nullopt;
    }
    s.type = static_cast<ShapeType>(type);
    world.shapes.push_back(std::move(s));
  }
  if (!r.text(world.console) || !r.done()) return std::nullopt;
  return world;
}

}  // namespace peacock::env
