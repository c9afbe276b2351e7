"""Footage: render -> track -> fit and back, on small synthetic frames.

References: closed forms typed from textbooks or the ledger (the damped pendulum, its
definitions f0 = sqrt(k/I)/2 pi and t_relax = I/beta, the ledger's orientation = theta/2,
an ellipse's axis), the shoelace area, the quadrature of ``analysis.silhouette_moments``
against the rasterizer, scipy's solve_ivp on a pendulum typed here, and the true trajectory
of each rendered run.
"""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from enneper_sym import analysis, camera, cli, engine, fit, geometry, mesh, raster, render
from enneper_sym import scene, track
from enneper_sym.generated import dynamics
from enneper_sym.sheet import Sheet

FPS = 200.0
PIXELS = 256  # small frames: the round trip's accuracy at full size is in the notebook
RINGS = 32


def test_pendulum_per_inertia_kernel():
    for f0, t_relax in ((6.0, 1 / 6), (0.3, 40.0), (1e3, 1e-4)):
        beta, k = dynamics.pendulum_per_inertia(f0, t_relax)
        assert beta == pytest.approx(1 / t_relax, rel=1e-15)
        assert k == pytest.approx((2 * math.pi * f0) ** 2, rel=1e-15)
        assert dynamics.pendulum_constants(1.0, beta, k)[:2] == pytest.approx((f0, t_relax),
                                                                               rel=1e-14)


def test_raster_covers_a_triangle_by_its_area_and_keeps_the_nearest_face():
    points = np.array([[3.2, 4.1], [40.7, 9.3], [17.5, 35.8], [10.0, 10.0], [30.0, 10.0],
                       [20.0, 30.0]])
    (a, b, c) = points[:3]
    shoelace = 0.5 * abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    one = raster.Canvas(48, 8).draw(points, np.zeros(6), np.array([[0, 1, 2]]), [1.0], 0.0)
    assert one.sum() == pytest.approx(shoelace, rel=2e-3)
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    depth = np.array([1.0, 1.0, 1.0, 0.5, 0.5, 0.5])  # the second face is nearer
    both = raster.Canvas(48, 1).draw(points, depth, faces, [1.0, 2.0], 0.0)
    assert both[15, 20] == 2.0 and both[10, 35] == 1.0
    far = raster.Canvas(48, 1).draw(points, depth[::-1], faces, [1.0, 2.0], 0.0)
    assert far[15, 20] == 1.0


def test_rendered_silhouette_has_the_quadrature_moments():
    """A noise-free, unblurred, unshaded frame against analysis.silhouette_moments: the
    renderer and the orientation observable see the plate through one camera."""
    from skimage.measure import moments_central

    s, height, theta = Sheet(), 0.4, 2.3
    disk = mesh.disk(48, s.r_edge)
    X = geometry.surface(disk.r, disk.phi, theta, s.c, s.R)
    sensor = camera.Sensor(400, 3e-4)  # 12 cm across: the plate's image is ~10 cm
    xy = sensor.to_pixels(camera.project(X, height))
    image = raster.Canvas(400, 4).draw(xy, -X[:, 2], disk.faces, np.ones(len(disk.faces)), 0.0)
    area, centroid, cov = analysis.silhouette_moments(theta, s.c, s.R, s.r_edge, height)
    mu = moments_central(image, order=2)  # mu[i, j]: rows^i columns^j
    pix = sensor.pixel_size
    assert mu[0, 0] * pix**2 == pytest.approx(area[0], rel=2e-3)
    # rows run along -y: cov_xx = mu_cc, cov_yy = mu_rr, cov_xy = -mu_rc.
    got = np.array([mu[0, 2], mu[2, 0], -mu[1, 1]]) / mu[0, 0] * pix**2
    spread = cov[0, 0] + cov[0, 1]
    assert np.abs(got - cov[0]).max() < 2e-3 * spread
    angle = 0.5 * math.atan2(2 * got[2], got[0] - got[1])
    expected = analysis.orientation_angle([theta], s.c, s.R, s.r_edge, height)[0][0]
    assert angle == pytest.approx(expected, abs=3e-3)


