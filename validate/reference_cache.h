// A folder of converged reference renders, so that `ocular validate --reference-cache DIR`
// renders each reference once: iterating on real-time settings, or running the
// broken-backend checks, then costs only the real-time frames.
//
// An entry is keyed by everything that determines the reference image: the scene as
// scene_to_json writes it (at the size rendered), the reference options, the bytes of
// every structure file and the coordinates used (a trajectory's frame puts its own into
// the topology), a format version, and the identity (path, size, modification time) of
// the module that holds the reference code, so that a rebuilt Ocular never reuses old references. Entries are two files,
// ref-<key>.exr (the Frame, every AOV) and ref-<key>.json (the reference statistics of report.json), each written
// atomically; a missing or unreadable half counts as a miss.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/render/frame.h"
#include "common/scene/scene.h"

namespace ocular::validate {

struct CachedReference {
  Frame frame;
  nlohmann::json stats;  // report.json's "reference" object
};

// 64-bit FNV-1a of the inputs, as 16 hex digits. `options` is any text that fixes the
// reference options (target error, budget, rays, seed).
std::string reference_key(const Scene& scene, const std::string& options);

std::optional<CachedReference> load_cached_reference(const std::string& dir, const std::string& key);
void store_cached_reference(const std::string& dir, const std::string& key, const Frame& frame,
                            const nlohmann::json& stats);

}  // namespace ocular::validate
