"""Raster grids snapped to the cell size, and atomic GeoTIFF writing (GDAL).

Every Grove raster lies on a grid whose origin is a multiple of the cell
size, so that maps of different flights or tiles align cell for cell.
Rows run north-up: row 0 is the northern edge, as in GeoTIFF.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from ._errors import InputError, MemoryBudgetError
from ._lasio import atomic_output, check_output_folder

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


def _gdal():
    try:
        from osgeo import gdal, osr  # noqa: F401
    except ImportError as exc:  # pragma: no cover
        raise InputError(
            "GDAL's Python bindings (osgeo) are missing. They ship with QGIS; "
            "on Debian/Ubuntu install 'python3-gdal'."
        ) from exc
    gdal.UseExceptions()
    return gdal, osr


def crs_to_wkt(crs: Optional[str]) -> str:
    """WKT for a CRS given as WKT or ``'EPSG:<code>'`` (``''`` for none)."""
    if not crs:
        return ""
    gdal, osr = _gdal()
    srs = osr.SpatialReference()
    try:
        if srs.SetFromUserInput(crs) != 0:
            return ""
    except RuntimeError:
        return ""
    return srs.ExportToWkt()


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
    """Read one band of a raster.

    Returns
    -------
    values : ndarray of shape ``(height, width)``, float64, NaN where nodata
    geotransform : tuple of 6 floats
    crs_wkt : str (``''`` when the raster has none)
    """
    gdal, _osr = _gdal()
    try:
        ds = gdal.Open(path)
    except RuntimeError as exc:
        raise InputError(f"The raster '{path}' could not be opened: {exc}") from exc
    if ds is None:
        raise InputError(f"The raster '{path}' could not be opened.")
    if band < 1 or band > ds.RasterCount:
        raise InputError(f"The raster '{path}' has {ds.RasterCount} band(s); band {band} does not exist.")
    b = ds.GetRasterBand(band)
    arr = b.ReadAsArray().astype(np.float64)
    nd = b.GetNoDataValue()
    if nd is not None:
        arr[arr == nd] = np.nan
    return arr, ds.GetGeoTransform(), ds.GetProjection() or ""
