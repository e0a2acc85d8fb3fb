#!/usr/bin/env python3
"""Markdown tables from ocular_render_bench's JSON lines (standard library only).

usage: bench/summarize_results.py bench/results/ref_render_<date>.jsonl

"spp" is AO samples per pixel on both sides. Ocular renders it as primary_spp jittered
samples with ao_rays_per_sample (K) AO rays each; the "k1" rows use K = 1 (the old
behaviour).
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


def pair(a, b, nd=2):
    return f"{fmt(a, nd)} ({fmt(b, nd)})"


def main(path):
    rows = [json.loads(line) for line in open(path) if line.strip().startswith("{")]
    # Ocular renders of the main rows and the K = 1 rows, in run order.
    ref = [r for r in rows if r["bench"] == "ref_render" and r.get("variant", "main") in ("main", "k1")]
    tac = {(r["structure"], r["spp"]): r for r in rows if r["bench"] == "tachyon_render" and "error" not in r}
    cmp_ = {(r["structure"], r["spp"], r.get("variant", "main")): r for r in rows if r["bench"] == "ref_vs_tachyon"}

    print("| structure | atoms | AO spp | primary spp × K | Ocular s (CPU s) | Tachyon s (CPU s) "
          "| ratio T/O wall (CPU) | Ocular AO RMSE | Tachyon AO RMSE | Tachyon bias | IoU | target met wall (CPU) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for o in ref:
        v = o.get("variant", "main")
        key = (o["structure"], o["spp"])
        t = tac.get(key)
        c = cmp_.get(key + (v,))
        split = f"{o.get('primary_spp', o['spp'])} × {o.get('ao_rays_per_sample', 1)}"
        if v != "main":
            split += f" ({v})"
        print("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            o["structure"], o["atoms"], o["spp"], split, pair(o["seconds"], o.get("cpu_s")),
            pair(t["seconds"], t.get("cpu_s")) if t else "-",
            pair(c["speed_ratio"], c.get("cpu_ratio")) if c else "-",
            fmt(c["ocular_ao_rmse"] if c else o["ao_rmse_vs_converged"], 4),
            fmt(c["tachyon_ao_rmse"], 4) if c else "-",
            fmt(c["tachyon_ao_bias"], 4) if c else "-",
            fmt(t["tachyon_coverage_iou"], 5) if t else "-",
            f"{fmt(c['target_met'])} ({fmt(c.get('target_met_cpu'))})" if c else "-"))

    print()
    print("| structure | AO spp | primary spp × K | Ocular rays (primary + AO) | Ocular Mrays/s (per CPU-s) "
          "| Tachyon rays | Tachyon Mrays/s (per CPU-s) | Ocular RMSE smooth | Tachyon RMSE smooth "
          "| peak RSS MB | load 1m (O / T) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for o in ref:
        v = o.get("variant", "main")
        t = tac.get((o["structure"], o["spp"]))
        split = f"{o.get('primary_spp', o['spp'])} × {o.get('ao_rays_per_sample', 1)}"
        if v != "main":
            split += f" ({v})"
        print("| {} | {} | {} | {:.1f} M ({:.1f} + {:.1f}) | {} | {} | {} | {} | {} | {} | {} / {} |".format(
            o["structure"], o["spp"], split, (o["primary_rays"] + o["ao_rays"]) / 1e6, o["primary_rays"] / 1e6,
            o["ao_rays"] / 1e6, pair(o["rays_per_second"] / 1e6, o.get("rays_per_cpu_s", 0) / 1e6),
            f"{t['rays_approx'] / 1e6:.1f} M" if t else "-",
            pair(t["rays_per_second"] / 1e6, t.get("rays_per_cpu_s", 0) / 1e6) if t else "-",
            fmt(o["ao_rmse_vs_converged_smooth"], 4), fmt(t["ao_rmse_vs_converged_smooth"], 4) if t else "-",
            fmt(o["peak_rss_MB"], 1), fmt(o.get("loadavg_1m"), 2), fmt(t.get("loadavg_1m"), 2) if t else "-"))

    eq = [r for r in rows if r["bench"] == "ref_equal_error"]
    if eq:
        print()
        print("| structure | Tachyon: spp, RMSE, s (CPU s) | Ocular AO spp needed: interpolated, measured "
              "(primary × K) | Ocular RMSE there (one step fewer) | Ocular s (CPU s) | speed-up wall (CPU) |")
        print("|---|---|---|---|---|---|")
        for r in eq:
            if not r.get("found"):
                print(f"| {r['structure']} | {r['tachyon_spp']}, {fmt(r['tachyon_ao_rmse'], 4)} | not found "
                      f"in {r['renders']} renders | - | - | - |")
                continue
            print("| {} | {}, {}, {} | {}, {} ({} × {}) | {} ({}) | {} | {} |".format(
                r["structure"], r["tachyon_spp"], fmt(r["tachyon_ao_rmse"], 4),
                pair(r["tachyon_s"], r["tachyon_cpu_s"]), fmt(r["ocular_spp_interpolated"], 1), r["ocular_spp"],
                r["primary_spp"], r["ao_rays_per_sample"], fmt(r["ocular_ao_rmse"], 4),
                fmt(r.get("ocular_ao_rmse_one_step_fewer"), 4), pair(r["ocular_s"], r["ocular_cpu_s"]),
                pair(r["speed_ratio"], r["cpu_ratio"])))

    bd = [r for r in rows if r["bench"] == "ref_breakdown"]
    if bd:
        top = {}
        for (s, spp), t in tac.items():
            if s not in top or spp > top[s]["spp"]:
                top[s] = t
        print()
        print("| structure | AO spp (primary × K) | CPU s: fixed / primary samples / AO | shares "
              "| CPU ns a primary sample | CPU ns an AO ray | Tachyon CPU ns a ray (largest spp) |")
        print("|---|---|---|---|---|---|---|")
        for r in bd:
            t = top.get(r["structure"])
            fixed, prim, full = r["fixed_cpu_s"], r["primary_cpu_s"], r["full_cpu_s"]
            print("| {} | {} ({} × {}) | {} / {} / {} | {:.0f} % / {:.0f} % / {:.0f} % | {:.0f} | {:.0f} | {} |".format(
                r["structure"], r["spp"], r["primary_spp"], r["ao_rays_per_sample"], fmt(fixed, 2),
                fmt(prim - fixed, 2), fmt(full - prim, 2), 100 * r["share_fixed"], 100 * r["share_primary_samples"],
                100 * r["share_ao"], r["cpu_ns_per_primary_sample"], r["cpu_ns_per_ao_ray"],
                f"{1e9 / t['rays_per_cpu_s']:.0f}" if t and t.get("rays_per_cpu_s") else "-"))

    for r in rows:
        if r["bench"] in ("tachyon_calibration", "ref_converged"):
            print()
            print(f"`{json.dumps(r)}`")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
