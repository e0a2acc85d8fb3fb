// The Python oracle of the XTC and TRR reader tests (MDAnalysis and mdtraj read a file into
// OUT.json + OUT.bin; MDAnalysis writes random XTCs and rewrites an XTC as TRR), run with
// xdr_test::run_python_script.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/traj/xdr_test_support.h"

namespace ocular::xdr_test {

inline const char* const kXdrOracle = R"PY(
import json, sys, warnings
warnings.filterwarnings("ignore")
import numpy as np

def read(module, path, out):
    frames, pos = [], []
    if module == "mda":
        from MDAnalysis.coordinates.XTC import XTCReader
        from MDAnalysis.coordinates.TRR import TRRReader
        r = (TRRReader if path.endswith(".trr") else XTCReader)(path)
        natoms = r.n_atoms
        for ts in r:
            pos.append(np.asarray(ts.positions, dtype=np.float64))
            box = ts.triclinic_dimensions
            frames.append({"time": float(ts.time), "step": int(ts.data.get("step", -1)),
                           "box": None if box is None else np.asarray(box, dtype=np.float64).ravel().tolist()})
    else:
        import mdtraj.formats as mf
        f = (mf.TRRTrajectoryFile if path.endswith(".trr") else mf.XTCTrajectoryFile)(path)
        got = f.read()
        xyz, time, step, box = got[0], got[1], got[2], got[3]
        natoms = xyz.shape[1]
        for k in range(xyz.shape[0]):
            pos.append(np.asarray(xyz[k], dtype=np.float64) * 10.0)
            b = None if box is None else (np.asarray(box[k], dtype=np.float64) * 10.0).ravel().tolist()
            if b is not None and not any(b):
                b = None
            frames.append({"time": float(time[k]), "step": int(step[k]), "box": b})
    with open(out + ".bin", "wb") as fb:
        for p in pos:
            fb.write(np.ascontiguousarray(p, dtype="<f8").tobytes())
    with open(out + ".json", "w") as fj:
        json.dump({"atoms": int(natoms), "frames": frames}, fj)

def write_random(path, natoms, nframes, digits, box_nm, step_nm, seed):
    # Chains of atoms a random step apart, chains scattered over the box: both large and
    # small (run-length) atoms, at the given precision.
    import MDAnalysis as mda
    from MDAnalysis.coordinates.XTC import XTCWriter
    rng = np.random.default_rng(seed)
    u = mda.Universe.empty(natoms, trajectory=True)
    with XTCWriter(path, natoms, precision=digits) as w:
        for k in range(nframes):
            x = np.empty((natoms, 3))
            i = 0
            while i < natoms:
                n = min(natoms - i, int(rng.integers(1, 12)))
                start = rng.uniform(0, box_nm, 3)
                steps = rng.normal(0, step_nm, (n, 3))
                steps[0] = 0
                x[i:i + n] = start + np.cumsum(steps, axis=0)
                i += n
            u.atoms.positions = (x * 10.0).astype(np.float32)
            u.trajectory.ts.dimensions = [box_nm * 10, box_nm * 10, box_nm * 10, 90, 90, 90]
            u.trajectory.ts.time = 2.0 * k
            w.write(u.atoms)

def xtc_to_trr(src, dst, box_A):
    # The XTC's positions and time, a box (none if box_A is 0) and random velocities.
    import MDAnalysis as mda
    from MDAnalysis.coordinates.XTC import XTCReader
    from MDAnalysis.coordinates.TRR import TRRWriter
    r = XTCReader(src)
    rng = np.random.default_rng(1)
    u = mda.Universe.empty(r.n_atoms, trajectory=True, velocities=True)
    with TRRWriter(dst, r.n_atoms) as w:
        for ts in r:
            u.atoms.positions = ts.positions
            u.atoms.velocities = rng.normal(0, 1, (r.n_atoms, 3)).astype(np.float32)
            u.trajectory.ts.dimensions = [box_A, box_A * 1.1, box_A * 1.2, 80, 85, 95] if box_A > 0 else None
            u.trajectory.ts.time = ts.time
            u.trajectory.ts.data["step"] = ts.data["step"]
            w.write(u.atoms)

# One process for several jobs (importing MDAnalysis takes a second):
#   read MODULE PATH OUT [MODULE PATH OUT ...]
#   write_random PATH NATOMS NFRAMES DIGITS BOX_NM STEP_NM SEED OUT  (then MDAnalysis reads it)
cmd = sys.argv[1]
if cmd == "read":
    for i in range(2, len(sys.argv), 3):
        read(sys.argv[i], sys.argv[i + 1], sys.argv[i + 2])
elif cmd == "write_random":
    write_random(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6]),
                 float(sys.argv[7]), int(sys.argv[8]))
    read("mda", sys.argv[2], sys.argv[9])
elif cmd == "xtc_to_trr":
    xtc_to_trr(sys.argv[2], sys.argv[3], float(sys.argv[4]))
)PY";

// Reads `path` with each of `modules` ("mda", "mdtraj") that imports, all in one python
// process, from a copy in a scratch folder `tag` (MDAnalysis writes an offsets file beside
// what it reads); `*dir` gets the folder, where MODULE.json and MODULE.bin are left. Returns
// the modules used: none if none imports, or if the script failed (a test failure).
inline std::vector<std::string> read_with_oracles(const std::string& path, const std::vector<std::string>& modules,
                                                  const std::string& tag, std::string* dir) {
  *dir = scratch_dir(tag);
  const std::string copy = *dir + "/" + std::filesystem::path(path).filename().string();
  std::filesystem::copy_file(path, copy);
  std::string args = "read";
  std::vector<std::string> used;
  for (const std::string& m : modules) {
    if (!have_module(m == "mda" ? "MDAnalysis" : m)) continue;
    used.push_back(m);
    args += " " + m + " '" + copy + "' '" + *dir + "/" + m + "'";
  }
  if (used.empty()) return used;
  const std::string err = run_python_script(tag, kXdrOracle, args);
  if (!err.empty()) {
    ADD_FAILURE() << "the oracles could not read " << path << ": " << err;
    return {};
  }
  return used;
}

}  // namespace ocular::xdr_test
