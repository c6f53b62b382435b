"""Point clouds (LAS/LAZ through laspy), rasters (GDAL) and coordinate reference systems.

- :mod:`.las`: :class:`PointCloud`, :func:`read_cloud`, :func:`write_cloud`,
  streaming reads, atomic outputs and the path checks every algorithm uses;
- :mod:`.raster`: :class:`GridSpec`, snapped grids, GeoTIFF reading and writing;
- :mod:`.crs`: the CRS of a LAS header, its :class:`Units`;
- :mod:`.laz`: writing a layered LAZ file by copying its unchanged layers
  (optional, with numba).
"""

from .crs import Units, crs_of_header, crs_to_wkt, units
from .las import (
    HEIGHT_DIMENSION,
    PointCloud,
    all_or_nothing,
    atomic_output,
    check_input_path,
    check_output_folder,
    check_output_path,
    header_of,
    open_chunks,
    read_cloud,
    read_points,
    write_cloud,
)
from .raster import (
    DEFAULT_GRID_BUDGET,
    HEIGHT_NODATA,
    GridSpec,
    RasterInfo,
    is_rotated,
    raster_info,
    read_raster,
    read_raster_over,
    read_raster_window,
    snapped_grid,
    write_binary_map,
    write_geotiff,
    write_height_raster,
)

__all__ = [
    "Units", "crs_of_header", "crs_to_wkt", "units",
    "HEIGHT_DIMENSION", "PointCloud", "all_or_nothing", "atomic_output", "check_input_path", "check_output_folder",
    "check_output_path", "header_of", "open_chunks", "read_cloud", "read_points", "write_cloud",
    "DEFAULT_GRID_BUDGET", "HEIGHT_NODATA", "GridSpec", "RasterInfo", "is_rotated", "raster_info", "read_raster",
    "read_raster_over", "read_raster_window", "snapped_grid", "write_binary_map", "write_geotiff", "write_height_raster",
]
