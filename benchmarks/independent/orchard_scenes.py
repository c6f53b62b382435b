"""The probe's scene list (fixed seeds). Run: python scenes.py [name ...]"""
import sys, time
from orchardgen import SceneParams, generate

SCENES = [
    SceneParams(name="s01_vine_600_flat", seed=101, kind="vineyard", density=600, row_spacing=2.5,
                plant_height=1.8, canopy_width=0.5, surface="grass"),
    SceneParams(name="s02_vine_1500_slope12_weeds", seed=102, kind="vineyard", density=1500, row_spacing=2.2,
                plant_height=1.7, canopy_width=0.45, slope=0.12, slope_azimuth_deg=10, relief=0.2,
                weed_alleys=0.5, weed_cover=0.6, weed_height=0.4, row_azimuth_deg=15),
    SceneParams(name="s03_vine_3000_slope15_tallweeds", seed=103, kind="vineyard", density=3000, row_spacing=2.8,
                plant_height=2.0, canopy_width=0.6, slope=0.15, slope_azimuth_deg=100, relief=0.3,
                weed_alleys=0.6, weed_cover=0.7, weed_height=0.8, surface="soil"),
    SceneParams(name="s04_hedge_600_slope8_weeds", seed=104, kind="hedgerow", density=600, row_spacing=3.5,
                plant_height=1.4, canopy_width=1.0, slope=0.08, slope_azimuth_deg=0, relief=0.2,
                weed_alleys=0.5, weed_cover=0.6, weed_height=0.45),
    SceneParams(name="s05_hedge_1500_flat", seed=105, kind="hedgerow", density=1500, row_spacing=4.0,
                plant_height=2.4, canopy_width=1.6, surface="soil", row_azimuth_deg=25),
    SceneParams(name="s06_hedge_3000_flat_tallweeds", seed=106, kind="hedgerow", density=3000, row_spacing=3.0,
                plant_height=1.1, canopy_width=0.8, weed_alleys=0.8, weed_cover=0.7, weed_height=0.75),
    SceneParams(name="s07_trees_600_flat_weeds", seed=107, kind="young_trees", density=600, row_spacing=4.5,
                plant_height=2.2, canopy_width=0.9, weed_alleys=0.5, weed_cover=0.5, weed_height=0.35),
    SceneParams(name="s08_trees_1500_slope15", seed=108, kind="young_trees", density=1500, row_spacing=4.0,
                plant_height=2.8, canopy_width=1.2, slope=0.15, slope_azimuth_deg=60, relief=0.15),
    SceneParams(name="s09_trees_3000_relief_weeds", seed=109, kind="young_trees", density=3000, row_spacing=5.0,
                plant_height=1.6, canopy_width=0.5, relief=0.5, weed_alleys=0.6, weed_cover=0.6, weed_height=0.5,
                surface="soil", row_azimuth_deg=10),
    SceneParams(name="s10_berry_1500_flat_tallweeds", seed=110, kind="berry", density=1500, row_spacing=2.5,
                plant_height=1.0, canopy_width=0.8, weed_alleys=0.7, weed_cover=0.7, weed_height=0.6),
    SceneParams(name="s11_berry_600_slope10", seed=111, kind="berry", density=600, row_spacing=2.0,
                plant_height=1.4, canopy_width=1.0, slope=0.10, slope_azimuth_deg=200, relief=0.2, surface="soil"),
    SceneParams(name="s12_berry_3000_slope5_lowbush_weeds", seed=112, kind="berry", density=3000, row_spacing=2.2,
                plant_height=0.65, canopy_width=0.5, slope=0.05, slope_azimuth_deg=45, relief=0.1,
                weed_alleys=0.8, weed_cover=0.8, weed_height=0.45),
    # sensitivity: same as s12 / s02 / s10 but with smooth (photogrammetric surface) weeds
    SceneParams(name="s13_berry_3000_slope5_lowbush_smoothweeds", seed=112, kind="berry", density=3000, row_spacing=2.2,
                plant_height=0.65, canopy_width=0.5, slope=0.05, slope_azimuth_deg=45, relief=0.1,
                weed_alleys=0.8, weed_cover=0.8, weed_height=0.45, weed_model="smooth"),
    SceneParams(name="s14_vine_1500_slope12_smoothweeds", seed=102, kind="vineyard", density=1500, row_spacing=2.2,
                plant_height=1.7, canopy_width=0.45, slope=0.12, slope_azimuth_deg=10, relief=0.2,
                weed_alleys=0.5, weed_cover=0.6, weed_height=0.4, row_azimuth_deg=15, weed_model="smooth"),
    SceneParams(name="s15_berry_1500_flat_smoothweeds06", seed=110, kind="berry", density=1500, row_spacing=2.5,
                plant_height=1.0, canopy_width=0.8, weed_alleys=0.7, weed_cover=0.7, weed_height=0.6, weed_model="smooth"),
]

if __name__ == "__main__":
    names = sys.argv[1:]
    for p in SCENES:
        if names and p.name not in names:
            continue
        t = time.time()
        m = generate(p, f"scenes/{p.name}")
        print(p.name, m["points"], f"{m['points_per_m2']:.0f} pts/m2", f"obst {m['obstacle_share']:.3f}",
              m["label_counts"], f"{time.time()-t:.1f}s", flush=True)
