"""Progress and cancel of every long-running Grove algorithm (issue 7).

Each algorithm runs through ``processing.run`` on inputs big enough to take a
couple of seconds, with a feedback that cancels once the progress reaches
30 %.  The run must stop promptly (under 2 s after the cancel), raise a
"cancelled" QgsProcessingException (or return cleanly, as some QGIS
algorithms do), leave no output and no temporary file, and leave its inputs
unchanged.  A few normal runs check that the progress is monotonic and
reaches 100 %.
"""

import faulthandler
import hashlib
import json
import os
import time

import gisfactory
import numpy as np
import pytest
from grove import core, synthetic

CANCEL_AT = 30.0
MAX_LATENCY = 1.5           # CPU seconds of this process (all its threads) from cancel() to the end of the run
MAX_WALL = 5.0              # wall seconds (the tests run two at a time on two cores)
X0, Y0 = 500000.0, 5400000.0


class ProgressFeedback:
    """Factory of a QgsProcessingFeedback subclass that records progress and may cancel."""

    _cls = None

    @classmethod
    def make(cls, cancel_at=None):
        if cls._cls is None:
            from qgis.core import QgsProcessingFeedback

            class _Feedback(QgsProcessingFeedback):
                def __init__(self, cancel_at):
                    super().__init__()
                    self.cancel_at = cancel_at
                    self.seen = []            # (time, percent)
                    self.cancelled_at = None  # time of cancel()
                    self.cancelled_cpu = None  # process CPU time at cancel()
                    self.progressChanged.connect(self._on_progress)

                def _on_progress(self, percent):
                    self.seen.append((time.perf_counter(), float(percent)))
                    if (self.cancel_at is not None and self.cancelled_at is None
                            and percent >= self.cancel_at):
                        self.cancelled_at = time.perf_counter()
                        self.cancelled_cpu = time.process_time()
                        self.cancel()
                        if os.environ.get("GROVE_DEBUG_CANCEL"):
                            # where a slow stop spends its time: every thread's stack each second
                            faulthandler.dump_traceback_later(1.0, repeat=True)

            cls._cls = _Feedback
        return cls._cls(cancel_at)


def sha(path):
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


# ---------------------------------------------------------------------------
# inputs (built once, in their own folder; outputs go to a separate folder)
# ---------------------------------------------------------------------------

_write_raster = gisfactory.write_raster


def _write_polygons(path, features, epsg=32632):
    from osgeo import ogr, osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    layer = ds.CreateLayer("labels", srs, ogr.wkbPolygon)
    layer.CreateField(ogr.FieldDefn("class", ogr.OFTString))
    for (x0, y0, x1, y1), value in features:
        f = ogr.Feature(layer.GetLayerDefn())
        f.SetField("class", value)
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)):
            ring.AddPoint_2D(float(x), float(y))
        g = ogr.Geometry(ogr.wkbPolygon)
        g.AddGeometry(ring)
        f.SetGeometry(g)
        layer.CreateFeature(f)
    ds = None
    return str(path)


def _write_points(path, xy, heights):
    feats = [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [float(x), float(y)]},
              "properties": {"height": float(h)}} for (x, y), h in zip(xy, heights)]
    doc = {"type": "FeatureCollection", "features": feats,
           "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32632"}}}
    with open(path, "w") as fh:
        json.dump(doc, fh)
    return str(path)


