"""entrain.fits against numpy on synthetic data of known coefficients."""
import math

import numpy as np
import pytest

from entrain import fits


def test_linear_fit_recovers_a_line_and_agrees_with_polyfit():
    rng = np.random.default_rng(3)
    x = np.linspace(0, 500, 11)
    y = 0.14 + 0.0021 * x + rng.normal(0, 0.01, len(x))
    f = fits.linear_fit(x, y)
    slope, intercept = np.polyfit(x, y, 1)
    assert f["slope"] == pytest.approx(slope, rel=1e-12)
    assert f["intercept"] == pytest.approx(intercept, rel=1e-12)
    assert f["slope"] == pytest.approx(0.0021, abs=1e-4)
    residual = y - (intercept + slope * x)
    assert f["r2"] == pytest.approx(1 - (residual ** 2).sum() / ((y - y.mean()) ** 2).sum())
    assert f["maxResidual"] == pytest.approx(np.abs(residual).max())


def test_linear_fit_of_an_exact_line():
    f = fits.linear_fit([1, 2, 3], [3, 5, 7])
    assert (f["intercept"], f["slope"], f["r2"]) == pytest.approx((1, 2, 1))


def test_linear_fit_needs_two_distinct_x():
    assert fits.linear_fit([1], [2]) is None
    assert fits.linear_fit([2, 2, 2], [1, 2, 3]) is None


def test_least_squares_recovers_known_coefficients():
    x = np.linspace(0, 1, 20)
    columns = np.column_stack([np.ones_like(x), x, x ** 2])
    c, sse = fits.least_squares(columns, 1 - 2 * x + 3 * x ** 2)
    assert c == pytest.approx([1, -2, 3])
    assert sse == pytest.approx(0, abs=1e-20)


def test_least_squares_refuses_dependent_columns():
    x = np.arange(5.0)
    assert fits.least_squares(np.column_stack([x, 2 * x]), x) is None


@pytest.mark.parametrize("xc", [5.0, 3.5])
def test_plateau_fit_finds_the_break(xc):
    ct = [1, 2, 3, 4, 5, 6, 8, 10]
    f = fits.plateau_fit(ct, [0.1 + 0.03 * min(x, xc) for x in ct])
    assert f["breakpoint"] == pytest.approx(xc, abs=0.03)
    assert f["slope"] == pytest.approx(0.03, abs=1e-3)
    assert f["plateau"] == pytest.approx(0.1 + 0.03 * xc, abs=1e-3)


def test_two_slope_fit_finds_both_slopes():
    ct = [1, 2, 3, 4, 5, 6, 8, 10]
    f = fits.two_slope_fit(ct, [0.1 + 0.09 * min(x, 4.5) + 0.02 * max(x - 4.5, 0) for x in ct])
    assert f["breakpoint"] == pytest.approx(4.5, abs=1e-3)
    assert f["slope"] == pytest.approx(0.09, abs=1e-4)
    assert f["slopeBeyond"] == pytest.approx(0.02, abs=1e-4)
    assert f["rmsResidual"] == pytest.approx(0, abs=1e-4)
    # each slope rests on at least two points: a break near the end is held back
    assert fits.two_slope_fit(ct, [0.1 + 0.03 * min(x, 9) for x in ct])["breakpoint"] <= 6
    assert fits.two_slope_fit([1, 2, 3, 4], [1, 2, 3, 4]) is None


def test_exponential_fit_recovers_amplitude_and_decay():
    u = np.linspace(0.15, 0.4, 6)
    t = 0.01 * math.exp(0.1234 / 0.05) * np.exp(-u / 0.05)
    f = fits.exponential_fit(u, t)
    assert f["decayVelocity"] == pytest.approx(0.05, rel=1e-9)
    assert f["amplitude"] == pytest.approx(0.01 * math.exp(0.1234 / 0.05), rel=1e-9)
    assert fits.exponential_fit([0.1, 0.2], [1.0, 2.0]) is None  # rising: not a decline
