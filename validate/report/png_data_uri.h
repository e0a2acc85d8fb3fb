// An 8-bit RGB image as a PNG "data:" URI, so that the HTML report is one self-contained
// file (no side files, nothing fetched). PNG encoding by OpenImageIO, in memory.
#pragma once
#include <string>

#include "validate/report/aov_images.h"

namespace ocular::validate {

// RFC 4648 base64 (standard alphabet, '=' padding, no line breaks).
std::string base64_encode(const std::string& bytes);

// "data:image/png;base64,..."; throws DeviceError when OpenImageIO cannot encode.
std::string png_data_uri(const Rgb8Image& image);

}  // namespace ocular::validate
