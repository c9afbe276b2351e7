"""Scenes: units, defaults, overrides, and every refusal with its file, key and reason."""

import math

import pytest

from enneper_sym import scene
from enneper_sym.scene import SceneError

BASE = """
[sheet]
R = "12 cm"
[state]
theta = "90 deg"
[effects]
damping = true
[time]
duration = "1 s"
"""

MAGNET = """
[effects.magnet]
m1 = 0.18
m2 = 32.0
d = "5 cm"
f = "4 Hz"
"""


def write(tmp_path, text, name="s.toml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_units_and_defaults(tmp_path):
    s = scene.load(write(tmp_path, BASE + MAGNET))
    assert s.sheet.R == pytest.approx(0.12) and s.state["theta"] == pytest.approx(math.pi / 2)
    assert s.effects["magnet"]["d"] == pytest.approx(0.05)
    assert s.effects["magnet"]["f"] == 4.0
    assert s.effects["magnet"]["r_m"] == s.sheet.r_edge  # glued at the edge by default
    assert set(s.effects) == {"damping", "magnet"}
    assert s.solver["method"] == "auto" and s.time["output_step"] == 1e-3


def test_overrides_are_validated_like_the_file(tmp_path):
    path = write(tmp_path, BASE)
    s = scene.load(path, ["sheet.aging=0.5", "effects.magnet.m1=0.2", "effects.magnet.m2=30",
                          "effects.magnet.d=6 cm", "effects.magnet.f='2 Hz'"])
    assert s.sheet.aging == 0.5 and s.effects["magnet"]["d"] == pytest.approx(0.06)
    assert s.effects["magnet"]["f"] == 2.0


def test_shipped_scenes_load_by_name():
    names = scene.shipped_scenes()
    assert "paper-free-aged" in names and "paper-free-fresh" in names
    for name in names:
        assert scene.load(name).name == name
    assert scene.load(None).name == scene.DEFAULT_SCENE


REFUSALS = [
    # (what is wrong, scene text, overrides, key, reason fragment)
    ("unknown key", BASE + "[solver]\nmethd = 'rk4'\n", [], "solver.methd", "unknown key"),
    ("unknown section", BASE + "[sheeet]\nc = 1\n", [], "sheeet", "unknown section"),
    ("unknown effect", BASE.replace("damping = true", "damping = true\nwind = true"), [],
     "effects.wind", "unknown effect"),
    ("wrong type", BASE.replace('R = "12 cm"', "R = true"), [], "sheet.R",
     "expected a number"),
    ("wrong unit", BASE.replace('R = "12 cm"', 'R = "12 Hz"'), [], "sheet.R",
     "not in units of m"),
    ("unreadable quantity", BASE.replace('R = "12 cm"', 'R = "twelve"'), [], "sheet.R",
     "cannot read"),
    ("negative thickness", BASE, ["sheet.thickness=-0.001"], "sheet.thickness", "> 0"),
    ("poisson out of range", BASE, ["sheet.poisson=0.7"], "sheet.poisson", "(-1, 0.5]"),
    ("aging out of range", BASE, ["sheet.aging=1.5"], "sheet.aging", "[0, 1]"),
    ("order not generated", BASE, ["sheet.order=3"], "sheet.order", "orders"),
    ("self-intersecting plate", BASE, ["sheet.r_edge=0.25"], "sheet.r_edge",
     "intersects itself"),
    ("not a thin sheet", BASE, ["sheet.thickness=0.02"], "sheet.thickness", "thin sheet"),
    ("magnet beyond the edge", BASE + MAGNET, ["effects.magnet.r_m=0.1"],
     "effects.magnet.r_m", "beyond the plate's edge"),
    ("missing magnet key", BASE + MAGNET.replace('d = "5 cm"\n', ""), [], "effects.magnet.d",
     "required"),
    ("negative frequency", BASE + MAGNET, ["effects.magnet.f=-4"], "effects.magnet.f",
     "out of range"),
    ("symplectic with damping", BASE, ["solver.method='symplectic'", "solver.dt=0.001"],
     "solver.method", "conservative"),
    ("fixed step without dt", BASE, ["solver.method='rk4'"], "solver.dt", "fixed-step"),
    ("unknown method", BASE, ["solver.method='euler'"], "solver.method", "not one of"),
    ("rtol out of range", BASE, ["solver.rtol=2"], "solver.rtol", "out of range"),
    ("output step too long", BASE, ["time.output_step=5"], "time.output_step", "longer"),
    ("missing duration", BASE.replace('duration = "1 s"', ""), [], "time.duration",
     "required"),
    ("infinite value", BASE, ["state.theta=inf"], "state.theta", "finite"),
    ("override without =", BASE, ["sheet.aging"], "sheet.aging", "KEY=VALUE"),
    ("override into a value", BASE, ["time.duration.x=1"], "time.duration.x", "not a table"),
    ("orientation without camera", BASE, ["observables.orientation=true"],
     "observables.camera_height", "isotropic"),
    ("bad TOML", BASE + "[[[", [], "(syntax)", ""),
]


@pytest.mark.parametrize("what,text,overrides,key,reason", REFUSALS,
                         ids=[r[0] for r in REFUSALS])
def test_refusals_name_file_key_and_reason(tmp_path, what, text, overrides, key, reason):
    path = write(tmp_path, text)
    with pytest.raises(SceneError) as info:
        scene.load(path, overrides)
    err = info.value
    assert err.key == key, str(err)
    assert reason in err.reason, str(err)
    assert str(err).startswith(err.source) and err.source in (path, "--set")


def test_missing_scene_file_and_unknown_name(tmp_path):
    with pytest.raises(SceneError, match="cannot read"):
        scene.load(str(tmp_path / "absent.toml"))
    with pytest.raises(SceneError, match="no shipped scene of that name"):
        scene.load("paper-nonesuch")
