#include "cli/movie_encoder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"
#include "common/base/temporary_folder.h"
#include "common/base/text.h"

namespace ocular {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool ffmpeg_available() { return run_shell_command("command -v ffmpeg >/dev/null 2>&1") == 0; }

MovieEncoder::MovieEncoder(const std::string& path, double fps) : path_(path), fps_(fps) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".mp4") throw InputError("--movie '" + path + "': the movie must be an .mp4 file");
  if (!(fps > 0 && fps <= 1000)) throw InputError("--fps " + std::to_string(fps) + ": expected 0 < fps <= 1000");
  out_ = std::make_unique<AtomicFile>(path);
}

MovieEncoder::~MovieEncoder() = default;

void MovieEncoder::encode(const std::vector<std::string>& pngs) {
  if (pngs.empty()) throw InputError("--movie '" + path_ + "': no images to encode");
  // ffmpeg's image sequence wants consecutive numbers: links 000000.png, 000001.png, ... to
  // the images (whose names carry the frame index, with gaps when --frames has a step).
  const TemporaryFolder scratch("ocular-movie");
  for (size_t i = 0; i < pngs.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/%06zu.png", i);
    std::error_code ec;
    std::filesystem::create_symlink(std::filesystem::absolute(pngs[i]), scratch.path() + name, ec);
    if (ec) throw DeviceError("--movie: cannot link " + pngs[i] + " in " + scratch.path() + ": " + ec.message());
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps_);
  const std::string log = scratch.path() + "/ffmpeg.log";
  const std::string cmd = "ffmpeg -nostdin -hide_banner -loglevel error -y -framerate " + std::string(rate) +
                          " -i " + shell_quoted(scratch.path() + "/%06d.png") +
                          " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -movflags +faststart"
                          " -f mp4 " + shell_quoted(out_->temp_path()) + " 2> " + shell_quoted(log);
  const int rc = run_shell_command(cmd);
  if (rc != 0) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    throw DeviceError("--movie " + path_ + ": ffmpeg failed" + (last.empty() ? "" : ": " + shorten(last, 200)));
  }
  out_->commit();
}

}  // namespace ocular
