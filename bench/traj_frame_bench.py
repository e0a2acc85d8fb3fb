#!/usr/bin/env python3
"""Per-frame cost over real trajectories, and 1 vs 2 MPI ranks.

    python3 bench/traj_frame_bench.py [--ocular PATH] [--frames A:B:STEP]

Needs ../shared/data/trajectories (skips what is absent). For each case it runs
`ocular area TOPOLOGY TRAJECTORY --json` and prints one JSON line with the median and
maximum per-frame surface time (`time_s` of each frame: the surface computation alone) and
the whole run's wall time per frame (reading, selection, surface, output):

  * AdK, CHARMM (adk.psf + adk_dims.dcd, 3,341 atoms): SES and SAS of the heavy atoms
    (FreeSASA's default selection, 1,656 atoms), the Gaussian surface of all atoms;
  * AdK in water (adk_oplsaa.gro + .xtc, 47,681 atoms, unwrapped): SES of the protein's heavy
    atoms, Gaussian of the protein and of everything;

then `ocular render` of 8 frames (the SES of the heavy atoms, 320x240, 4 spp) with 1 and with 2 MPI ranks (wall time, speed-up), when
mpirun is installed. Exit 0 always (a benchmark reports; it does not gate).
"""
import argparse
import glob
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "data", "trajectories")


def find_ocular(given):
    if given:
        return given
    for c in [os.path.join(ROOT, "build", "cli", "ocular")] + sorted(glob.glob(os.path.join(ROOT, "build*", "cli", "ocular"))):
        if os.path.exists(c):
            return c
    sys.exit("ocular not found: build it or pass --ocular")


def area_case(ocular, name, top, traj, args, frames):
    if not (os.path.exists(top) and os.path.exists(traj)):
        print(json.dumps({"bench": "traj_frames", "case": name, "skipped": "data absent"}))
        return
    cmd = [ocular, "area", top, traj, "--frames", frames, "--json"] + args
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        print(json.dumps({"bench": "traj_frames", "case": name, "error": r.stderr.strip().splitlines()[-1:]}))
        return
    fr = json.loads(r.stdout)["frames"]
    ts = [f["time_s"] for f in fr]
    print(json.dumps({"bench": "traj_frames", "case": name, "frames": len(fr), "atoms": fr[0]["atoms"],
                      "surface_s_median": round(statistics.median(ts), 4), "surface_s_max": round(max(ts), 4),
                      "wall_s_per_frame": round(wall / len(fr), 4), "area_A2_frame0": fr[0]["total_area_A2"]}))


def mpi_case(ocular, top, traj, frames):
    if shutil.which("mpirun") is None or not os.path.exists(os.path.join(os.path.dirname(ocular), "ocular-mpi.so")):
        print(json.dumps({"bench": "traj_mpi", "skipped": "mpirun or ocular-mpi.so absent"}))
        return
    if not (os.path.exists(top) and os.path.exists(traj)):
        print(json.dumps({"bench": "traj_mpi", "skipped": "data absent"}))
        return
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_btl="self,tcp",
               OMPI_MCA_btl_tcp_if_include="lo", OMPI_MCA_oob_tcp_if_include="lo")
    out = {}
    for ranks in (1, 2):
        d = tempfile.mkdtemp(prefix="ocular-mpi-bench-")
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(ranks), ocular, "render", top, traj,
               "--frames", frames, "--repr", "ses", "--selection", "not hydrogen", "--size", "320x240", "--spp", "4", "-q", "-o",
               os.path.join(d, "f_%04d.exr")]
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        out[ranks] = time.perf_counter() - t0
        shutil.rmtree(d, ignore_errors=True)
        if r.returncode != 0:
            errors = [l for l in r.stderr.splitlines() if l.startswith("ocular:")]
            print(json.dumps({"bench": "traj_mpi", "ranks": ranks, "error": errors[-1:] or r.stderr.splitlines()[-1:]}))
            return
        print(json.dumps({"bench": "traj_mpi", "ranks": ranks, "frames": frames, "wall_s": round(out[ranks], 3)}))
    print(json.dumps({"bench": "traj_mpi", "speedup_2_vs_1": round(out[1] / out[2], 3)}))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ocular")
    ap.add_argument("--frames", default="0:98:7")
    a = ap.parse_args()
    ocular = find_ocular(a.ocular)
    dims = os.path.join(SHARED, "mdanalysis_adk_dims")
    psf, dcd = os.path.join(dims, "adk.psf"), os.path.join(dims, "adk_dims.dcd")
    opls = os.path.join(SHARED, "mdanalysis_adk_oplsaa")
    gro, xtc = os.path.join(opls, "adk_oplsaa.gro"), os.path.join(opls, "adk_oplsaa.xtc")
    area_case(ocular, "adk_charmm_ses_heavy", psf, dcd, ["--surface", "ses"], a.frames)
    area_case(ocular, "adk_charmm_sas_heavy", psf, dcd, ["--surface", "sas"], a.frames)
    area_case(ocular, "adk_charmm_ses_all", psf, dcd, ["--surface", "ses", "--selection", "all", "--radii", "bondi"],
              a.frames)
    area_case(ocular, "adk_charmm_gaussian_all", psf, dcd, ["--surface", "gaussian", "--selection", "all"], a.frames)
    area_case(ocular, "adk_water_ses_protein_heavy", gro, xtc, ["--surface", "ses", "--unwrap"], "0:10")
    area_case(ocular, "adk_water_gaussian_protein", gro, xtc,
              ["--surface", "gaussian", "--unwrap", "--selection", "protein"], "0:10")
    area_case(ocular, "adk_water_gaussian_all", gro, xtc, ["--surface", "gaussian", "--selection", "all"], "0:10")
    mpi_case(ocular, psf, dcd, "0:8")


if __name__ == "__main__":
    main()