def _chm(shape, spacing=8.0, cell=0.25, seed=0):
    """Paraboloid crowns on a jittered grid: a CHM of ``shape`` cells."""
    rng = np.random.default_rng(seed)
    h, w = shape
    chm = np.zeros(shape, np.float32)
    r_px = int(5.0 / cell)
    yy, xx = np.mgrid[-r_px:r_px + 1, -r_px:r_px + 1]
    for cy in np.arange(spacing / 2, h * cell, spacing):
        for cx in np.arange(spacing / 2, w * cell, spacing):
            top = rng.uniform(6, 15)
            r = rng.uniform(2.5, 4.5)
            px, py = int((cx + rng.normal(0, 0.5)) / cell), int((cy + rng.normal(0, 0.5)) / cell)
            d = np.hypot(xx, yy) * cell
            crown = (top * np.clip(1 - (d / r) ** 2, 0, None)).astype(np.float32)
            ya, yb, xa, xb = py - r_px, py + r_px + 1, px - r_px, px + r_px + 1
            ca, cb = max(0, -ya), crown.shape[0] - max(0, yb - h)
            da, db = max(0, -xa), crown.shape[1] - max(0, xb - w)
            sub = chm[max(ya, 0):min(yb, h), max(xa, 0):min(xb, w)]
            np.maximum(sub, crown[ca:cb, da:db], out=sub)
    chm += rng.normal(0, 0.05, shape).astype(np.float32)
    return np.clip(chm, 0, None)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    import laspy

    d = tmp_path_factory.mktemp("cancel_inputs")
    paths = {"dir": str(d)}
    orchard = synthetic.make_orchard(synthetic.OrchardScene(size_x=40, size_y=40, density=800), seed=7)
    paths["orchard"] = synthetic.write_scene_las(orchard, str(d / "orchard.laz"))
    paths["orchard_cls"] = synthetic.write_scene_las(orchard, str(d / "orchard_cls.laz"),
                                                classify_truth=True)
    las = laspy.read(paths["orchard_cls"])
    las.add_extra_dim(laspy.ExtraBytesParams(name=core.HEIGHT_DIMENSION, type=np.float32))
    z = np.asarray(las.z)
    las[core.HEIGHT_DIMENSION] = (z - np.percentile(z, 5)).astype(np.float32)
    paths["orchard_hag"] = str(d / "orchard_hag.laz")
    las.write(paths["orchard_hag"])
    del las, orchard

    plantation = synthetic.make_plantation(synthetic.PlantationScene(size_x=100, size_y=100, density=150),
                                      seed=8)
    paths["plantation"] = synthetic.write_scene_las(plantation, str(d / "plantation.laz"),
                                               classify_truth=True)
    # classifymultiscale reaches 30 % only after some 17 s on the whole plantation: its input is
    # the plantation's south-west 50 x 50 m (a quarter of the points, still several seconds)
    sw = np.all(plantation.xyz[:, :2] < np.asarray(plantation.origin[:2]) + 50.0, axis=1)
    quarter = synthetic.Scene(plantation.xyz[sw], plantation.labels[sw],
                              None if plantation.rgb is None else plantation.rgb[sw],
                              plantation.instance[sw], plantation.truth, plantation.crs, plantation.kind)
    paths["plantation_quarter"] = synthetic.write_scene_las(quarter, str(d / "plantation_quarter.laz"),
                                                       classify_truth=True)
    del plantation, quarter
    model = core.classify.train_from_files([paths["plantation"]], [2, 4, 5], [0.5, 1.0, 2.0],
                                  classifier=0, max_points_per_class=500)
    paths["model"] = core.save_model(model, str(d / "model.json"))

    cell = 0.25
    chm = _chm((2400, 2400), cell=cell)
    paths["chm"] = _write_raster(d / "chm.tif", chm, (X0, cell, 0.0, Y0 + 2400 * cell, 0.0, -cell))

    rng = np.random.default_rng(0)
    big = (rng.random((2000, 2000)) * 0.8).astype(np.float32)
    gt = (X0, 0.02, 0.0, Y0, 0.0, -0.02)
    paths["raster"] = _write_raster(d / "occupancy.tif", big, gt)
    paths["labels"] = _write_polygons(d / "labels.gpkg", [
        ((X0 + 1, Y0 - 39, X0 + 19, Y0 - 1), "obstacle"),
        ((X0 + 21, Y0 - 39, X0 + 39, Y0 - 1), "free")])

    ref = rng.uniform(0, 3000, (60000, 2)) + (X0, Y0)
    det = ref + rng.normal(0, 0.5, ref.shape)
    paths["reference"] = _write_points(d / "reference.geojson", ref, rng.uniform(5, 15, len(ref)))
    paths["detected"] = _write_points(d / "detected.geojson", det, rng.uniform(5, 15, len(det)))
    return paths


