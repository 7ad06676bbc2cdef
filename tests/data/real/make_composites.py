"""Composite a rendered ball into real camera footage, with its true sub-pixel position (issue 15).

The footage is OpenCV's own sample video (Apache-2.0, OpenCV's ``samples/data``, as Debian's
``opencv-doc`` 4.6.0+dfsg-12 ships it in ``/usr/share/doc/opencv-doc/examples/data``):

* ``vtest.avi``: 768x576, 10 fps, MS-MPEG4 (msmpeg4v3), 795 frames of people walking across a
  campus road, from a fixed camera (SHA-256 45cddc94...16cf);
* ``tree.avi``: 320x240, Cinepak, 68 frames of a tree swaying in front of a bright sky, whose
  frames are stored at irregular instants (5 to 11 ticks of 1/15 s apart: a real variable frame
  rate), SHA-256 4666099d...82dc.

Each clip takes consecutive decoded frames of one source (``vtest`` cropped to 640x480 by whole
pixels, so the camera's noise, optical blur and MPEG-4 blocks stay as they were), draws a ball
into them and encodes the result with libx264 (yuv420p, ``crf``; ``crf`` 38 for the heavy
compression variant), the codec of phone and action cameras.  The ball is a disk of
``radius_px`` and flat luma (grey or white: no hue), its coverage supersampled 5 x 5 per pixel and
averaged over 9 instants spread over the exposure (motion blur: a streak), smoothed by a Gaussian
of 0.7 px (the lens: the footage's own edges are that soft) and given sensor noise where it covers
the picture (3 levels, about the footage's own).  Its path is a throw: gravity (``g_px``,
px/s^2) and a light quadratic drag, integrated every 0.5 ms, so the image acceleration is nearly
but not exactly constant.  The balls fly below the walkers (over the lawn, or the bright road for
``grey30``): a ball merged with a walker's region is another problem (its centroid is the merged
region's), not the one these clips measure.  Times are the frames' presentation timestamps: the
source's own for ``tree`` (its variable rate kept), uniform at ``fps`` otherwise, or a phone's
jittered intervals with a dropped frame (``vfr30``).

Truth (``<clip>.csv``): per frame ``frame, t_s, x_px, y_px, in_flight, hand, x2_px, y2_px``:
the centroid of the ball's drawn coverage (the mean of its instants: what a centroid measures
on a streak), whether it flies free and wholly in the picture (``in_flight`` 0 while the hand
holds it, or when any of its coverage reaches the frame's edge pixels), and where the
distractors are (``x2_px, y2_px``: the second ball, NaN when none).  Distractors: the walkers of
``vtest`` (real), a hand (a pale blob) that carries the ball and releases it, a second grey ball
rolling slowly along the road, a second thrown ball (``two_balls30``: two equally plausible
paths), the swaying tree (real), hand-held camera shake (a random walk of translation and
rotation applied to whole frames, sub-pixel, bicubic) and an auto-exposure step (the gain of the
whole picture eases from 1 to 0.8 over 6 frames).

    apt-get download opencv-doc && dpkg -x opencv-doc_*.deb deb
    python tests/data/real/make_composites.py --source deb/usr/share/doc/opencv-doc/examples/data

Version 1 (issue 15).  The clips are written beside this script with ``composites.json`` (the
parameters of each clip, the sources' checksums and this version).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

VERSION = 1
HERE = Path(__file__).resolve().parent
SOURCES = {
    "vtest": ("vtest.avi", "45cddc9490be69345cbdab64ca583be65987e864ca408038e648db99e10516cf"),
    "tree": ("tree.avi", "4666099d0f704e310047b2f0a5ec9f936cb76a7271de9a2e70a0c57f82ac82dc"),
}
#: The 640x480 crop of vtest's 768x576 frames (whole pixels: nothing resampled), x, y.
VTEST_CROP = (64, 96, 640, 480)
INSTANTS, SUPERSAMPLE, LENS_SIGMA_PX, NOISE_LEVELS = 9, 5, 0.7, 3.0


@dataclass(frozen=True)
class Clip:
    """One composite: the source, its frames, the ball's throw and what else is in the picture."""

    name: str
    source: str = "vtest"
    first_frame: int = 200
    frames: int = 14
    fps: float = 15.0
    start_px: tuple = (120.0, 200.0)
    velocity_px_s: tuple = (700.0, -300.0)
    g_px: float = 1400.0
    drag_per_px: float = 2e-4
    radius_px: float = 6.0
    luma: float = 235.0
    exposure: float = 0.4
    crf: int = 23
    release_frame: int = 0
    roller: tuple | None = None
    second_throw: tuple | None = None
    shake_px: float = 0.0
    exposure_step: tuple | None = None
    jitter: bool = False
    seed: int = 1
    notes: str = ""
    extra: dict = field(default_factory=dict)


