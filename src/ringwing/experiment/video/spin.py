"""The spin rate from slow-motion footage (section 'Detailed Results for a single Launch').

The paper drew a black line on the ring and counted the frames between its passes in 960 fps
footage.  Here the ring's brightness does the counting: the mean luma of the tracked ring (its
core pixels, :class:`~.locate.Candidate.brightness`) drops each time the line turns to face the
camera, or, when nothing moves against the background (a ring spun in place), the mean luma of
the region of interest.  From that signal:

1. **Spectral peak**: the signal less a quadratic trend (the ring's size and light change as it
   flies), Hann-windowed and zero-padded to 16 times its length, has its largest peak between
   ``min_hz`` (at least 1.5 turns in the clip) and ``max_hz`` (0.4 of the frame rate); the peak
   is refined by a parabola through the log-magnitudes of its three bins.  A peak whose half
   frequency holds at least half its magnitude is taken as the second harmonic (a line seen
   half of each turn makes a rich signal), and the half frequency is used.
2. **Refined** by least squares (the maximum-likelihood frequency of a periodic signal in white
   noise): the signal is fitted by a quadratic trend plus ``HARMONICS`` harmonics of a frequency
   f, whose residual is minimised over f near the peak (the other coefficients are linear).  The
   uncertainty is the fit's standard error of f (the covariance of all coefficients, scaled by
   the residual, widened by sqrt((1 + r1) / (1 - r1)) for residuals with a lag-1 autocorrelation
   r1 > 0): the spin rate ``spin_hz`` and ``uncertainty_hz``.
3. **Passes**: the extremes of the signal (minima for a dark line, maxima for a bright one,
   told apart by the sign of its skewness: the line is seen less than half of the time) at
   least 0.6 periods apart, each refined to a fraction of a frame by a parabola fitted over
   half a period around it; the longest run of passes spaced by about one period is kept.
   They go to :func:`~ringwing.experiment.rotation_frequency` (a straight-line fit of frame
   against pass number, as frames counted by hand would), whose rate ``passes_hz`` is the check
   on the fit: a single pass is known to a frame or two, the fit uses every frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .region import roi_region

#: Zero padding of the spectrum, and the fraction of the period the pass fits span.
PADDING = 16
PASS_FIT_FRACTION = 0.5
#: A spectral peak whose half frequency holds this fraction of its magnitude is a harmonic.
HARMONIC_RATIO = 0.5
#: Harmonics of the least-squares model (a line seen half of each turn: a half-wave shape).
HARMONICS = 4
#: Largest false-alarm probability of the spectral peak for a spin to be found (see
#: :func:`false_alarm_probability`), and the smallest peak-to-peak swing of the brightness less its
#: trend, in luma levels of 0-255: one level is the picture's own step, below it a "period" is the
#: codec's (a static clip's frames flicker by 0.07 levels in H.264 at crf 23, tests/test_evidence.py).
MAX_FALSE_ALARM = 1e-3
MIN_SWING_LEVELS = 1.0


class NoSpinFound(ValueError):
    """The brightness holds no significant periodic signal: no spin is reported (a ``ValueError``)."""


def false_alarm_probability(signal) -> tuple[float, int]:
    """The chance that white noise makes a periodogram peak as high as ``signal``'s, and the bins searched.

    Schuster's periodogram of white Gaussian noise has ordinates ``sigma^2 * Exp(1)`` at the
    Fourier frequencies, so the largest of ``M`` exceeds ``z sigma^2`` with probability
    ``1 - (1 - exp(-z))^M`` (Scargle, ApJ 263, 835, 1982, eq. 14; Horne & Baliunas, ApJ 302, 757,
    1986).  The noise floor ``sigma^2`` is the band's median ordinate over ln 2 (the median of
    Exp(1)), which the few bins of a real spin and its harmonics do not move.
    """
    n = signal.size
    power = np.abs(np.fft.rfft(signal)) ** 2 / n
    band = power[2 : n // 2 - 1]  # past the trend's bins; the Nyquist bin is not independent
    if band.size < 4:
        return 1.0, int(band.size)
    floor = float(np.median(band)) / math.log(2)
    if floor <= 0:  # a constant signal (or one spike): nothing periodic
        return 1.0, int(band.size)
    z = float(band.max()) / floor
    return float(-np.expm1(band.size * np.log1p(-math.exp(-z)))), int(band.size)


@dataclass(frozen=True)
class SpinRate:
    """A spin rate measured from the passes of a marker line.

    Attributes
    ----------
    spin_hz, uncertainty_hz : float
        The least-squares frequency of the brightness signal and its standard error.
    spectral_hz : float
        The spectral peak the fit started from.
    passes_hz, passes_uncertainty_hz : float
        From the passes (:func:`~ringwing.experiment.rotation_frequency`): the check.
    pass_frames : tuple of float
        Frame numbers of the passes used, refined to a fraction of a frame.
    frame_rate_hz : float
        The capture frame rate used.
    start_frame, end_frame : int
        The frames analysed.
    signal_source : str
        ``"tracked object"`` or ``"region"``.
    """

    spin_hz: float
    uncertainty_hz: float
    spectral_hz: float
    passes_hz: float
    passes_uncertainty_hz: float
    pass_frames: tuple
    frame_rate_hz: float
    start_frame: int
    end_frame: int
    signal_source: str

    def to_dict(self) -> dict:
        """Plain numbers and lists for JSON."""
        return {
            "spin_hz": self.spin_hz, "uncertainty_hz": self.uncertainty_hz, "spectral_hz": self.spectral_hz,
            "passes_hz": self.passes_hz, "passes_uncertainty_hz": self.passes_uncertainty_hz,
            "pass_frames": [round(float(f), 3) for f in self.pass_frames], "passes": len(self.pass_frames),
            "frame_rate_hz": self.frame_rate_hz, "start_frame": self.start_frame, "end_frame": self.end_frame,
            "signal_source": self.signal_source,
        }


def brightness_signal(video, *, roi=None, start_frame: int = 0, end_frame: int | None = None,
                      frame_rate_hz: float | None = None, colour=None, progress=None):
    """The brightness of the ring in each frame: ``(frames, values, source)``.

    The tracked ring's core brightness (NaN where it was not found), or, if nothing moving is
    found, the region's mean luma.
    """
    from .pipeline import NoObjectFound, frame_range, reader_of, track

    reader = reader_of(video, frame_rate_hz)
    try:
        result = track(reader, start_frame=start_frame, end_frame=end_frame, roi=roi, colour=colour,
                       progress=progress)
    except NoObjectFound:
        info = reader.info
        start, end = frame_range(info, start_frame, end_frame)
        box = roi_region(roi, info.width, info.height)
        frames, values = [], []
        for frame in reader.frames(start, end):
            frames.append(frame.index)
            values.append(float(frame.luma[box.y0:box.y1, box.x0:box.x1].mean()))
            if progress is not None:
                progress(frame.index - start + 1, end - start + 1)
        return np.array(frames), np.array(values), "region"
    # a ring cut by the edge of the picture shows only part of its line: not a measurement of it
    values = np.where(result.found & ~result.clipped, result.brightness, np.nan)
    return result.frame, values, "tracked object"


def spin_rate(video, *, roi=None, frame_rate_hz: float | None = None, start_frame: int = 0,
              end_frame: int | None = None, colour=None, min_hz: float | None = None,
              max_hz: float | None = None, progress=None) -> SpinRate:
    """The spin of a ring from slow-motion footage of its marker line (see the module docstring).

    Parameters
    ----------
    video : str, Path or VideoReader
    roi : (x, y, width, height), optional
        Where the ring is (pixels).
    frame_rate_hz : float, optional
        The capture rate, if the file's is not (a 960 fps clip stored at 30 fps).
    start_frame, end_frame : int, optional
    colour : optional
        Colour prior of the tracker.
    min_hz, max_hz : float, optional
        Search band of the spectral peak.

    Raises
    ------
    ValueError
        Bad input as for :func:`~.pipeline.track`; a signal too short or without periodic passes.
    """
    from .pipeline import reader_of

    reader = reader_of(video, frame_rate_hz)
    frames, values, source = brightness_signal(reader, roi=roi, start_frame=start_frame, end_frame=end_frame,
                                               colour=colour, progress=progress)
    return spin_from_signal(frames, values, reader.info.frame_rate_hz, min_hz=min_hz, max_hz=max_hz,
                            source=source)


def spin_from_signal(frames, values, frame_rate_hz: float, *, min_hz: float | None = None,
                     max_hz: float | None = None, source: str = "signal") -> SpinRate:
    """The spin from a brightness signal sampled at consecutive ``frames`` (NaN: not measured).

    Raises
    ------
    ValueError
        Fewer than 16 measured frames, more than a fifth of them missing, no peak in the band, or
        fewer than two passes; :class:`NoSpinFound` for a signal without a significant period
        (false-alarm probability above :data:`MAX_FALSE_ALARM`, or a swing under
        :data:`MIN_SWING_LEVELS`).
    """
    from ..launch_values import rotation_frequency

    frames = np.asarray(frames, dtype=float)
    values = np.asarray(values, dtype=float)
    known = np.isfinite(values)
    if known.sum() < 16:
        raise ValueError(f"spin: only {int(known.sum())} frames with a brightness; at least 16 are needed")
    first, last = np.flatnonzero(known)[[0, -1]]
    frames, values, known = frames[first:last + 1], values[first:last + 1], known[first:last + 1]
    if known.mean() < 0.8:
        raise ValueError(f"spin: the ring's brightness is missing in {int((~known).sum())} of frames "
                         f"{int(frames[0])} to {int(frames[-1])}; give a region of interest around the ring")
    values = np.interp(frames, frames[known], values[known])
    t = frames - frames.mean()
    signal = values - np.polyval(np.polyfit(t, values, 2), t)
    swing = float(np.ptp(signal))
    if swing < MIN_SWING_LEVELS:
        raise NoSpinFound(f"spin: no spin found in frames {int(frames[0])} to {int(frames[-1])}: the "
                          f"brightness (less its trend) swings by {swing:.2g} luma levels, under the "
                          f"{MIN_SWING_LEVELS:g} of a marker line (a codec's flicker)")
    chance, searched = false_alarm_probability(signal)
    if chance > MAX_FALSE_ALARM:
        raise NoSpinFound(f"spin: no spin found in frames {int(frames[0])} to {int(frames[-1])}: the "
                          f"brightness's highest periodogram peak of {searched} is what noise makes with "
                          f"probability {chance:.2g} (at most {MAX_FALSE_ALARM:g} is a spin)")
    peak = _spectral_peak(signal, frame_rate_hz, min_hz, max_hz)
    cycles, sigma = _harmonic_fit(t, values, peak / frame_rate_hz)
    period = 1.0 / cycles
    passes = _passes(signal, period) + frames[0]
    if passes.size < 2:
        raise ValueError(f"spin: fewer than two marker passes in frames {int(frames[0])} to "
                         f"{int(frames[-1])} (spectral peak {peak:.4g} Hz, a period of {period:.3g} frames)")
    counted = rotation_frequency(passes, frame_rate_hz)
    return SpinRate(
        spin_hz=float(cycles * frame_rate_hz), uncertainty_hz=float(sigma * frame_rate_hz),
        spectral_hz=float(peak),
        passes_hz=float(counted.value), passes_uncertainty_hz=float(counted.stat),
        pass_frames=tuple(float(p) for p in passes), frame_rate_hz=float(frame_rate_hz),
        start_frame=int(frames[0]), end_frame=int(frames[-1]), signal_source=source,
    )


def _spectral_peak(signal, rate, min_hz, max_hz) -> float:
    n = signal.size
    size = 1 << math.ceil(math.log2(PADDING * n))
    magnitude = np.abs(np.fft.rfft(signal * np.hanning(n), size))
    freqs = np.fft.rfftfreq(size, 1.0 / rate)
    low = max(min_hz or 0.0, 1.5 * rate / n)
    high = min(max_hz or math.inf, 0.4 * rate)
    band = np.flatnonzero((freqs >= low) & (freqs <= high))
    if band.size < 3:
        raise ValueError(f"spin: no frequencies between {low:.3g} and {high:.3g} Hz in {n} frames at "
                         f"{rate:.4g} fps; use a longer clip")
    k = int(band[np.argmax(magnitude[band])])
    hz = _refine(magnitude, freqs, k)
    half = hz / 2
    if half >= low and np.interp(half, freqs, magnitude) >= HARMONIC_RATIO * magnitude[k]:
        j = int(np.argmin(np.abs(freqs - half)))
        window = np.arange(max(j - PADDING // 2, 1), min(j + PADDING // 2, freqs.size - 1))
        hz = _refine(magnitude, freqs, int(window[np.argmax(magnitude[window])]))
    return hz


def _design(t, cycles):
    """Columns of the model: 1, t, t^2 and cos/sin of each harmonic (t in frames)."""
    columns = [np.ones_like(t), t, t * t]
    for h in range(1, HARMONICS + 1):
        angle = 2 * math.pi * h * cycles * t
        columns += [np.cos(angle), np.sin(angle)]
    return np.column_stack(columns)


def _residual(t, values, cycles) -> float:
    design = _design(t, cycles)
    coefficients = np.linalg.lstsq(design, values, rcond=None)[0]
    return float(((values - design @ coefficients) ** 2).sum())


def _harmonic_fit(t, values, start) -> tuple[float, float]:
    """The least-squares frequency (cycles per frame) near ``start`` and its standard error."""
    from scipy.optimize import minimize_scalar

    width = 1.0 / t.size  # about one bin of the unpadded spectrum
    grid = np.linspace(start - width, start + width, 41)
    best = grid[int(np.argmin([_residual(t, values, f) for f in grid]))]
    step = grid[1] - grid[0]
    found = minimize_scalar(lambda f: _residual(t, values, f), bounds=(best - step, best + step),
                            method="bounded", options={"xatol": 1e-10})
    cycles = float(found.x)
    design = _design(t, cycles)
    coefficients = np.linalg.lstsq(design, values, rcond=None)[0]
    residual = values - design @ coefficients
    # the model's derivative with respect to the frequency, beside the linear columns
    d_model = np.zeros_like(t)
    for h in range(1, HARMONICS + 1):
        a, b = coefficients[1 + 2 * h], coefficients[2 + 2 * h]
        angle = 2 * math.pi * h * cycles * t
        d_model += 2 * math.pi * h * t * (-a * np.sin(angle) + b * np.cos(angle))
    jacobian = np.column_stack([design, d_model])
    variance = float((residual**2).sum()) / (t.size - jacobian.shape[1])
    covariance = variance * np.linalg.pinv(jacobian.T @ jacobian)
    # residuals that follow each other (the model is not the signal's exact shape) carry less
    # information than independent ones: widen by the lag-1 autocorrelation's effective sample size
    lag1 = float(np.dot(residual[:-1], residual[1:]) / np.dot(residual, residual))
    widen = math.sqrt((1 + lag1) / (1 - lag1)) if 0 < lag1 < 1 else 1.0
    return cycles, widen * float(math.sqrt(max(covariance[-1, -1], 0.0)))


def _refine(magnitude, freqs, k) -> float:
    if k <= 0 or k >= magnitude.size - 1:
        return float(freqs[k])
    a, b, c = np.log(magnitude[k - 1:k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return float(freqs[k] + shift * (freqs[1] - freqs[0]))


def _passes(signal, period) -> np.ndarray:
    """Sub-frame positions of the marker's passes (see the module docstring), longest regular run."""
    from scipy.signal import find_peaks

    centred = signal - signal.mean()
    skew = float((centred**3).mean())
    dips = -centred if skew < 0 else centred  # a dark line seen under half the time: a skewed signal
    spread = float(np.std(dips))
    peaks, _ = find_peaks(dips, distance=max(1, int(0.6 * period)), prominence=0.5 * spread)
    half = max(1, round(PASS_FIT_FRACTION * period / 2))
    refined = []
    for k in peaks:
        lo, hi = max(0, k - half), min(dips.size, k + half + 1)
        if hi - lo < 3:
            refined.append(float(k))
            continue
        x = np.arange(lo, hi, dtype=float)
        a, b, _ = np.polyfit(x - k, dips[lo:hi], 2)
        vertex = -b / (2 * a) if a < 0 else 0.0
        refined.append(float(k + vertex) if abs(vertex) <= half else float(k))
    refined = np.array(refined)
    if refined.size < 2:
        return refined
    # the longest run of passes about one period apart (a missed pass splits the run)
    regular = np.abs(np.diff(refined) / period - 1) < 0.4
    best, run_start, best_span = (0, 0), 0, 0
    for i, ok in enumerate([*regular, False]):
        if not ok:
            if i - run_start > best_span:
                best, best_span = (run_start, i), i - run_start
            run_start = i + 1
    return refined[best[0]:best[1] + 1] if best_span else refined[:1]
