"""Before a run: estimates against the machine, and the orientation's camera and silhouette
over every Bonnet angle (each refusal a SceneError naming the key)."""

import pytest

from enneper_sym import machine, preflight, scene
from enneper_sym.scene import SceneError


def test_output_memory_refused_with_the_estimate_and_the_limit():
    s = scene.load("paper-spinning", ["time.output_step=1e-9"])
    with pytest.raises(SceneError) as info:
        preflight.check(s)
    assert info.value.key == "time.output_step"
    # 1e10 samples x (16 + 6) words x 8 bytes: the model's estimate, and the limit.
    assert "1e+10 output samples, ~1.64e+03 GiB to hold, above the limit" in info.value.reason
    assert "GiB (half the memory available now)" in info.value.reason


def test_memory_model_against_the_scene():
    s = scene.load("paper-free-aged")  # orientation and energies
    assert preflight.output_bytes(s, 1000) == 8 * (16 + 6 + 3) * 1000


def test_long_run_estimate_and_max_steps_note():
    """A run of 1e12 s sampled every 1e9 s fits in memory, but its step count (measured on
    a prefix) exceeds max_steps: the notes say so before it starts."""
    notes = preflight.check(scene.load("paper-spinning", ["time.duration=1e12",
                                                          "time.output_step=1e9"]))
    assert notes[0].startswith("estimated ~") and "1e+03 output samples" in notes[0]
    assert "more than solver.max_steps = 10000000: the run will stop early" in notes[1]
    assert preflight.check(scene.load("paper-spinning")) == []  # shipped: quick, silent


def test_available_memory_is_read():
    assert 2**20 < machine.available_memory() and 0 < machine.memory_limit() \
        < machine.available_memory()
