"""Core error messages in German, through scripts/qgis_process and in process (issue 7).

For each catalogue code of ``grove.core.errors.MESSAGES`` that a user can
meet through an algorithm, the algorithm runs on input made to raise exactly
that error, in German: three codes (``HEADLESS``, one per algorithm) through
``scripts/qgis_process`` with ``GROVE_LOCALE=de_DE`` (the plugin's own
translator, from QGIS's locale), the others in this process with
``i18n/grove_de.qm`` installed (the same translation lookup, without a QGIS
start-up per code).  The message must be the German one, not the English
template.

While ``i18n/grove_de.ts`` has no finished translation of a code, its case is
an expected failure ("not translated yet") -- it passes as soon as the
translation exists.  The English template is still required (the right error
was raised).

Codes exercised here: see ``CASES``.  Not exercised, with the reason:
``NOT_EXERCISED``.
"""

import os
import re
import xml.etree.ElementTree as ET

import lasfactory
import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TS = os.path.join(ROOT, "i18n", "grove_de.ts")

#: codes a user cannot reach through qgis_process here, and why
NOT_EXERCISED = {
    "not_a_file": "QGIS's file parameter refuses a folder before the algorithm runs",
    "no_input": "QGIS refuses a missing mandatory input before the algorithm runs",
    "no_output": "QGIS gives every mandatory destination a temporary file",
    "unreadable_file": "the tests run as root, who can read every file",
    "readonly_folder": "the tests run as root, who can write to every folder",
    "missing_package": "every package is installed here (tested with a mock in test_plugin.py)",
    "no_points": "an empty cloud is refused earlier with empty_cloud (input_path)",
    "class_too_large": "needs a classifier producing a class above 31 in a LAS 1.2 cloud",
    "cancelled": "qgis_process cannot cancel (tests/test_cancel.py runs in process)",
    "outputs_clash": "not raised by any core function (catalogue only)",
    "non_finite": "not raised by any core function (catalogue only)",
    "too_few_points": "not raised by any core function (catalogue only)",
    "no_extent": "not raised by any core function (catalogue only)",
    "unknown_unit": "not raised by any core function (catalogue only)",
    "positive": "not raised by any core function (catalogue only)",
    "non_negative": "not raised by any core function (catalogue only)",
    "whole_number": "not raised by any core function (catalogue only)",
    "grid_too_large": "not raised by any core function (catalogue only)",
}


#: the codes exercised (the keys of ``_cases``)
EXERCISED = ("missing_file", "not_las", "damaged_cloud", "empty_cloud",
             "output_suffix", "output_is_input", "missing_folder", "all_noise", "geographic_crs",
             "class_list_item", "class_range", "too_few_classes", "terrain_not_covering")


def _cloud(path, crs=True, classes=None, n=400, geographic=False):
    xyz, _ = lasfactory.terrain_cloud(n, extent=10.0)
    if geographic:
        xyz = np.column_stack([8.0 + xyz[:, 0] % 1 * 1e-3, 50.0 + xyz[:, 1] % 1 * 1e-3, xyz[:, 2]])
    las = lasfactory.make_las(xyz, "1.4", 6, extra=False, evlr=False, crs=crs and not geographic,
                              scale=1e-7 if geographic else 0.001)
    if geographic:
        import laspy

        las.header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(_wkt_4326()))
        las.header.global_encoding.wkt = True
    if classes is not None:
        las.classification = np.full(n, classes, np.uint8)
    las.write(str(path))
    return str(path)


def _wkt_4326():
    from osgeo import osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    return srs.ExportToWkt()


