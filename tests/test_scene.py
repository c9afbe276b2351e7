"""Scenes: units, defaults, overrides, and every refusal with its file, key and reason."""

import math
import sys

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


def test_one_override_may_be_given_as_a_string():
    one = scene.load("paper-free-aged", "time.duration=0.25")
    assert one.time["duration"] == 0.25
    assert one == scene.load("paper-free-aged", ["time.duration=0.25"])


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
    # below 100 eps a step's rounding floors the error: 1e-20 only costs steps
    ("rtol below rounding", BASE, ["solver.rtol=1e-20"], "solver.rtol",
     f"must be >= {100 * sys.float_info.epsilon:g}"),
    ("output step too long", BASE, ["time.output_step=5"], "time.output_step", "longer"),
    ("missing duration", BASE.replace('duration = "1 s"', ""), [], "time.duration",
     "required"),
    ("infinite value", BASE, ["state.theta=inf"], "state.theta", "finite"),
    ("override without =", BASE, ["sheet.aging"], "sheet.aging", "KEY=VALUE"),
    ("override into a value", BASE, ["time.duration.x=1"], "time.duration.x", "not a table"),
    ("orientation without camera", BASE, ["observables.orientation=true"],
     "observables.camera_height", "isotropic"),
    ("bad TOML", BASE + "[[[", [], "(syntax)", ""),
    ("an angle for a pure number", BASE, ["sheet.aging=57 deg"], "sheet.aging",
     "'57 deg' is an angle: sheet.aging takes a pure number"),
    ("an angle times a length", BASE, ["sheet.R=3 rad*cm"], "sheet.R", "is an angle"),
    ("unbalanced parentheses", BASE, ["sheet.R=(12 cm"], "sheet.R", "unbalanced parentheses"),
    ("closing parenthesis first", BASE, ["sheet.R=12) cm("], "sheet.R",
     "unbalanced parentheses"),
    ("trailing operator", BASE, ["sheet.R=12 cm *"], "sheet.R", "ends with an operator"),
    ("trailing slash", BASE, ["sheet.R=12 cm/"], "sheet.R", "ends with an operator"),
    ("huge integer", BASE, [f"sheet.R={10**400}"], "sheet.R", "too large for a float"),
    ("huge power", BASE, ["sheet.R=10**400 cm"], "sheet.R", "too large"),
    ("integer beyond 64 bits", BASE, [f"solver.max_steps={10**23}"], "solver.max_steps",
     "64-bit"),
    ("dt below the time's resolution", BASE, ["solver.dt=1e-300"], "solver.dt",
     "below the resolution"),
    ("dt beyond max_steps", BASE, ["solver.method='rk4'", "solver.dt=1e-8"], "solver.dt",
     "more than solver.max_steps"),
    ("magnets touching", BASE + MAGNET, ["effects.magnet.d=1e-12"], "effects.magnet.d",
     "d must be >= 3.11 cm"),
    ("magnets touching, bigger rotor", BASE + MAGNET, ["effects.magnet.rotor_diameter=10 cm"],
     "effects.magnet.d", "d must be >= 5.91 cm"),
    ("name escaping out/", 'name = "../../escape"\n' + BASE, [], "name",
     "not a folder name"),
    ("empty name", 'name = ""\n' + BASE, [], "name", "not a folder name"),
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


