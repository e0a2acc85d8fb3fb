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

// An EXR and/or PNG output made all-or-nothing. The constructor checks the names and
// creates both temporaries at once, so an output that cannot be written (missing or
// read-only folder, a target that is a folder) fails before any rendering; write()
// completes both temporaries and only then renames them over their targets. An empty
// path leaves that file out. Removed on a signal like any AtomicFile.
class FrameOutput {
 public:
  FrameOutput(const std::string& exr_path, const std::string& png_path);
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;
  void write(const Frame& frame);

 private:
  std::string exr_path_, png_path_;
  std::unique_ptr<AtomicFile> exr_, png_;
};

// One-part scanline OpenEXR, 32-bit float channels, ZIP compression; Frame::metadata as
// string attributes (keys must look like "namespace:name", e.g. "ocular:backend").
// atom_id is stored as float (exact below 2^24; larger ids are rejected).
void write_exr(const Frame& frame, const std::string& path);

// 8-bit sRGB PNG of the color: RGB only (A is dropped, RGB is already composited over
// the background), each channel round(255 * clamp(linear_to_srgb(c), 0, 1)), NaN -> 0.
void write_png(const Frame& frame, const std::string& path);

// Reads an EXR written by write_exr (or any EXR with at least R, G, B): the planes whose
// channels exist are filled (A defaults to 1 when absent), the others left empty; string
// attributes named "namespace:name" (other than oiio:/openexr:) become metadata.
Frame read_exr(const std::string& path);

}  // namespace ocular
