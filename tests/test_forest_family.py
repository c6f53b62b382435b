"""The generated forest family (grove.synthetic.forests) and grove:pouringtrees' defaults on it.

The blob markers of the generic defaults were chosen on the family's seeds 0-9 (and on real plots);
the benchmark validates on seeds 200-204; seed 7 here is a tuning seed, so these are regression
tests of the chosen defaults, not validation figures.
"""

import numpy as np
import pytest
from grove import core
from grove.core.errors import InputError
from grove.synthetic import FOREST_FAMILY, forest_member
from test_trees_real import lmf


def _ma(scene, xy):
    xy = np.asarray(xy).reshape(-1, 2)
    return core.match_trees(scene.tops, xy[scene.scored(xy)], 2.0).mapping_accuracy


def test_a_member_is_a_repeatable_stand_with_its_visible_tops():
    a, b = forest_member("two_storey", 3), forest_member("two_storey", 3)
    assert np.array_equal(a.chm, b.chm) and np.array_equal(a.tops, b.tops)
    assert a.chm.shape == (240, 240) and a.grid.cell == 0.25 and a.chm.dtype == np.float32
    # the young storey's trees overtopped by a tall crown, or on its shoulder, are not references
    assert len(a.all_tops) == 165 and len(a.tops) == 132 and set(a.species) == {"conifer"}
    assert np.all(a.heights >= 5.0) and np.all(a.scored(a.tops))
    # a coarser CHM is the highest value of each block of the same stand
    c = forest_member("two_storey", 3, cell=1.0)
    assert c.chm.shape == (60, 60) and np.array_equal(c.chm, a.chm.reshape(60, 4, 60, 4).max(axis=(1, 3)))
    assert np.array_equal(c.tops, a.tops)
    assert set(FOREST_FAMILY) == {"conifer_open", "conifer_dense", "conifer_clumped", "broadleaf",
                                  "mixed", "two_storey"}
    with pytest.raises(InputError, match="expected one of"):
        forest_member("palms", 1)
    with pytest.raises(InputError, match="multiple of 0.25"):
        forest_member("broadleaf", 1, cell=0.3)


@pytest.mark.parametrize("member, defaults, before, baseline", [
    ("conifer_dense", 1.0, 0.638, 0.829),      # tall, narrow trees 2 m and more apart
    ("conifer_clumped", 0.94, 0.58, 0.71),     # clumps of 2-4 trees 1.8-3 m apart
    ("conifer_open", 1.0, 0.893, 0.947),
])
def test_blob_markers_keep_close_conifers_apart(member, defaults, before, baseline):
    """Measured: the defaults (blob markers), the defaults before them, lidR's lmf(ws = 3)."""
    s = forest_member(member, 7)
    det = core.detect_trees(s.chm, s.grid, core.PouringParams())
    plain = core.detect_trees(s.chm, s.grid, core.PouringParams(marker_scale=0.0, orphan_distance=0.0))
    got = [_ma(s, np.column_stack([d.x, d.y])) for d in (det, plain)] + [_ma(s, lmf(s.chm, s.grid))]
    assert got == pytest.approx([defaults, before, baseline], abs=0.005)
    assert got[0] >= got[2] and got[0] >= got[1]
