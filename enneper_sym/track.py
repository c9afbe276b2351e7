"""Tracking the sheet in footage: the orientation angle of its silhouette, frame by frame.

What the tracker assumes about the footage:

* one sheet, filmed from above by a fixed camera, and the largest connected region on the
  far side of the threshold is the sheet (bright on a dark background by default;
  ``sheet="dark"`` for a dark sheet on a bright one, e.g. back-lit);
* the sheet lies wholly inside every frame (a region touching the border is refused: its
  moments would be those of a cut silhouette);
* frames are uniformly spaced in time: a video's own frame rate, or ``fps`` for a folder of
  images (sorted by name) or a GIF (whose delays are rounded to hundredths of a second);
* the orientation changes by less than a quarter turn of the pi-periodic ellipse axis (pi/4)
  between frames, so that it can be unwrapped; more is refused.

Per frame: grey levels in [0, 1] (colour frames through ``skimage.color.rgb2gray``), a global
threshold by Otsu's method (``skimage.filters.threshold_otsu``: the level that maximizes the
between-class variance of the frame's histogram), the largest 8-connected component
(``skimage.measure.label``), and its second-moment ellipse by ``skimage.measure.regionprops``.

Conventions: regionprops' ``orientation`` is the angle from the image's row axis (pointing
down the image) to the ellipse's major axis, counter-clockwise as displayed, in
[-pi/2, pi/2]. With the sensor of :mod:`camera` (columns along lab x, rows along -y) the lab
orientation, counter-clockwise from x seen from above as in
:func:`enneper_sym.analysis.orientation_angle`, is that angle + pi/2 (mod pi). The first
frame's angle is taken in (-pi/2, pi/2]; later frames are unwrapped from it. The
eccentricity is regionprops' (sqrt(1 - minor^2/major^2) of the ellipse axes), not the
``1 - minor/major`` of ``analysis.orientation_angle``.
"""

from __future__ import annotations

import csv
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