def _params(alg, inp, out):
    """``(parameters, input files)`` of ``alg`` writing into the folder ``out``."""
    o = str(out)
    if alg == "csfground":
        return ({"INPUT": inp["orchard"], "CLOTH_RESOLUTION": 0.5, "OUTPUT": f"{o}/ground.laz",
                 "OUTPUT_DTM": f"{o}/dtm.tif"}, [inp["orchard"]])
    if alg == "heightfilter":
        return ({"INPUT": inp["orchard_hag"], "MIN_HEIGHT": 0.5, "MAX_HEIGHT": 1.5,
                 "OUTPUT": f"{o}/filtered.laz"}, [inp["orchard_hag"]])
    if alg == "occupancygrid":
        return ({"INPUT": inp["orchard_cls"], "CELL_SIZE": 0.05, "OUTPUT": f"{o}/occ.tif",
                 "OUTPUT_COUNTS": f"{o}/counts.tif", "OUTPUT_ROS": f"{o}/map.yaml"},
                [inp["orchard_cls"]])
    if alg == "orchardmap":
        return ({"INPUT": inp["orchard"], "OUTPUT": f"{o}/map.tif",
                 "OUTPUT_CLOUD": f"{o}/cloud.laz", "OUTPUT_COUNTS": f"{o}/counts.tif",
                 "OUTPUT_ROS": f"{o}/map.yaml"}, [inp["orchard"]])
    if alg == "thresholdevaluation":
        return ({"INPUT": inp["raster"], "LABELS": inp["labels"], "LABEL_FIELD": "class",
                 "OUTPUT_HTML": f"{o}/report.html", "OUTPUT_TABLE": f"{o}/sweep.csv",
                 "OUTPUT_MAP": f"{o}/obstacles.tif"}, [inp["raster"], inp["labels"]])
    if alg == "canopyheight":
        return ({"INPUT": inp["plantation"], "RESOLUTION": 0.1, "OUTPUT_CHM": f"{o}/chm.tif",
                 "OUTPUT_DTM": f"{o}/dtm.tif", "OUTPUT_DSM": f"{o}/dsm.tif"}, [inp["plantation"]])
    if alg == "pouringtrees":
        return ({"INPUT": inp["chm"], "OUTPUT_TREES": f"{o}/trees.gpkg",
                 "OUTPUT_CROWNS": f"{o}/crowns.gpkg", "OUTPUT_SEGMENTS": f"{o}/segments.tif"},
                [inp["chm"]])
    if alg == "detectionaccuracy":
        return ({"DETECTED": inp["detected"], "DETECTED_HEIGHT_FIELD": "height",
                 "REFERENCE": inp["reference"], "REFERENCE_HEIGHT_FIELD": "height",
                 "OUTPUT": f"{o}/status.gpkg", "OUTPUT_HTML": f"{o}/accuracy.html"},
                [inp["detected"], inp["reference"]])
    if alg == "palminventory":
        return ({"INPUT": inp["plantation"], "OUTPUT_TREES": f"{o}/palms.gpkg",
                 "OUTPUT_CROWNS": f"{o}/crowns.gpkg", "OUTPUT_CHM": f"{o}/chm.tif"},
                [inp["plantation"]])
    if alg == "voxelfilter":
        return ({"INPUT": inp["orchard"], "VOXEL_SIZE": 0.05, "OUTPUT": f"{o}/thin.laz"},
                [inp["orchard"]])
    if alg == "trainmultiscale":
        return ({"INPUT": inp["plantation"], "CLASSES": "2,4,5", "MAX_POINTS_PER_CLASS": 3000,
                 "OUTPUT_MODEL": f"{o}/model.json", "OUTPUT_HTML": f"{o}/training.html"},
                [inp["plantation"]])
    if alg == "classifymultiscale":
        return ({"INPUT": inp["plantation_quarter"], "MODEL": inp["model"],
                 "OUTPUT": f"{o}/classified.laz"}, [inp["plantation_quarter"], inp["model"]])
    raise KeyError(alg)


