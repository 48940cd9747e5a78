"""The spectral-line estimator (fmu_scripts/hgr/spectrum.py) on synthetic records of known
lines: 1X at 10,000 rpm (166.67 Hz) sampled at 1e-4 s over 2 s sits a third of a bin off
the 0.5 Hz FFT grid, where the largest Hann bin reads it 7 % low (the scalloping loss, in
closed form below). Fitted at the exact frequency the amplitude and phase are exact to
rounding (1e-9 asserted; 1e-13 reached); a line left out of the fit moves the result by
at most the Hann sidelobe bound a / (π δ (δ² − 1)), δ = Δf T.
"""

import math

import numpy as np
import pytest

from fmu_scripts.hgr.spectrum import amplitude_spectrum, line_amplitude, line_phasors

DT = 1e-4
T = np.arange(20_000) * DT  # 2 s: FFT bins every 0.5 Hz
F1X = 10_000 / 60  # 166.67 Hz, between bins
OFFSET = 4.5e-3  # the static deflection of gear 1 [m]


def cosine(amplitude, f, phase):
    return amplitude * np.cos(2 * np.pi * f * T + phase)


def test_line_between_bins_is_exact_where_the_largest_bin_is_7_percent_low():
    x = OFFSET + cosine(3.1e-4, F1X, 0.7)
    a = line_phasors(x, DT, [F1X])[0]
    assert abs(a) == pytest.approx(3.1e-4, rel=1e-9)
    assert np.angle(a) == pytest.approx(0.7, abs=1e-9)
    # The old estimate, the largest Hann bin within ±1 bin, shows the window's response a
    # third of a bin off its centre: sinc(1/3) / (1 − 1/9).
    f, amp = amplitude_spectrum(x, DT)
    k = int(np.argmin(np.abs(f - F1X)))
    scallop = math.sin(math.pi / 3) / (math.pi / 3) / (1 - 1 / 9)
    assert np.max(amp[k - 1:k + 2]) / 3.1e-4 == pytest.approx(scallop, rel=1e-4)
    assert scallop < 0.931


def test_known_lines_fitted_together_are_exact():
    # The paper case's lines: 1X, its ±32 Hz ripple sidebands (400 times smaller), gear 2's
    # rotation and the mesh frequency, all off the FFT grid, on an offset.
    lines = [(F1X, 3.1e-4, 0.7), (F1X - 32, 8e-7, -1.2), (F1X + 32, 7.7e-7, 2.5),
             (F1X * 17 / 60, 2.4e-5, 0.3), (17 * F1X, 2.3e-5, -2.0)]
    x = OFFSET + sum(cosine(a, f, p) for f, a, p in lines)
    fitted = line_phasors(x, DT, [f for f, _, _ in lines])
    for a, (f, amplitude, phase) in zip(fitted, lines):
        assert abs(a) == pytest.approx(amplitude, rel=1e-9), f
        assert np.angle(a) == pytest.approx(phase, abs=1e-9), f


@pytest.mark.parametrize("df", [2.3, 5.7, 10.1, 31.7])
def test_a_line_left_out_leaks_within_the_hann_sidelobe_bound(df):
    delta = df * T.size * DT
    bound = 1.0 / (math.pi * delta * (delta ** 2 - 1))  # relative to equal amplitudes
    for phase in np.linspace(0.0, math.pi, 5):
        x = OFFSET + cosine(3.1e-4, F1X, 0.7) + cosine(3.1e-4, F1X + df, phase)
        assert abs(line_amplitude(x, DT, F1X) / 3.1e-4 - 1) <= bound, (df, phase)


def test_frequencies_outside_the_record_are_nan_and_close_lines_refused():
    x = OFFSET + cosine(3.1e-4, F1X, 0.7)
    a = line_phasors(x, DT, [0.4, F1X, 5000.0, 6000.0])  # 0.4 Hz: less than a period in 2 s
    assert np.isnan(a[[0, 2, 3]]).all()
    assert abs(a[1]) == pytest.approx(3.1e-4, rel=1e-9)
    with pytest.raises(ValueError):
        line_phasors(x, DT, [F1X, F1X + 0.3])  # closer than 1/T = 0.5 Hz
