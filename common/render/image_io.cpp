// EXR and PNG output of Frames through OpenImageIO, written atomically (see image_io.h
// and docs/aovs.md), and EXR input back into a Frame.
#include "common/render/image_io.h"


#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>

#include "common/base/atomic_file.h"
#include "common/base/color.h"
#include "common/base/error.h"
#include "common/base/resource_limits.h"
#include "common/base/text.h"

namespace ocular {

namespace {

namespace fs = std::filesystem;

constexpr int ROWS_PER_CHUNK = 16;         // one OpenEXR ZIP block
constexpr int32_t MAX_EXACT_ID = 1 << 24;  // float represents every integer below

// ---- checks done before anything touches the disk --------------------------------

bool valid_metadata_key(const std::string& key) {
  size_t colon = key.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == key.size()) return false;
  std::string ns = key.substr(0, colon);
  return ns != "oiio" && ns != "openexr";
}

// Every number written or read is finite; only Z may be +inf (the background,
// docs/aovs.md). A bad value read is the file's fault (InputError); one about to be
// written is a failure of the run (not written).
void check_finite(const Frame& f, const std::string& path, bool reading) {
  auto finite = [&](const char* name, const std::vector<float>& plane, int stride, bool z) {
    for (size_t k = 0; k < plane.size(); ++k) {
      const float v = plane[k];
      if (std::isfinite(v) || (z && v == HUGE_VALF)) continue;
      const size_t p = k / size_t(stride);
      const std::string where = "the " + std::string(name) + " plane holds " + std::to_string(v) + " at pixel (" +
                                std::to_string(p % size_t(f.width)) + ", " + std::to_string(p / size_t(f.width)) + ")";
      if (reading) throw InputError(path + ": " + where + " (values must be finite; Z may be +inf)");
      throw std::runtime_error(path + ": not written: " + where + "; every value written must be finite");
    }
  };
  finite("RGBA", f.rgba, 4, false);
  finite("Z", f.z, 1, true);
  finite("N", f.normal, 3, false);
  finite("AO", f.ao, 1, false);
  finite("AO_stderr", f.ao_stderr, 1, false);
  finite("albedo", f.albedo, 3, false);
}

void check_frame(const Frame& f, const std::string& path) {
  auto bad = [&](const std::string& msg) { throw InputError(path + ": inconsistent Frame: " + msg); };
  if (f.width <= 0 || f.height <= 0)
    bad("size " + std::to_string(f.width) + "x" + std::to_string(f.height) + " is empty");
  const size_t n = f.pixel_count();
  auto check = [&](const char* name, size_t size, size_t per_pixel, bool optional) {
    if ((optional && size == 0) || size == per_pixel * n) return;
    bad(std::string(name) + " has " + std::to_string(size) + " values, expected " +
        (optional ? "0 or " : "") + std::to_string(per_pixel * n) + " for " + std::to_string(f.width) + "x" +
        std::to_string(f.height));
  };
  check("rgba", f.rgba.size(), 4, false);
  check("z", f.z.size(), 1, true);
  check("normal", f.normal.size(), 3, true);
  check("ao", f.ao.size(), 1, true);
  check("ao_stderr", f.ao_stderr.size(), 1, true);
  check("albedo", f.albedo.size(), 3, true);
  check("atom_id", f.atom_id.size(), 1, true);
  for (int32_t id : f.atom_id)
    if (id < -1 || id >= MAX_EXACT_ID)
      bad("atom_id " + std::to_string(id) + " is outside -1..2^24-1 (not exact as a float channel)");
  check_finite(f, path, false);
  for (const auto& kv : f.metadata)
    if (!valid_metadata_key(kv.first))
      bad("metadata key \"" + kv.first + "\" must look like \"namespace:name\" (not oiio: or openexr:)");
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void check_output_path(const std::string& path, const char* ext) {
  if (lower_extension(path) != ext) throw InputError(path + ": expected a file name ending in " + ext);
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(path + ": output folder \"" + parent.string() + "\" does not exist");
}

// ---- atomic write ----------------------------------------------------------------

// fill(y0, y1, buffer) writes rows [y0, y1) as interleaved channels of type T.
template <typename T, typename Fill>
void write_temporary(AtomicFile& file, const std::string& path, const char* format, const OIIO::ImageSpec& spec,
                     Fill fill) {
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw DeviceError(path + ": OpenImageIO has no " + format + " writer: " + OIIO::geterror());
  if (!out->open(file.temp_path(), spec))
    throw DeviceError(path + ": cannot write " + file.temp_path() + ": " + out->geterror());
  std::vector<T> rows;
  for (int y0 = 0; y0 < spec.height; y0 += ROWS_PER_CHUNK) {
    const int y1 = std::min(y0 + ROWS_PER_CHUNK, spec.height);
    rows.assign(size_t(y1 - y0) * size_t(spec.width) * size_t(spec.nchannels), T(0));
    fill(y0, y1, rows.data());
    if (!out->write_scanlines(y0, y1, 0, spec.format, rows.data())) {
      std::string err = out->geterror();
      out->close();
      throw DeviceError(path + ": cannot write " + file.temp_path() + ": " + err);
    }
  }
  if (!out->close()) throw DeviceError(path + ": cannot write " + file.temp_path() + ": " + out->geterror());
}

// One channel of the EXR: where its values come from.
struct ChannelSource {
  const float* f = nullptr;    // float plane, or
  const int32_t* i = nullptr;  // atom_id plane
  int stride = 1, offset = 0;
};

void add_planes(const Frame& f, std::vector<std::string>* names, std::vector<ChannelSource>* sources) {
  auto add = [&](const char* name, const std::vector<float>& plane, int stride, int offset) {
    if (plane.empty()) return;
    names->push_back(name);
    if (sources) sources->push_back({plane.data(), nullptr, stride, offset});
  };
  add("R", f.rgba, 4, 0);
  add("G", f.rgba, 4, 1);
  add("B", f.rgba, 4, 2);
  add("A", f.rgba, 4, 3);
  add("Z", f.z, 1, 0);
  add("N.X", f.normal, 3, 0);
  add("N.Y", f.normal, 3, 1);
  add("N.Z", f.normal, 3, 2);
  add("AO", f.ao, 1, 0);
  add("AO_stderr", f.ao_stderr, 1, 0);
  add("albedo.R", f.albedo, 3, 0);
  add("albedo.G", f.albedo, 3, 1);
  add("albedo.B", f.albedo, 3, 2);
  if (!f.atom_id.empty()) {
    names->push_back("atom_id");
    if (sources) sources->push_back({nullptr, f.atom_id.data(), 1, 0});
  }
}

uint8_t to_srgb8(float linear) {
  if (!(linear > 0)) return 0;  // also NaN
  const double s = linear_to_srgb(linear);
  if (s >= 1) return 255;
  return uint8_t(std::floor(s * 255.0 + 0.5));
}

// OpenEXR reads most attribute types by their own layout, not by the declared size: a
// size that disagrees would put its reader and ours out of step (found by fuzzing: a
// chlist read past its declared end, then a "1.6 GB" attribute). Checks the value of
// `type` against `size` and leaves `in` after the value.
// What one part's header says about the size of its pixels (the attributes OpenEXR
// sizes its buffers by).
struct ExrLayout {
  int64_t x_min = 0, y_min = 0, x_max = -1, y_max = -1;  // dataWindow
  int64_t bytes_per_pixel = 0;                           // over the channel list
  int compression = 0;                                   // OpenEXR's enum
  int64_t tile_x = 0, tile_y = 0;                        // tiledesc (0: scanlines)
};

int64_t read_le32(const char* p) {
  return int32_t(uint32_t(uint8_t(p[0])) | uint32_t(uint8_t(p[1])) << 8 | uint32_t(uint8_t(p[2])) << 16 |
                 uint32_t(uint8_t(p[3])) << 24);
}

template <typename Bad>
void check_exr_attribute(std::ifstream& in, const std::string& name, const std::string& type, int64_t size, Bad bad,
                         ExrLayout* layout) {
  static const std::map<std::string, int64_t> fixed = {
      {"int", 4},      {"float", 4},      {"double", 8},     {"box2i", 16},        {"box2f", 16},
      {"v2i", 8},      {"v2f", 8},        {"v2d", 16},       {"v3i", 12},          {"v3f", 12},
      {"v3d", 24},     {"m33f", 36},      {"m33d", 72},      {"m44f", 64},         {"m44d", 128},
      {"compression", 1}, {"lineOrder", 1}, {"envmap", 1},    {"deepImageState", 1}, {"chromaticities", 32},
      {"tiledesc", 9}, {"rational", 8},   {"timecode", 8},   {"keycode", 28}};
  const std::string what = "attribute \"" + shorten(name, 40) + "\" of type " + shorten(type, 20);
  auto f = fixed.find(type);
  if (f != fixed.end() && f->second != size)
    bad(what + " has size " + std::to_string(size) + ", expected " + std::to_string(f->second));
  if (type == "chlist" || type == "preview") {
    std::string v(size_t(size), '\0');
    if (!in.read(v.data(), size)) bad(what + " is truncated");
    if (type == "preview") {
      if (size < 8) bad(what + " is shorter than its dimensions");
      auto u32 = [&](size_t at) {
        return uint64_t(uint8_t(v[at])) | uint64_t(uint8_t(v[at + 1])) << 8 | uint64_t(uint8_t(v[at + 2])) << 16 |
               uint64_t(uint8_t(v[at + 3])) << 24;
      };
      if (8 + 4 * u32(0) * u32(4) != uint64_t(size)) bad(what + " does not hold its width x height pixels");
      return;
    }
    // chlist: (name NUL, 16 bytes)* NUL, ending exactly at the declared size.
    size_t at = 0;
    for (;;) {
      const size_t nul = v.find('\0', at);
      if (nul == std::string::npos) bad(what + " is not terminated");
      if (nul == at) {
        if (nul + 1 != v.size()) bad(what + " ends before its declared size");
        return;
      }
      at = nul + 1 + 16;
      if (at > v.size()) bad(what + " is truncated");
      const int64_t pixel_type = read_le32(v.data() + nul + 1);  // UINT, HALF, FLOAT
      if (name == "channels") layout->bytes_per_pixel += pixel_type == 1 ? 2 : 4;
    }
  }
  if ((name == "dataWindow" && type == "box2i") || (name == "compression" && type == "compression") ||
      (name == "tiles" && type == "tiledesc")) {
    char v[16];
    if (!in.read(v, size)) bad(what + " is truncated");
    if (type == "box2i") {
      layout->x_min = read_le32(v);
      layout->y_min = read_le32(v + 4);
      layout->x_max = read_le32(v + 8);
      layout->y_max = read_le32(v + 12);
    } else if (type == "compression") {
      layout->compression = uint8_t(v[0]);
    } else {
      layout->tile_x = uint32_t(read_le32(v));
      layout->tile_y = uint32_t(read_le32(v + 4));
    }
    return;
  }
  in.seekg(size, std::ios::cur);
}

// The bytes of pixels a file of `file_bytes` can plausibly hold: no EXR compression packs
// more than ~1000:1 (deflate's limit), so 4096:1 is generous; 1 MiB at least. (A 64 MiB
// floor let a 527-byte file declaring 1058568 x 1 x 14 floats make OpenEXR allocate
// line buffers of 59 MB each: found by fuzzing.)
double max_exr_pixel_bytes(double file_bytes) { return std::max(4096.0 * file_bytes, 1024.0 * 1024); }

// Refuses a part whose pixels, or whose decoding buffers, a file this small cannot need:
// OpenEXR allocates a block of scanlines (up to 256 for DWAB) or a tile per thread when
// the file is opened (found by fuzzing: a 2 kB file declaring 2097160 x 8 pixels of 14
// channels made it ask for 1.9 GB), before any pixel is read.
template <typename Bad>
void check_exr_layout(const ExrLayout& l, double file_bytes, Bad bad) {
  const double width = double(l.x_max) - double(l.x_min) + 1, height = double(l.y_max) - double(l.y_min) + 1;
  if (!(width >= 1 && height >= 1) || l.bytes_per_pixel == 0) return;  // OpenImageIO reports it
  static const int kLinesPerBlock[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};  // NONE .. DWAB
  const double lines = l.compression >= 0 && l.compression < 10 ? kLinesPerBlock[l.compression] : 256;
  const double bpp = double(l.bytes_per_pixel);
  const double pixels = width * height * bpp;
  const double block = l.tile_x > 0 ? double(l.tile_x) * double(l.tile_y) * bpp : width * std::min(height, lines) * bpp;
  const double limit = max_exr_pixel_bytes(file_bytes);
  if (pixels > limit || block > limit)
    bad("declares " + std::to_string(int64_t(width)) + "x" + std::to_string(int64_t(height)) + " pixels of " +
        std::to_string(l.bytes_per_pixel) + " bytes (" + format_bytes(std::max(pixels, block)) + ") in a file of " +
        format_bytes(file_bytes) + ": more than any EXR compression holds (truncated or corrupt)");
}

// Walks the EXR header's attributes (name, type, int32 size, value) before OpenEXR does:
// OpenEXR allocates what a size claims, so a 100-byte file claiming a 1.8 GB attribute
// would spend the memory (found by fuzzing). Every size must fit in the file.
void check_exr_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t file_size = fs::file_size(path, ec);
  if (!in || ec) return;  // OpenImageIO reports it
  unsigned char magic[8];
  if (!in.read(reinterpret_cast<char*>(magic), 8)) return;
  if (!(magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01)) return;  // not EXR
  const bool multipart = (magic[5] & 0x10) != 0;
  auto read_word = [&](std::string* w) {
    w->clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (w->size() >= 255) return false;
      *w += c;
    }
    return false;
  };
  auto bad = [&](const std::string& why) { throw InputError(path + ": corrupt EXR header: " + why); };
  for (int parts = 0, attributes = 0; parts < 4096; ++parts) {
    ExrLayout layout;
    for (;;) {
      std::string name, type;
      if (!read_word(&name)) bad("an attribute name is not terminated");
      if (name.empty()) break;  // end of this header
      if (++attributes > 100000) bad("too many attributes");
      if (!read_word(&type)) bad("attribute \"" + shorten(name, 40) + "\" has no type");
      unsigned char sz[4];
      if (!in.read(reinterpret_cast<char*>(sz), 4)) bad("attribute \"" + shorten(name, 40) + "\" is truncated");
      const int64_t size = int32_t(uint32_t(sz[0]) | uint32_t(sz[1]) << 8 | uint32_t(sz[2]) << 16 | uint32_t(sz[3]) << 24);
      const int64_t left = int64_t(file_size) - int64_t(in.tellg());
      if (size < 0 || size > left)
        bad("attribute \"" + shorten(name, 40) + "\" claims " + std::to_string(size) + " bytes, " +
            std::to_string(left) + " remain in the file");
      check_exr_attribute(in, name, type, size, bad, &layout);
    }
    check_exr_layout(layout, double(file_size), [&](const std::string& why) { throw InputError(path + ": " + why); });
    if (!multipart) return;
    if (in.peek() == 0) return;  // the empty header that ends a multi-part list
  }
}

}  // namespace

