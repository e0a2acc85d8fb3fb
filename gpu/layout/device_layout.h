/* How a device record is declared once for three languages: the host's C++, the kernels'
 * OpenCL C and the shaders' GLSL (std430). A layout header (ses_patch_layout.h,
 * glyph_layout.h) lists each record's members once with these macros; every member is a
 * 16-byte vector (four floats or four 32-bit ints) or a 4x4 float matrix, so the C++ arrays, OpenCL float4/int4
 * and GLSL vec4/ivec4 have the same size and offsets by construction. Kernels and shaders
 * include the layout headers by relative path (resolved when they are embedded at build
 * time, cmake/embed_sources.cmake); the host includes them as usual. Comments are C-style
 * so that the file is valid in all three. */
#ifndef OCULAR_DEVICE_LAYOUT_H
#define OCULAR_DEVICE_LAYOUT_H

#if defined(__cplusplus)
#include <cstdint>
#define OCULAR_RECORD_BEGIN(name) struct name {
#define OCULAR_RECORD_END(name) };
#define OCULAR_F4(member) float member[4];
#define OCULAR_I4(member) int32_t member[4];
#define OCULAR_M4(member) float member[16]; /* column-major */
#elif defined(__OPENCL_VERSION__)
#define OCULAR_RECORD_BEGIN(name) typedef struct {
#define OCULAR_RECORD_END(name) } name;
#define OCULAR_F4(member) float4 member;
#define OCULAR_I4(member) int4 member;
#define OCULAR_M4(member) float16 member;
#else /* GLSL */
#define OCULAR_RECORD_BEGIN(name) struct name {
#define OCULAR_RECORD_END(name) };
#define OCULAR_F4(member) vec4 member;
#define OCULAR_I4(member) ivec4 member;
#define OCULAR_M4(member) mat4 member;
#endif

#endif
