"""Whole estates in tiles on Dask (grove.core.tiles and the 'Large areas' algorithms).

Equivalence: generated scenes cut into 2 x 2 files with seams through crowns and bush rows
are run tiled on a LocalCluster of 2 workers and compared with the single-cloud verbs on the
whole scene.  Faults: a damaged file, a worker killed mid-run, a rerun on the same folder, a
real cluster (``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1).
"""

import dataclasses
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("distributed")

from tilefactory import point_keys, raster_agreement, weeds_orchard, write_split, write_xyz_split  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGE = os.path.join(ROOT, ".build", "plugins")


# -- scenes and a cluster shared by the module -------------------------------------------


@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    from grove.synthetic import OrchardScene, PlantationScene, make_orchard, make_plantation

    base = tmp_path_factory.mktemp("tiles")
    out = {}
    palms = make_plantation(PlantationScene(size_x=120, size_y=120, density=15), seed=3)
    out["palm"] = write_split(palms, str(base / "palm"), str(base / "palm.laz"), classify_truth=True)
    out["palm_whole"] = str(base / "palm.laz")
    ground = make_plantation(PlantationScene(size_x=240, size_y=240, density=4), seed=7)
    out["ground"] = write_split(ground, str(base / "ground"), str(base / "ground.laz"),
                                seam=(121.3, 118.7))
    out["ground_whole"] = str(base / "ground.laz")
    orchard = make_orchard(OrchardScene(size_x=120, size_y=120, density=20), seed=7)
    out["orchard"] = write_split(orchard, str(base / "orchard"), str(base / "orchard.laz"))
    out["orchard_whole"] = str(base / "orchard.laz")
    # rough weeds in every alley, bushes in rows: the low-vegetation rule at work across the seams
    out["weedy"] = write_xyz_split(weeds_orchard(), str(base / "weedy"), str(base / "weedy.laz"),
                                   seam=(18.3, 11.7))
    out["weedy_whole"] = str(base / "weedy.laz")
    out["base"] = str(base)
    return out


@pytest.fixture(scope="module")
def client():
    from grove.core.tiles import ClusterParams, connect
    from grove.core.tiles.runner import close

    c, local = connect(ClusterParams(workers=2))
    yield c
    close(c, local)


@pytest.fixture(scope="module")
def palm_run(scenes, client, tmp_path_factory):
    """The estate's palm inventory in 60 m tiles with its CHM mosaic, run once for the module:
    compared with the single cloud, rerun (in a copy of its folder) and compared with the run on
    a real cluster.  Its folder is never written to by the tests."""
    from grove.core import trees
    from grove.core.tiles import palm_inventory_tiles

    base = tmp_path_factory.mktemp("palm_run")
    return palm_inventory_tiles(scenes["palm"], str(base / "out"), trees.PalmInventoryParams(),
                                tile_size=60, buffer=30, client=client, chm=str(base / "chm.vrt"))


# -- catalog and tiling ----------------------------------------------------------------------


def test_catalog_reads_headers(scenes):
    from grove.core import read_cloud
    from grove.core.tiles import read_catalog

    cat = read_catalog(scenes["palm"])
    assert len(cat) == 4 and [f.name for f in cat.files] == ["p00.laz", "p01.laz", "p10.laz", "p11.laz"]
    whole = read_cloud(scenes["palm_whole"])
    assert cat.point_count == whole.n
    assert np.allclose(cat.mins[:2], whole.las.header.mins[:2]) and cat.crs == whole.crs
    # a list of files, a ';' list and a folder give the same catalog
    paths = [f.path for f in cat.files]
    assert read_catalog(paths).files == cat.files == read_catalog(";".join(paths)).files


def test_catalog_refuses_mixed_crs_and_damaged_headers(scenes, tmp_path):
    from grove.core import InputError
    from grove.core.tiles import read_catalog
    from grove.synthetic import PlantationScene, make_plantation, write_scene_las

    other = make_plantation(PlantationScene(size_x=20, size_y=20, density=2, crs="EPSG:32633"), seed=1)
    folder = tmp_path / "mixed"
    shutil.copytree(scenes["palm"], folder)
    write_scene_las(other, str(folder / "z.laz"))
    with pytest.raises(InputError, match="different CRSs.*reprojects nothing"):
        read_catalog(str(folder))
    os.unlink(folder / "z.laz")
    (folder / "broken.laz").write_bytes(b"LASF" + b"\0" * 50)
    with pytest.raises(InputError, match="broken.laz"):
        read_catalog(str(folder))


def test_tiles_are_snapped_to_the_cells(scenes):
    from grove.core.tiles import Tiling, cell_quantum, make_tiles, read_catalog

    assert cell_quantum([0.05, 0.25, 0.1]) == 0.5
    t = Tiling(61.3, 21.1, (0.25, 0.1))
    assert (t.tile_size, t.buffer) == (61.5, 21.5)
    cat = read_catalog(scenes["palm"])
    tiles = make_tiles(cat, Tiling(60, 30, (0.25,)))
    assert 6 <= len(tiles) <= 9 and len({t.name for t in tiles}) == len(tiles)
    cores = np.array([t.core for t in tiles])
    assert cores[:, 0].min() <= cat.mins[0] and cores[:, 2].max() > cat.maxs[0]
    for tile in tiles:
        assert all(v % 60 == 0 for v in tile.core)
        assert tile.buffered == (tile.core[0] - 30, tile.core[1] - 30, tile.core[2] + 30, tile.core[3] + 30)
    assert [t.row for t in tiles] == sorted(t.row for t in tiles)      # north to south


