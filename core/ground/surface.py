"""A surface as a regular grid of nodes: the base of the cloth and of the adaptive terrain."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np

__all__ = ["NodeSurface"]


@dataclass(frozen=True, eq=False)
class NodeSurface:
    """Heights on a regular grid of nodes; subclasses interpolate between them (``height_at``).

    Attributes
    ----------
    x0, y0 : float
        Coordinates of node ``(0, 0)``: the minimum-x, minimum-y node.
    resolution : float
        Distance between nodes (m).
    heights : ndarray, shape (ny, nx), float64
        ``heights[j, i]`` is the height at ``x0 + i * resolution``,
        ``y0 + j * resolution``.  **Row 0 is the minimum y** (south); flip
        with ``heights[::-1]`` for a north-up image.
    """

    x0: float
    y0: float
    resolution: float
    heights: np.ndarray

    @property
    def shape(self) -> Tuple[int, int]:
        """``(ny, nx)``."""
        return self.heights.shape

    def height_at(self, x, y) -> np.ndarray:  # pragma: no cover - each surface interpolates its own way
        """Surface height at ``(x, y)`` (broadcast together); NaN outside the grid."""
        raise NotImplementedError
