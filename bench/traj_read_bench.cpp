// `ocular_traj_read_bench FILE [--repeat N]`: how fast Ocular's own trajectory readers
// (XTC, TRR, DCD, multi-model PDB: common/traj/) decode a file. Opens it (the index of frame headers), then reads
// every frame N times in order into one reused frame, touching every coordinate. Prints one
// JSON line:
//   {"bench":"traj_read","format":"xtc","file":...,"atoms":...,"frames":...,"frames_per_s":...,
//    "repeat":N,"open_s":...,"read_s":...,"atoms_per_s":...,"checksum":...}
// frames_per_s counts frames read (frames x N) per second of wall clock, best pass of N
// (the least disturbed by other processes on a shared machine). bench/traj_read_bench.py runs
// it next to MDAnalysis and mdtraj on the same file.
#include <cstdio>
#include <string>

#include "bench/bench_util.h"
#include "common/traj/trajectory.h"

using namespace ocular;
using namespace ocular::bench;

int main(int argc, char** argv) {
  try {
    std::string file;
    int repeat = 20;
    for (ArgReader args(argc, argv); args.next();) {
      if (args.flag() == "--repeat") {
        repeat = std::stoi(args.value());
        if (repeat < 1) throw InputError("--repeat: at least 1");
      } else if (args.flag() == "--help" || args.flag() == "-h") {
        std::printf("usage: ocular_traj_read_bench FILE.xtc|FILE.trr [--repeat N]\n");
        return 0;
      } else if (!args.flag().empty() && args.flag()[0] == '-') {
        throw InputError("unknown option " + args.flag());
      } else {
        file = args.flag();
      }
    }
    if (file.empty()) throw InputError("usage: ocular_traj_read_bench TRAJECTORY [--repeat N]");

    const auto t_open = Clock::now();
    std::unique_ptr<TrajectoryReader> reader = open_trajectory(file);  // told by content
    const double open_s = seconds_since(t_open);
    if (!reader->warning().empty()) std::fprintf(stderr, "warning: %s\n", reader->warning().c_str());

    TrajectoryFrame frame;
    double checksum = 0;
    double best_pass_s = kInf, total_s = 0;
    for (int pass = 0; pass < repeat; ++pass) {
      const auto t0 = Clock::now();
      for (size_t k = 0; k < reader->frame_count(); ++k) {
        reader->read_frame(k, &frame);
        double sum = 0;
        for (const Vec3d& p : frame.position_A) sum += p.x + p.y + p.z;
        checksum += sum;
      }
      const double s = seconds_since(t0);
      best_pass_s = std::min(best_pass_s, s);
      total_s += s;
    }
    const double frames = double(reader->frame_count());
    json j;
    j["bench"] = "traj_read";
    j["format"] = reader->format();
    j["file"] = file;
    j["atoms"] = reader->atom_count();
    j["frames"] = reader->frame_count();
    j["frames_per_s"] = frames / best_pass_s;
    j["repeat"] = repeat;
    j["open_s"] = open_s;
    j["read_s"] = total_s;
    j["mean_frames_per_s"] = frames * repeat / total_s;
    j["atoms_per_s"] = frames * double(reader->atom_count()) / best_pass_s;
    j["checksum"] = checksum / repeat;
    std::printf("%s\n", j.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_traj_read_bench: %s\n", e.what());
    return 1;
  }
}
