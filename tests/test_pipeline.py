"""The derivation -> generated/ pipeline: check, determinism, the printer, the numba cache."""

import math
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import sympy as sp

from enneper_sym.derive import build, codegen
from enneper_sym.derive.record import (Derivation, IdentityFailed, Kernel, Pack,
                                       VerdictChanged, identity, paper_claim)

GENERATED = Path(build.__file__).resolve().parents[1] / "generated"
CLI = [sys.executable, "-m", "enneper_sym.cli"]


@pytest.fixture(scope="module")
def geometry_files():
    return build.build(["geometry_n1"], report=lambda _: None)


def test_check_reports_stale_missing_and_unexpected_files(tmp_path, geometry_files):
    (tmp_path / "geometry_n1.py").write_text(geometry_files["geometry_n1.py"])
    assert build.check(tmp_path, geometry_files, complete=True) == []
    (tmp_path / "geometry_n1.py").write_text(geometry_files["geometry_n1.py"] + "# edited\n")
    (tmp_path / "orphan.py").write_text("x = 1\n")
    problems = build.check(tmp_path, {**geometry_files, "absent.py": "y = 2\n"}, complete=True)
    text = "".join(problems)
    assert "-# edited" in text and "--- generated/geometry_n1.py" in text
    assert "--- missing/absent.py" in text and "+y = 2" in text
    assert "generated/orphan.py: not produced by any derivation" in text
    assert build.write(tmp_path, geometry_files, complete=True) == [
        "geometry_n1.py", "orphan.py (removed)"]
    assert build.check(tmp_path, geometry_files, complete=True) == []


