"""Spectral lines at known frequencies, and an amplitude spectrum for plots.

The line estimator fits the lines where they are, not on an FFT grid: a record of
T = 2 s at 1e-4 s has bins every 0.5 Hz, 1X at 10,000 rpm (166.67 Hz) falls a third of a
bin off it, and the largest Hann bin reads such a line 7 % low (the window's scalloping).
"""

import numpy as np


def line_phasors(x, dt, freqs):
    """Complex amplitudes A_k of the lines at the known frequencies freqs [Hz] in x, sampled
    every dt [s] from t = 0 at x[0]: a least-squares fit of
        x(t) = c + sum_k Re(A_k exp(2 pi i f_k t))
    with the mean c and all lines together, weighted by a Hann window. |A_k| is the line's
    amplitude (half its peak-to-peak, in x's units), angle(A_k) the phase of its cosine at
    x[0]. Exact, to rounding, for a record of these lines and an offset; a line outside freqs
    at Δf from f_k, of amplitude a, moves |A_k| by at most about a / (π (Δf T)³) (the Hann
    sidelobes; T = len(x) dt, Δf T ≥ 2). A frequency with less than one period in the record
    (f T < 1) or at or above Nyquist (f dt ≥ 0.5) gets NaN and stays out of the fit; two
    fitted frequencies closer than 1/T cannot be told apart and raise ValueError."""
    x = np.asarray(x, dtype=float)
    f = np.asarray(freqs, dtype=float)
    n = len(x)
    span = n * dt
    fit = (f * span >= 1.0) & (f * dt < 0.5)
    if np.any(np.diff(np.sort(f[fit])) * span < 1.0):
        raise ValueError(f"lines closer than 1/T = {1 / span:.3g} Hz: {sorted(f[fit])}")
    t = np.arange(n) * dt
    w = np.sqrt(np.hanning(n))
    phase = 2 * np.pi * np.outer(t, f[fit])
    basis = np.column_stack([np.ones(n), np.cos(phase), np.sin(phase)])
    coef = np.linalg.lstsq(basis * w[:, None], x * w, rcond=None)[0]
    k = int(np.count_nonzero(fit))
    out = np.full(len(f), np.nan, dtype=complex)
    out[fit] = coef[1:1 + k] - 1j * coef[1 + k:]  # a cos + b sin = Re((a - i b) e^{i w t})
    return out


def line_amplitude(x, dt, f):
    """Amplitude of the one line at f [Hz] in x sampled every dt [s] (line_phasors)."""
    return float(np.abs(line_phasors(x, dt, [f])[0]))


def amplitude_spectrum(x, dt):
    """One-sided amplitude spectrum of x about its mean (Hann window, amplitude-corrected),
    for plots: frequencies [Hz] on the 1/(len(x) dt) grid and amplitudes in x's units."""
    x = np.asarray(x, dtype=float)
    w = np.hanning(len(x))
    amp = 2.0 * np.abs(np.fft.rfft((x - np.mean(x)) * w)) / np.sum(w)
    return np.fft.rfftfreq(len(x), dt), amp