std::vector<std::string> exr_channel_names(const Frame& frame) {
  std::vector<std::string> names;
  add_planes(frame, &names, nullptr);
  return names;
}

namespace {

std::string background_attribute(const Frame& frame) {
  if (frame.transparent) return "transparent";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", double(frame.background.r), double(frame.background.g),
                double(frame.background.b));
  return buf;
}

void add_resolution(OIIO::ImageSpec& spec, double dpi) {
  spec.attribute("XResolution", float(dpi));
  spec.attribute("YResolution", float(dpi));
  spec.attribute("ResolutionUnit", "in");
}

// The EXR's DateTime (OpenImageIO writes the current time otherwise): SOURCE_DATE_EPOCH
// (seconds since 1970, the reproducible-builds convention) when set, so that two runs of
// the same scene, or one run spread over MPI ranks, give byte-identical files.
void add_reproducible_date(OIIO::ImageSpec& spec) {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (!epoch || !*epoch) return;
  char* end = nullptr;
  const long long t = std::strtoll(epoch, &end, 10);
  if (*end != '\0' || t < 0 || t > 253402300799LL) return;  // not a plain date up to year 9999: ignored
  const std::time_t tt = std::time_t(t);
  std::tm utc{};
  gmtime_r(&tt, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &utc);
  spec.attribute("DateTime", buf);
}

