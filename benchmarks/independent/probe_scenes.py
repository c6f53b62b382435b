"""Build the probe scene set (fixed seeds). Writes scenes/<name>.las, <name>_unclassified.las,
<name>_truth.csv and scenes/scenes.json.  Run from this folder: python probe_scenes.py"""
import json, os, itertools, numpy as np
from palmgen import SceneParams, generate, write_las

def specs():
    out = []
    combos = list(itertools.product([30, 60, 200], ["touch", "sep"], [False, True], ["flat", "slope"]))
    for k, (dens, crowns, spear, terr) in enumerate(combos):
        r = np.random.default_rng(1000 + k)          # per-scene design choices
        grid = "triangular" if k % 2 == 0 else "square"
        s = float(np.round(r.uniform(7.5, 10.0), 2))
        if crowns == "touch":
            cd = (min(12.0, 1.0 * s), min(12.0, 1.25 * s))
        else:
            cd = (max(6.0, 0.62 * s), max(6.5, 0.78 * s))
        h = float(np.round(r.uniform(3.0, 15.0), 1))
        lidar = (k // 2) % 2 == 0
        p = SceneParams(seed=k + 1, grid=grid, spacing=s, crown_d=cd,
                        spear_prob=0.85 if spear else 0.0, h_mean=h,
                        h_trend=float(np.round(r.uniform(1, 3), 1)),
                        slope_deg=float(np.round(r.uniform(8, 15), 1)) if terr == "slope" else 0.0,
                        relief=1.5 if terr == "slope" else 0.2,
                        density=float(dens),
                        penetration=0.2 if lidar else 0.03, noise=0.04 if lidar else 0.08,
                        missing=0.04, n_shrubs=int(r.integers(5, 20)))
        name = f"s{k:02d}_d{dens}_{crowns}_{'spear' if spear else 'nospear'}_{terr}"
        out.append((name, p, "lidar" if lidar else "photo"))
    # controls: the worst sloped scenes of the first run made flat, everything else identical
    # (slope and relief only scale terrain terms; the random draws are the same)
    import dataclasses
    for k in (1, 13, 21):
        name, p, mode = out[k]
        out.append((name.replace("_slope", "_flatctl"), dataclasses.replace(p, slope_deg=0.0, relief=0.2), mode))
    # young-palm follow-up: s01's design (square 9.03 m, crowns 9-11.3 m, stems ~2.5-4 m) on flat
    # ground with other seeds and densities, to see how often the s01 flat-control failure recurs
    base = out[1][1]
    for seed in (101, 102, 103):
        for dens in (30, 60, 200):
            p = dataclasses.replace(base, seed=seed, density=float(dens), slope_deg=0.0, relief=0.2)
            out.append((f"y{seed}_d{dens}_young_touch_flat", p, out[1][2]))
    return out

if __name__ == "__main__":
    os.makedirs("scenes", exist_ok=True)
    meta = {}
    for name, p, mode in specs():
        xyz, cls, t = generate(p)
        write_las(f"scenes/{name}.las", xyz, cls, p)
        write_las(f"scenes/{name}_unclassified.las", xyz, cls, p, all_class1=True)
        o = np.asarray(p.origin)
        with open(f"scenes/{name}_truth.csv", "w") as f:
            f.write("id,x,y,h_top,h_stem,crown_r,spear,h_chm\n")
            for r in t:
                f.write(f"{r['id']},{r['x']+o[0]:.3f},{r['y']+o[1]:.3f},{r['h_top']:.3f},{r['h_stem']:.3f},{r['crown_r']:.3f},{int(r['spear'])},{r['h_chm']:.3f}\n")
        d = p.describe(); d["mode"] = mode; d["n_points"] = int(len(xyz)); d["n_truth"] = int(len(t))
        meta[name] = d
        print(name, len(xyz), len(t), flush=True)
    json.dump(meta, open("scenes/scenes.json", "w"), indent=1)
