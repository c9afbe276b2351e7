"""Sweeps: the grid, its refusals, and the same table locally and on a dask cluster."""

import pytest

from enneper_sym import sweep
from enneper_sym.scene import SceneError

OVER = ["effects.magnet.d=4 cm:7 cm:2", "effects.magnet.f=1:6:2"]
SHORT = ["time.duration=2.0", "time.transient=0.5"]


def test_parse_over_with_units():
    key, values = sweep.parse_over("effects.magnet.d=4 cm:7 cm:4")
    assert key == "effects.magnet.d"
    assert values.tolist() == pytest.approx([0.04, 0.05, 0.06, 0.07])


@pytest.mark.parametrize("spec,key,reason", [
    ("effects.magnet.d", "effects.magnet.d", "KEY=START:STOP:N"),
    ("effects.magnet.d=4 cm:7 cm", "effects.magnet.d", "START:STOP:N"),
    ("effects.magnet.d=4 cm:7 Hz:3", "effects.magnet.d", "not in units of m"),
    ("effects.magnet.d=4:7:zero", "effects.magnet.d", "positive integer"),
    ("solver.method=1:2:3", "solver.method", "takes a number"),
    ("sheet.nonesuch=1:2:3", "sheet.nonesuch", "takes a number"),
])
def test_parse_over_refusals(spec, key, reason):
    with pytest.raises(SceneError) as info:
        sweep.parse_over(spec)
    assert info.value.key == key and reason in info.value.reason


def test_every_point_is_validated_before_anything_runs():
    with pytest.raises(SceneError, match="sheet.aging"):
        sweep.grid("paper-phase-diagram", ["sheet.aging=0.5:1.5:3"], SHORT)


def test_local_processes_and_a_dask_cluster_give_the_same_table():
    distributed = pytest.importorskip("distributed")
    keys, points, built = sweep.grid("paper-phase-diagram", OVER, SHORT)
    assert len(points) == 4 and keys == ["effects.magnet.d", "effects.magnet.f"]
    local = sweep.run(keys, points, built, workers=2, progress=False)
    serial = sweep.run(keys, points, built, workers=1, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster:
        remote = sweep.run(keys, points, built, scheduler=cluster.scheduler_address,
                           progress=False)
    assert local == serial == remote
    assert [(r["effects.magnet.d"], r["effects.magnet.f"]) for r in local] == [
        (0.04, 1.0), (0.04, 6.0), (0.07, 1.0), (0.07, 6.0)]


def test_swept_values_are_the_decimal_grid_asked_for():
    """4 cm:7 cm:7 is 0.04, 0.045, ..., 0.07 as written (float arithmetic gives
    0.05500000000000001 for the fourth, which then stood in sweep.csv); a grid without a
    finite decimal step gets the nearest floats (4/3)."""
    import numpy as np

    key, values = sweep.parse_over("effects.magnet.d=4 cm:7 cm:7")
    assert [repr(float(v)) for v in values] == ["0.04", "0.045", "0.05", "0.055", "0.06", "0.065",
                                         "0.07"]
    assert repr(float(np.linspace(0.04, 0.07, 7)[3])) == "0.05500000000000001"
    _, values = sweep.parse_over("effects.magnet.f=1:2:4")
    assert values.tolist() == [1.0, 4 / 3, 5 / 3, 2.0]
    assert sweep.parse_over("effects.magnet.f=3 Hz:9 Hz:1")[1].tolist() == [3.0]
