"""Grove's error hierarchy and its message catalogue.

Every error raised on purpose by :mod:`grove.core` derives from
:class:`GroveError`, so that the QGIS wrappers can translate all of them into
a ``QgsProcessingException``.  Messages name the problem *and* the fix,
because they are shown to users as they are.

Errors users meet often carry a stable ``code`` and the ``params`` of their
message: ``InputError.of("missing_file", path=p)`` formats the English
template ``MESSAGES["missing_file"]``.  :mod:`grove.core` stays QGIS-free;
the QGIS wrappers translate a coded error by looking its template up in the
translation context ``GroveErrors`` and formatting it with the same
parameters (``scripts/i18n.py`` collects the templates for translators).
"""

from __future__ import annotations

__all__ = ["GroveError", "InputError", "MemoryBudgetError", "CancelledError", "MESSAGES"]

#: code -> English message template (``str.format`` fields named as the parameters)
MESSAGES = {
    # files and folders
    "no_input": "No input point cloud was given. Choose a .las or .laz file.",
    "missing_file": "The input file '{path}' does not exist. Check the path.",
    "not_a_file": "The input '{path}' is not a file. Choose a .las or .laz file.",
    "unreadable_file": "The input file '{path}' cannot be read ({reason}). Check its permissions.",
    "not_las": ("The file '{path}' is not a LAS/LAZ point cloud (it does not start with the "
                "'LASF' signature). Convert it to LAS or LAZ first, for example with PDAL or "
                "CloudCompare."),
    "damaged_cloud": ("The point cloud '{path}' could not be read: {reason}. The file may be "
                      "damaged or truncated; try opening it in CloudCompare or re-exporting it."),
    "no_output": "No output file was given. Choose a .las or .laz destination.",
    "output_suffix": "The output '{path}' must end in .las or .laz. Choose a point-cloud file name.",
    "output_is_input": ("The output '{path}' is the input file. Grove never overwrites its "
                        "input: choose another output file name."),
    "outputs_clash": "Two outputs are the same file '{path}'. Choose a different file for each.",
    "missing_folder": ("The output folder '{folder}' does not exist. Create it or choose another "
                       "folder."),
    "readonly_folder": ("The output folder '{folder}' cannot be written to. Choose a folder you "
                        "have write permission for."),
    "missing_package": ("The Python package '{package}' is missing. Install it in QGIS's Python "
                        "with 'python3 -m pip install {package}'."),
    # clouds
    "empty_cloud": "The point cloud '{path}' has no points. Choose a cloud with points.",
    "no_points": "The point cloud has no points. Choose a cloud with points.",
    "all_noise": ("Every point is classified as noise (7, 18) or withheld, so there is nothing "
                  "to classify. Reset the classification of the cloud first."),
    "non_finite": ("{count} point(s) have coordinates that are not finite numbers (NaN or "
                   "infinite). Remove them first, for example with PDAL's filters.range."),
    "too_few_points": ("Only {count} point(s) are usable; at least {minimum} are needed. Choose a "
                       "larger cloud."),
    "no_extent": ("The points have no horizontal extent (they all lie on one vertical line). "
                  "Choose a cloud that covers an area."),
    "class_too_large": ("Class {code} cannot be stored in LAS point format {format} (classes 0-31 "
                        "only). Convert the cloud to point format 6 or later."),
    # coordinate reference systems
    "geographic_crs": ("The {what} is in a geographic CRS ({crs}), whose units are degrees, but "
                       "Grove's lengths are metres. Reproject it to a projected CRS first (for "
                       "example UTM), e.g. with PDAL ('pdal translate in.laz out.laz "
                       "reprojection --filters.reprojection.out_srs=EPSG:32632') or 'las2las'."),
    "unknown_unit": ("The {what}'s CRS has the unit '{unit}', which Grove cannot convert to "
                     "metres. Reproject it to a CRS in metres or feet first."),
    # rasters
    "terrain_not_covering": ("The terrain model {path} does not cover the point cloud. Check that "
                             "both are in the same CRS and area."),
    # parameters
    "positive": "{name} must be a positive number, e.g. {example}.",
    "non_negative": "{name} must be 0 or more, e.g. {example}.",
    "whole_number": "{name} must be a whole number of at least {minimum}, e.g. {example}.",
    "class_list_item": ("The {what} '{text}' contains '{item}', which is not a class number. Give "
                        "class codes separated by commas, for example '2' or '7,18'."),
    "class_range": "The class {code} in the {what} is outside 0-255. LAS classes are 0-255.",
    "too_few_classes": ("At least two classes are needed to train a classifier (got {n}). List "
                        "the codes to learn, e.g. '2,4,5' for ground, other vegetation and palms."),
    # memory
    "grid_too_large": ("A {what} of {nx} x {ny} cells at {cell:g} m would need {gib:.1f} GiB, "
                       "more than the {budget_gib:.1f} GiB allowed. Use a coarser cell size or "
                       "split the cloud into tiles."),
    # cancel
    "cancelled": "Cancelled by the user.",
}


class GroveError(Exception):
    """Base class of all errors raised by :mod:`grove.core`.

    Attributes
    ----------
    code : str or None
        Key of :data:`MESSAGES` when the message comes from the catalogue.
    params : dict
        The values formatted into the template.
    """

    def __init__(self, message: str = "", *, code: str = None, params: dict = None):
        super().__init__(message)
        self.code = code
        self.params = dict(params or {})

    @classmethod
    def of(cls, key: str, /, **params) -> "GroveError":
        """The error of catalogue entry ``key`` with ``params`` formatted in."""
        return cls(MESSAGES[key].format(**params), code=key, params=params)


class InputError(GroveError, ValueError):
    """The input data or a parameter cannot be used (says why and what to do)."""


class MemoryBudgetError(GroveError, MemoryError):
    """The requested work would need more memory than the configured budget."""


class CancelledError(GroveError):
    """The caller asked to stop (through the ``is_cancelled`` callback)."""
