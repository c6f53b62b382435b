"""Raster grids snapped to the cell size, and all of Grove's GDAL raster I/O.

Every Grove raster lies on a grid whose origin is a multiple of the cell
size, so that maps of different flights or tiles align cell for cell.
Rows run north-up: row 0 is the northern edge, as in GeoTIFF.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from ..errors import InputError, MemoryBudgetError
from ..progress import as_monitor
from .crs import _gdal, crs_to_wkt
from .las import atomic_output, check_output_folder

__all__ = [
    "DEFAULT_GRID_BUDGET",
    "GridSpec",
    "snapped_grid",
    "write_geotiff",
    "read_raster",
    "read_height_grid",
    "value_dtype",
    "value_threshold",
    "HEIGHT_NODATA",
    "write_height_raster",
    "RasterInfo",
    "raster_info",
    "read_raster_window",
    "write_binary_map",
    "is_rotated",
]

#: Default memory budget (bytes) for one in-memory grid band.
DEFAULT_GRID_BUDGET = 2 * 1024 ** 3


@dataclass(frozen=True)
class GridSpec:
    """A north-up raster grid.

    Attributes
    ----------
    xmin, ymax : float
        The grid's western and northern edges (multiples of ``cell``).
    cell : float
        Cell size in CRS units.
    width, height : int
        Number of columns and rows.
    """

    xmin: float
    ymax: float
    cell: float
    width: int
    height: int

    @property
    def xmax(self) -> float:
        return self.xmin + self.width * self.cell

    @property
    def ymin(self) -> float:
        return self.ymax - self.height * self.cell

    @property
    def shape(self):
        """``(height, width)``."""
        return (self.height, self.width)

    @property
    def geotransform(self):
        return (self.xmin, self.cell, 0.0, self.ymax, 0.0, -self.cell)

    def cell_of(self, x: np.ndarray, y: np.ndarray):
        """Row and column (int64 arrays) of the cells holding points ``x, y``."""
        col = np.floor((np.asarray(x) - self.xmin) / self.cell).astype(np.int64)
        row = np.floor((self.ymax - np.asarray(y)) / self.cell).astype(np.int64)
        np.clip(col, 0, self.width - 1, out=col)
        np.clip(row, 0, self.height - 1, out=row)
        return row, col

    def scaled(self, factor: float) -> "GridSpec":
        """The same grid with every coordinate multiplied by ``factor`` (a change of unit)."""
        f = float(factor)
        if f == 1.0:
            return self
        return GridSpec(self.xmin * f, self.ymax * f, self.cell * f, self.width, self.height)

    def centres(self):
        """Cell-centre coordinates: ``x`` of shape ``(width,)``, ``y`` of shape ``(height,)``."""
        x = self.xmin + (np.arange(self.width) + 0.5) * self.cell
        y = self.ymax - (np.arange(self.height) + 0.5) * self.cell
        return x, y


def snapped_grid(xmin: float, ymin: float, xmax: float, ymax: float, cell: float,
                 bytes_per_cell: int = 4, budget: int = DEFAULT_GRID_BUDGET,
                 what: str = "raster") -> GridSpec:
    """The smallest grid snapped to multiples of ``cell`` covering a box.

    Raises :class:`InputError` for a non-positive cell and
    :class:`MemoryBudgetError` (with the size in the message) when one band
    of ``bytes_per_cell`` bytes per cell would exceed ``budget``.
    """
    if not (cell > 0 and math.isfinite(cell)):
        raise InputError(f"The cell size must be a positive number of metres (got {cell}).")
    if not all(map(math.isfinite, (xmin, ymin, xmax, ymax))):
        raise InputError("The data has no finite extent; check the input coordinates.")
    gx0 = math.floor(xmin / cell) * cell
    gy1 = math.ceil(ymax / cell) * cell
    width = max(1, int(math.floor((xmax - gx0) / cell)) + 1)
    height = max(1, int(math.floor((gy1 - ymin) / cell)) + 1)
    if gy1 == ymax and ymin == ymax:
        height = 1
    cells = width * height
    need = cells * bytes_per_cell
    if need > budget:
        raise MemoryBudgetError(
            f"The {what} would have {width} x {height} = {cells:,} cells at "
            f"{cell:g} m ({need / 1024 ** 3:.1f} GiB per band), more than the "
            f"{budget / 1024 ** 3:.1f} GiB allowed. Use a larger cell size or "
            "split the cloud into tiles."
        )
    return GridSpec(float(gx0), float(gy1), float(cell), int(width), int(height))


def write_geotiff(path: str, bands: Sequence[np.ndarray], grid: GridSpec,
                  crs: Optional[str], nodata: Optional[float] = None,
                  band_names: Optional[Sequence[str]] = None, predictor: bool = True) -> str:
    """Write bands of shape ``grid.shape`` to a tiled, compressed GeoTIFF, atomically.

    DEFLATE at level 3 on all cores (GDAL's ``NUM_THREADS``): for a 5.6M-cell
    occupancy map 0.16 s instead of 0.73 s at the default level on one.

    Parameters
    ----------
    path : str
        Destination ``.tif``.
    bands : sequence of ndarray, each of shape ``(height, width)``
        One dtype for all bands (float32, uint8, int32, ...).
    grid : GridSpec
    crs : str or None
        WKT or ``'EPSG:<code>'``.
    nodata : float, optional
    band_names : sequence of str, optional
        Stored as band descriptions.
    predictor : bool, default True
        Use the floating-point predictor for float bands: smaller files for
        smooth surfaces (terrain, canopy), larger ones for maps of repeated
        values such as occupancy probabilities (15 MB instead of 5 MB).
    """
    gdal, _osr = _gdal()
    check_output_folder(path)
    bands = [np.asarray(b) for b in bands]
    if not bands:
        raise InputError("Nothing to write.")
    dtype = bands[0].dtype
    gdt = {
        np.dtype(np.float32): gdal.GDT_Float32, np.dtype(np.float64): gdal.GDT_Float64,
        np.dtype(np.uint8): gdal.GDT_Byte, np.dtype(np.uint16): gdal.GDT_UInt16,
        np.dtype(np.int16): gdal.GDT_Int16, np.dtype(np.int32): gdal.GDT_Int32,
        np.dtype(np.uint32): gdal.GDT_UInt32,
    }[dtype]
    options = ["COMPRESS=DEFLATE", "ZLEVEL=3", "NUM_THREADS=ALL_CPUS", "TILED=YES",
               "BIGTIFF=IF_SAFER"]
    if dtype.kind == "f" and predictor:
        options.append("PREDICTOR=3")
    with atomic_output(path, suffix=".tif") as tmp:
        drv = gdal.GetDriverByName("GTiff")
        ds = drv.Create(tmp, grid.width, grid.height, len(bands), gdt, options=options)
        ds.SetGeoTransform(grid.geotransform)
        wkt = crs_to_wkt(crs)
        if wkt:
            ds.SetProjection(wkt)
        for i, arr in enumerate(bands, start=1):
            if arr.shape != grid.shape:
                raise ValueError(f"band {i} has shape {arr.shape}, grid is {grid.shape}")
            band = ds.GetRasterBand(i)
            if nodata is not None:
                band.SetNoDataValue(float(nodata))
            if band_names is not None:
                band.SetDescription(str(band_names[i - 1]))
            band.WriteArray(arr.astype(dtype, copy=False))
        ds.FlushCache()
        ds = None
    return path


def read_raster(path: str, band: int = 1):
    """Read one band of a raster, in strips, as the values it stands for.

    The band's scale and offset are applied, and every cell that GDAL calls
    invalid (the mask band, the nodata value) or that is not finite becomes
    NaN, as in :func:`read_raster_over`.

    Returns
    -------
    values : ndarray of shape ``(height, width)``, float64, NaN where nodata
    geotransform : tuple of 6 floats
    crs_wkt : str (``''`` when the raster has none)

    Raises
    ------
    InputError
        The file cannot be opened, the band does not exist, or the raster has
        no georeferencing or no real-valued data type.
    """
    info = raster_info(path, band)
    values, valid = read_raster_window(path, band, (0, 0, info.width, info.height))
    values = values.astype(np.float64, copy=False)
    values[~valid] = np.nan
    return values, info.geotransform, info.crs_wkt


#: rotation terms below this fraction of a cell (rounding in a GeoTIFF's tags) are none
_ROTATION_TOLERANCE = 1e-9


def is_rotated(gt) -> bool:
    """Whether a GDAL geotransform has rotation or shear terms beyond rounding.

    Parameters
    ----------
    gt : sequence of 6 floats
        A GDAL geotransform ``(x0, dx, rx, y0, ry, dy)``.

    Returns
    -------
    bool
        True when ``rx`` or ``ry`` exceeds the tolerance relative to the cell size.
    """
    return (abs(gt[2]) > _ROTATION_TOLERANCE * abs(gt[1])
            or abs(gt[4]) > _ROTATION_TOLERANCE * abs(gt[5]))


def _north_up(values: np.ndarray, gt, col0: int = 0, row0: int = 0):
    """``(values, geotransform)`` of a grid flipped to row 0 north and column 0 west.

    ``values`` (H, W) is the window from column ``col0`` and row ``row0`` of
    a raster stored under the unrotated geotransform ``gt``; a south-up or
    east-to-west window comes back as a flipped view, with the window's
    geotransform north up and west to east.
    """
    h, w = values.shape[:2]
    if gt[1] < 0:                                  # east to west: column 0 is the east
        values = values[:, ::-1]
        col0 += w
    if gt[5] > 0:                                  # south up: row 0 is the south
        values = values[::-1]
        row0 += h
    return values, (float(gt[0] + col0 * gt[1]), abs(float(gt[1])), 0.0,
                    float(gt[3] + row0 * gt[5]), 0.0, -abs(float(gt[5])))


def read_height_grid(path: str, band: int = 1, what: str = "canopy height model"):
    """A north-up height raster (a CHM, a DTM) as float32 values on a :class:`GridSpec`.

    Parameters
    ----------
    path : str
    band : int
    what : str
        The raster's role in error messages.

    Returns
    -------
    values : ndarray of float32, shape ``grid.shape``, NaN where nodata
        Flipped to north-up, west-to-east when stored otherwise.
    grid : GridSpec
        In the raster's CRS units.
    crs_wkt : str
        ``''`` when the raster has none.

    Raises
    ------
    InputError
        A rotated grid, non-square cells, or only nodata cells.
    """
    values, gt, wkt = read_raster(path, band)
    if is_rotated(gt):
        raise InputError(f"The {what} is rotated; warp it to a north-up grid first "
                         "('Warp (reproject)').")
    cx, cy = abs(gt[1]), abs(gt[5])
    if not (cx > 0 and abs(cx - cy) <= 0.01 * cx):
        raise InputError(f"The {what} has non-square cells ({cx:g} x {cy:g}); resample it to "
                         "square cells first.")
    values, gt = _north_up(values, gt)
    grid = GridSpec(gt[0], gt[3], float(cx), int(values.shape[1]), int(values.shape[0]))
    values = values.astype(np.float32)
    if not np.isfinite(values).any():
        raise InputError(f"The {what} has only nodata cells. Check the raster (and its nodata "
                         "value), or rebuild it with 'Canopy height model'.")
    return values, grid, wkt


# -- exact thresholds of float32 and integer values ------------------------------------


def value_dtype(dtype) -> np.dtype:
    """float32 for float32 and small integer rasters (exact), else float64."""
    dtype = np.dtype(dtype)
    if dtype == np.float32 or (dtype.kind in "iub" and dtype.itemsize <= 2):
        return np.dtype(np.float32)
    return np.dtype(np.float64)


def value_threshold(t, dtype):
    """Thresholds ``t'`` in ``dtype`` with ``v >= t'`` iff ``v >= t`` for every ``v`` of ``dtype``."""
    t = np.asarray(t, dtype=np.float64)
    if np.dtype(dtype) != np.float32:
        return t
    with np.errstate(over="ignore"):
        t32 = t.astype(np.float32)
    low = t32.astype(np.float64) < t
    if np.any(low):
        t32 = np.where(low, np.nextafter(t32, np.float32(np.inf)), t32)
    return t32


#: nodata of Grove's height rasters (DTM, DSM, CHM)
HEIGHT_NODATA = -9999.0


def write_height_raster(path: str, values: np.ndarray, grid: GridSpec,
                        crs: Optional[str], name: str = "height") -> str:
    """Write one float32 height band (NaN -> :data:`HEIGHT_NODATA`) atomically."""
    band = np.where(np.isfinite(values), values, HEIGHT_NODATA).astype(np.float32)
    return write_geotiff(path, [band], grid, crs, nodata=HEIGHT_NODATA, band_names=[name])


# ---------------------------------------------------------------------------
# reading rasters in windows and thresholding them (the evaluation's inputs)
# ---------------------------------------------------------------------------

_CHUNK = 1 << 22  # values per strip of a windowed read (~4M)


@dataclass(frozen=True)
class RasterInfo:
    """What :func:`raster_info` reads from a raster file.

    Attributes
    ----------
    path : str
    band : int
    width, height : int
    geotransform : tuple of 6 floats
    crs_wkt : str
    nodata : float or None
    dtype : numpy dtype of the band as stored
    scale, offset : float
        GDAL's unit scale and offset; values are ``stored * scale + offset``
        (as QGIS shows them), read as float64 when they are not 1 and 0.
    """

    path: str
    band: int
    width: int
    height: int
    geotransform: tuple
    crs_wkt: str
    nodata: Optional[float]
    dtype: np.dtype
    scale: float = 1.0
    offset: float = 0.0

    @property
    def scaled(self) -> bool:
        return self.scale != 1.0 or self.offset != 0.0

    @property
    def value_dtype(self) -> np.dtype:
        """The dtype of the values as read (float64 when scaled)."""
        return np.dtype(np.float64) if self.scaled else self.dtype

    @property
    def shape(self):
        return (self.height, self.width)


def _open(path: str, band: int):
    gdal, _osr = _gdal()
    try:
        ds = gdal.Open(str(path))
    except RuntimeError as exc:
        raise InputError(f"The raster '{path}' could not be opened ({exc}). Choose a raster file GDAL can read.") from exc
    if ds is None:
        raise InputError(f"The raster '{path}' could not be opened. Choose a raster file GDAL can read.")
    if not 1 <= int(band) <= ds.RasterCount:
        raise InputError(
            f"The raster '{path}' has {ds.RasterCount} band(s); band {band} does not "
            f"exist. Choose a band from 1 to {ds.RasterCount}.")
    return ds, ds.GetRasterBand(int(band))


def raster_info(path: str, band: int = 1) -> RasterInfo:
    """Size, georeferencing and nodata of one band of a raster file."""
    ds, b = _open(path, band)
    return _info_of(ds, b, path, band)


def _info_of(ds, b, path, band) -> RasterInfo:
    """:class:`RasterInfo` of an open dataset's band (see :func:`raster_info`)."""
    gdal, _osr = _gdal()
    gt = ds.GetGeoTransform(can_return_null=True)
    if gt is None:
        raise InputError(
            f"The raster '{path}' has no georeferencing, so its cells have no map position. "
            "Georeference it first (Raster > Georeferencer).")
    from osgeo import gdal_array

    code = gdal_array.GDALTypeCodeToNumericTypeCode(b.DataType)
    if code is None or np.dtype(code).kind == "c":
        raise InputError(
            f"The band {band} of '{path}' has the data type "
            f"{gdal.GetDataTypeName(b.DataType)}, which holds no real values. Use a real-valued band.")
    dtype = np.dtype(code)
    scale = b.GetScale()
    offset = b.GetOffset()
    return RasterInfo(str(path), int(band), ds.RasterXSize, ds.RasterYSize, tuple(gt),
                      ds.GetProjection() or "", b.GetNoDataValue(), dtype,
                      1.0 if scale in (None, 0) else float(scale),
                      0.0 if offset is None else float(offset))


def _valid_mask(gdal, band, arr, xoff, yoff, w, h):
    valid = None
    flags = band.GetMaskFlags()
    if not flags & gdal.GMF_ALL_VALID:
        valid = band.GetMaskBand().ReadAsArray(xoff, yoff, w, h) > 0
    if arr.dtype.kind == "f":
        fin = np.isfinite(arr)
        valid = fin if valid is None else (valid & fin)
    if valid is None:
        valid = np.ones(arr.shape, dtype=bool)
    return valid


def read_raster_window(path: str, band: int, window: Tuple[int, int, int, int],
                       progress=None, is_cancelled=None):
    """Read a window of one band, in strips, with its validity mask.

    Parameters
    ----------
    path : str
    band : int
    window : (col0, row0, width, height)

    Returns
    -------
    values : ndarray, shape (height, width), the band's dtype
    valid : ndarray of bool, shape (height, width)
        ``False`` at nodata (GDAL mask band, nodata value) and non-finite cells.
    """
    mon = as_monitor(progress, is_cancelled)
    gdal, _osr = _gdal()
    ds, b = _open(path, band)
    col0, row0, w, h = (int(x) for x in window)
    info = _info_of(ds, b, path, band)
    values = np.empty((h, w), dtype=info.value_dtype)
    valid = np.empty((h, w), dtype=bool)
    strip = max(1, _CHUNK // max(w, 1))
    for r in range(0, h, strip):
        n = min(strip, h - r)
        arr = b.ReadAsArray(col0, row0 + r, w, n)
        if arr is None:
            raise InputError(f"The raster '{path}' could not be read (rows {row0 + r}–{row0 + r + n}).")
        valid[r:r + n] = _valid_mask(gdal, b, arr, col0, row0 + r, w, n)
        if info.scaled:
            arr = arr.astype(np.float64) * info.scale + info.offset
        values[r:r + n] = arr
        mon.step((r + n) / h)
    return values, valid


def read_raster_over(path: str, xmin: float, ymin: float, xmax: float, ymax: float,
                     band: int = 1, budget: int = DEFAULT_GRID_BUDGET):
    """The window of a north-up raster (or one flipped) over a box, with one cell to spare.

    Reads only the window (in strips), applies the band's scale and offset
    and turns nodata (the GDAL mask band, the nodata value, non-finite
    values) into NaN; a south-up or east-to-west raster is flipped.

    Parameters
    ----------
    path : str
    xmin, ymin, xmax, ymax : float
        The box, in the raster's coordinates.
    band : int
    budget : int
        Bytes the window may take (8 per cell).

    Returns
    -------
    values : ndarray of float64, shape (h, w)
        Row 0 is the north, column 0 the west.  Empty (0, 0) when the box
        misses the raster.
    geotransform : tuple of 6 floats
        The window's, north up and west to east.

    Raises
    ------
    InputError
        A rotated raster, or a window larger than ``budget``.
    """
    info = raster_info(path, band)
    gt = [float(v) for v in info.geotransform]
    if is_rotated(gt) or gt[1] == 0 or gt[5] == 0:
        raise InputError(
            f"The raster '{path}' is rotated. Warp it to a north-up grid first "
            "(Raster > Projections > Warp).")
    ca, cb = (xmin - gt[0]) / gt[1], (xmax - gt[0]) / gt[1]
    c0 = max(int(math.floor(min(ca, cb))) - 1, 0)
    c1 = min(int(math.ceil(max(ca, cb))) + 1, info.width)
    ra, rb = (ymax - gt[3]) / gt[5], (ymin - gt[3]) / gt[5]
    r0 = max(int(math.floor(min(ra, rb))) - 1, 0)
    r1 = min(int(math.ceil(max(ra, rb))) + 1, info.height)
    if c1 <= c0 or r1 <= r0:
        return np.empty((0, 0)), (gt[0], abs(gt[1]), 0.0, gt[3], 0.0, -abs(gt[5]))
    if 8 * (c1 - c0) * (r1 - r0) > budget:
        raise InputError(
            f"The window of '{path}' over the cloud is {c1 - c0} x {r1 - r0} cells, more than the "
            "memory budget. Resample the raster to a coarser cell first (Raster > Projections > Warp).")
    values, valid = read_raster_window(path, band, (c0, r0, c1 - c0, r1 - r0))
    values = values.astype(np.float64, copy=False)
    values[~valid] = np.nan
    values, window_gt = _north_up(values, gt, c0, r0)
    return np.ascontiguousarray(values), window_gt


def write_binary_map(src_path: str, band: int, threshold: float, out_path: str,
                     progress=None, is_cancelled=None) -> str:
    """Write the thresholded map: 1 obstacle (``value >= threshold``), 0 driveable.

    The output is a byte GeoTIFF on the input's grid (same geotransform and
    CRS), nodata 255 where the input is nodata; written in strips and
    atomically (no partial file on failure or cancel).
    """
    mon = as_monitor(progress, is_cancelled)
    gdal, _osr = _gdal()
    if not str(out_path).lower().endswith((".tif", ".tiff")):
        raise InputError(f"The output map '{out_path}' must be a GeoTIFF (.tif).")
    src = os.path.abspath(str(src_path))
    out = os.path.abspath(str(out_path))
    if os.path.exists(out) and os.path.exists(src) and os.path.samefile(src, out):
        raise InputError("The output map is the input raster; choose another file name.")
    check_output_folder(out)
    ds, b = _open(src_path, band)
    w, h = ds.RasterXSize, ds.RasterYSize
    info = raster_info(src_path, band)
    vdt = value_dtype(info.value_dtype)
    t = value_threshold(threshold, vdt)
    strip = max(1, _CHUNK // max(w, 1))
    with atomic_output(out, suffix=".tif") as tmp:
        drv = gdal.GetDriverByName("GTiff")
        dst = drv.Create(tmp, w, h, 1, gdal.GDT_Byte,
                         options=["COMPRESS=DEFLATE", "TILED=YES", "BIGTIFF=IF_SAFER"])
        dst.SetGeoTransform(ds.GetGeoTransform())
        dst.SetProjection(ds.GetProjection() or "")
        ob = dst.GetRasterBand(1)
        ob.SetNoDataValue(255)
        ob.SetDescription("obstacle (1) / driveable (0)")
        for r in range(0, h, strip):
            n = min(strip, h - r)
            arr = b.ReadAsArray(0, r, w, n)
            valid = _valid_mask(gdal, b, arr, 0, r, w, n)
            if info.scaled:
                arr = arr.astype(np.float64) * info.scale + info.offset
            vals = arr.astype(vdt, copy=False)
            with np.errstate(invalid="ignore"):
                out_arr = (vals >= t).astype(np.uint8)
            out_arr[~valid] = 255
            ob.WriteArray(out_arr, 0, r)
            mon.step((r + n) / h)
        ob.FlushCache()
        dst = None
    return out
