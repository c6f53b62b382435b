"""Further scenes (young / mixed-age / adult control), seeds 501-518 (seen while fixing).
Same conventions as probe_scenes.py: scenes/<name>.las (ground 2, rest 1),
<name>_unclassified.las (all 1), <name>_truth.csv, scenes/scenes.json (all parameters + origin).
palmgen.py is the first probe's generator plus an optional `mix` field (mixed-age blocks);
with mix=None the output is identical to the original generator.
Run from this folder: python val_scenes.py"""
import json, os, numpy as np
from palmgen import SceneParams, generate, write_las, is_young

LIDAR = dict(penetration=0.2, noise=0.04)
PHOTO = dict(penetration=0.03, noise=0.08)


def terrain(r, sloped):
    if sloped:
        return dict(slope_deg=float(np.round(r.uniform(3.0, 12.0), 1)), relief=float(np.round(r.uniform(0.8, 1.5), 2)))
    return dict(slope_deg=0.0, relief=0.2)


def specs():
    out = []
    # ---- 12 young: per density a full 2x2 of sensor x spear; grid and terrain 2/2 per density
    design = np.random.default_rng(5000)
    k = 0
    for dens in (30, 60, 200):
        grids = design.permutation(["triangular", "triangular", "square", "square"])
        terrs = design.permutation([False, False, True, True])
        for j, (mode, spear) in enumerate([("lidar", False), ("photo", True), ("lidar", True), ("photo", False)]):
            r = np.random.default_rng(5100 + k)
            s = float(np.round(r.uniform(7.5, 10.0), 2))
            lo = float(np.round(r.uniform(7.0, 9.5), 2))
            cd = (lo, float(np.round(min(11.0, lo + r.uniform(1.0, 2.0)), 2)))
            p = SceneParams(seed=501 + k, grid=str(grids[j]), spacing=s, crown_d=cd,
                            spear_prob=0.85 if spear else 0.0,
                            h_mean=float(np.round(r.uniform(2.5, 5.0), 1)),
                            h_trend=float(np.round(r.uniform(0.3, 1.2), 1)), h_wave=0.4, h_noise=0.4,
                            density=float(dens), missing=0.04, n_shrubs=int(r.integers(5, 20)),
                            **terrain(r, bool(terrs[j])), **(LIDAR if mode == "lidar" else PHOTO))
            t = "slope" if terrs[j] else "flat"
            g = "tri" if grids[j] == "triangular" else "sq"
            out.append((f"v{501 + k}_d{dens}_young_{mode}_{'spear' if spear else 'nospear'}_{g}_{t}", p, mode, "young"))
            k += 1
    # ---- 3 mixed-age: one block young (stems 2.5-4 m), the other adult (stems 8-14 m), density 60
    for j, (mode, spear, grid, sloped, across) in enumerate([("lidar", True, "triangular", False, False),
                                                              ("photo", False, "square", True, True),
                                                              ("lidar", False, "triangular", True, False)]):
        r = np.random.default_rng(5200 + j)
        s = float(np.round(r.uniform(7.5, 10.0), 2))
        az = float(np.round(r.uniform(0, 180), 1))
        lo = float(np.round(r.uniform(7.0, 8.5), 2))
        mix = dict(young_dir_deg=float(np.round((az if across else az + 90) + 180 * r.integers(0, 2), 1)),
                   young_offset=float(np.round(r.uniform(-5, 5), 2)),
                   young_h_mean=float(np.round(r.uniform(3.0, 3.4), 1)), young_h_trend=0.3,
                   young_h_wave=0.3, young_h_noise=0.3, young_h_clip=(2.5, 4.0),
                   young_crown_d=(lo, float(np.round(min(11.0, lo + 1.5), 2))), adult_h_clip=(8.0, 14.0))
        p = SceneParams(seed=513 + j, grid=grid, spacing=s, azimuth=az,
                        crown_d=(round(min(12.0, 1.0 * s), 2), round(min(12.0, 1.25 * s), 2)),
                        spear_prob=0.85 if spear else 0.0,
                        h_mean=float(np.round(r.uniform(10.0, 12.0), 1)), h_trend=1.0,
                        density=60.0, missing=0.04, n_shrubs=int(r.integers(5, 20)), mix=mix,
                        **terrain(r, sloped), **(LIDAR if mode == "lidar" else PHOTO))
        g = "tri" if grid == "triangular" else "sq"
        out.append((f"v{513 + j}_d60_mixed_{mode}_{'spear' if spear else 'nospear'}_{g}_{'slope' if sloped else 'flat'}",
                    p, mode, "mixed"))
    # ---- 3 adult controls: stems 8-15 m, touching crowns
    for j, (dens, mode, spear, grid, sloped) in enumerate([(30, "lidar", True, "triangular", False),
                                                            (60, "photo", False, "square", False),
                                                            (200, "lidar", False, "triangular", True)]):
        r = np.random.default_rng(5300 + j)
        s = float(np.round(r.uniform(7.5, 10.0), 2))
        p = SceneParams(seed=516 + j, grid=grid, spacing=s,
                        crown_d=(round(min(12.0, 1.0 * s), 2), round(min(12.0, 1.25 * s), 2)),
                        spear_prob=0.85 if spear else 0.0,
                        h_mean=float(np.round(r.uniform(10.5, 12.5), 1)), h_trend=1.0, h_wave=0.6, h_noise=0.5,
                        density=float(dens), missing=0.04, n_shrubs=int(r.integers(5, 20)),
                        **terrain(r, sloped), **(LIDAR if mode == "lidar" else PHOTO))
        g = "tri" if grid == "triangular" else "sq"
        out.append((f"v{516 + j}_d{dens}_adult_{mode}_{'spear' if spear else 'nospear'}_{g}_{'slope' if sloped else 'flat'}",
                    p, mode, "adult"))
    return out


if __name__ == "__main__":
    os.makedirs("scenes", exist_ok=True)
    meta = {}
    for name, p, mode, kind in specs():
        xyz, cls, t = generate(p)
        write_las(f"scenes/{name}.las", xyz, cls, p)
        write_las(f"scenes/{name}_unclassified.las", xyz, cls, p, all_class1=True)
        o = np.asarray(p.origin)
        with open(f"scenes/{name}_truth.csv", "w") as f:
            f.write("id,x,y,h_top,h_stem,crown_r,spear,h_chm\n")
            for r in t:
                f.write(f"{r['id']},{r['x']+o[0]:.3f},{r['y']+o[1]:.3f},{r['h_top']:.3f},{r['h_stem']:.3f},{r['crown_r']:.3f},{int(r['spear'])},{r['h_chm']:.3f}\n")
        d = p.describe(); d["mode"] = mode; d["kind"] = kind
        d["n_points"] = int(len(xyz)); d["n_truth"] = int(len(t))
        d["h_stem_range"] = [float(t["h_stem"].min()), float(t["h_stem"].max())]
        d["h_top_range"] = [float(t["h_top"].min()), float(t["h_top"].max())]
        if p.mix is not None:
            y = is_young(p, np.column_stack([t["x"], t["y"]]))
            d["n_truth_young"] = int(y.sum()); d["n_truth_adult"] = int((~y).sum())
            d["young_truth_ids"] = [int(i) for i in t["id"][y]]
        meta[name] = d
        print(name, len(xyz), len(t), d["h_stem_range"], flush=True)
    json.dump(meta, open("scenes/scenes.json", "w"), indent=1)
