#include "common/traj/trajectory.h"

#include "common/base/error.h"
#include "common/traj/dcd_reader.h"
#include "common/traj/pdb_models_reader.h"
#include "common/traj/trajectory_format.h"
#include "common/traj/trr_reader.h"
#include "common/traj/xtc_reader.h"

namespace ocular {

std::unique_ptr<TrajectoryReader> open_trajectory(const std::string& path) {
  switch (detect_trajectory_format(path)) {
    case TrajectoryFormat::Xtc: return open_xtc(path);
    case TrajectoryFormat::Trr: return open_trr(path);
    case TrajectoryFormat::Dcd: return open_dcd(path);
    case TrajectoryFormat::Pdb: return open_pdb_models(path);
    default:
      throw InputError(path + ": not a trajectory Ocular reads (XTC, TRR, DCD or multi-model PDB, told by their "
                              "first bytes)");
  }
}

}  // namespace ocular
