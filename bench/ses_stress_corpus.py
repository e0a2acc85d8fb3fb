#!/usr/bin/env python3
"""The SES stress corpus on real structures with their hydrogens (issue 12).

Protonates each structure with PyMOL (scripts/protonate_structure.py: waters removed,
cmd.h_add) into a temporary folder, then runs

    ocular area FILE --surface ses --selection all --radii bondi --probe P --json

for every probe P from 0.5 to 3.0 A in 0.1 A steps (--probes to change) and checks each
result: exit 0, finite area and volume (the closure of the surface is checked inside
`ocular area`, which refuses a surface whose normal does not integrate to zero).
Prints one JSON line per case and a summary line: cases, refusals (must be 0), time.

Usage: /usr/bin/python3 bench/ses_stress_corpus.py [--ocular build/cli/ocular]
           [--probes 0.5:3.0:0.1] STRUCTURE...
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def probes(spec):
    lo, hi, step = (float(x) for x in spec.split(":"))
    n = int(round((hi - lo) / step))
    return [round(lo + k * step, 6) for k in range(n + 1)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ocular", default=os.path.join(HERE, "..", "build", "cli", "ocular"))
    ap.add_argument("--probes", default="0.5:3.0:0.1")
    ap.add_argument("structures", nargs="+")
    a = ap.parse_args()
    cases = refused = 0
    t_all = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for src in a.structures:
            name = os.path.basename(src).split(".")[0]
            dst = os.path.join(tmp, name + "_h.pdb")
            subprocess.run([sys.executable, os.path.join(HERE, "..", "scripts", "protonate_structure.py"), src, dst],
                           check=True, stdout=subprocess.DEVNULL)
            for p in probes(a.probes):
                cases += 1
                t0 = time.time()
                r = subprocess.run([a.ocular, "area", dst, "--surface", "ses", "--selection", "all", "--radii",
                                    "bondi", "--probe", str(p), "--json"], capture_output=True, text=True)
                wall = time.time() - t0
                rec = {"structure": name, "probe_A": p, "wall_s": round(wall, 3)}
                ok = r.returncode == 0
                if ok:
                    j = json.loads(r.stdout)
                    ok = math.isfinite(j["total_area_A2"]) and math.isfinite(j["volume_A3"])
                    rec.update(atoms=j["atoms"], area_A2=j["total_area_A2"], volume_A3=j["volume_A3"],
                               clipped=j["patches"]["clipped_probes"], time_s=j["time_s"])
                if not ok:
                    refused += 1
                    rec["error"] = (r.stderr.strip().splitlines() or ["?"])[-1]
                print(json.dumps(rec), flush=True)
    print(json.dumps({"cases": cases, "refused": refused, "wall_s": round(time.time() - t_all, 1)}))
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
