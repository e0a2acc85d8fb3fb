// Triangle mesh export (the Gaussian surface of either backend): PLY and Wavefront OBJ,
// both written atomically (common/base/atomic_file.h: a temporary name in the target folder,
// then renamed), in world coordinates (A): origin_A + positions, in double precision.
//  - PLY: binary little-endian; vertex x y z (double), nx ny nz (float) when the mesh has
//    normals, red green blue (uchar, sRGB-encoded from the linear colors) when it has
//    colors; face list (uchar count, uint indices). Comments name the units and origin.
//  - OBJ: "v x y z" (%.17g) per vertex, "vn" per vertex when the mesh has normals,
//    faces "f a//a b//b c//c" (1-based; "f a b c" without normals). Colors are not
//    written (OBJ has no standard vertex color).
// InputError when the file cannot be created (bad folder, no permission) or the mesh is
// inconsistent (attribute counts, indices out of range); DeviceError when writing fails.
#pragma once
#include <string>

#include "common/base/triangle_mesh.h"

namespace ocular {

void write_ply(const std::string& path, const TriangleMesh& mesh);
void write_obj(const std::string& path, const TriangleMesh& mesh);

}  // namespace ocular
