/* Constants of the AO density volume shared by the host (gpu/compute/ao_volume_builder.cpp,
 * tests) and the kernels (ao_volume.cl): valid C++ and OpenCL C. Defined once here.
 *
 * Fixed point: the grid accumulates uint units of 2^-16 of a voxel's volume, so a fill
 * fraction f is stored as round(f * 65536). A voxel saturates at 2^32 - 1 units, i.e.
 * just under 65536 voxel volumes of primitives; a saturated voxel reads back as exactly
 * OCULAR_AO_SATURATED_FILL. */
#ifndef OCULAR_AO_VOLUME_SHARED_H
#define OCULAR_AO_VOLUME_SHARED_H

#define OCULAR_AO_FIXED_SHIFT 16
#define OCULAR_AO_FIXED_ONE 65536.0f             /* units per voxel volume: 2^OCULAR_AO_FIXED_SHIFT */
#define OCULAR_AO_SATURATED_FILL 65536.0f        /* what a saturated voxel reads back as */

#endif
