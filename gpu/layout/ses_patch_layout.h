/* The records of the rt backend's SES patch buffers (the meaning of each field:
 * gpu/layout/ses_patches_gpu.h), declared once for the host, the OpenCL Contour-Buildup
 * (compute/kernels/ses_contour_buildup.cl) and the GLSL ray casting
 * (raster/shaders/ses_common.glsl). Positions are local (world minus the buffers' origin). */
#ifndef OCULAR_SES_PATCH_LAYOUT_H
#define OCULAR_SES_PATCH_LAYOUT_H
#include "device_layout.h"

#if defined(__cplusplus)
namespace ocular::rt {
#endif

OCULAR_RECORD_BEGIN(SesAtomGpu)
  OCULAR_F4(center_radius) /* xyz local center, w van der Waals radius r */
  OCULAR_F4(color)         /* rgb linear albedo, w SAS radius R = r + p */
  OCULAR_I4(ids)           /* x global atom id, y first cap (into caps), z cap count, w flags (bit 0: buried) */
OCULAR_RECORD_END(SesAtomGpu)

OCULAR_RECORD_BEGIN(SesCapGpu)
  OCULAR_F4(n_a)           /* xyz unit axis n, w a (exposed iff dot(u, n) <= a) */
OCULAR_RECORD_END(SesCapGpu)

OCULAR_RECORD_BEGIN(SesTorusGpu)
  OCULAR_F4(center_rho)    /* xyz local ring center, w rho (ring radius) */
  OCULAR_F4(axis_p)        /* xyz unit axis (atom i toward atom j), w probe radius p */
  OCULAR_F4(e1_phi0)       /* xyz unit e1 (perpendicular to the axis), w phi0 (rad) */
  OCULAR_F4(e2_phi1)       /* xyz e2 = axis x e1, w phi1 (rad) */
  OCULAR_F4(theta)         /* x theta_i, y theta_j, z radius of a bounding sphere about center, w 0 */
  OCULAR_I4(ids)           /* x atom i, y atom j (indices into atoms, i < j), z, w 0 */
OCULAR_RECORD_END(SesTorusGpu)

OCULAR_RECORD_BEGIN(SesProbeGpu)
  OCULAR_F4(center_p)      /* xyz local probe center, w p */
  OCULAR_I4(atoms)         /* x, y, z the touching atoms (indices into atoms), w first overlap (into probe_overlaps) */
  OCULAR_I4(counts)        /* x overlap count, y, z, w 0 */
OCULAR_RECORD_END(SesProbeGpu)

#if defined(__cplusplus)
}  /* namespace ocular::rt */
#endif

#endif
