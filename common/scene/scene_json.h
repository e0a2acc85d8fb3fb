// The JSON form of a Scene (docs/scene-format.md): a strict parser whose every error is
// an InputError "file: $.json.path: message" (or "file:line:column: ..." for malformed
// JSON), and the inverse, for reports. Structures are not loaded here: StructureSource::
// path is resolved to an absolute path and StructureSource::data is left empty.
#pragma once
#include <string>

#include "common/scene/scene.h"

namespace ocular {

// Parses a scene from `text`. `file_for_messages` prefixes every error message;
// relative structure paths are resolved against `base_dir` (itself made absolute
// against the current folder; "" means the current folder), which is also stored in
// Scene::base_dir.
Scene parse_scene_json(const std::string& text, const std::string& file_for_messages,
                       const std::string& base_dir);

// Reads and parses the scene file at `path`; base_dir is the file's folder.
Scene load_scene_file(const std::string& path);

// The scene as JSON (2-space indented), in the same form parse_scene_json reads, with
// every setting spelled out. parse_scene_json(scene_to_json(s), ...) gives back `s`
// (structure data aside) whenever its colors are "#rrggbb" colors or the defaults.
std::string scene_to_json(const Scene& scene);

}  // namespace ocular