CLIPS = [
    Clip("toss15", first_frame=200, frames=14, fps=15, start_px=(170, 320), velocity_px_s=(680, -380),
         g_px=1500, release_frame=3, roller=(560, 330, -70, 4, 6, 150),
         notes="the issue's case: a white ball released by a hand at 15 fps, walkers, a grey ball rolling"),
    Clip("toss15_heavy", first_frame=200, frames=14, fps=15, start_px=(170, 320), velocity_px_s=(680, -380),
         g_px=1500, release_frame=3, roller=(560, 330, -70, 4, 6, 150), crf=38,
         notes="toss15 with heavy compression (crf 38)"),
    Clip("grey30", first_frame=320, frames=12, fps=30, start_px=(270, 165), velocity_px_s=(950, 280),
         g_px=800, radius_px=4.0, luma=140.0, exposure=0.5,
         notes="a small grey ball (8 px, no hue) over the bright road (luma 180-200) at 30 fps, blurred"),
    Clip("fast15", first_frame=420, frames=8, fps=15, start_px=(30, 380), velocity_px_s=(1450, -300),
         g_px=1500, radius_px=3.5, luma=245.0, exposure=0.25,
         notes="100 px per frame, a 7 px ball blurred into a 25 px streak"),
    Clip("shake30", first_frame=500, frames=20, fps=30, start_px=(60, 330), velocity_px_s=(1000, -350),
         g_px=1500, radius_px=5.0, shake_px=3.0, exposure_step=(8, 6, 0.8),
         notes="hand-held shake and an auto-exposure step"),
    Clip("vfr30", first_frame=600, frames=15, fps=30, start_px=(60, 300), velocity_px_s=(1000, -300),
         g_px=1500, radius_px=5.0, jitter=True,
         notes="a phone's variable frame rate: intervals 25-41 ms and one dropped frame"),
    Clip("short10", first_frame=700, frames=10, fps=15, start_px=(60, 330), velocity_px_s=(700, -300),
         g_px=1200, radius_px=7.0,
         notes="only 10 frames"),
    Clip("two_balls30", first_frame=260, frames=16, fps=30, start_px=(60, 330), velocity_px_s=(1000, -300),
         g_px=1500, radius_px=5.0, second_throw=(600, 340, -950, -250),
         notes="two balls thrown at once: two equally plausible paths"),
    Clip("tree_vfr", source="tree", first_frame=20, frames=14, start_px=(200, 40), velocity_px_s=(20, 6),
         g_px=4.0, drag_per_px=0.0, radius_px=4.0, luma=90.0, exposure=0.02,
         notes="a dark ball drifting over the bright sky past the swaying tree, at the footage's own "
               "irregular instants (0.33-0.73 s apart)"),
]