@pytest.mark.parametrize("key,text,si", [
    ("effects.magnet.f", "240 rpm", 4.0),
    ("effects.magnet.f", "4 rad/s", 4 / (2 * math.pi)),
    ("effects.magnet.f", "3 cycle/s", 3.0),
    ("effects.magnet.f", "0.5 kHz", 500.0),
    ("state.omega", "1 Hz", 2 * math.pi),
    ("state.omega", "60 rpm", 2 * math.pi),
    ("state.omega", "4 rad/s", 4.0),
    ("state.omega", "90 deg/s", math.pi / 2),
    ("state.theta", "57 deg", math.radians(57)),
    ("state.theta", "0.25 turn", math.pi / 2),
    ("state.theta", "1.5", 1.5),
    ("effects.magnet.d", "5 cm", 0.05),
])
def test_angles_are_not_pure_numbers(tmp_path, key, text, si):
    """A frequency (Hz) and an angular velocity (rad/s) differ by 2 pi (pint alone makes
    240 rpm 25.13 Hz and 1 Hz 1 rad/s); an angle given as a pure number is in radians."""
    s = scene.load(write(tmp_path, BASE + MAGNET), [f"{key}={text}"])
    section, name = key.rsplit(".", 1)
    values = s.effects["magnet"] if section == "effects.magnet" else getattr(s, section)
    assert values[name] == pytest.approx(si, rel=1e-14)


def test_non_utf8_scene_file_is_refused_with_the_byte(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(BASE.encode() + 'description = "caf\xe9"\n'.encode("latin-1"))
    with pytest.raises(SceneError) as info:
        scene.load(str(path))
    assert info.value.key == "(file)" and "not UTF-8" in info.value.reason
    assert "0xe9 on line 10" in info.value.reason


def test_a_local_folder_named_like_a_shipped_scene_does_not_shadow_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper-spinning").mkdir()
    s = scene.load("paper-spinning")
    assert s.name == "paper-spinning" and s.source.startswith("paper-spinning (shipped; not ")
    (tmp_path / "mine").write_text(BASE)
    with pytest.raises(SceneError, match=r"give a path \(\./mine\)"):
        scene.load("mine")
    assert scene.load("./mine").name == "mine"


def test_staged_set_replaces_the_old_one_whole_or_not_at_all(tmp_path):
    """output.staged: the new set replaces the old as a whole (stale files gone); if the
    writer dies midway the old set is untouched and no staging folder is left; a folder
    that is not an earlier set is refused, its files kept."""
    from enneper_sym import output

    out = tmp_path / "set"
    with output.staged(out) as tmp:
        for name in ("mode-01.png", "mode-02.png", "mode-03.png"):
            (tmp / name).write_text("old")
    with pytest.raises(RuntimeError):
        with output.staged(out) as tmp:
            (tmp / "mode-01.png").write_text("new")
            raise RuntimeError("killed midway")
    assert sorted(p.read_text() for p in out.glob("mode-*")) == ["old"] * 3
    with output.staged(out) as tmp:
        (tmp / "mode-01.png").write_text("new")
    assert sorted(p.name for p in out.iterdir()) == [output.MARK, "mode-01.png"]
    assert (out / "mode-01.png").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["set"]
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    with pytest.raises(scene.SceneError, match=r"not an earlier output .*it holds notes.txt\)"):
        with output.staged(mine) as tmp:
            (tmp / "mode-01.png").write_text("new")
    assert [(p.name, p.read_text()) for p in mine.iterdir()] == [("notes.txt", "keep")]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "set"]


def test_units_without_a_usable_user_cache(tmp_path):
    """pint's unit definitions are cached in the user's cache folder; where there is none
    (a file where the folder would be), or its files are truncated (a writer stopped half
    way), quantities still convert."""
    import subprocess
    import sys

    code = ("from enneper_sym import scene; "
            "print(scene.to_si('4 cm', 'm', 'effects.magnet.d', 'test'))")

    def convert(cache_home):
        env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "XDG_CACHE_HOME": cache_home}
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env=env, timeout=120)
        assert proc.returncode == 0, proc.stderr[-2000:]
        assert float(proc.stdout) == pytest.approx(0.04, rel=1e-15)

    convert("/dev/null/cache")
    convert(str(tmp_path / "cache"))  # writes the cache
    cached = [f for f in (tmp_path / "cache").rglob("*.pickle")]
    assert cached
    for f in cached:
        f.write_bytes(f.read_bytes()[: f.stat().st_size // 2])
    convert(str(tmp_path / "cache"))
