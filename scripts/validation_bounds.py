#!/usr/bin/env python3
"""Sets the "expect" bounds of scenes/validation/*.json from measurements.

Usage (from the repository root):
  build/cli/ocular validate scenes/validation/*.json --report /tmp/full
  build/cli/ocular validate scenes/validation/*.json --scale 0.25 --report /tmp/quarter
  python3 scripts/validation_bounds.py /tmp/full/report.json /tmp/quarter/report.json

The bounds must hold at both sizes (CI runs the quarter size); scenes not in the reports are
left as they are. Rules (scenes/validation/README.md):
  all methods: coverage_iou >= 0.9999, depth_mae_A <= 0.002, depth_p99_A <= 0.001,
               normal_mean_deg <= 0.02, normal_p99_deg <= 0.01 (the two backends share the
               camera and intersect the same primitives; measured ~1e-5 A, ~1e-3 deg),
               each widened to 1.5 x the measurement (coverage: measurement - 0.002) where
               rt approximates the geometry (the Gaussian surface's mesh); holes_px,
               speckles_px, nonfinite_px <= 0 where none was measured (else 1.5 x);
  each approximation: ao_mae <= 1.05 * max + 0.003, ao_pearson >= min - 0.03,
               ao_bias within [min - 0.02, max + 0.02], flip_mean <= 1.05 * max + 0.003,
               ssim >= min - 0.01;
  none (AO = 1, so its error is the reference's AO itself): ao_mae and ao_bias within
               +-0.02 of the measurements, which catches a change of the reference.
Rewrites each scene file in the suite's compact layout. Standard library only.
"""
import collections
import glob
import json
import math
import sys


def up(x):
    return math.ceil(x * 1000) / 1000


def down(x):
    return math.floor(x * 1000) / 1000


def compact(v):
    return json.dumps(v, separators=(", ", ": "))


def write_scene(path, s):
    out = ["{"]
    keys = list(s.keys())
    for i, k in enumerate(keys):
        comma = "," if i + 1 < len(keys) else ""
        if k == "validate":
            v = dict(s[k])
            ex = v.pop("expect", {})
            out.append('  "validate": ' + compact(v)[:-1] + ', "expect": {')
            for j, m in enumerate(ex):
                out.append("    %s: %s%s" % (json.dumps(m), compact(ex[m]), "," if j + 1 < len(ex) else ""))
            out.append("  }}" + comma)
        elif k == "representations":
            out.append('  "representations": [')
            for j, r in enumerate(s[k]):
                out.append("    " + compact(r) + ("," if j + 1 < len(s[k]) else ""))
            out.append("  ]" + comma)
        else:
            out.append("  %s: %s%s" % (json.dumps(k), compact(s[k]), comma))
    out.append("}")
    open(path, "w").write("\n".join(out) + "\n")


def main(reports):
    vals = collections.defaultdict(lambda: collections.defaultdict(list))
    for path in reports:
        for sc in json.load(open(path))["scenes"]:
            for m in sc["methods"]:
                for k, v in m["metrics"].items():
                    vals[(sc["name"], m["ao_method"])][k].append(v)
    for path in sorted(glob.glob("scenes/validation/*.json")):
        s = json.load(open(path))
        name = s["validate"]["name"]
        if not any(scene == name for (scene, _) in vals):
            print("%s: not in the reports, left as it is" % path)
            continue
        # Geometry: the fixed bounds for glyphs (both backends intersect the same
        # primitives), widened to 1.5 x the measurement where rt approximates the geometry
        # itself (the Gaussian surface: a marching-cubes mesh against the exact level set).
        geo = collections.defaultdict(list)
        for (scene, _), v in vals.items():
            if scene == name:
                for k in ("coverage_iou", "depth_mae_A", "depth_p99_A", "normal_mean_deg", "normal_p99_deg"):
                    geo[k] += v[k]
        cov = min(geo["coverage_iou"])
        exp = {"all": {"coverage_iou": {"min": 0.9999 if cov >= 0.99995 else down(cov - 0.002)},
                       "depth_mae_A": {"max": max(0.002, up(1.5 * max(geo["depth_mae_A"])))},
                       "depth_p99_A": {"max": max(0.001, up(1.5 * max(geo["depth_p99_A"])))},
                       "normal_mean_deg": {"max": max(0.02, up(1.5 * max(geo["normal_mean_deg"])))},
                       "normal_p99_deg": {"max": max(0.01, up(1.5 * max(geo["normal_p99_deg"])))}}}
        # Artifacts (reports that have them): none at all where none was measured, else
        # 1.5 x the measurement.
        for k in ("holes_px", "speckles_px", "nonfinite_px"):
            got = [x for (scene, _), v in vals.items() if scene == name for x in v.get(k, []) if x is not None]
            if got:
                exp["all"][k] = {"max": 0 if max(got) == 0 else math.ceil(1.5 * max(got))}
        for method in s["validate"].get("ao_methods", ["object", "screen", "darkening", "none"]):
            v = vals[(name, method)]
            if not v:
                sys.exit("%s: no measurement of %s %s in the reports" % (path, name, method))
            e = {}
            if method == "none":
                e["ao_mae"] = {"min": down(min(v["ao_mae"]) - 0.02), "max": up(max(v["ao_mae"]) + 0.02)}
            else:
                e["ao_mae"] = {"max": up(max(v["ao_mae"]) * 1.05 + 0.003)}
                e["ao_pearson"] = {"min": down(min(v["ao_pearson"]) - 0.03)}
            e["ao_bias"] = {"min": down(min(v["ao_bias"]) - 0.02), "max": up(max(v["ao_bias"]) + 0.02)}
            e["flip_mean"] = {"max": up(max(v["flip_mean"]) * 1.05 + 0.003)}
            e["ssim"] = {"min": down(min(v["ssim"]) - 0.01)}
            exp[method] = e
        s["validate"]["expect"] = exp
        write_scene(path, s)
        print("%s: %d bounds" % (path, sum(len(x) for x in exp.values())))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
