#!/usr/bin/python3
"""The speed/accuracy trade of every validation scene as JSON lines: runs
`ocular validate SCENES --trade` and prints one line per measured configuration
({"bench":"trade","scene",...,"backend","ao_method","params","time_s","ao_mae","flip_mean","pareto"})
and one per AO-error budget with the fastest configuration that meets it. The same
numbers are plotted in the report's index.html (written to --report, default a
temporary folder).

  python3 bench/trade_bench.py [--ocular build/cli/ocular] [--scale 0.25] [--report DIR] [SCENE.json ...]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
ap = argparse.ArgumentParser()
ap.add_argument("--ocular", default=os.path.join(root, "build", "cli", "ocular"))
ap.add_argument("--scale", default="0.25")
ap.add_argument("--report", default="")
ap.add_argument("scenes", nargs="*")
a = ap.parse_args()
scenes = a.scenes or sorted(glob.glob(os.path.join(root, "scenes", "validation", "*.json")))
report = a.report or tempfile.mkdtemp(prefix="ocular-trade-")
r = subprocess.run([a.ocular, "validate", *scenes, "--trade", "--no-areas", "--scale", a.scale, "--report", report, "-q"])
if r.returncode not in (0, 5):  # 5: a bound violated, the trade is still measured
    sys.exit(r.returncode)
with open(os.path.join(report, "report.json")) as f:
    rep = json.load(f)
for sc in rep["scenes"]:
    t = sc.get("trade", {})
    for p in t.get("points", []):
        print(json.dumps({"bench": "trade", "scene": sc["name"], "scale": float(a.scale), **p}))
    for adv in t.get("advice", []):
        print(json.dumps({"bench": "trade", "scene": sc["name"], "advice": adv}))
print(json.dumps({"bench": "trade", "report": os.path.join(report, "index.html")}))
