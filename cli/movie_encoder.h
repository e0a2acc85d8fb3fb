// A movie from the images of a frame sequence (`ocular render TOPOLOGY TRAJECTORY -o
// out_%05d.exr --movie out.mp4`): Debian's ffmpeg, when installed, encodes the PNG images in
// their order into an H.264 MP4 (yuv420p, what every player reads; an odd width or height
// padded by one pixel). Without ffmpeg the image sequence is the output (the caller says so).
// The movie is written atomically: a failed or interrupted encode leaves no file.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace ocular {

class AtomicFile;

// Whether `ffmpeg` is on PATH.
bool ffmpeg_available();

class MovieEncoder {
 public:
  // Checks `path` (.mp4) and `fps` (0 < fps <= 1000) and creates the output's temporary, so
  // that a bad name or an unwritable folder fails before any frame is rendered: InputError.
  MovieEncoder(const std::string& path, double fps);
  ~MovieEncoder();
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  // Encodes `pngs` (in this order, all of one size) and renames the movie into place.
  // DeviceError with ffmpeg's own last line when it fails.
  void encode(const std::vector<std::string>& pngs);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double fps_;
  std::unique_ptr<AtomicFile> out_;
};

// `s` quoted for /bin/sh (single quotes; a quote inside becomes '\'').
std::string shell_quoted(const std::string& s);

}  // namespace ocular
