// A multi-model PDB file as a trajectory: each MODEL ... ENDMDL block is a frame (a file
// without MODEL records is one frame). Opening indexes the blocks' byte ranges; reading
// frame k parses that block alone with the structure reader (common/chem/structure_io.h),
// so altlocs and the atom order are those of the topology read from the same file, and
// every model must have the topology's atom count.
#pragma once
#include <memory>
#include <string>

#include "common/traj/trajectory.h"

namespace ocular {

std::unique_ptr<TrajectoryReader> open_pdb_models(const std::string& path);

}  // namespace ocular
