"""grove:palminventory with a multi-scale model: broadleaf trees and shrubs are no
longer counted as palms (commission falls), and MA >= 0.97 against palms only (issue 14's
target for a model trained on other scenes).

Measured 0.983 (116 of 116 palms, 2 commissions).  The palm-only canopy's count of maxima
gives a spacing of 7.0 m, below the planting grid's (8.5 m triangular, sqrt(area per palm)
7.9 m), because the fronds of the young palms (4-6 m) lie under the 3.5 m minimum height; the
planting grid found in the CHM's autocorrelation restores it (before: MA 0.943, 5 split crowns
of young palms).  Validation seeds 61-65: 0.983-1.000; see docs/accuracy.md."""

import numpy as np
import palmfactory
import pytest
from grove import core, synthetic

DENSITY = 60.0


@pytest.fixture(scope="module")
def palm_model(tmp_path_factory):
    """A random forest trained on two generated plantations (several training clouds)."""
    folder = tmp_path_factory.mktemp("inv")
    return palmfactory.train_palm_model(folder / "palms.json", (61, 64))


def test_model_removes_broadleaf_commissions(palm_model, tmp_path, qgis_process_json):
    scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=100, size_y=100, density=DENSITY),
                                 seed=62)
    # truth classes in the file: without a model the inventory takes class 2 as ground
    src = synthetic.write_scene_las(scene, str(tmp_path / "plantation.laz"), classify_truth=True)
    t = scene.truth.trees
    palms = t["species"] == "palm"
    assert (~palms).sum() >= 10                  # a patch of broadleaf trees to be fooled by
    ref_palms = np.c_[t["x"][palms], t["y"][palms]]
    out = {}
    for name, extra in (("without", {}), ("with", {"MODEL": palm_model})):
        trees = tmp_path / f"palms_{name}.gpkg"
        proc, res = qgis_process_json("grove:palminventory", {
            "INPUT": src, "OUTPUT_TREES": trees, **extra}, timeout=900)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        out[name] = (core.match_trees(ref_palms, palmfactory.read_points(trees), 2.0), res["results"])
        m = out[name][0]
        print(f"\n{name} model: {m.detected} palms found, omission {m.omission}, commission "
              f"{m.commission}, MA against palms {m.mapping_accuracy:.3f} "
              f"(ground from {res['results'].get('GROUND_SOURCE')})")
    without, with_model = out["without"][0], out["with"][0]
    assert out["with"][1].get("GROUND_SOURCE") == "model"
    assert with_model.mapping_accuracy >= 0.97
    assert with_model.commission < without.commission / 2
    assert with_model.mapping_accuracy > without.mapping_accuracy
    # the broadleaf trees are what the model stops counting
    ref_broadleaf = np.c_[t["x"][~palms], t["y"][~palms]]
    fooled = {k: core.match_trees(ref_broadleaf, palmfactory.read_points(tmp_path / f"palms_{k}.gpkg"), 2.0).detected
              for k in out}
    assert fooled["with"] < fooled["without"] / 2, fooled
