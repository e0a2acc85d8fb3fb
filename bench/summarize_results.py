#!/usr/bin/env python3
"""Markdown tables from ocular_render_bench's JSON lines (standard library only).

usage: bench/summarize_results.py bench/results/ref_render_<date>.jsonl
"""
import json
import sys


def fmt(x, nd=3):
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.{nd}f}"
    return str(x)


def main(path):
    rows = [json.loads(line) for line in open(path) if line.strip().startswith("{")]
    ref = {(r["structure"], r["spp"]): r for r in rows if r["bench"] == "ref_render"}
    tac = {(r["structure"], r["spp"]): r for r in rows if r["bench"] == "tachyon_render" and "error" not in r}
    cmp_ = {(r["structure"], r["spp"]): r for r in rows if r["bench"] == "ref_vs_tachyon"}

    print("| structure | atoms | spp | Ocular s (CPU s) | Tachyon s (CPU s) | ratio T/O wall (CPU) "
          "| Ocular AO RMSE | Tachyon AO RMSE | Tachyon bias | IoU | target met |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for key in ref:
        o = ref[key]
        t = tac.get(key)
        c = cmp_.get(key)
        print("| {} | {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} | {} |".format(
            key[0], o["atoms"], key[1], fmt(o["seconds"], 2), fmt(o.get("cpu_s"), 2),
            f"{fmt(t['seconds'], 2)} ({fmt(t.get('cpu_s'), 2)})" if t else "-",
            f"{fmt(c['speed_ratio'], 2)} ({fmt(c.get('cpu_ratio'), 2)})" if c else "-",
            fmt(c["ocular_ao_rmse"] if c else o["ao_rmse_vs_converged"], 4),
            fmt(c["tachyon_ao_rmse"], 4) if c else "-",
            fmt(c["tachyon_ao_bias"], 4) if c else "-",
            fmt(t["tachyon_coverage_iou"], 5) if t else "-",
            fmt(c["target_met"]) if c else "-"))

    print()
    print("| structure | spp | Ocular rays | Ocular Mrays/s (per CPU-s) | Tachyon rays | Tachyon Mrays/s (per CPU-s) "
          "| Ocular RMSE smooth | Tachyon RMSE smooth | BVH s | peak RSS MB | load 1m |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for key in ref:
        o = ref[key]
        t = tac.get(key)
        print("| {} | {} | {:.1f}M | {} ({}) | {} | {} | {} | {} | {} | {} | {} |".format(
            key[0], key[1], (o["primary_rays"] + o["ao_rays"]) / 1e6,
            fmt(o["rays_per_second"] / 1e6, 2), fmt(o.get("rays_per_cpu_s", 0) / 1e6, 2),
            f"{t['rays_approx'] / 1e6:.1f}M" if t else "-",
            f"{fmt(t['rays_per_second'] / 1e6, 2)} ({fmt(t.get('rays_per_cpu_s', 0) / 1e6, 2)})" if t else "-",
            fmt(o["ao_rmse_vs_converged_smooth"], 4), fmt(t["ao_rmse_vs_converged_smooth"], 4) if t else "-",
            fmt(o["bvh_build_s"], 3), fmt(o["peak_rss_MB"], 1), fmt(o.get("loadavg_1m"), 2)))

    for r in rows:
        if r["bench"] in ("tachyon_calibration", "ref_converged", "ref_breakdown"):
            print()
            print(f"`{json.dumps(r)}`")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
