// The camera of a scene: the explicit one of its "camera" key, or one auto-framed on the
// primitives its representations produced.
#pragma once
#include "common/render/camera.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"

namespace ocular {

// The camera of the scene: explicit, or auto-framed on the primitives whose atoms the
// camera's frame_selection selects (all primitives when it selects none).
Camera make_camera(const Scene& scene, const SceneGeometry& geometry);

}  // namespace ocular