def ellipse_frames(folder, angles, size=96, axes=(30.0, 18.0), centre=None):
    """PNG frames of a bright ellipse whose major axis is at the lab angle ``angles[k]``
    (counter-clockwise from x, y up the image)."""
    import imageio.v3 as imageio

    folder.mkdir(parents=True, exist_ok=True)
    rows, cols = np.mgrid[0:size, 0:size]
    cx, cy = centre or ((size - 1) / 2, (size - 1) / 2)
    x, y = cols - cx, cy - rows
    for k, (a, major, minor) in enumerate(angles):
        u = x * math.cos(a) + y * math.sin(a)
        v = -x * math.sin(a) + y * math.cos(a)
        inside = (u / major) ** 2 + (v / minor) ** 2 <= 1
        imageio.imwrite(folder / f"f{k:03d}.png", np.where(inside, 220, 30).astype(np.uint8))
    return folder


def test_tracker_orientation_convention_and_unwrapping(tmp_path):
    truth = np.linspace(1.2, 2.9, 12)  # crosses pi/2 and keeps turning
    folder = ellipse_frames(tmp_path / "frames", [(a, 30.0, 18.0) for a in truth])
    trace = track.track(folder, fps=50.0, progress=False)
    assert trace.orientation == pytest.approx(truth, abs=0.01)  # first in (-pi/2, pi/2]
    assert np.diff(trace.t) == pytest.approx(np.full(11, 0.02))
    assert trace.columns["eccentricity"] == pytest.approx(math.sqrt(1 - (18 / 30) ** 2),
                                                          abs=0.01)


def test_orientation_to_bonnet_inverts_the_camera_model():
    s = Sheet()
    theta = np.linspace(-7.0, 9.0, 41)
    for height in (0.2, 0.4):
        psi = analysis.orientation_angle(theta, s.c, s.R, s.r_edge, height)[0]
        back, rate = fit.bonnet_from_orientation(psi, s, height)
        assert rate == pytest.approx(0.5, abs=1e-12)  # ledger observables.first_order_moment
        assert back - back[0] == pytest.approx(theta - theta[0], abs=1e-9)
        assert psi == pytest.approx(theta / 2 + psi[0] - theta[0] / 2, abs=1e-9)


def test_sheet_from_inverts_the_derived_frequency_and_relaxation_time():
    for base in (Sheet(), Sheet(inertia_aging=3e-7)):
        target = base.replace(aging=0.27, viscosity=850.0)
        got, _ = fit.sheet_from(base, target.natural_frequency, target.relaxation_time)
        assert got.aging == pytest.approx(0.27, rel=1e-10)
        assert got.viscosity == pytest.approx(850.0, rel=1e-10)
    with pytest.raises(fit.FitError, match="out of reach"):
        fit.sheet_from(Sheet(), 100.0, 0.1)


def textbook_pendulum(t, f0, t_relax, theta0, offset):
    """theta'' + (2/t_relax) theta' + (2 pi f0)^2 sin(theta - offset) = 0, released at rest."""
    from scipy.integrate import solve_ivp

    w2 = (2 * math.pi * f0) ** 2
    sol = solve_ivp(lambda _t, y: [y[1], -2 / t_relax * y[1] - w2 * math.sin(y[0] - offset)],
                    (t[0], t[-1]), [offset + theta0, 0.0], t_eval=t, method="DOP853",
                    rtol=1e-12, atol=1e-13)
    return sol.y[0]


def write_csv(path, **columns):
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle)
        out.writerow(columns)
        out.writerows(zip(*(np.asarray(v).tolist() for v in columns.values())))
    return path