def test_check_exit_status_and_unknown_names():
    done = subprocess.run(CLI + ["regenerate", "--check", "--only", "nonesuch"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 2 and "unknown derivation(s): nonesuch" in done.stderr
    assert "Traceback" not in done.stderr


def test_header_names_source_versions_config_and_hash(geometry_files):
    head = geometry_files["geometry_n1.py"].split('"""')[1]
    assert "GENERATED FILE: DO NOT EDIT" in head
    assert "derive/geometry.py derive(order=1)" in head
    from enneper_sym.derive import geometry

    config = codegen.config_for(geometry.derive(1))
    assert config.unit_phases and f"SymPy {sp.__version__}; {config}" in head
    # the hash covers the derivation, what it imports from derive/ and the generator
    sources = head.split("Sources sha256: ")[1].split("\n")[0]
    for label in ("derive/geometry.py", "derive/phases.py", "derive/codegen.py",
                  "derive/record.py"):
        assert label in sources
    assert not re.search(r"\d{4}-\d\d-\d\d|\d\d:\d\d", head)  # no dates or times
    assert "operations." in geometry_files["geometry_n1.py"]


def test_a_derivation_others_build_on_is_derived_once_a_process(geometry_files):
    """regenerate runs geometry_n1 as derive(order=1), and energy, dynamics, magnet call
    derive(1): one record a process (functools.cache keys the two calls apart unless the
    registry's keywords are bound to positions)."""
    from enneper_sym.derive import geometry

    assert build._run("geometry_n1", keep=True)[-1] is geometry.derive(1)


def test_derivation_processes_get_an_unbounded_sympy_cache(monkeypatch):
    """The spawned derivations import sympy with SYMPY_CACHE_SIZE=none (its default 1000
    entries evict within a derivation); the parent's environment is left as it was."""
    probe = [sys.executable, "-c", "import sympy.core.cache as c; print(c.SYMPY_CACHE_SIZE)"]
    monkeypatch.setenv("SYMPY_CACHE_SIZE", "123")
    with build._unbounded_sympy_cache():
        assert subprocess.run(probe, capture_output=True, text=True).stdout.strip() == "None"
    assert os.environ["SYMPY_CACHE_SIZE"] == "123"
    monkeypatch.delenv("SYMPY_CACHE_SIZE")
    with build._unbounded_sympy_cache():
        pass
    assert "SYMPY_CACHE_SIZE" not in os.environ


def test_hash_follows_every_imported_derivation_module():
    """The transitive hash: editing a module the derivation imports changes the header."""
    sources = build.derivation_sources("mathieu")
    assert {"derive/mathieu.py", "derive/magnet.py", "derive/geometry.py",
            "derive/phases.py"} <= set(sources)
    base = codegen.source_hash(*(sources[k] for k in sorted(sources)))
    edited = {**sources, "derive/phases.py": sources["derive/phases.py"] + "# edit\n"}
    assert codegen.source_hash(*(edited[k] for k in sorted(edited))) != base


def test_cancellation_free_rewrites_one_minus_cos():
    x, k = sp.symbols("x k", positive=True)
    assert codegen.cancellation_free(k - k * sp.cos(x)) == 2 * k * sp.sin(x / 2) ** 2
    assert codegen.cancellation_free(1 + sp.cos(x)) == 2 * sp.cos(x / 2) ** 2
    assert codegen.cancellation_free(3 - sp.cos(x)) == 3 - sp.cos(x)


def _compile(tmp_path, kernel, name="tiny", config=codegen.DEFAULT):
    source = codegen.module_source(Derivation(name, "A test module", kernels=[kernel]),
                                   "tests", {}, config)
    (tmp_path / f"{name}.py").write_text(source)
    sys.path.insert(0, str(tmp_path))
    try:
        module = __import__(name)
    finally:
        sys.path.remove(str(tmp_path))
    return source, module


def test_printer_emits_numba_float_code_that_keeps_accuracy(tmp_path):
    x, y = sp.symbols("x y", real=True)
    kernel = Kernel("energy", (x, y), (y * (1 - sp.cos(x)), sp.Rational(1, 3) * y**-2,
                                       sp.sqrt(y) + x**7), "test kernel", ("a", "b", "c"),
                    array=True)
    source, module = _compile(tmp_path, kernel)
    assert "sympy" not in source and "Rational" not in source
    assert "0.3333333333333333" in source and "math.sin" in source
    for angle in (1e-8, 1e-150):
        a, b, c = module.energy(angle, 2.0)
        assert a == pytest.approx(2.0 * 2 * math.sin(angle / 2) ** 2, rel=1e-15)
        assert a == pytest.approx(angle**2, rel=1e-15)  # 1 - cos(x) = x^2/2 + O(x^4)
    assert module.energy(0.5, 3.0)[1:] == pytest.approx((1 / 27, math.sqrt(3) + 0.5**7), rel=1e-15)
    import numpy as np
    out = np.empty((4, 3))
    module.energy_array(np.full(4, 0.5), np.full(4, 3.0), out)
    assert out[2] == pytest.approx(module.energy(0.5, 3.0), rel=0)


def test_kernel_refuses_symbols_missing_from_its_arguments():
    x, y = sp.symbols("x y")
    with pytest.raises(ValueError, match="not in args: y"):
        Kernel("bad", (x,), (x + y,), "")


def test_kernel_refuses_duplicate_arguments():
    x, y = sp.symbols("x y")
    with pytest.raises(ValueError, match="duplicate arguments: x"):
        Kernel("bad", (x, Pack("p", (x, y))), (x + y,), "")
    with pytest.raises(ValueError, match="duplicate arguments: p"):
        Kernel("bad", (Pack("p", (x,)), Pack("p", (y,))), (x + y,), "")


def test_packed_arguments_and_output_arrays(tmp_path):
    """A Pack arrives as one array (its layout a module constant); `into` fills an array;
    an array loop shares the pack between its points; no array loop unless asked."""
    import numpy as np

    t, x, v, a, b = sp.symbols("t x v a b", real=True)
    system = Kernel("system", (t, Pack("y", (x, v)), Pack("p", (a, b))),
                    (v, -a * x - b * v + sp.cos(t)), "a test system", ("dx", "dv"), into="out")
    source, module = _compile(tmp_path, system, name="tiny_system")
    assert module.SYSTEM_Y == ("x", "v") and module.SYSTEM_P == ("a", "b")
    assert module.SYSTEM_SIZE == 2 and "system_array" not in source
    out = np.empty(2)
    module.system(0.3, np.array([0.5, -1.0]), np.array([2.0, 0.1]), out)
    assert out.tolist() == [-1.0, -2.0 * 0.5 + 0.1 + math.cos(0.3)]
    scaled = Kernel("scaled", (x, Pack("p", (a, b))), (a * x + b,), "", ("s",), array=True)
    _, module = _compile(tmp_path, scaled, name="tiny_scaled")
    out = np.empty(3)
    module.scaled_array(np.array([0.0, 1.0, 2.0]), np.array([3.0, 0.5]), out)
    assert out.tolist() == [0.5, 3.5, 6.5]


def test_claims_fail_loudly():
    x = sp.Symbol("x")
    with pytest.raises(IdentityFailed, match="broken"):
        identity("broken", "s", "a false identity", sp.sin(x) ** 2, 1 - sp.cos(x) ** 2 + x)
    assert identity("ok", "s", "true", sp.sin(x) ** 2, 1 - sp.cos(x) ** 2).verdict == "ours"
    with pytest.raises(VerdictChanged, match="stated verdict 'matches'"):
        paper_claim("p", "s", "claimed", 2 * x, 3 * x)
    with pytest.raises(ValueError, match="explanation"):
        paper_claim("p", "s", "claimed", 2 * x, 3 * x, expect="differs")
    row = paper_claim("p", "s", "claimed", 2 * x, 3 * x, expect="differs", because="factor 3/2")
    assert row.verdict == "differs" and row.note == "factor 3/2"


def test_ledger_has_the_geometry_rows_with_verdicts():
    ledger = (GENERATED / "CLAIMS.md").read_text()
    for row, verdict in [("geometry.family_xyz", "matches"), ("geometry.metric", "matches"),
                         ("geometry.radial_tangent", "matches"),
                         ("geometry.rotated_normal", "matches"), ("geometry.H_zero", "matches"),
                         ("geometry.K_negative", "matches"),
                         ("geometry.rotation_axis", "differs"),
                         ("geometry.areal_shrinking.intro", "differs")]:
        line = next(line for line in ledger.splitlines() if line.startswith(f"| {row} |"))
        assert f"**{verdict}**" in line


def test_kernels_load_from_a_cache_directory_outside_the_source_tree(tmp_path):
    """As in a read-only install: NUMBA_CACHE_DIR holds the cache; a second process loads it."""
    script = textwrap.dedent("""
        from enneper_sym.generated import geometry_n1 as g
        g.curvatures(0.05, 0.1, 0.2, 0.7, 0.12)
        s = g.curvatures.stats
        print(len(s.cache_hits), len(s.cache_misses))
    """)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    runs = [subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                           text=True, timeout=300, check=True).stdout.split() for _ in range(2)]
    assert runs[0] == ["0", "1"], runs  # first process compiles ...
    assert runs[1] == ["1", "0"], runs  # ... the second only loads
    cached = [p.name for p in (tmp_path / "cache").rglob("*") if p.is_file()]
    assert any(n.startswith("geometry_n1.curvatures") and n.endswith(".nbi") for n in cached)


def test_no_top_level_derive_or_generated_is_installed(tmp_path):
    """Only enneper_sym.derive and enneper_sym.generated exist once installed."""
    script = ("import importlib.util as u, enneper_sym.derive, enneper_sym.generated; "
              "print(u.find_spec('derive'), u.find_spec('generated'))")
    done = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120, check=True)
    assert done.stdout.split() == ["None", "None"]


