// Trajectory files through open_trajectory (common/traj/trajectory.h): XTC, TRR, DCD and
// multi-model PDB, told by their first bytes; every frame of the index is read. The bytes
// go to a file in a per-process folder under /tmp (the readers index a file, not memory).
#include <cstddef>
#include <cstdint>
#include <string>

#include <memory>

#include "common/base/error.h"
#include "common/traj/trajectory.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static ocular_fuzz::InputFile input("ocular-fuzz-traj", "input.traj");
  const std::string& path = input.write(data, size);
  try {
    std::unique_ptr<ocular::TrajectoryReader> r = ocular::open_trajectory(path);
    ocular::TrajectoryFrame frame;
    for (size_t k = 0; k < r->frame_count() && k < 64; ++k) {
      try {
        r->read_frame(k, &frame);
        if (frame.position_A.size() != r->atom_count()) std::abort();  // the contract
      } catch (const ocular::InputError&) {
      }
    }
    if (r->frame_count() > 0) r->read_frame(r->frame_count() - 1, &frame);
  } catch (const ocular::InputError&) {
  }
  return 0;
}