@pytest.mark.parametrize("angle", ["bonnet", "orientation"])
def test_fit_recovers_a_users_pendulum_csv(tmp_path, angle, capsys):
    """A user's CSV from an independent pendulum (typed here), noise added."""
    t = np.arange(0, 1.5, 0.002)
    theta = textbook_pendulum(t, 5.3, 0.21, 1.2, 1.37)
    theta += np.random.default_rng(1).normal(0, 1e-3, t.size)
    columns = {"theta": theta} if angle == "bonnet" else {"orientation": theta / 2}  # ledger
    trace = write_csv(tmp_path / "mine.csv", t=t, **columns)
    out = tmp_path / "fitted"
    assert cli.main(["fit", str(trace), "--angle", angle, "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    ls = summary["least_squares"]
    assert ls["f0_hz"] == pytest.approx(5.3, rel=1e-4)
    assert ls["t_relax_s"] == pytest.approx(0.21, rel=1e-3)
    assert ls["theta0_rad"] == pytest.approx(1.2, rel=1e-3)
    # the true values lie within a few standard errors
    assert abs(ls["f0_hz"] - 5.3) < 5 * ls["errors"]["f0_hz"]
    assert abs(ls["t_relax_s"] - 0.21) < 5 * ls["errors"]["t_relax_s"]
    assert sorted(p.name for p in out.iterdir()) == [
        ".enneper-sym-output", "fit.csv", "fit.png", "fitted-scene.toml", "summary.json"]
    fitted = scene.load(str(out / "fitted-scene.toml"))
    assert fitted.sheet.natural_frequency == pytest.approx(ls["f0_hz"], rel=1e-10)
    assert fitted.sheet.relaxation_time == pytest.approx(ls["t_relax_s"], rel=1e-10)
    assert summary["sheet"]["aging"] == pytest.approx(fitted.sheet.aging, rel=1e-12)
    # the fitted scene runs and reproduces the fitted model
    run = engine.simulate(fitted)
    model = np.loadtxt(out / "fit.csv", delimiter=",", skiprows=1, usecols=2)
    offset = ls["offset_rad"]
    assert run.theta == pytest.approx(model - offset, abs=1e-6)


def test_round_trip_free_decay_through_the_cli(tmp_path, capsys):
    """render (MP4) -> track -> fit of the shipped scene: f0, t_relax within 1 %, aging 2 %."""
    out = tmp_path / "film"
    assert cli.main(["render", "paper-free-aged", "--set", "time.duration=1", "--fps",
                     str(FPS), "--resolution", str(PIXELS), "--mesh", str(RINGS), "--out",
                     str(out), "--quiet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == [".enneper-sym-output", "footage.json",
                                                     "footage.mp4", "truth.csv"]
    trace = tmp_path / "trace.csv"
    assert cli.main(["track", str(out / "footage.mp4"), "--out", str(trace), "--quiet"]) == 0
    header = trace.read_text().splitlines()[0].split(",")
    assert header == list(track.COLUMNS)
    capsys.readouterr()
    assert cli.main(["fit", str(trace), "--out", str(tmp_path / "fit"), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    true = Sheet()  # paper-free-aged's sheet
    ls = summary["least_squares"]
    assert ls["f0_hz"] == pytest.approx(true.natural_frequency, rel=0.01)
    assert ls["t_relax_s"] == pytest.approx(true.relaxation_time, rel=0.01)
    assert summary["sheet"]["aging"] == pytest.approx(true.aging, rel=0.02)
    assert summary["orientation_per_bonnet"] == pytest.approx(0.5, abs=1e-12)


@pytest.mark.parametrize("aging", [0.6, 0.9])
def test_round_trip_free_decay_at_other_agings(tmp_path, aging):
    """paper-free-aged at another aging, 1 s filmed with blur and noise."""
    sc = scene.load("paper-free-aged", [f"time.output_step={1 / FPS!r}", "time.duration=1",
                                        f"sheet.aging={aging}", "observables.energies=false",
                                        "observables.orientation=false"])
    run = engine.simulate(sc)
    film = render.of_trajectory(sc.sheet, sc.name, run.t, run.theta, run.solution.y[1], FPS,
                                sc.observables["camera_height"], RINGS)
    render.write(film, tmp_path / "film", view=render.TopView(PIXELS, 1.0, 0.02),
                 progress=False)
    trace = track.track(tmp_path / "film" / "footage.mp4", progress=False)
    track.write(trace, tmp_path / "trace.csv")
    result = fit.fit(tmp_path / "trace.csv", scene.load("paper-free-aged"))
    p = result.pendulum.values
    assert p["f0"] == pytest.approx(sc.sheet.natural_frequency, rel=0.01)
    assert p["t_relax"] == pytest.approx(sc.sheet.relaxation_time, rel=0.01)
    assert result.sheet.aging == pytest.approx(aging, rel=0.02)
    assert result.sheet.viscosity == pytest.approx(sc.sheet.viscosity, rel=0.02)
    # the tracked orientation is the camera model's, frame by frame
    assert np.abs(trace.orientation - film.truth["orientation"]).mean() < 5e-3


def test_driven_run_orientation_turns_at_half_the_bonnet_angle(tmp_path):
    """paper-spinning, tracked: d(orientation)/d(theta) = 1/2 (derived), not the paper's 2."""
    fps = 250.0
    sc = scene.load("paper-spinning", [f"time.output_step={1 / fps!r}", "time.duration=2",
                                       "time.transient=0", "observables.orientation=false"])
    run = engine.simulate(sc)
    late = run.t >= 1.5
    film = render.of_trajectory(sc.sheet, sc.name, run.t[late], run.theta[late],
                                run.solution.y[1][late], fps, sc.observables["camera_height"],
                                20)
    assert np.ptp(film.truth["bonnet"]) > 2 * math.pi  # more than a turn of the Bonnet angle
    render.write(film, tmp_path / "spin", fmt="gif", frames=True,
                 view=render.TopView(128, 1.0, 0.02), progress=False)
    trace = track.track(tmp_path / "spin" / "frames", fps, progress=False)
    slope = np.polyfit(film.truth["bonnet"], trace.orientation, 1)[0]
    assert slope == pytest.approx(0.5, abs=2e-3)


def test_render_is_deterministic_and_seeded(tmp_path):
    sc = scene.load("paper-free-aged")
    t = np.linspace(0, 0.02, 5)
    film = render.of_trajectory(sc.sheet, "x", t, np.full(5, 0.3), np.zeros(5), 200.0, 0.4, 8)
    sensor = render.sensor_for(film, 48)
    frames = [list(render.top_view_frames(film, render.TopView(48, 1.0, 0.05, True, seed), sensor))
              for seed in (3, 3, 4)]
    assert all(np.array_equal(a, b) for a, b in zip(frames[0], frames[1]))
    assert not np.array_equal(frames[0][0], frames[2][0])
    assert not np.array_equal(frames[0][0], frames[0][1])  # fresh noise in every frame


def test_render_a_run_folder_and_the_perspective_view(tmp_path, capsys):
    import imageio.v3 as imageio

    run_dir = tmp_path / "run"
    assert cli.main(["run", "--set", "time.duration=0.1", "--out", str(run_dir)]) == 0
    out = tmp_path / "persp"
    assert cli.main(["render", str(run_dir), "--camera", "perspective", "--fps", "50",
                     "--resolution", "120", "--format", "gif", "--out", str(out),
                     "--quiet"]) == 0
    movie = imageio.imread(out / "footage.gif", index=None)
    assert movie.shape[0] == 6 and movie.shape[-1] == 3  # 0, 20, ..., 100 ms; RGB
    truth = np.genfromtxt(out / "truth.csv", delimiter=",", names=True)
    series = np.load(run_dir / "timeseries.npz")
    assert truth["theta"] == pytest.approx(series["theta"][::20], abs=1e-12)
    meta = json.loads((out / "footage.json").read_text())
    assert meta["fps"] == pytest.approx(50.0) and meta["camera"] == "perspective"


def refused(argv, capsys, *needles):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    for needle in needles:
        assert needle in err, err
    return err


def test_track_refusals(tmp_path, capsys):
    out = ["--out", str(tmp_path / "trace.csv"), "--quiet"]
    good = [(0.3 + 0.05 * k, 30.0, 18.0) for k in range(12)]
    bad = tmp_path / "video.mp4"
    bad.write_text("not a video")
    refused(["track", str(bad), *out], capsys, str(bad), "cannot read the video")
    refused(["track", str(tmp_path / "none.mp4"), *out], capsys,
            "no such file")
    folder = ellipse_frames(tmp_path / "ok", good)
    refused(["track", str(folder), *out], capsys, "give --fps")
    few = ellipse_frames(tmp_path / "few", good[:5])
    refused(["track", str(few), "--fps", "50", *out], capsys,
            "too few frames: 5 < 10")
    blank = ellipse_frames(tmp_path / "blank", good)
    import imageio.v3 as imageio

    imageio.imwrite(blank / "f004.png", np.full((96, 96), 30, np.uint8))
    refused(["track", str(blank), "--fps", "50", *out], capsys, "f004.png",
            "frame 4: blank frame")
    lost = ellipse_frames(tmp_path / "lost", good[:6] + [(0.6, 15.0, 9.0)] + good[7:])
    refused(["track", str(lost), "--fps", "50", *out], capsys, "f006.png",
            "lost the sheet")
    edge = ellipse_frames(tmp_path / "edge", good, centre=(20.0, 47.5))
    refused(["track", str(edge), "--fps", "50", *out], capsys,
            "touches the image border")
    round_ = ellipse_frames(tmp_path / "round", [(0.0, 25.0, 25.0)] * 12)
    refused(["track", str(round_), "--fps", "50", *out], capsys,
            "the silhouette is round")
    fast = ellipse_frames(tmp_path / "fast", [(0.9 * k, 30.0, 18.0) for k in range(12)])
    refused(["track", str(fast), "--fps", "50", *out], capsys,
            "too few frames per turn")
    refused(["track", str(folder), "--fps", "0", *out], capsys, "--fps 0")
    assert not (tmp_path / "trace.csv").exists() and not list(tmp_path.glob(".trace.csv*"))


def test_fit_refusals(tmp_path, capsys):
    t = np.arange(0, 1.0, 0.002)
    decay = textbook_pendulum(t, 5.0, 0.2, 1.0, 0.0)
    out = tmp_path / "fit"
    cases = [
        (write_csv(tmp_path / "cols.csv", time=t, angle=decay), "wrong columns: needs t and "
         "orientation, missing t, orientation (found: time, angle)"),
        (write_csv(tmp_path / "short.csv", t=t[:10], orientation=decay[:10]),
         "too short: 10 samples < 20"),
        (write_csv(tmp_path / "nan.csv", t=t, orientation=np.where(t > 0.5, np.nan, decay)),
         "line 253: NaN"),
        (write_csv(tmp_path / "back.csv", t=np.r_[t[:100], t[99:]],
                   orientation=np.r_[decay[:100], decay[99:]]), "time is not increasing"),
        (write_csv(tmp_path / "creep.csv", t=t, orientation=np.exp(-t / 0.3)), "no peaks"),
        (tmp_path / "missing.csv", "cannot read"),
    ]
    (tmp_path / "text.csv").write_text("t,orientation\n0,a\n")
    cases.append((tmp_path / "text.csv", "line 2: t and orientation must be numbers"))
    for path, reason in cases:
        refused(["fit", str(path), "--out", str(out)], capsys, str(path), reason)
    good = write_csv(tmp_path / "good.csv", t=t, orientation=decay / 2)
    refused(["fit", str(good), "--set", "sheet.young=1e3", "--out", str(out)], capsys,
            "out of reach")
    refused(["fit", str(good), "--methods-window", "0.5", "--out", str(out)], capsys,
            "--methods-window 0.5")
    refused(["fit", str(good), "--methods-window", "5:6", "--out", str(out)], capsys,
            "no peaks to fit in 5..6 s")
    blind = tmp_path / "blind.toml"
    blind.write_text("[time]\nduration = '1 s'\n")
    refused(["fit", str(good), "--scene", str(blind), "--out", str(out)], capsys, str(blind),
            "observables.camera_height is not set")
    assert not out.exists()


def test_render_refusals(tmp_path, capsys):
    out = tmp_path / "film"
    refused(["render", "--fps", "0", "--out", str(out)], capsys, "--fps 0")
    refused(["render", "--resolution", "255", "--out", str(out)], capsys,
            "--resolution 255", "even")
    refused(["render", "no-such-scene", "--out", str(out)], capsys, "no-such-scene")
    empty = tmp_path / "empty"
    empty.mkdir()
    refused(["render", str(empty), "--out", str(out)], capsys, "not a run folder")
    refused(["render", "--set", "observables.camera_height=0.01", "--set", "time.duration=0.1",
             "--out", str(out)], capsys, "observables.camera_height", "is not above the plate")
    assert not out.exists()
