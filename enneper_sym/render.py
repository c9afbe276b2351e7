"""Footage of the sheet: frames through the experiment's camera, written as a movie.

The renderer films a :class:`Footage`, a surface per frame: triangles over vertices whose
lab positions are given frame by frame. A pendulum trajectory gives them from the Bonnet
angle through the geometry kernels (:func:`of_trajectory`); a discrete shell in time gives
its mesh vertices directly, through the same code path:
``Footage(name, t, disk.faces, lambda k: vertices[k], marker, camera_height)``.

Two cameras:

* ``top``: what the experiment's overhead camera saw. The plate is drawn through the pinhole
  of :mod:`camera` at the scene's camera height as a filled silhouette (bright sheet, dark
  background), each face shaded by |n . v| (n its normal, v towards the camera: a ring light
  around the lens) unless shading is off, integrated over each pixel's area, blurred by a
  Gaussian (the optics' point-spread function), with Gaussian noise of the sensor (seeded:
  the same seed gives the same bytes) and quantized to 8 bits.
* ``perspective``: a matplotlib 3-D view of the plate with the path of an edge point.
"""

from __future__ import annotations

import csv
import json
import math
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Callable

import numpy as np

from . import camera, geometry, mesh, output, raster

SHEET = 0.85  # brightness of a face-on sheet, of full scale
BACKGROUND = 0.12
AMBIENT = 0.3  # a face seen edge-on still gets this fraction of the light
FILL = 0.8  # the plate's widest extent over the footage spans this fraction of the frame
TOP_RINGS, PERSPECTIVE_RINGS = 40, 16  # default meshes (mesh.disk rings) of the two views


@dataclass(frozen=True)
class Footage:
    """What the camera films: the surface at each frame time."""

    name: str
    t: np.ndarray  # frame times (s), uniformly spaced
    faces: np.ndarray  # (M, 3) vertex indices of the triangles
    points: Callable[[int], np.ndarray]  # frame index -> (N, 3) lab positions (m)
    marker: int  # the vertex (an edge point) whose path the perspective view draws
    camera_height: float | None  # m above the mount
    truth: dict = field(default_factory=dict)  # per-frame columns for truth.csv

    @property
    def fps(self) -> float:
        return 1.0 / float(np.median(np.diff(self.t)))


def frame_times(t_start: float, t_end: float, fps: float) -> np.ndarray:
    """Frames at t_start + k / fps up to t_end."""
    n = int(math.floor((t_end - t_start) * fps * (1 + 1e-12)))
    return t_start + np.arange(n + 1) / fps


def of_trajectory(sheet, name, t, theta, omega, fps, camera_height, rings=TOP_RINGS):
    """Footage of a pendulum trajectory (Bonnet angle ``theta`` away from the preferred one
    and its rate ``omega`` at times ``t``) at ``fps`` frames per second. Between samples the
    angle is the cubic Hermite interpolant of (theta, omega) (exact at the samples)."""
    from scipy.interpolate import CubicHermiteSpline

    times = frame_times(t[0], t[-1], fps)
    angle = CubicHermiteSpline(t, theta, omega)(times)
    total = angle + sheet.preferred_angle
    disk = mesh.disk(rings, sheet.r_edge)

    def points(k):
        return geometry.surface(disk.r, disk.phi, total[k], sheet.c, sheet.R, order=sheet.order)

    truth = {"t": times, "theta": angle, "bonnet": total}
    if camera_height is not None:
        from . import analysis

        truth["orientation"] = analysis.orientation_angle(total, sheet.c, sheet.R, sheet.r_edge,
                                                          camera_height, sheet.order)[0]
    marker = int(np.flatnonzero(disk.ring == disk.rings)[0])  # r = r_edge, phi = 0
    return Footage(name, times, disk.faces, points, marker, camera_height, truth)