ALGORITHMS = ["csfground", "heightfilter", "occupancygrid", "orchardmap", "thresholdevaluation",
              "canopyheight", "pouringtrees", "detectionaccuracy", "palminventory", "voxelfilter",
              "trainmultiscale", "classifymultiscale"]


def _run(run_alg, alg, params, fb):
    from qgis.core import QgsProcessingException

    t0 = time.perf_counter()
    try:
        results, error = run_alg(f"grove:{alg}", params, feedback=fb), None
    except QgsProcessingException as exc:
        results, error = None, exc
    return results, error, t0, time.perf_counter()


def test_every_long_running_algorithm_is_tested(grove_processing):
    ids = {a.name() for a in grove_processing.algorithms()}
    assert set(ALGORITHMS) <= ids


@pytest.mark.parametrize("alg", ALGORITHMS)
def test_cancel_at_30_percent(alg, inputs, tmp_path, run_alg):
    out = tmp_path / "out"
    out.mkdir()
    params, files = _params(alg, inputs, out)
    hashes = {p: sha(p) for p in files}
    listing = sorted(os.listdir(inputs["dir"]))
    fb = ProgressFeedback.make(CANCEL_AT)
    results, error, t0, t1 = _run(run_alg, alg, params, fb)
    assert fb.cancelled_at is not None, (
        f"{alg}: the progress never reached {CANCEL_AT} % (last {fb.seen[-1:]}, "
        f"error {error}); it ran {t1 - t0:.1f} s")
    cpu = time.process_time() - fb.cancelled_cpu
    faulthandler.cancel_dump_traceback_later()
    if os.environ.get("GROVE_DEBUG_CANCEL"):
        print([(round(t - t0, 3), p) for t, p in fb.seen[-6:]])
    latency = t1 - fb.cancelled_at
    print(f"\n{alg}: cancel at {fb.cancelled_at - t0:.2f} s, stopped {latency:.3f} s later "
          f"({cpu:.3f} CPU s)")
    # the work done after cancel(), in CPU seconds of this process (little affected when another
    # test file shares the cores; run alone every algorithm stops within 0.5 s of wall time),
    # and a bound on the wall time
    assert cpu < MAX_LATENCY, f"{alg} worked {cpu:.2f} CPU s after cancel()"
    assert latency < MAX_WALL, f"{alg} took {latency:.2f} s to stop after cancel()"
    if error is not None:
        assert "cancel" in str(error).lower(), f"{alg}: {error}"
    left = sorted(os.listdir(out))
    assert left == [], f"{alg} left {left} after cancel (results {results})"
    for key, value in params.items():
        if key.startswith("OUTPUT"):
            assert not os.path.exists(value), value
    assert sorted(os.listdir(inputs["dir"])) == listing, "files appeared among the inputs"
    for path, digest in hashes.items():
        assert sha(path) == digest, f"{alg} changed its input {path}"


#: quick ones, with multi-step feedbacks (whose last step used to stop short of 100 %) and monitors
PROGRESS_CHECKED = ["csfground", "heightfilter", "occupancygrid", "orchardmap", "thresholdevaluation",
                    "pouringtrees"]


@pytest.mark.parametrize("alg", PROGRESS_CHECKED)
def test_progress_is_monotonic_and_reaches_100(alg, inputs, tmp_path, run_alg):
    out = tmp_path / "out"
    out.mkdir()
    params, _ = _params(alg, inputs, out)
    fb = ProgressFeedback.make(None)
    results, error, _, _ = _run(run_alg, alg, params, fb)
    assert error is None, error
    values = [p for _, p in fb.seen]
    assert len(values) >= 3, f"{alg} reported progress only {len(values)} times: {values}"
    assert all(0.0 <= v <= 100.0 for v in values), values
    drops = [(a, b) for a, b in zip(values, values[1:]) if b < a - 1e-6]
    assert not drops, f"{alg}: progress went back: {drops}"
    assert values[-1] == pytest.approx(100.0), f"{alg} ended at {values[-1]} %"
    for key, value in params.items():
        if key.startswith("OUTPUT"):
            assert os.path.exists(results[key]), key