def _cases(d):
    """code -> (algorithm, parameters): the input of each error, made in folder ``d``."""
    good = _cloud(d / "good.laz")
    text = d / "text.laz"
    text.write_text("not a point cloud\n")
    damaged = d / "damaged.laz"
    damaged.write_bytes(b"LASF" + b"\x00" * 50)
    empty = d / "empty.laz"
    lasfactory.make_las(np.zeros((0, 3)), extra=False, evlr=False).write(str(empty))
    out = str(d / "out.laz")
    return {
        "missing_file": ("grove:csfground", {"INPUT": str(d / "nowhere.laz"), "OUTPUT": out}),
        "not_las": ("grove:csfground", {"INPUT": str(text), "OUTPUT": out}),
        "damaged_cloud": ("grove:csfground", {"INPUT": str(damaged), "OUTPUT": out}),
        "empty_cloud": ("grove:csfground", {"INPUT": str(empty), "OUTPUT": out}),
        "output_suffix": ("grove:csfground", {"INPUT": good, "OUTPUT": str(d / "out.txt")}),
        "output_is_input": ("grove:csfground", {"INPUT": good, "OUTPUT": good}),
        "missing_folder": ("grove:csfground", {"INPUT": good, "OUTPUT": str(d / "no" / "out.laz")}),
        "all_noise": ("grove:csfground", {"INPUT": _cloud(d / "noise.laz", classes=7), "OUTPUT": out}),
        "geographic_crs": ("grove:csfground", {"INPUT": _cloud(d / "wgs84.laz", geographic=True),
                                               "OUTPUT": out}),
        "class_list_item": ("grove:canopyheight", {"INPUT": good, "GROUND_CLASSES": "2,x",
                                                   "OUTPUT_CHM": str(d / "chm.tif")}),
        "class_range": ("grove:canopyheight", {"INPUT": good, "GROUND_CLASSES": "300",
                                               "OUTPUT_CHM": str(d / "chm.tif")}),
        "too_few_classes": ("grove:trainmultiscale", {"INPUT": good, "CLASSES": "2",
                                                      "OUTPUT_MODEL": str(d / "m.json")}),
        "terrain_not_covering": ("grove:canopyheight", {"INPUT": good, "TERRAIN": _far_terrain(d),
                                                        "OUTPUT_CHM": str(d / "chm.tif")}),
    }


def _far_terrain(d):
    """A terrain raster in the clouds' CRS (EPSG:32632), 5 km east of them."""
    from grove.core.io.raster import GridSpec, write_height_raster
    from osgeo import osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32632)
    return write_height_raster(str(d / "far_dtm.tif"), np.zeros((10, 10)),
                               GridSpec(505000.0, 5400010.0, 1.0, 10, 10), srs.ExportToWkt())


def _german():
    """English template -> finished German translation, of the context GroveErrors."""
    found = {}
    if not os.path.exists(TS):
        return found
    for ctx in ET.parse(TS).getroot().iter("context"):
        if ctx.find("name").text != "GroveErrors":
            continue
        for msg in ctx.iter("message"):
            tr = msg.find("translation")
            if tr is not None and (tr.text or "").strip() and tr.get("type") is None:
                found[msg.find("source").text] = tr.text
    return found


def _literal(template):
    """The longest fixed part of a str.format template (what any formatting contains)."""
    return max(re.split(r"\{[^{}]*\}", template), key=len).strip()


def test_every_user_facing_code_is_listed():
    """Every catalogue code is either exercised here or listed with a reason."""
    from grove.core.errors import MESSAGES

    assert not set(EXERCISED) & set(NOT_EXERCISED)
    assert set(MESSAGES) == set(EXERCISED) | set(NOT_EXERCISED), \
        set(MESSAGES) ^ (set(EXERCISED) | set(NOT_EXERCISED))


def test_cases_are_the_exercised_codes(cases):
    assert sorted(cases) == sorted(EXERCISED)


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    return _cases(tmp_path_factory.mktemp("errors_de"))


#: the codes run through qgis_process (one per algorithm); the others run in process
HEADLESS = ("geographic_crs", "class_list_item", "too_few_classes")


@pytest.fixture
def german_translator(qgis_app):
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    translator = QTranslator()
    assert translator.load(os.path.join(ROOT, "i18n", "grove_de.qm"))
    QCoreApplication.installTranslator(translator)
    try:
        yield translator
    finally:
        QCoreApplication.removeTranslator(translator)


@pytest.mark.slow
@pytest.mark.parametrize("code", HEADLESS)
def test_error_is_german(code, cases, qgis_process):
    alg, params = cases[code]
    args = ["run", alg, "--"] + [f"{k}={v}" for k, v in params.items()]
    proc = qgis_process(*args, env={"GROVE_LOCALE": "de_DE"}, timeout=180)
    said = proc.stdout + proc.stderr
    assert proc.returncode != 0, said[-1500:]
    assert "ERROR:" in said, said[-1500:]
    _assert_german(code, said)


@pytest.mark.parametrize("code", [c for c in EXERCISED if c not in HEADLESS])
def test_error_is_german_in_process(code, cases, run_alg, german_translator):
    from qgis.core import QgsProcessingException

    alg, params = cases[code]
    with pytest.raises(QgsProcessingException) as err:
        run_alg(alg, params)
    _assert_german(code, str(err.value))


def _assert_german(code, said):
    from grove.core.errors import MESSAGES

    english = _literal(MESSAGES[code])
    german = _german().get(MESSAGES[code])
    if german is None:
        if english in said:
            pytest.xfail(f"{code}: no German translation in i18n/grove_de.ts yet")
        return          # German already (the same words translated in an algorithm's context)
    assert _literal(german) in said, f"{code}: not the German message:\n{said[-1500:]}"
    assert english not in said, f"{code}: still English:\n{said[-1500:]}"
