// Kernel (.cl) and shader (.glsl) sources embedded at build time, with their
// #include "..." lines resolved (cmake/embed_sources.cmake). Names are paths relative
// to gpu/compute/kernels/ and gpu/raster/shaders/, e.g. kernel_source("ao_volume.cl").
#pragma once
#include <string>
#include <vector>

namespace ocular::rt {

const std::string* kernel_source(const std::string& name);   // nullptr when unknown
std::vector<std::string> kernel_source_names();
const std::string* shader_source(const std::string& name);   // nullptr when unknown
std::vector<std::string> shader_source_names();

}  // namespace ocular::rt
