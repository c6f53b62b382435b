"""grove.core: Grove's QGIS-free numeric package.

Pure functions over numpy arrays, frozen dataclasses of parameters, and a
single error base class :class:`GroveError`.  Nothing here imports QGIS, so
``import grove.core`` works in any Python with numpy and scipy (laspy and
lazrs for point-cloud I/O).  Long-running functions take ``progress`` and
``is_cancelled`` callbacks (see :class:`Monitor`).

The public API is flat, over private modules, in the style of laspy and
scikit-image: import from ``grove.core``, never from ``grove.core._x``.
"""

from ._errors import CancelledError, GroveError, InputError, MemoryBudgetError
from ._progress import Monitor, as_monitor
from ._jit import status as kernel_status
from ._lasio import (
    HEIGHT_DIMENSION,
    PointCloud,
    atomic_output,
    check_input_path,
    check_output_folder,
    check_output_path,
    crs_of_header,
    header_of,
    noise_mask,
    open_chunks,
    read_cloud,
    write_cloud,
)
from ._raster import GridSpec, crs_to_wkt, read_raster, snapped_grid, write_geotiff
from ._csf import *  # noqa: F401,F403
from ._synthetic import *  # noqa: F401,F403
from ._occupancy import *  # noqa: F401,F403
from ._evaluation import *  # noqa: F401,F403
from ._chm import *  # noqa: F401,F403
from ._pouring import *  # noqa: F401,F403
from ._matching import *  # noqa: F401,F403
from ._multiscale import *  # noqa: F401,F403
from ._voxel import *  # noqa: F401,F403

__version__ = "0.1.0"
