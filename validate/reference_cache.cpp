#include "validate/reference_cache.h"

#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "common/render/image_io.h"
#include "common/base/hash.h"
#include "common/scene/scene_json.h"

namespace ocular::validate {

namespace {

constexpr const char* FORMAT = "ocular reference cache v1";

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the structure file");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string stem(const std::string& dir, const std::string& key) { return dir + "/ref-" + key; }

// The size and modification time of the file that holds this code (the ocular-validate
// module, or a test program; not the launcher, which a rebuild of the renderer leaves as
// it is): any rebuild gives new keys, so a cache never outlives the code that filled it.
std::string program_identity() {
  std::error_code ec;
  Dl_info info{};
  std::filesystem::path exe;
  if (dladdr(reinterpret_cast<void*>(&program_identity), &info) && info.dli_fname && info.dli_fname[0])
    exe = std::filesystem::canonical(info.dli_fname, ec);
  if (exe.empty() || ec) exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "unknown program";
  const auto size = std::filesystem::file_size(exe, ec);
  const auto time = std::filesystem::last_write_time(exe, ec).time_since_epoch().count();
  return exe.string() + " " + std::to_string(size) + " " + std::to_string(time);
}

}  // namespace

std::string reference_key(const Scene& scene, const std::string& options) {
  uint64_t h = kFnv1aBasis;
  fnv1a(h, FORMAT);
  fnv1a(h, program_identity());
  fnv1a(h, scene_to_json(scene));
  fnv1a(h, options);
  for (const StructureSource& s : scene.structures) {
    fnv1a(h, read_all(s.path));
    // The coordinates used, which are not the file's for a trajectory's frame.
    if (s.data && !s.data->position.empty())
      fnv1a(h, std::string(reinterpret_cast<const char*>(s.data->position.data()),
                           s.data->position.size() * sizeof(s.data->position[0])));
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

std::optional<CachedReference> load_cached_reference(const std::string& dir, const std::string& key) {
  const std::string base = stem(dir, key);
  std::error_code ec;
  if (!std::filesystem::exists(base + ".exr", ec) || !std::filesystem::exists(base + ".json", ec)) return std::nullopt;
  try {
    CachedReference c;
    c.frame = read_exr(base + ".exr");
    std::ifstream in(base + ".json");
    c.stats = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
    if (!c.stats.is_object() || c.frame.ao.empty() || c.frame.ao_stderr.empty()) return std::nullopt;
    return c;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged entry is re-rendered and overwritten
  }
}

void store_cached_reference(const std::string& dir, const std::string& key, const Frame& frame,
                            const nlohmann::json& stats) {
  const std::string base = stem(dir, key);
  write_exr(frame, base + ".exr");
  write_text_file_atomically(base + ".json", stats.dump(2) + "\n");
}

}  // namespace ocular::validate