def of_shell(name, t, theta, positions, faces, marker, fps, camera_height):
    """Footage of a shell run (``enneper-sym run`` of a model = "shell" scene): its vertex
    positions (T, N, 3) at times ``t``, linearly interpolated to the frame times (exact at
    the samples; frames finer than the run's output step interpolate the motion linearly).
    Truth: the run's Bonnet angle (interpolated) and the camera's orientation of the
    filmed vertices themselves (:func:`analysis.surface_orientation`)."""
    times = frame_times(t[0], t[-1], fps)
    k = np.clip(np.searchsorted(t, times, side="right") - 1, 0, len(t) - 2)
    w = ((times - t[k]) / (t[k + 1] - t[k]))[:, None, None]
    positions = np.asarray(positions, float)

    def points(j):
        return (1 - w[j]) * positions[k[j]] + w[j] * positions[k[j] + 1]

    truth = {"t": times, "theta": np.interp(times, t, theta)}
    if camera_height is not None:
        from . import analysis

        frames = np.array([points(j) for j in range(times.size)])
        start = analysis.surface_orientation(positions[:1], faces, camera_height)[0]
        truth["orientation"] = analysis.surface_orientation(frames, faces, camera_height,
                                                            start)
    return Footage(name, times, faces, points, int(marker), camera_height, truth)


@dataclass(frozen=True)
class TopView:
    """The overhead camera's rendering choices."""

    pixels: int = 512  # the square frame's side
    blur: float = 1.0  # Gaussian point-spread function, standard deviation in pixels
    noise: float = 0.02  # sensor noise, standard deviation as a fraction of full scale
    shading: bool = True  # faces shaded by |n . v|; False: a flat silhouette
    seed: int = 0
    supersample: int = 3  # samples per pixel side


def sensor_for(footage: Footage, pixels: int) -> camera.Sensor:
    """The pixel size at which the plate's widest image over the footage spans FILL of it."""
    reach = max(np.abs(camera.project(footage.points(k), footage.camera_height)).max()
                for k in range(len(footage.t)))
    return camera.Sensor(pixels, 2 * reach / (FILL * pixels))


def shade(X, faces, height, light=None) -> np.ndarray:
    """AMBIENT + (1 - AMBIENT) |n . v| per face: n its unit normal, v towards the camera (a
    light at the lens) or along ``light``."""
    a, b, c = X[faces[:, 0]], X[faces[:, 1]], X[faces[:, 2]]
    normal = np.cross(b - a, c - a)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    if light is None:
        towards = camera.view_direction((a + b + c) / 3, height)
    else:
        towards = np.broadcast_to(np.asarray(light) / np.linalg.norm(light), normal.shape)
    return AMBIENT + (1 - AMBIENT) * np.abs(np.einsum("ij,ij->i", normal, towards))


def top_view_frames(footage: Footage, view: TopView, sensor: camera.Sensor):
    """The overhead camera's 8-bit grey frames, one per frame time."""
    from scipy.ndimage import gaussian_filter

    flat = np.ones(len(footage.faces))
    canvas = raster.Canvas(sensor.pixels, view.supersample)
    for k in range(len(footage.t)):
        X = footage.points(k)
        xy = sensor.to_pixels(camera.project(X, footage.camera_height))
        light = shade(X, footage.faces, footage.camera_height) if view.shading else flat
        value = BACKGROUND + (SHEET - BACKGROUND) * light
        image = canvas.draw(xy, -X[:, 2], footage.faces, value, BACKGROUND)
        if view.blur > 0:
            image = gaussian_filter(image, view.blur, mode="nearest")
        if view.noise > 0:
            rng = np.random.default_rng([view.seed, k])  # per frame: any frame alone
            image = image + rng.normal(0.0, view.noise, image.shape)
        yield np.round(255 * np.clip(image, 0.0, 1.0)).astype(np.uint8)