def test_read_only_install_without_a_writable_home_falls_back_to_a_private_cache(tmp_path):
    """No NUMBA_CACHE_DIR, no writable __pycache__ beside the sources, no writable HOME
    (each blocked by a plain file where a folder must go, which holds even for root): Numba
    alone fails with "cannot cache function"; the package puts the cache in a private
    temporary folder and says so, and the kernel runs (and is cached there)."""
    import shutil

    import enneper_sym

    root = Path(enneper_sym.__file__).parent
    install = tmp_path / "site" / "enneper_sym"
    shutil.copytree(root, install, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    for mapped in ("generated", "derive"):
        shutil.copytree(root / mapped if (root / mapped).is_dir() else root.parent / mapped,
                        install / mapped, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    for folder in [install, *[p for p in install.rglob("*") if p.is_dir()]]:
        (folder / "__pycache__").write_text("not a folder")
    (tmp_path / "home").write_text("not a folder")
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(install.parent), HOME=str(tmp_path / "home" / "user"),
               XDG_CACHE_HOME=str(tmp_path / "home" / "cache"), TMPDIR=str(temp),
               PYTHONDONTWRITEBYTECODE="1")
    script = ("import math, enneper_sym.generated.energy as m; assert m.__file__.startswith("
              f"{str(install)!r}); print(m.elastic_energy(math.pi, 1.0))")
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "2.0"  # 2 k sin^2(theta/2) at theta = pi
    assert "note: the install and the user cache" in done.stderr and "Traceback" not in done.stderr
    cached = [p.name for p in temp.rglob("*.nbi")]
    assert any(n.startswith("energy.elastic_energy") for n in cached), cached