def test_read_box_streams_only_the_blocks_it_needs(scenes, tmp_path):
    from grove.core import read_cloud
    from grove.core.tiles import block_index, read_box, read_catalog

    cat = read_catalog(scenes["palm"])
    whole = read_cloud(scenes["palm_whole"]).xyz(local=False)
    ox, oy = cat.mins[0], cat.mins[1]
    box = (ox + 40, oy + 35, ox + 90, oy + 80)        # meets all four files
    cloud = read_box(cat.overlapping(box), box, index_dir=str(tmp_path))
    inside = ((whole[:, 0] >= box[0]) & (whole[:, 0] <= box[2]) & (whole[:, 1] >= box[1])
              & (whole[:, 1] <= box[3]))
    assert cloud.n == int(inside.sum())
    assert np.array_equal(np.sort(point_keys(cloud.xyz(local=False))), np.sort(point_keys(whole[inside])))
    assert len(os.listdir(tmp_path)) == 4                    # one block index per file, kept
    index = block_index(cat.files[0].path)
    assert index.shape == (-(-cat.files[0].point_count // 50_000), 4)


# -- equivalence with the single-cloud verbs -----------------------------------------------


def test_ground_tiles_equal_the_single_cloud(scenes, client, tmp_path):
    """Every point once, labels as one run over the scene; the DTM mosaic equals its cloth."""
    from grove.core import CSF, ground, read_cloud
    from grove.core.io import read_raster
    from grove.core.tiles import ground_tiles

    csf = CSF()
    result = ground_tiles(scenes["ground"], str(tmp_path / "out"), csf, tile_size=120, buffer=30,
                          client=client, dtm=str(tmp_path / "dtm.tif"))
    whole = read_cloud(scenes["ground_whole"])
    done = ground.classify_cloud(whole, csf)
    keys = point_keys(whole.xyz(local=False))
    order = np.argsort(keys)
    labels = whole.classification
    seen = agree = 0
    for path in result.outputs["clouds"]:
        tile = read_cloud(path)
        assert tile.has_dimension("HeightAboveGround")
        k = point_keys(tile.xyz(local=False))
        pos = order[np.searchsorted(keys[order], k)]
        assert np.array_equal(keys[pos], k)
        seen += len(k)
        agree += int(np.count_nonzero(labels[pos] == tile.classification))
    assert seen == whole.n == result.points                  # every point once, none lost
    # measured 0.99998 (5 of 232,000 points): the tiles' cloths lie on the estate's lattice of
    # nodes and start at its lowest point; 0.9999 without the lattice (23 points)
    assert agree / seen >= 0.9999
    assert result.extra["ground"] + result.extra["offground"] + result.extra["excluded"] == seen
    values, gt, _wkt = read_raster(result.outputs["dtm"])
    assert gt[1] == csf.cloth_resolution and gt[0] % csf.cloth_resolution == 0
    s, o = done.surface, done.origin
    xs = gt[0] + (np.arange(values.shape[1]) + 0.5) * gt[1] - o[0]
    ys = gt[3] + (np.arange(values.shape[0]) + 0.5) * gt[5] - o[1]
    gx, gy = np.meshgrid(xs, ys)
    inside = ((gx >= s.x0) & (gx <= s.x0 + (s.shape[1] - 1) * s.resolution)
              & (gy >= s.y0) & (gy <= s.y0 + (s.shape[0] - 1) * s.resolution))
    ref = s.height_at(gx[inside], gy[inside]) + o[2]
    diff = np.abs(ref - values[inside])
    # measured: 99.64 % of the cells within 0.01 m, 99.99 % within 0.05 m (max 0.052 m); without
    # the lattice 87.9 % and 98.3 %
    assert np.mean(diff <= 0.01) >= 0.995 and np.mean(diff <= 0.05) >= 0.999


def test_copc_inputs_give_the_laz_inputs_result(scenes, client, tmp_path):
    """COPC files are read with laspy's spatial queries (only the octree nodes a box meets).

    laspy cannot write COPC; tests/copcfactory.py writes the estate's four files as COPC
    (octree of two levels below the root, each node one LAZ chunk, the hierarchy EVLR).
    A box read from them holds exactly the file's points inside it, and the tiled ground
    classification of the COPC estate equals that of the LAZ estate, point for point."""
    import laspy
    from copcfactory import write_copc
    from grove.core import read_cloud
    from grove.core.tiles import ground_tiles, read_box, read_catalog

    folder = tmp_path / "copc"
    folder.mkdir()
    originals = {}
    for name in sorted(os.listdir(scenes["ground"])):
        las = laspy.read(os.path.join(scenes["ground"], name))
        target = folder / name.replace(".laz", ".copc.laz")
        write_copc(las, str(target), extra_evlr=True)
        originals[str(target)] = np.column_stack([las.x, las.y, las.z])
        with laspy.CopcReader.open(str(target)) as reader:           # a valid COPC for laspy
            assert reader.header.point_count == len(las.points)
    cat = read_catalog(str(folder))
    assert len(cat.files) == 4 and all(f.copc for f in cat.files)
    assert all(f.crs for f in cat.files) and cat.crs
    f = max(cat.files, key=lambda c: c.point_count)
    xyz = originals[f.path]
    box = (f.mins[0] + 10.0, f.mins[1] + 20.0, f.mins[0] + 70.0, f.mins[1] + 55.0)
    got = read_box([f], box).xyz(local=False)
    inside = ((xyz[:, 0] >= box[0]) & (xyz[:, 0] <= box[2]) & (xyz[:, 1] >= box[1])
              & (xyz[:, 1] <= box[3]))
    assert 0 < len(got) == int(inside.sum()) < len(xyz)
    assert np.array_equal(np.sort(point_keys(got)), np.sort(point_keys(xyz[inside])))

    # one COPC file read whole and written: a plain LAZ (laspy refuses to write COPC records);
    # the other EVLR and the CRS stay.  With output=*.laz and a large file the reader takes the
    # partial read + layer copy path, which must not take a COPC file (MIN_WORK lowered here)
    from grove.core import io as gio
    from grove.core import write_cloud
    from grove.core._compiled import jit

    def plain(cloud, name):
        write_cloud(cloud, str(tmp_path / name))
        back = laspy.read(str(tmp_path / name))
        assert not [v for v in list(back.header.vlrs) + list(back.evlrs or []) if v.user_id == "copc"]
        assert [v.user_id for v in back.evlrs] == ["grove-test"]
        assert back.header.parse_crs() is not None
        assert np.array_equal(np.sort(point_keys(np.column_stack([back.x, back.y, back.z]))),
                              np.sort(point_keys(xyz)))

    plain(read_cloud(f.path), "plain.laz")
    old = jit.MIN_WORK
    try:
        jit.MIN_WORK = 1
        assert gio.las._layered_input(f.path, "x.laz") is None
        plain(read_cloud(f.path, output=str(tmp_path / "plain2.laz")), "plain2.laz")
    finally:
        jit.MIN_WORK = old
    # the voxel filter streams a COPC file into a plain LAZ as well
    from grove.core.classify import voxel_filter_file

    voxel_filter_file(f.path, str(tmp_path / "thin.laz"), 0.01)
    thin = laspy.read(str(tmp_path / "thin.laz"))
    assert not [v for v in list(thin.header.vlrs) + list(thin.evlrs or []) if v.user_id == "copc"]
    assert len(thin.points) == len(xyz)

    kw = dict(tile_size=120, buffer=30, client=client)
    laz = ground_tiles(scenes["ground"], str(tmp_path / "laz_out"), **kw)
    copc = ground_tiles(str(folder), str(tmp_path / "copc_out"), **kw)
    assert copc.tiles == laz.tiles and copc.points == laz.points
    assert copc.extra["ground"] == laz.extra["ground"]
    for a, b in zip(sorted(laz.outputs["clouds"]), sorted(copc.outputs["clouds"])):
        ta, tb = read_cloud(a), read_cloud(b)
        ka, kb = point_keys(ta.xyz(local=False)), point_keys(tb.xyz(local=False))
        oa, ob = np.argsort(ka), np.argsort(kb)
        assert np.array_equal(ka[oa], kb[ob])
        assert np.array_equal(ta.classification[oa], tb.classification[ob])


@pytest.mark.shared
def test_ground_tiles_in_feet_equal_the_single_cloud(shared_data, client, tmp_path):
    """Autzen (international feet) cut into 2 x 2 files: the tiles' cloths on the estate's lattice
    (in metres) give the single run's labels, and the DTM mosaic is laid out in feet.

    A built-up area needs a wider buffer than a plantation: there the cloth of a tile still
    differs from the whole's more than 30 m in from the buffer's edge (not for want of
    iterations: with both run to the tile's 45 the worst tile differs on as many points).
    Measured agreement: 94.6 % at 30 m (93.4 % without the lattice), 99.64 % at 60 m, 99.77 % at
    90 m, 99.85 % at 150 m."""
    import laspy
    from grove.core import CSF, ground, read_cloud
    from grove.core.io import read_raster
    from grove.core.tiles import ground_tiles

    src = os.path.join(shared_data, "misc", "autzen_trim.laz")
    las = laspy.read(src)
    x, y = np.asarray(las.x), np.asarray(las.y)
    cx, cy = np.median(x) + 13.7, np.median(y) - 9.1               # seams in feet, off the cells
    folder = tmp_path / "in"
    folder.mkdir()
    for name, m in (("a", (x < cx) & (y < cy)), ("b", (x >= cx) & (y < cy)),
                    ("c", (x < cx) & (y >= cy)), ("d", (x >= cx) & (y >= cy))):
        part = laspy.LasData(las.header)
        part.points = las.points[m].copy()
        part.write(str(folder / f"{name}.laz"))
    csf = CSF()
    result = ground_tiles(str(folder), str(tmp_path / "out"), csf, tile_size=120, buffer=60,
                          client=client, dtm=str(tmp_path / "dtm.tif"))
    whole = read_cloud(src)
    ground.classify_cloud(whole, csf)
    keys = point_keys(whole.xyz(local=False))
    order = np.argsort(keys)
    seen = agree = 0
    for path in result.outputs["clouds"]:
        tile = read_cloud(path)
        k = point_keys(tile.xyz(local=False))
        pos = order[np.searchsorted(keys[order], k)]
        assert np.array_equal(keys[pos], k)
        seen += len(k)
        agree += int(np.count_nonzero(whole.classification[pos] == tile.classification))
    assert seen == whole.n == 110_000
    assert agree / seen >= 0.996                       # measured 0.99642
    _values, gt, wkt = read_raster(result.outputs["dtm"])
    assert gt[1] == pytest.approx(csf.cloth_resolution / 0.3048) and "Lambert" in wkt


def test_orchard_tiles_equal_the_single_cloud(scenes, client, tmp_path):
    """The mosaic is the single run's map (prior over the whole area): the same counts in every cell."""
    from grove.core import occupancy
    from grove.core.tiles import orchard_map_tiles

    params = occupancy.OrchardMapParams(cell_size=0.2)
    result = orchard_map_tiles(scenes["orchard"], str(tmp_path / "out"), params, tile_size=60,
                               buffer=30, client=client, output=str(tmp_path / "occ.tif"),
                               counts=str(tmp_path / "counts.vrt"))
    single, _cloud = occupancy.orchard_map_file(scenes["orchard_whole"], params)
    prior = result.extra["prior"]
    # measured: the same prior to the last bit (alpha 0.30688)
    assert prior.alpha == pytest.approx(single.map.prior.alpha, rel=1e-4)
    assert prior.beta == pytest.approx(single.map.prior.beta, rel=1e-4)
    share, cells = raster_agreement(single.map.mean(), single.map.grid, result.outputs["occupancy"], 0.01)
    # measured 1.0 (186,809 cells); 0.9962 while the fine cloth ran over the elevations and
    # started at each tile's lowest kept point, 0.9948 before the cloths lay on the estate's
    # lattice. Over the heights it starts at the band's floor in every tile
    assert cells > 100_000 and share >= 0.9999
    counts, _n = raster_agreement(single.map.n.astype(float), single.map.grid, result.outputs["counts"])
    assert counts == 1.0                               # measured: every cell's n the same
    k_same, _n = raster_agreement(single.map.k.astype(float), single.map.grid, result.outputs["counts"],
                                  band=2)
    assert k_same == 1.0                               # measured: every cell's k the same
    assert result.extra["cells"] == pytest.approx(int(np.count_nonzero(single.map.n)), rel=0.005)


def test_orchard_tiles_with_low_vegetation_equal_the_single_cloud(scenes, client, tmp_path):
    """Grass alleys cut by the seams: the low-vegetation rule gives every cell the single run's k."""
    from grove.core import occupancy
    from grove.core.tiles import orchard_map_tiles

    params = occupancy.OrchardMapParams()
    result = orchard_map_tiles(scenes["weedy"], str(tmp_path / "out"), params, tile_size=12,
                               buffer=20, client=client, counts=str(tmp_path / "counts.tif"))
    single, _cloud = occupancy.orchard_map_file(scenes["weedy_whole"], params)
    off, _cloud = occupancy.orchard_map_file(scenes["weedy_whole"],
                                             occupancy.OrchardMapParams(min_obstacle_height=0))
    # measured: 121,128 of the 164,278 points the cloths called off-ground made ground
    assert single.low_vegetation > 100_000
    assert int(off.map.k.sum()) - int(single.map.k.sum()) == single.low_vegetation
    # the tiles' cores count the same points to within one in 10^5 (measured 121,129 against
    # 121,128 with every cell's k the same below: a point ground either way, which one cloth
    # already called ground and the other left to the rule), and those points are ground
    assert abs(result.extra["low_vegetation"] - single.low_vegetation) <= single.low_vegetation // 100_000
    assert int(single.low.sum()) == single.low_vegetation and not (single.low & ~single.ground).any()
    k_same, cells = raster_agreement(single.map.k.astype(float), single.map.grid,
                                     result.outputs["counts"], band=2)
    # measured: every cell's k the same, 346,080 cells in 12 tiles
    assert len(result.tiles) >= 9 and cells > 300_000 and k_same == 1.0


def test_orchard_tiles_with_the_coarse_cloth_equal_the_single_cloud(scenes, client, tmp_path):
    """The paper's coarse cloth under the band: each tile's starts at the estate's lowest point."""
    from grove.core import occupancy
    from grove.core.tiles import orchard_map_tiles

    params = occupancy.OrchardMapParams(cell_size=0.2, ground_method="csf")
    result = orchard_map_tiles(scenes["orchard"], str(tmp_path / "out"), params, tile_size=60,
                               buffer=30, client=client, counts=str(tmp_path / "counts.tif"))
    single, _cloud = occupancy.orchard_map_file(scenes["orchard_whole"], params)
    counts, cells = raster_agreement(single.map.n.astype(float), single.map.grid, result.outputs["counts"])
    # measured 1.0 (186,719 cells); 0.9994 (n) while each tile's coarse cloth started at its own
    # lowest point
    assert cells > 100_000 and counts >= 0.9999


def test_palm_tiles_equal_the_single_cloud(scenes, palm_run):
    """The same trees (within 0.1 m, none twice at the seams), ids unique, the same CHM."""
    from grove.core import read_cloud, trees
    from grove.core.tiles import iter_trees
    from scipy.spatial import cKDTree

    params = trees.PalmInventoryParams()
    result = palm_run               # default parameters, 60 m tiles, 30 m buffer, the CHM mosaic
    # one crown scale for the estate, estimated on its fullest tile and used by every tile
    scale = result.extra["crown_scale"]
    # the fullest tile ran first, once, on its own estimate, and handed it to the others
    assert sorted(result.summaries) == sorted(result.tiles)
    setters = [s for s in result.summaries.values() if s.get("crown_scale")]
    assert len(setters) == len(result.tiles)
    assert all(s["crown_scale"]["spacing"] == scale.spacing for s in setters)
    # and the fullest tile's smoothing choice (SMOOTHING_CHOICES) with it: one smoothing everywhere
    assert scale.smoothing_scale in trees.PALM_PARAMS.smoothing_choices
    assert all(s["crown_scale"]["smoothing_scale"] == scale.smoothing_scale for s in setters)
    # meanwhile the other worker computed the canopies of the next two fullest tiles, which their
    # jobs used (and removed) once the scale was known
    ahead = sorted(n for n, s in result.summaries.items() if s.get("canopy_kept"))
    order = [n for n in sorted(result.tiles, key=lambda n: -result.summaries[n]["read"])]
    assert len(ahead) == 2 and set(ahead) <= set(order[1:4])
    assert not os.listdir(os.path.join(result.folder, ".grove-tiles", "canopy"))
    whole = read_cloud(scenes["palm_whole"])
    free = trees.palm_inventory_cloud(whole, params).trees
    assert scale.spacing == pytest.approx(free.crown_scale.spacing, rel=0.1)
    single = trees.palm_inventory_cloud(whole, dataclasses.replace(
        params, pouring=dataclasses.replace(params.pouring, crown_scale=scale)))
    # the fullest tile holds 65 % of this small estate's canopy: 236 palms with its scale, 223 with
    # the whole cloud's own (measured)
    assert abs(len(single.trees) - len(free)) <= 0.08 * len(free)
    batches = list(iter_trees(result.folder, result.tiles))
    ids = np.concatenate([b.tree_id for b in batches])
    x = np.concatenate([b.x for b in batches])
    y = np.concatenate([b.y for b in batches])
    assert np.array_equal(ids, np.arange(1, len(ids) + 1))        # unique across the estate
    assert len(ids) == len(single.trees) == result.extra["trees"] > 100
    assert result.extra["gap_tops"] == single.trees.n_gaps           # the cores' gap tops (GAP_DISTANCE)
    dist, nearest = cKDTree(np.c_[x, y]).query(np.c_[single.trees.x, single.trees.y])
    assert dist.max() < 0.1
    assert len(set(nearest.tolist())) == len(nearest)                # no tree twice at a seam
    crowns = np.concatenate([b.crowns for b in batches])
    assert crowns.shape[1:] == (params.pouring.n_rays, 2)
    share, cells = raster_agreement(single.chm.chm, single.chm.grid, result.outputs["chm"], 0.02)
    # measured 0.99989 within 0.02 m, and the same share bit-identical (26 of 229,449 cells differ)
    assert cells > 200_000 and share >= 0.9995


# -- resuming, failures, cancel, memory --------------------------------------------------------


def test_palm_tiles_of_an_unclassified_slope_check_the_terrain(client, tmp_path):
    """An unclassified estate on a 15-25 degree slope: every tile runs the cloth and the terrain
    check, reports it in its summary, and the estate's heights match the truth as the single
    cloud's do (seed 300, 15 points/m², 120 m, 2 x 2 files, 60 m tiles).  Measured on the
    scene's arrays: mean |dh| 9.98 m with the cloth alone, 1.15 m checked, 0.81 m with the true
    ground classes (at 15 points/m² the tops fall between the points); from the written files
    1.07 m single and 1.09 m tiled, 3 tops dropped by both."""
    from grove.core import match_trees, read_cloud, trees
    from grove.core.tiles import iter_trees, palm_inventory_tiles
    from grove.synthetic import make_plantation, plantation_member

    scene = make_plantation(plantation_member("steep", 300, density=15, size=120.0), seed=300)
    folder = write_split(scene, str(tmp_path / "steep"), str(tmp_path / "steep.laz"))
    params = trees.PalmInventoryParams()
    single = trees.palm_inventory_cloud(read_cloud(str(tmp_path / "steep.laz")), params)
    res = palm_inventory_tiles(folder, str(tmp_path / "out"), params, tile_size=60, buffer=30,
                               client=client)
    summaries = list(res.summaries.values())
    assert {s["ground_source"] for s in summaries if s["points"]} == {"csf"}
    assert all(s["terrain_checked"] is not None for s in summaries if s["points"])
    assert res.extra["terrain_checked"] > 0.5
    assert res.extra["terrain_dropped"] == sum(s.get("terrain_dropped", 0) for s in summaries)
    t = scene.truth.trees
    ref, ref_h = np.c_[t["x"], t["y"]], np.asarray(t["height"], float)
    got = [b for b in iter_trees(res.folder, res.tiles)]
    xy = np.concatenate([np.c_[b.x, b.y] for b in got])
    h = np.concatenate([b.height for b in got])
    tiled, one = (match_trees(ref, xy, 2.0, ref_h, h),
                  match_trees(ref, np.c_[single.trees.x, single.trees.y], 2.0, ref_h, single.trees.height))
    print(f"\nsingle: MA {one.mapping_accuracy:.3f} |dh| {one.mean_abs_dh:.2f} m, dropped "
          f"{single.terrain_dropped}; tiles: MA {tiled.mapping_accuracy:.3f} |dh| "
          f"{tiled.mean_abs_dh:.2f} m, dropped {res.extra['terrain_dropped']}")
    assert h.min() >= params.pouring.min_height
    assert tiled.mapping_accuracy >= one.mapping_accuracy - 0.02 and tiled.mapping_accuracy >= 0.9
    assert tiled.mean_abs_dh <= one.mean_abs_dh + 0.1 and one.mean_abs_dh <= 1.4


def test_rerun_skips_finished_tiles_and_redoes_missing_ones(scenes, client, palm_run, tmp_path):
    from grove.core import InputError, trees
    from grove.core.tiles import palm_inventory_tiles
    from grove.core.tiles.jobs import tile_paths

    # the first run is the module's (with the CHM mosaic, so the reruns ask for it too: the
    # tiles' markers record whether they hold a CHM); rerun in a copy of its folder
    folder = str(tmp_path / "out")
    shutil.copytree(palm_run.folder, folder)
    params = trees.PalmInventoryParams()
    first = palm_run
    assert first.skipped == []
    again = palm_inventory_tiles(scenes["palm"], folder, params, tile_size=60, buffer=30, client=client,
                                 chm=str(tmp_path / "chm_again.vrt"))
    assert sorted(again.skipped) == sorted(first.tiles) and again.extra == first.extra
    # the estate's crown scale was kept with the tiles: the rerun did not estimate it again
    assert os.path.exists(os.path.join(folder, ".grove-tiles", "crown_scale.json"))
    os.unlink(tile_paths(folder, "palm", first.tiles[2])["marker"])
    third = palm_inventory_tiles(scenes["palm"], folder, params, tile_size=60, buffer=30, client=client,
                                 chm=str(tmp_path / "chm_third.vrt"))
    assert sorted(set(first.tiles) - set(third.skipped)) == [first.tiles[2]]
    assert third.extra["trees"] == first.extra["trees"]
    with pytest.raises(InputError, match="holds the tiles of another run"):
        palm_inventory_tiles(scenes["palm"], folder, trees.PalmInventoryParams(resolution=0.5),
                             tile_size=60, buffer=30, client=client)


def test_a_damaged_file_fails_its_tiles_by_name_and_the_rest_completes(scenes, client, tmp_path):
    from grove.core import CSF
    from grove.core.tiles import TilesFailed, ground_tiles
    from grove.core.tiles.jobs import tile_paths

    folder = tmp_path / "in"
    shutil.copytree(scenes["ground"], folder)
    damaged = folder / "p11.laz"
    data = damaged.read_bytes()
    damaged.write_bytes(data[: len(data) // 3])              # the header is intact, the points not
    out = str(tmp_path / "out")
    with pytest.raises(TilesFailed, match="p11.laz") as info:
        ground_tiles(str(folder), out, CSF(), tile_size=120, buffer=30, client=client)
    failed = info.value.failed
    result = info.value.result
    assert 0 < len(failed) < len(result.tiles)
    for name in set(result.tiles) - set(failed):
        assert os.path.exists(tile_paths(out, "ground", name)["marker"])
        assert os.path.exists(tile_paths(out, "ground", name)["cloud"])


def test_a_damaged_file_under_the_fullest_palm_tile_is_reported_by_name(scenes, client, tmp_path):
    """The tile that sets the estate's crown scale runs first; when it cannot read its points the
    run goes on (every tile then estimates its own scale) and reports the file like any other."""
    from grove.core import trees
    from grove.core.tiles import TilesFailed, palm_inventory_tiles

    folder = tmp_path / "in"
    shutil.copytree(scenes["palm"], folder)
    for name in ("p00.laz", "p01.laz", "p10.laz", "p11.laz"):     # every tile reads a damaged file
        data = (folder / name).read_bytes()
        (folder / name).write_bytes(data[: len(data) // 3])
    lines = []
    with pytest.raises(TilesFailed, match=r"p\d\d\.laz") as info:
        palm_inventory_tiles(str(folder), str(tmp_path / "out"), trees.PalmInventoryParams(),
                             tile_size=60, buffer=30, client=client, log=lines.append)
    assert any("failed before the others" in line and "its own crown scale" in line for line in lines)
    assert sorted(info.value.failed) == sorted(info.value.result.tiles)
    assert not os.path.exists(tmp_path / "out" / ".grove-tiles" / "crown_scale.json")


def test_a_worker_killed_mid_run_is_replaced_and_the_result_complete(scenes, tmp_path):
    from grove.core import CSF
    from grove.core.tiles import ClusterParams, connect, ground_tiles
    from grove.core.tiles.runner import close

    client, local = connect(ClusterParams(workers=2))
    try:
        pids = client.run(os.getpid)
        killed = []

        def log(text):
            if text.startswith("Tile ") and not killed:   # a tile is done: another one is running
                victim = sorted(pids.values())[0]
                os.kill(victim, signal.SIGKILL)
                killed.append(victim)

        result = ground_tiles(scenes["ground"], str(tmp_path / "out"), CSF(), tile_size=120,
                              buffer=30, client=client, log=log)
        assert killed and not result.skipped
        assert len(result.summaries) == len(result.tiles) >= 4
        total = sum(s["points"] for s in result.summaries.values())
        from grove.core.tiles import read_catalog

        assert total == read_catalog(scenes["ground"]).point_count
    finally:
        close(client, local)


def test_cancel_stops_the_run_and_keeps_finished_tiles(scenes, client, tmp_path):
    from grove.core import CSF, CancelledError
    from grove.core.tiles import ground_tiles

    calls = []

    def cancelled():
        calls.append(1)
        return len(calls) > 3

    t0 = time.perf_counter()
    with pytest.raises(CancelledError):
        ground_tiles(scenes["ground"], str(tmp_path / "out"), CSF(), tile_size=120, buffer=30,
                     client=client, is_cancelled=cancelled)
    assert time.perf_counter() - t0 < 60
    # the futures were cancelled: the cluster is free for the next run at once
    assert client.submit(sum, [1, 2], pure=False).result(timeout=30) == 3


def test_a_task_whose_dependency_failed_runs_on_its_own(client):
    """A tile's job waits for its canopy; if that task fails (its worker died), the job runs
    once more without it instead of being reported failed."""
    import operator

    from grove.core.tiles.runner import run_tasks

    broken = client.submit(operator.truediv, 1, 0, pure=False)     # fails: ZeroDivisionError
    done, failed = run_tasks(client, {"t": (abs, -42, broken)})
    assert done == {"t": 42} and failed == {}
    broken.release()


def test_a_kept_canopy_is_the_canopy(scenes, tmp_path):
    """An unclassified tile (cloth and terrain check): its canopy written ahead and read back is
    the canopy array for array, another run's is not used, and the job finds the same palms."""
    from grove.core import trees
    from grove.core.tiles import Tiling, make_tiles, read_catalog
    from grove.core.tiles.jobs import PalmJob

    cat = read_catalog(scenes["ground"])
    tile = max(make_tiles(cat, Tiling(120, 30, (0.25, 0.1))), key=lambda t: t.expected_points)
    job = PalmJob(tile=tile, folder=str(tmp_path / "a"), signature="run-1",
                  anchor=tuple(float(v) for v in cat.mins), params=trees.PalmInventoryParams())
    canopy, info = job.canopy()
    assert canopy.terrain_check and canopy.checked is not None and canopy.ground_source == "csf"
    assert job.save_canopy()["canopy"] and job.canopy_kept()
    kept, kept_info = job._kept_canopy()
    assert kept_info == info and info["points"] > 0
    for name in ("chm", "checked"):
        a, b = getattr(canopy, name), getattr(kept, name)
        assert a.grid == b.grid and (a.n_ground, a.n_surface, a.n_filled) == (b.n_ground, b.n_surface, b.n_filled)
        for field in ("dtm", "dsm", "chm", "footprint"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
            assert getattr(a, field).dtype == getattr(b, field).dtype
    assert (kept.terrain_check, kept.ground_source, kept.n_input, kept.n_used, kept.notes) == \
        (canopy.terrain_check, canopy.ground_source, canopy.n_input, canopy.n_used, canopy.notes)
    other = dataclasses.replace(job, signature="run-2")
    assert not other.canopy_kept() and other._kept_canopy() is None
    used = job.run()
    assert used["canopy_kept"] and not os.path.exists(job.canopy_path)
    fresh = dataclasses.replace(job, folder=str(tmp_path / "b")).run()
    assert not fresh["canopy_kept"] and used["trees"] == fresh["trees"] > 10
    a, b = np.load(job.paths["trees"]), np.load(os.path.join(str(tmp_path / "b"), ".grove-tiles",
                                                             "trees", f"{tile.name}.npz"))
    for key in ("x", "y", "height", "crown_area"):
        np.testing.assert_array_equal(a[key], b[key])


def test_cancel_while_the_fullest_palm_tile_sets_the_scale(scenes, client, palm_run, tmp_path):
    """Cancel while the fullest tile runs and the other worker computes canopies ahead: the run
    stops, the cluster is free, and a rerun in the same folder gives the module run's palms."""
    from grove.core import CancelledError, trees
    from grove.core.tiles import iter_trees, palm_inventory_tiles

    lines = []

    def cancelled():                    # once the canopies ahead are queued behind the fullest tile
        return any(line.startswith("Canopies of 2 tile(s) computed while") for line in lines)

    folder = str(tmp_path / "out")
    t0 = time.perf_counter()
    with pytest.raises(CancelledError):
        palm_inventory_tiles(scenes["palm"], folder, trees.PalmInventoryParams(), tile_size=60,
                             buffer=30, client=client, chm=str(tmp_path / "chm.vrt"),
                             is_cancelled=cancelled, log=lines.append)
    assert time.perf_counter() - t0 < 60
    assert not any("sets the estate's crown scale" in line for line in lines)
    assert not os.path.exists(os.path.join(folder, ".grove-tiles", "crown_scale.json"))
    assert client.submit(sum, [1, 2], pure=False).result(timeout=60) == 3
    again = palm_inventory_tiles(scenes["palm"], folder, trees.PalmInventoryParams(), tile_size=60,
                                 buffer=30, client=client, chm=str(tmp_path / "chm.vrt"))
    assert again.extra["trees"] == palm_run.extra["trees"]
    xy = [np.concatenate([(b.x, b.y)[i] for b in iter_trees(r.folder, r.tiles)]) for r in (again, palm_run)
          for i in (0, 1)]
    assert np.array_equal(xy[0], xy[2]) and np.array_equal(xy[1], xy[3])


def test_the_palm_memory_estimate_follows_the_compiled_kernels(monkeypatch):
    """170 bytes per point with numba, 200 with the numpy code (both measured)."""
    pytest.importorskip("numba", reason="numba is not installed: only the numpy estimate exists")
    from grove.core.tiles import estimate_tile_memory

    compiled = estimate_tile_memory("palm", 1e7, 200.0, (0.25, 2.0))
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    assert estimate_tile_memory("palm", 1e7, 200.0, (0.25, 2.0)) - compiled == pytest.approx(30 * 1e7)
    assert estimate_tile_memory("ground", 1e7, 200.0, (0.0, 2.0)) == pytest.approx(
        (256 * 1024 ** 2) + 160 * 1e7 + 448 * 200.0 ** 2 / 4)


def test_a_tile_too_large_for_the_workers_is_refused_before_work(scenes, tmp_path):
    from grove.core import MemoryBudgetError, trees
    from grove.core.tiles import ClusterParams, estimate_tile_memory, palm_inventory_tiles

    assert estimate_tile_memory("palm", 1e7, 300, (0.25, 2.0)) > estimate_tile_memory(
        "palm", 1e6, 300, (0.25, 2.0))
    with pytest.raises(MemoryBudgetError, match="smaller TILE_SIZE"):
        palm_inventory_tiles(scenes["palm"], str(tmp_path / "out"), trees.PalmInventoryParams(),
                             tile_size=120, buffer=30,
                             cluster=ClusterParams(workers=1, memory_limit=200 * 1024 ** 2))
    assert not os.path.exists(tmp_path / "out" / "chm")


def test_local_workers_import_this_grove(client):
    import grove.core

    where = client.run(lambda: __import__("grove.core").core.__file__)
    assert set(where.values()) == {grove.core.__file__}


def test_local_workers_keep_glibcs_malloc_thresholds(client):
    # Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536 for its workers; with it a palm tile
    # took 1.7 times as long (every large temporary array mapped and faulted in anew)
    import dask

    if not (dask.config.get("distributed.nanny.pre-spawn-environ", None) or {}).get("MALLOC_TRIM_THRESHOLD_"):
        pytest.skip("this Dask does not set MALLOC_TRIM_THRESHOLD_ for its workers")
    if "MALLOC_TRIM_THRESHOLD_" in os.environ:
        pytest.skip("the tests' own environment sets MALLOC_TRIM_THRESHOLD_ (the workers inherit it)")
    seen = client.run(lambda: __import__("os").environ.get("MALLOC_TRIM_THRESHOLD_"))
    assert len(seen) == 2 and set(seen.values()) == {None}
    threads = client.run(lambda: __import__("os").environ.get("OPENBLAS_NUM_THREADS"))
    assert set(threads.values()) == {"1"}           # the rest of Dask's worker environment stays


# -- a real cluster: dask scheduler and two dask workers on 127.0.0.1 -------------------------


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow
def test_a_real_cluster_gives_the_same_trees(scenes, palm_run, tmp_path):
    from grove.core import trees
    from grove.core.tiles import ClusterParams, palm_inventory_tiles

    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([STAGE, os.environ.get("PYTHONPATH", "")]))
    procs = [subprocess.Popen(dask + ["--host", "127.0.0.1", "--port", str(port),
                                      "--dashboard-address", ":0"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        time.sleep(2)
        for _ in range(2):
            procs.append(subprocess.Popen(
                [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                 "--nworkers", "1", "--host", "127.0.0.1", "--no-dashboard", "--memory-limit", "4GiB"],
                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        params = trees.PalmInventoryParams()
        remote = palm_inventory_tiles(scenes["palm"], str(tmp_path / "remote"), params, tile_size=60,
                                      buffer=30, cluster=ClusterParams(scheduler=address))
        local = palm_run            # the same parameters and tiling on the LocalCluster
        assert remote.extra["trees"] == local.extra["trees"] > 100
        assert {k: v["trees"] for k, v in remote.summaries.items()} == \
            {k: v["trees"] for k, v in local.summaries.items()}
        # these workers were started by Dask's nanny (MALLOC_TRIM_THRESHOLD_=65536): the first
        # job raised glibc's thresholds in each
        from distributed import Client

        with Client(address) as c:
            seen = c.run(lambda: (__import__("os").environ.get("MALLOC_TRIM_THRESHOLD_"),
                                  list(__import__("grove.core.tiles.jobs").core.tiles.jobs._MALLOC_DONE)))
        assert all(env == "65536" for env, _ in seen.values())
        assert ("65536", [True]) in seen.values()            # a worker that ran a job
        assert all(done in ([], [True]) for _, done in seen.values())
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_an_unreachable_scheduler_is_explained(scenes, tmp_path):
    from grove.core import InputError, trees
    from grove.core.tiles import ClusterParams, palm_inventory_tiles

    t0 = time.perf_counter()
    with pytest.raises(InputError, match="could not be reached"):
        palm_inventory_tiles(scenes["palm"], str(tmp_path / "out"), trees.PalmInventoryParams(),
                             tile_size=60, cluster=ClusterParams(scheduler=f"127.0.0.1:{_free_port()}",
                                                                 connect_timeout=2))
    assert time.perf_counter() - t0 < 30


# -- the Processing algorithms ----------------------------------------------------------------


def test_palminventorytiles_algorithm(scenes, run_alg, tmp_path):
    from qgis.core import QgsVectorLayer

    res = run_alg("grove:palminventorytiles", {
        "INPUT": [os.path.join(scenes["palm"], n) for n in sorted(os.listdir(scenes["palm"]))],
        "TILE_SIZE": 60, "WORKERS": 2, "OUTPUT_FOLDER": str(tmp_path / "out"),
        "OUTPUT_TREES": str(tmp_path / "palms.gpkg"), "OUTPUT_CROWNS": str(tmp_path / "crowns.gpkg"),
        "OUTPUT_CHM": str(tmp_path / "chm.tif")})
    assert res["TILES"] >= 6 and res["POINTS"] > 200_000 and res["TREE_COUNT"] > 100
    layer = QgsVectorLayer(str(res["OUTPUT_TREES"]), "palms", "ogr")
    assert layer.isValid()
    ids = sorted(f["tree_id"] for f in layer.getFeatures())
    assert ids == list(range(1, res["TREE_COUNT"] + 1))            # one layer, ids unique
    crowns = list(QgsVectorLayer(str(res["OUTPUT_CROWNS"]), "crowns", "ogr").getFeatures())
    assert len(crowns) == res["TREE_COUNT"]
    assert os.path.exists(res["OUTPUT_CHM"])


@pytest.mark.slow
def test_csfgroundtiles_headless(scenes, qgis_process_json, tmp_path):
    proc, out = qgis_process_json("grove:csfgroundtiles", {
        "INPUT": scenes["ground"], "TILE_SIZE": 120, "WORKERS": 2,
        "OUTPUT_FOLDER": str(tmp_path / "out"), "OUTPUT_DTM": str(tmp_path / "dtm.vrt")},
        env={"PYTHONPATH": STAGE})
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = out["results"]
    assert results["TILES"] >= 4 and results["POINTS"] > 200_000
    assert results["GROUND_COUNT"] + results["OFFGROUND_COUNT"] <= results["POINTS"]
    assert 4 <= len([n for n in os.listdir(tmp_path / "out") if n.endswith(".laz")]) <= results["TILES"]
    assert open(results["OUTPUT_DTM"]).read().startswith("<VRTDataset")


def test_can_execute_explains_how_to_install_dask(grove_processing, monkeypatch):
    from grove.algorithms import _base
    from grove.algorithms.orchard_map_tiles import OrchardMapTilesAlgorithm

    real = _base.missing_packages
    monkeypatch.setattr(_base, "missing_packages",
                        lambda mods: [m for m in real(mods)] + ["dask", "distributed"])
    ok, message = OrchardMapTilesAlgorithm().canExecute()
    assert not ok and "dask distributed" in message and "pip install" in message


def test_a_tile_failure_is_a_clear_processing_error(scenes, run_alg, tmp_path):
    from qgis.core import QgsProcessingException

    folder = tmp_path / "in"
    shutil.copytree(scenes["ground"], folder)
    data = (folder / "p00.laz").read_bytes()
    (folder / "p00.laz").write_bytes(data[: len(data) // 2])
    with pytest.raises(QgsProcessingException, match="tile.*failed.*p00.laz"):
        run_alg("grove:csfgroundtiles", {"INPUT": [str(folder)], "TILE_SIZE": 120, "WORKERS": 2,
                                         "OUTPUT_FOLDER": str(tmp_path / "out")})