IMAGE_SUFFIXES = (".png", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp")
MIN_FRAMES = 10
MIN_CONTRAST = 0.05  # of full scale between the darkest and brightest pixel of a frame
MIN_AREA = 1e-3  # of the frame: a smaller largest region is no sheet
MAX_AREA_JUMP = 0.2  # relative change of the sheet's area between frames: lost it
MAX_STEP = math.pi / 4  # largest orientation change between frames that unwraps safely
MIN_ECCENTRICITY = 0.05  # a rounder silhouette has no orientation to speak of
COLUMNS = ("frame", "t", "orientation", "area", "eccentricity", "centroid_column",
           "centroid_row", "threshold")


def _reason(err) -> str:
    """The last line of a library's (possibly many-line) error message."""
    lines = [line.strip() for line in str(err).splitlines() if line.strip()]
    return lines[-1] if lines else type(err).__name__


class TrackError(ValueError):
    """Footage the tracker refuses: which file, and why."""

    def __init__(self, source, reason: str):
        super().__init__(f"{source}: {reason}")
        self.source, self.reason = str(source), reason


@dataclass(frozen=True)
class Trace:
    """The tracked orientation (rad, unwrapped) and per-frame quality, one row a frame."""

    source: str
    fps: float
    columns: dict  # name (COLUMNS) -> array

    @property
    def t(self):
        return self.columns["t"]

    @property
    def orientation(self):
        return self.columns["orientation"]


def frames_of(source: Path, fps: float | None):
    """(frame iterator, frame rate, frame count or None) of a video file or an image folder."""
    source = Path(source)
    if not source.exists():
        raise TrackError(source, "no such file or folder")
    import imageio.v3 as imageio

    if source.is_dir():
        files = sorted(p for p in source.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not files:
            raise TrackError(source, f"no image files ({', '.join(IMAGE_SUFFIXES)}) in the folder")
        if len(files) < MIN_FRAMES:
            raise TrackError(source, f"too few frames: {len(files)} < {MIN_FRAMES}")
        if fps is None:
            raise TrackError(source, "a folder of frames carries no time stamps: give --fps")

        def read():
            for path in files:
                try:
                    yield path, imageio.imread(path)
                except Exception as err:  # imageio raises many types for a bad file
                    raise TrackError(path, f"cannot read the image ({_reason(err)})") from None

        return read(), fps, len(files)
    try:
        meta = imageio.immeta(source, plugin="FFMPEG") if source.suffix.lower() != ".gif" \
            else imageio.immeta(source)
    except Exception as err:
        raise TrackError(source, f"cannot read the video ({_reason(err)})") from None
    if fps is None:
        if source.suffix.lower() == ".gif":
            raise TrackError(source, "a GIF's frame delays are rounded to hundredths of a "
                             "second: give the capture rate with --fps")
        fps = meta.get("fps")
        if not fps or not math.isfinite(fps) or fps <= 0:
            raise TrackError(source, "the video has no frame rate: give --fps")

    def read():
        try:
            for image in imageio.imiter(source, **({} if source.suffix.lower() == ".gif"
                                                   else {"plugin": "FFMPEG"})):
                yield source, image
        except TrackError:
            raise
        except Exception as err:
            raise TrackError(source, f"cannot decode the video ({_reason(err)})") from None

    return read(), float(fps), None


def grey(image) -> np.ndarray:
    """A frame as grey levels in [0, 1]."""
    from skimage.color import rgb2gray
    from skimage.util import img_as_float

    image = np.asarray(image)
    if image.ndim == 3 and image.shape[-1] == 4:
        image = image[..., :3]
    if image.ndim == 3 and image.shape[-1] == 3:
        return rgb2gray(image)
    if image.ndim != 2:
        raise ValueError(f"a frame of shape {image.shape} is neither grey nor RGB")
    return img_as_float(image)


def silhouette(image, sheet="bright"):
    """(regionprops of the sheet's region, Otsu threshold) of one grey frame; raises
    ValueError with the reason when there is no sheet to see."""
    from skimage.filters import threshold_otsu
    from skimage.measure import label, regionprops

    if image.max() - image.min() < MIN_CONTRAST:
        raise ValueError(f"blank frame (grey levels span {image.max() - image.min():.3g} < "
                         f"{MIN_CONTRAST} of full scale)")
    level = threshold_otsu(image)
    mask = image > level if sheet == "bright" else image < level
    regions = regionprops(label(mask, connectivity=2))
    region = max(regions, key=lambda p: p.area)
    if region.area < MIN_AREA * image.size:
        raise ValueError(f"no sheet: the largest region has {region.area:.0f} pixels")
    r0, c0, r1, c1 = region.bbox
    if r0 == 0 or c0 == 0 or r1 == image.shape[0] or c1 == image.shape[1]:
        raise ValueError("the sheet touches the image border (part of it is out of view)")
    return region, level


def track(source, fps=None, sheet="bright", progress=True) -> Trace:
    """The orientation of the sheet in every frame of ``source``; raises TrackError."""
    from tqdm import tqdm

    frames, fps, count = frames_of(source, fps)
    rows = []
    for k, (path, image) in enumerate(tqdm(frames, total=count, unit="frame", desc="track",
                                           disable=not progress)):
        try:
            region, level = silhouette(grey(image), sheet)
        except ValueError as err:
            raise TrackError(path, f"frame {k}: {err}") from None
        if rows and abs(region.area / rows[-1][3] - 1) > MAX_AREA_JUMP:
            raise TrackError(path, f"frame {k}: lost the sheet (its area jumps from "
                             f"{rows[-1][3]:.0f} to {region.area:.0f} pixels, more than "
                             f"{MAX_AREA_JUMP:.0%})")
        if region.eccentricity < MIN_ECCENTRICITY:
            raise TrackError(path, f"frame {k}: the silhouette is round (eccentricity "
                             f"{region.eccentricity:.3g} < {MIN_ECCENTRICITY}): its "
                             "orientation is undefined")
        # regionprops: from the row axis (down the image); the lab angle is from x.
        angle = region.orientation + math.pi / 2
        angle -= math.pi * math.floor(angle / math.pi + 0.5)  # first frame: (-pi/2, pi/2]
        row, column = region.centroid
        rows.append((k, k / fps, angle, float(region.area), region.eccentricity, column, row,
                     level))
    if len(rows) < MIN_FRAMES:
        raise TrackError(source, f"too few frames: {len(rows)} < {MIN_FRAMES}")
    table = np.array(rows, dtype=float)
    step = np.diff(np.unwrap(table[:, 2], period=math.pi))
    worst = int(np.argmax(np.abs(step)))
    if abs(step[worst]) > MAX_STEP:
        raise TrackError(source, f"frames {worst} -> {worst + 1}: the orientation turns by "
                         f"{abs(step[worst]):.3g} rad (> pi/4): too few frames per turn to "
                         "unwrap a pi-periodic angle")
    table[:, 2] = np.unwrap(table[:, 2], period=math.pi)
    columns = {name: table[:, i] for i, name in enumerate(COLUMNS)}
    columns["frame"] = columns["frame"].astype(int)
    return Trace(str(source), fps, columns)


def write(trace: Trace, path: Path) -> Path:
    """The trace as CSV (COLUMNS), written to a temporary file and moved into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", newline="") as out:
            writer = csv.writer(out)
            writer.writerow(COLUMNS)
            writer.writerows(zip(*(trace.columns[c].tolist() for c in COLUMNS)))
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path