void write_exr_temporary(const Frame& frame, AtomicFile& file, const std::string& path, const ImageOutputOptions& opt) {
  std::vector<std::string> names;
  std::vector<ChannelSource> sources;
  add_planes(frame, &names, &sources);
  OIIO::ImageSpec spec(frame.width, frame.height, int(names.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = 3;
  spec.z_channel = frame.z.empty() ? -1 : 4;
  spec.attribute("compression", "zip");
  spec.attribute("oiio:ColorSpace", "Linear");
  add_resolution(spec, opt.dpi);
  for (const auto& kv : frame.metadata) spec.attribute(kv.first, kv.second);
  spec.attribute("ocular:background", background_attribute(frame));
  add_reproducible_date(spec);
  if (frame.world_to_camera.size() == 16) spec.attribute("worldtocamera", OIIO::TypeMatrix44, frame.world_to_camera.data());
  if (frame.world_to_ndc.size() == 16) spec.attribute("worldtoNDC", OIIO::TypeMatrix44, frame.world_to_ndc.data());
  const size_t w = size_t(frame.width);
  // RGB premultiplied by A over no background (OpenEXR's convention, what a compositor's
  // "over" expects): the background the Frame was composited over is taken out.
  const Rgb bg = frame.transparent ? Rgb(0, 0, 0) : frame.background;
  write_temporary<float>(file, path, "openexr", spec, [&](int y0, int y1, float* out) {
    for (size_t p = size_t(y0) * w; p < size_t(y1) * w; ++p) {
      float* px = out;
      for (const ChannelSource& c : sources) {
        const size_t k = p * size_t(c.stride) + size_t(c.offset);
        *out++ = c.f ? c.f[k] : float(c.i[k]);
      }
      // (Not clamped at 0: read_exr's inverse then gives the Frame back to float rounding.)
      const float uncovered = 1.0f - px[3];
      px[0] -= uncovered * bg.r;
      px[1] -= uncovered * bg.g;
      px[2] -= uncovered * bg.b;
    }
  });
}

uint16_t to_srgb16(float linear) {
  if (!(linear > 0)) return 0;  // also NaN
  const double s = linear_to_srgb(linear);
  if (s >= 1) return 65535;
  return uint16_t(std::floor(s * 65535.0 + 0.5));
}

template <typename T, typename Encode>
void write_png_pixels(const Frame& frame, AtomicFile& file, const std::string& path, const ImageOutputOptions& opt,
                      OIIO::TypeDesc type, Encode encode) {
  // Opaque: RGB as composited over the background. Transparent: RGBA with unassociated
  // alpha (PNG's convention): the premultiplied color divided by A.
  const int channels = frame.transparent ? 4 : 3;
  OIIO::ImageSpec spec(frame.width, frame.height, channels, type);
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (frame.transparent) {
    spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the values below are unassociated already
  }
  add_resolution(spec, opt.dpi);
  for (const auto& kv : frame.metadata) spec.attribute(kv.first, kv.second);
  const size_t w = size_t(frame.width);
  write_temporary<T>(file, path, "png", spec, [&](int y0, int y1, T* out) {
    for (size_t p = size_t(y0) * w; p < size_t(y1) * w; ++p) {
      const float* px = &frame.rgba[4 * p];
      if (!frame.transparent) {
        for (size_t c = 0; c < 3; ++c) *out++ = encode(px[c]);
        continue;
      }
      const float a = std::clamp(px[3], 0.0f, 1.0f);
      for (size_t c = 0; c < 3; ++c) *out++ = a > 0 ? encode(px[c] / a) : T(0);
      *out++ = T(std::floor(double(a) * double(std::numeric_limits<T>::max()) + 0.5));
    }
  });
}

void write_png_temporary(const Frame& frame, AtomicFile& file, const std::string& path, const ImageOutputOptions& opt) {
  if (opt.png_bits == 16)
    write_png_pixels<uint16_t>(frame, file, path, opt, OIIO::TypeDesc::UINT16, to_srgb16);
  else
    write_png_pixels<uint8_t>(frame, file, path, opt, OIIO::TypeDesc::UINT8, to_srgb8);
}

}  // namespace

FrameOutput::FrameOutput(const std::string& exr_path, const std::string& png_path, const ImageOutputOptions& options)
    : exr_path_(exr_path), png_path_(png_path), options_(options) {
  if (options.png_bits != 8 && options.png_bits != 16) throw InputError("PNG depth must be 8 or 16 bits");
  if (!(options.dpi > 0 && options.dpi <= 1e6)) throw InputError("image resolution must be in (0, 1e6] dots per inch");
  if (!exr_path.empty()) check_output_path(exr_path, ".exr");
  if (!png_path.empty()) check_output_path(png_path, ".png");
  if (!exr_path.empty()) exr_ = std::make_unique<AtomicFile>(exr_path);
  if (!png_path.empty()) png_ = std::make_unique<AtomicFile>(png_path);
}

FrameOutput::~FrameOutput() = default;

void FrameOutput::write(const Frame& frame) {
  if (exr_) check_frame(frame, exr_path_);
  if (png_) check_frame(frame, png_path_);
  // Both temporaries complete before either replaces its target: a failure leaves the
  // old pair (or nothing) and never a new EXR beside an old PNG.
  if (exr_) write_exr_temporary(frame, *exr_, exr_path_, options_);
  if (png_) write_png_temporary(frame, *png_, png_path_, options_);
  if (exr_) exr_->commit();
  if (png_) png_->commit();
}

void write_exr(const Frame& frame, const std::string& path) { FrameOutput(path, "").write(frame); }

void write_png(const Frame& frame, const std::string& path) { FrameOutput("", path).write(frame); }

Frame read_exr(const std::string& path) {
  {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not an EXR file");
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    const uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > resource_limits().max_input_bytes) fail_input_too_large(path, double(size));
  }
  check_exr_header(path);
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path + ": cannot read image: " + shorten(OIIO::geterror(), 200));
  if (std::string(in->format_name()) != "openexr")
    throw InputError(path + ": not an OpenEXR file (" + in->format_name() + ")");
  const OIIO::ImageSpec spec = in->spec();
  if (spec.deep || spec.depth > 1 || spec.x != 0 || spec.y != 0)
    throw InputError(path + ": unsupported EXR layout (deep, volume or offset data window)");
  std::map<std::string, int> index;
  for (int c = 0; c < spec.nchannels; ++c) index[spec.channelnames[size_t(c)]] = c;
  const int nch = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || nch <= 0) throw InputError(path + ": empty image");
  // The pixels as read, the planes, and the caller's copies: about three times the floats.
  check_memory(3.0 * 4.0 * double(spec.width) * double(spec.height) * double(nch),
               path + ": reading a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " EXR of " +
                   std::to_string(nch) + " channels");
  Frame f;
  f.width = spec.width;
  f.height = spec.height;
  const size_t n = f.pixel_count();
  std::vector<float> px(n * size_t(nch));
  // OpenImageIO 2.4's read_image/read_scanlines allocate a buffer of 256 scanlines whatever
  // the height (found by fuzzing: a 1 kB file declaring 327681x1 pixels asked for 1.6 GB);
  // an image lower than that is read a scanline at a time, which allocates one scanline.
  bool read_ok = true;
  if (f.height >= 256) {
    read_ok = in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, px.data());
  } else {
    const size_t row = size_t(f.width) * size_t(nch);
    for (int y = 0; y < f.height && read_ok; ++y)
      read_ok = in->read_scanline(y, 0, OIIO::TypeDesc::FLOAT, px.data() + size_t(y) * row);
  }
  if (!read_ok)
    throw InputError(path + ": cannot read pixels (truncated or corrupt EXR?): " + shorten(in->geterror(), 200));
  in->close();

  // Copies channels `names` (all or none must exist) into `plane`; false when none exist.
  auto gather = [&](std::initializer_list<const char*> names, std::vector<float>& plane, int stride) {
    int found = 0;
    for (const char* name : names) found += index.count(name) ? 1 : 0;
    if (found == 0) return false;
    if (found != int(names.size()))
      throw InputError(path + ": incomplete channel group starting with \"" + *names.begin() + "\"");
    plane.assign(n * size_t(stride), 0.0f);
    int offset = 0;
    for (const char* name : names) {
      const int c = index[name];
      for (size_t p = 0; p < n; ++p)
        plane[p * size_t(stride) + size_t(offset)] = px[p * size_t(nch) + size_t(c)];
      ++offset;
    }
    return true;
  };
  std::vector<float> rgb, alpha;
  if (!gather({"R", "G", "B"}, rgb, 3)) throw InputError(path + ": no R, G, B channels");
  const bool has_alpha = gather({"A"}, alpha, 1);
  f.rgba.resize(4 * n);
  for (size_t p = 0; p < n; ++p) {
    for (size_t c = 0; c < 3; ++c) f.rgba[4 * p + c] = rgb[3 * p + c];
    f.rgba[4 * p + 3] = has_alpha ? alpha[p] : 1.0f;
  }
  gather({"Z"}, f.z, 1);
  gather({"N.X", "N.Y", "N.Z"}, f.normal, 3);
  gather({"AO"}, f.ao, 1);
  gather({"AO_stderr"}, f.ao_stderr, 1);
  gather({"albedo.R", "albedo.G", "albedo.B"}, f.albedo, 3);
  std::vector<float> ids;
  if (gather({"atom_id"}, ids, 1)) {
    f.atom_id.resize(n);
    for (size_t p = 0; p < n; ++p) {
      const float v = ids[p];
      if (!(v >= -1 && v < float(MAX_EXACT_ID)) || v != std::floor(v))
        throw InputError(path + ": atom_id " + std::to_string(v) + " is not an atom index or -1");
      f.atom_id[p] = int32_t(v);
    }
  }
  for (const auto& p : spec.extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING && valid_metadata_key(p.name().string()))
      f.metadata[p.name().string()] = p.get_string();
  // Ocular's files hold premultiplied RGB: composited again over the background they name,
  // as the Frame was in memory (a file without the attribute is taken as it is).
  auto bg = f.metadata.find("ocular:background");
  if (bg != f.metadata.end()) {
    f.metadata.erase(bg);
    const std::string text = spec.get_string_attribute("ocular:background");
    float r = 0, g = 0, b = 0;
    char extra = 0;
    if (text == "transparent") {
      f.transparent = true;
      f.background = Rgb(0, 0, 0);
    } else if (std::sscanf(text.c_str(), "%f %f %f %c", &r, &g, &b, &extra) == 3 && std::isfinite(r) &&
               std::isfinite(g) && std::isfinite(b) && r >= 0 && g >= 0 && b >= 0) {
      f.background = Rgb(r, g, b);
      for (size_t p = 0; p < n; ++p) {
        const float uncovered = 1.0f - f.rgba[4 * p + 3];
        f.rgba[4 * p + 0] += uncovered * r;
        f.rgba[4 * p + 1] += uncovered * g;
        f.rgba[4 * p + 2] += uncovered * b;
      }
    } else {
      throw InputError(path + ": attribute ocular:background \"" + shorten(text, 60) +
                       "\" is neither \"transparent\" nor three linear components");
    }
  }
  check_finite(f, path, true);
  return f;
}

}  // namespace ocular
