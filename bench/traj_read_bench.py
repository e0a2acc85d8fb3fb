#!/usr/bin/env python3
"""Trajectory reading speed: Ocular's own XTC/TRR/DCD readers next to MDAnalysis and mdtraj.

    bench/traj_read_bench.py [FILE] [--bench PATH] [--repeat N]

Runs `ocular_traj_read_bench FILE --repeat N` (default FILE: the shared AdK XTC,
../shared/data/trajectories/mdanalysis_adk_oplsaa/adk_oplsaa.xtc; default PATH: the
first of build*/bench/ocular_traj_read_bench), then, in the same run on the same file
(copied to a temporary folder, as MDAnalysis writes an offsets file beside what it reads):

  * MDAnalysis: XTCReader/TRRReader/DCDReader (by the file's extension) opened once, every frame iterated N times, touching
    the positions (their sum), as Ocular's benchmark does;
  * mdtraj: XTCTrajectoryFile/TRRTrajectoryFile read one frame at a time (the same
    access as the others), N passes; and, as "mdtraj_chunked", whole-file reads
    (mdtraj's fastest way, all frames in one array).

Each prints one JSON line {"bench":"traj_read","impl":...,"frames_per_s":...}; then a
line with the ratios ocular/MDAnalysis and ocular/mdtraj. frames_per_s is the best pass
(the least disturbed on a shared machine). Use Debian's python3 (/usr/bin/python3), which
has python3-mdanalysis and python3-mdtraj; a missing module is reported and skipped.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FILE = os.path.join(ROOT, "..", "shared", "data", "trajectories", "mdanalysis_adk_oplsaa", "adk_oplsaa.xtc")


def emit(obj):
    print(json.dumps(obj), flush=True)


def find_bench():
    candidates = [os.path.join(ROOT, "build", "bench", "ocular_traj_read_bench")]
    for p in candidates + sorted(glob.glob(os.path.join(ROOT, "build*", "bench", "ocular_traj_read_bench"))):
        if os.access(p, os.X_OK):
            return p
    return None


def best_pass(passes, frames):
    best = min(passes)
    return {"frames_per_s": frames / best, "mean_frames_per_s": frames * len(passes) / sum(passes)}


def time_mdanalysis(path, repeat):
    from MDAnalysis.coordinates.DCD import DCDReader
    from MDAnalysis.coordinates.TRR import TRRReader
    from MDAnalysis.coordinates.XTC import XTCReader
    t0 = time.perf_counter()
    r = {"trr": TRRReader, "dcd": DCDReader}.get(path.rsplit(".", 1)[-1], XTCReader)(path)
    open_s = time.perf_counter() - t0
    passes, frames, checksum = [], 0, 0.0
    for _ in range(repeat):
        t0 = time.perf_counter()
        frames = 0
        for ts in r:
            checksum += float(ts.positions.sum())
            frames += 1
        passes.append(time.perf_counter() - t0)
    out = {"impl": "mdanalysis", "atoms": r.n_atoms, "frames": frames, "open_s": open_s}
    out.update(best_pass(passes, frames))
    r.close()
    return out


def time_mdtraj(path, repeat, chunked):
    import mdtraj.formats as mf
    ext = path.rsplit(".", 1)[-1]
    cls = {"trr": mf.TRRTrajectoryFile, "dcd": mf.DCDTrajectoryFile}.get(ext, mf.XTCTrajectoryFile)
    scale = 1.0 if ext == "dcd" else 10.0  # mdtraj gives nm for XTC/TRR, A for DCD
    passes, frames, atoms = [], 0, 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        frames = 0
        with cls(path) as f:
            if chunked:
                xyz = f.read()[0]
                frames, atoms = xyz.shape[0], xyz.shape[1]
                float((xyz * scale).sum())
            else:
                while True:
                    xyz = f.read(n_frames=1)[0]
                    if len(xyz) == 0:
                        break
                    atoms = xyz.shape[1]
                    float((xyz * scale).sum())
                    frames += 1
        passes.append(time.perf_counter() - t0)
    out = {"impl": "mdtraj_chunked" if chunked else "mdtraj", "atoms": atoms, "frames": frames}
    out.update(best_pass(passes, frames))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", nargs="?", default=DEFAULT_FILE)
    ap.add_argument("--bench", default=None, help="the ocular_traj_read_bench binary")
    ap.add_argument("--repeat", type=int, default=20)
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    path = os.path.abspath(args.file)
    if not os.path.exists(path):
        sys.exit(f"traj_read_bench.py: {path} does not exist")
    fmt = {"trr": "trr", "dcd": "dcd"}.get(path.rsplit(".", 1)[-1], "xtc")
    results = {}

    bench = args.bench or find_bench()
    if bench is None:
        print("traj_read_bench.py: no build*/bench/ocular_traj_read_bench (build the target "
              "ocular_traj_read_bench, or give --bench)", file=sys.stderr)
    else:
        out = subprocess.run([bench, path, "--repeat", str(args.repeat)], check=True, capture_output=True, text=True)
        line = json.loads(out.stdout.strip().splitlines()[-1])
        line["impl"] = "ocular"
        emit(line)
        results["ocular"] = line

    with tempfile.TemporaryDirectory(prefix="traj_read_bench_") as tmp:
        copy = os.path.join(tmp, os.path.basename(path))
        shutil.copyfile(path, copy)
        for impl, run in (("mdanalysis", lambda: time_mdanalysis(copy, args.repeat)),
                          ("mdtraj", lambda: time_mdtraj(copy, args.repeat, False)),
                          ("mdtraj_chunked", lambda: time_mdtraj(copy, args.repeat, True))):
            try:
                line = {"bench": "traj_read", "format": fmt, "file": path}
                line.update(run())
            except ImportError as e:
                print(f"traj_read_bench.py: {impl} skipped: {e}", file=sys.stderr)
                continue
            emit(line)
            results[impl] = line

    if "ocular" in results:
        ratio = {"bench": "traj_read_ratio", "format": fmt, "file": path}
        for impl in ("mdanalysis", "mdtraj", "mdtraj_chunked"):
            if impl in results:
                ratio["ocular_over_" + impl] = results["ocular"]["frames_per_s"] / results[impl]["frames_per_s"]
        emit(ratio)


if __name__ == "__main__":
    main()
