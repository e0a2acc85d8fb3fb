// OpenCL C 1.2 (not C++) helpers shared by the kernels, included with
// #include "ocl_common.h" (a .h so that it is not embedded as a program of its own;
// the include is resolved when the sources are embedded at build time).
#ifndef OCULAR_OCL_COMMON_H
#define OCULAR_OCL_COMMON_H

// Kernels with one work-item per element take a `uint n` and are launched on n rounded
// up to a whole work-group: they start with OCULAR_GUARD(n).
#define OCULAR_GUARD(n) if (get_global_id(0) >= (size_t)(n)) return

// The voxel of a point g given in voxel units relative to the grid's minimum corner:
// floor on every axis (a point exactly on a boundary belongs to the voxel above it),
// clamped to the grid; NaN goes to voxel 0 (fmax returns the non-NaN operand).
// Returns the flat index x + nx*(y + ny*z).
uint ocular_voxel_index(float3 g, int4 dims) {
  float3 hi = convert_float3(dims.xyz - (int3)(1));
  int3 v = convert_int3(fmin(fmax(floor(g), (float3)(0.0f)), hi));
  return (uint)v.x + (uint)dims.x * ((uint)v.y + (uint)dims.y * (uint)v.z);
}

#endif