def perspective_frames(footage: Footage, pixels: int):
    """A 3-D view of the plate (lit by its normals) with the edge point's path so far."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    path = np.array([footage.points(k)[footage.marker] for k in range(len(footage.t))])
    reach = 1.05 * max(np.abs(footage.points(k)).max() for k in (0, len(footage.t) // 2))
    dpi = 100
    fig = Figure(figsize=(pixels / dpi, pixels / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d", computed_zorder=False)  # the path stays on top
    for k in range(len(footage.t)):
        X = 100 * footage.points(k)  # cm
        ax.cla()
        light = shade(X, footage.faces, None, light=(-1.0, -1.0, 2.0))
        ax.add_collection3d(Poly3DCollection(X[footage.faces], linewidths=0,
                                             facecolors=_colours(light), zorder=1))
        ax.plot(*(100 * path[: k + 1].T), color="tab:red", lw=1.2, zorder=2)
        ax.scatter(*(100 * path[k]), color="tab:red", s=14, zorder=3)
        lim = 100 * reach
        ax.set(xlim=(-lim, lim), ylim=(-lim, lim), zlim=(-lim, lim), xlabel="x (cm)",
               ylabel="y (cm)", zlabel="z (cm)")
        ax.set_box_aspect((1, 1, 1))
        ax.set_title(f"{footage.name}   t = {footage.t[k]:.3f} s", fontsize=9)
        canvas.draw()
        yield np.asarray(canvas.buffer_rgba())[..., :3].copy()


def _colours(light):
    from matplotlib import colormaps

    return colormaps["Blues"](0.25 + 0.7 * light)


def write(footage: Footage, directory: Path, *, camera_view="top", fmt="mp4", frames=False,
          view: TopView = TopView(), progress=True, source="") -> list[str]:
    """The movie ``footage.mp4`` (or ``.gif``), optional PNG frames ``frames/frame-NNNNN.png``,
    ``truth.csv`` (what was filmed) and ``footage.json`` (how), written atomically."""
    import imageio.v3 as imageio
    from tqdm import tqdm

    fps = footage.fps
    meta = {"source": source, "name": footage.name, "camera": camera_view, "format": fmt,
            "fps": fps, "frames": len(footage.t), "t_first": float(footage.t[0]),
            "camera_height_m": footage.camera_height, "pixels": view.pixels}
    if camera_view == "top":
        sensor = sensor_for(footage, view.pixels)
        meta.update(pixel_size_m=sensor.pixel_size, blur_px=view.blur, noise=view.noise,
                    shading=view.shading, seed=view.seed, supersample=view.supersample,
                    sheet_brightness=SHEET, background_brightness=BACKGROUND)
        images = top_view_frames(footage, view, sensor)
    else:
        images = perspective_frames(footage, view.pixels)
    with output.staged(directory) as tmp:
        if frames:
            (tmp / "frames").mkdir()
        with _movie(tmp / f"footage.{fmt}", fps, meta) as movie:
            for k, image in enumerate(tqdm(images, total=len(footage.t), unit="frame",
                                           desc=f"render {camera_view}", disable=not progress)):
                movie.append(image)
                if frames:
                    imageio.imwrite(tmp / "frames" / f"frame-{k:05d}.png", image,
                                    compress_level=1)  # fast; the frames are bulky anyway
        if footage.truth:
            with open(tmp / "truth.csv", "w", newline="") as handle:
                out = csv.writer(handle)
                out.writerow(footage.truth)
                out.writerows(zip(*(np.asarray(v).tolist() for v in footage.truth.values())))
        (tmp / "footage.json").write_text(json.dumps(meta, indent=2) + "\n")
        names = sorted(p.name for p in tmp.iterdir())
    return names


@contextmanager
def _movie(path: Path, fps: float, meta: dict):
    """A writer with ``append(frame)``: MP4 streamed through ffmpeg, GIF written at the end."""
    if path.suffix == ".mp4":
        import imageio.v2 as imageio

        # Near-lossless H.264 (constant rate factor 10) at the capture frame rate, so that
        # the video's time stamps are the frames' times.
        writer = imageio.get_writer(path, format="FFMPEG", fps=fps, codec="libx264",
                                    quality=None, output_params=["-crf", "10"],
                                    macro_block_size=1)
        with writer:
            yield SimpleNamespace(append=writer.append_data)
        return
    import imageio.v3 as imageio

    # GIF delays are whole hundredths of a second (>= 2 plays at speed in every viewer): a
    # high-speed capture plays in slow motion, and tracking it needs --fps.
    meta["gif_frame_delay_ms"] = max(20, 10 * round(100 / fps))
    images = []
    yield SimpleNamespace(append=images.append)
    imageio.imwrite(path, np.stack(images), duration=meta["gif_frame_delay_ms"], loop=0)
