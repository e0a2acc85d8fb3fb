// Writing and reading Frames (docs/aovs.md). Writes are atomic: the image goes to a
// temporary file in the target's folder ("<stem>.tmp-<pid>-<n><ext>") that is renamed over
// the target only after a successful close; on failure the temporary is removed and the
// old target, if any, is left untouched.
// Every value written must be finite (Z may be +inf, the background): a Frame holding
// NaN or inf is not written (std::runtime_error naming the plane and pixel).
// Errors: InputError for what the caller can fix (missing output folder, wrong extension,
// inconsistent Frame, unreadable or unsuitable input file); DeviceError for I/O failures.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/render/frame.h"

namespace ocular {

// The EXR channel names written for `frame`, in the order given to the writer:
// R G B A, then Z, N.X N.Y N.Z, AO AO_stderr, albedo.R albedo.G albedo.B, atom_id for the
// planes that are present. (OpenEXR itself stores channels sorted by name, and readers
// such as OpenImageIO present them in their own canonical order: look channels up by name.)
std::vector<std::string> exr_channel_names(const Frame& frame);

class AtomicFile;

// How images are encoded (not what they show).
struct ImageOutputOptions {
  int png_bits = 8;   // 8 or 16 bits per PNG channel
  double dpi = 72;    // resolution metadata: PNG pHYs, EXR xDensity
};

// An EXR and/or PNG output made all-or-nothing. The constructor checks the names and
// creates both temporaries at once, so an output that cannot be written (missing or
// read-only folder, a target that is a folder) fails before any rendering; write()
// completes both temporaries and only then renames them over their targets. An empty
// path leaves that file out. Removed on a signal like any AtomicFile.
class FrameOutput {
 public:
  FrameOutput(const std::string& exr_path, const std::string& png_path, const ImageOutputOptions& options = {});
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;
  void write(const Frame& frame);

 private:
  std::string exr_path_, png_path_;
  ImageOutputOptions options_;
  std::unique_ptr<AtomicFile> exr_, png_;
};

// One-part scanline OpenEXR, 32-bit float channels, ZIP compression; Frame::metadata as
// string attributes (keys must look like "namespace:name", e.g. "ocular:backend").
// R G B are premultiplied by A over no background (OpenEXR's convention): the Frame's
// background is taken out, RGB - (1 - A) * background, and named in the attribute
// "ocular:background" ("r g b" linear, or "transparent"); worldToCamera/worldToNDC when
// the Frame has them; xDensity from the resolution.
// atom_id is stored as float (exact below 2^24; larger ids are rejected).
void write_exr(const Frame& frame, const std::string& path);

// sRGB PNG of the color, 8 bits (or 16: ImageOutputOptions), each channel
// round(max * clamp(linear_to_srgb(c), 0, 1)), NaN -> 0: RGB as composited over the
// background, or, for a transparent Frame, RGBA with unassociated alpha (RGB / A).
void write_png(const Frame& frame, const std::string& path);

// Reads an EXR written by write_exr (or any EXR with at least R, G, B): the planes whose
// channels exist are filled (A defaults to 1 when absent), the others left empty; string
// attributes named "namespace:name" (other than oiio:/openexr:) become metadata; an
// "ocular:background" attribute sets Frame::background/transparent and composites RGB
// over it again, as write_exr's Frame had it.
Frame read_exr(const std::string& path);

}  // namespace ocular