def checksum(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def source_frames(path: Path, first: int, count: int):
    """``count`` decoded RGB frames from ``first`` on, and their times (s) from the timestamps."""
    import av

    frames, times = [], []
    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        for index, frame in enumerate(container.decode(stream)):
            if index < first:
                continue
            frames.append(frame.to_ndarray(format="rgb24"))
            times.append(float(frame.pts * stream.time_base))
            if len(frames) == count:
                break
    return frames, np.array(times) - times[0]


def throw(clip: Clip, start, velocity, times: np.ndarray) -> np.ndarray:
    """Positions (n, 2) at ``times`` (s) of a ball under gravity ``g_px`` and quadratic drag."""
    dt = 5e-4
    p, v = np.array(start, float), np.array(velocity, float)
    out, t = [], 0.0
    for target in np.sort(times):
        while t < target - 1e-12:
            step = min(dt, target - t)
            a = np.array([0.0, clip.g_px]) - clip.drag_per_px * np.hypot(*v) * v
            p, v, t = p + v * step + 0.5 * a * step * step, v + a * step, t + step
        out.append(p.copy())
    order = np.argsort(np.argsort(times))
    return np.array(out)[order]


def coverage(shape, points, radius: float) -> np.ndarray:
    """The disk's coverage (0-1) averaged over the instants ``points`` (k, 2), in a full-size map."""
    import cv2

    height, width = shape
    out = np.zeros(shape, np.float32)
    reach = radius + 4
    x0 = max(0, math.floor(points[:, 0].min() - reach))
    x1 = min(width, math.ceil(points[:, 0].max() + reach))
    y0 = max(0, math.floor(points[:, 1].min() - reach))
    y1 = min(height, math.ceil(points[:, 1].max() + reach))
    if x1 <= x0 or y1 <= y0:
        return out
    s = SUPERSAMPLE
    gx = x0 + (np.arange((x1 - x0) * s) + 0.5) / s
    gy = y0 + (np.arange((y1 - y0) * s) + 0.5) / s
    X, Y = np.meshgrid(gx, gy)
    total = np.zeros((y1 - y0, x1 - x0))
    for cx, cy in points:
        inside = ((X - cx) ** 2 + (Y - cy) ** 2 <= radius * radius).astype(float)
        total += inside.reshape(y1 - y0, s, x1 - x0, s).mean(axis=(1, 3))
    patch = (total / len(points)).astype(np.float32)
    out[y0:y1, x0:x1] = cv2.GaussianBlur(patch, (0, 0), LENS_SIGMA_PX)
    return out


def instants(clip: Clip, start, velocity, times, frame_dt: float) -> np.ndarray:
    """(n, INSTANTS, 2): the ball's positions over each frame's exposure, centred on its time."""
    offsets = (np.arange(INSTANTS) / (INSTANTS - 1) - 0.5) * clip.exposure * frame_dt
    when = (times[:, None] + offsets[None, :]).ravel()
    flat = throw(clip, start, velocity, when - when.min())  # start: where the first instant is
    return flat.reshape(len(times), INSTANTS, 2)


def draw(image: np.ndarray, cover: np.ndarray, luma: float, rng) -> np.ndarray:
    """Blend a grey level into ``image`` (float RGB) by ``cover``, with noise where it covers."""
    noise = rng.normal(0, NOISE_LEVELS, cover.shape).astype(np.float32) * (cover > 0.02)
    value = (luma + noise)[..., None]
    return image * (1 - cover[..., None]) + value * cover[..., None]


def shake_transforms(clip: Clip, count: int, rng):
    """Hand-held shake: per frame a 2x3 affine (translation random walk, small rotation)."""
    import cv2

    offset, angle, out = np.zeros(2), 0.0, []
    for _ in range(count):
        offset = 0.8 * offset + rng.normal(0, clip.shake_px, 2)
        angle = 0.8 * angle + rng.normal(0, 0.25)
        matrix = cv2.getRotationMatrix2D((320.0, 240.0), angle, 1.0)
        matrix[:, 2] += offset
        out.append(matrix)
    return out


def frame_times(clip: Clip, source_times: np.ndarray, rng) -> np.ndarray:
    if clip.source == "tree":
        return source_times
    dt = 1.0 / clip.fps
    if not clip.jitter:
        return np.arange(clip.frames) * dt
    intervals = rng.uniform(25e-3, 41e-3, clip.frames - 1)
    intervals[6] += dt  # a dropped frame
    return np.concatenate([[0.0], np.cumsum(intervals)])


def make(clip: Clip, source_dir: Path, out_dir: Path) -> dict:
    import cv2
    import pandas as pd

    name, digest = SOURCES[clip.source]
    path = source_dir / name
    if checksum(path) != digest:
        raise SystemExit(f"{path}: not the expected file (SHA-256 {digest})")
    rng = np.random.default_rng(clip.seed)
    frames, source_times = source_frames(path, clip.first_frame, clip.frames)
    if clip.source == "vtest":
        x, y, w, h = VTEST_CROP
        frames = [f[y:y + h, x:x + w] for f in frames]
    height, width = frames[0].shape[:2]
    times = frame_times(clip, source_times, rng)
    frame_dt = 1.0 / clip.fps if clip.source != "tree" else float(np.median(np.diff(times)))
    release = clip.release_frame
    flight = instants(clip, clip.start_px, clip.velocity_px_s, times[release:] - times[release], frame_dt)
    ball = np.concatenate([np.repeat(flight[:1], release, axis=0), flight])  # held: replaced below
    shakes = shake_transforms(clip, clip.frames, rng) if clip.shake_px else None
    rows, images = [], []
    for n, background in enumerate(frames):
        image = background.astype(np.float32)
        points = ball[n]
        held = n < release
        hand_xy = (math.nan, math.nan)
        if held:
            # the hand carries the ball at 40 px per frame, 9 px behind and below it, until the release
            points = np.repeat(ball[release][None, INSTANTS // 2], INSTANTS, axis=0) - (
                release - n) * np.array([40.0, -12.0])
            hand_xy = tuple(points[0] + (-9.0, 9.0))
        elif clip.release_frame:
            # after the release the hand slows down and drops out of the way
            k = n - clip.release_frame + 1
            release_point = ball[release][INSTANTS // 2]
            hand_xy = tuple(release_point + np.array([-9.0 + 40 * (1 - 0.5**k), 9.0 + 14 * k * k]))
        if not math.isnan(hand_xy[0]):
            hand = np.array([hand_xy] * INSTANTS) + np.linspace(-6, 6, INSTANTS)[:, None] * (1.0, 0.2)
            image = draw(image, coverage((height, width), hand, 11.0), 200.0, rng)
        x2 = y2 = math.nan
        if clip.roller is not None:
            rx, ry, vx, vy, radius, luma = clip.roller
            t = times[n]
            spread = (np.arange(INSTANTS) / (INSTANTS - 1) - 0.5) * clip.exposure * frame_dt
            roll = np.array([[rx + vx * (t + o), ry + vy * (t + o)] for o in spread])
            image = draw(image, coverage((height, width), roll, radius), luma, rng)
            x2, y2 = roll.mean(axis=0)
        if clip.second_throw is not None:
            sx, sy, vx, vy = clip.second_throw
            other = instants(clip, (sx, sy), (vx, vy), times, frame_dt)[n]
            image = draw(image, coverage((height, width), other, clip.radius_px), clip.luma, rng)
            x2, y2 = other.mean(axis=0)
        cover = coverage((height, width), points, clip.radius_px)
        image = draw(image, cover, clip.luma, rng)
        truth = points.mean(axis=0)
        if shakes is not None:
            matrix = shakes[n]
            image = cv2.warpAffine(image, matrix, (width, height), flags=cv2.INTER_CUBIC,
                                   borderMode=cv2.BORDER_REFLECT)
            truth = matrix[:, :2] @ truth + matrix[:, 2]
            if not math.isnan(x2):
                x2, y2 = matrix[:, :2] @ (x2, y2) + matrix[:, 2]
        if clip.exposure_step is not None:
            start, length, gain = clip.exposure_step
            image = image * (1 + (gain - 1) * min(1.0, max(0.0, (n - start) / length)))
        # wholly in the picture: nothing of the ball's drawn coverage on the frame's edge pixels
        edges = max(cover[0].max(), cover[-1].max(), cover[:, 0].max(), cover[:, -1].max())
        inside = bool(cover.max() > 0.05 and edges < 0.01)
        rows.append({"frame": n, "t_s": round(float(times[n]), 6), "x_px": truth[0], "y_px": truth[1],
                     "in_flight": int(inside and not held), "hand": int(held),
                     "x2_px": x2, "y2_px": y2})
        images.append(np.clip(np.rint(image), 0, 255).astype(np.uint8))
    video = out_dir / f"{clip.name}.mp4"
    encode(images, times, video, clip.fps, clip.crf)
    pd.DataFrame(rows).to_csv(out_dir / f"{clip.name}.csv", index=False, float_format="%.4f")
    return {**asdict(clip), "width": width, "height": height, "source_sha256": digest,
            "bytes": video.stat().st_size}


def encode(images, times, path: Path, fps: float, crf: int) -> None:
    """H.264 MP4 (yuv420p, libx264 ``crf``) with each frame's timestamp (1/90000 s ticks)."""
    import av

    base = Fraction(1, 90000)
    with av.open(str(path), "w") as container:
        stream = container.add_stream("libx264", rate=Fraction(fps).limit_denominator(1000))
        stream.height, stream.width = images[0].shape[:2]
        stream.pix_fmt = "yuv420p"
        stream.time_base = stream.codec_context.time_base = base  # the encoder keeps each timestamp
        stream.options = {"crf": str(crf), "preset": "medium"}
        for image, t in zip(images, times, strict=True):
            frame = av.VideoFrame.from_ndarray(image, format="rgb24")
            frame.pts, frame.time_base = round(t / base), base
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", type=Path, default=Path("/usr/share/doc/opencv-doc/examples/data"),
                        help="folder holding vtest.avi and tree.avi")
    parser.add_argument("--out", type=Path, default=HERE)
    parser.add_argument("--only", nargs="*", help="clip names (default: all)")
    args = parser.parse_args(argv)
    manifest = {"version": VERSION, "sources": {k: {"file": f, "sha256": d} for k, (f, d) in SOURCES.items()},
                "clips": {}}
    for clip in CLIPS:
        if args.only and clip.name not in args.only:
            continue
        manifest["clips"][clip.name] = make(clip, args.source, args.out)
        print(clip.name, manifest["clips"][clip.name]["bytes"], "bytes")
    if not args.only:
        (args.out / "composites.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
