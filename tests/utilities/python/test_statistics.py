"""entrain.statistics: spreads of known values, the seeded parametric bootstrap on a known
distribution, and likelihood intervals of a known profile."""
import numpy as np
import pytest

from entrain import statistics


def test_mean_sd_sem_of_known_values():
    mean, sd, sem = statistics.mean_sd_sem([2, 4, 4, 4, 5, 5, 7, 9])
    assert mean == 5
    assert sd == pytest.approx(np.std([2, 4, 4, 4, 5, 5, 7, 9], ddof=1))
    assert sem == pytest.approx(sd / np.sqrt(8))
    assert statistics.mean_sd_sem([3.0]) == (3.0, None, None)
    assert statistics.mean_sd_sem([]) == (None, None, None)
    assert statistics.spread([1.0, None, 3.0]) == (2.0, pytest.approx(np.sqrt(2)), 2)


def normal_sample(rng):
    return rng.normal(10.0, 2.0, 25)


def test_bootstrap_of_the_mean_has_the_known_standard_error():
    means = statistics.parametric_bootstrap(normal_sample, np.mean, 4000, seed=7)
    assert len(means) == 4000
    assert means.mean() == pytest.approx(10.0, abs=0.03)
    # the mean of 25 draws of sd 2 scatters by 2/5
    assert means.std(ddof=1) == pytest.approx(0.4, rel=0.05)
    # and its 95 % quantile lies 1.645 standard errors above the mean
    assert np.quantile(means, 0.95) == pytest.approx(10 + 1.645 * 0.4, abs=0.05)


def test_bootstrap_is_repeatable_by_its_seed():
    a = statistics.parametric_bootstrap(normal_sample, np.mean, 50, seed=1)
    b = statistics.parametric_bootstrap(normal_sample, np.mean, 50, seed=1)
    c = statistics.parametric_bootstrap(normal_sample, np.mean, 50, seed=2)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_calibrated_drop_keeps_the_chi_squared_floor():
    assert statistics.calibrated_drop(np.array([]), 0.95, 1.92) == 1.92
    assert statistics.calibrated_drop(np.linspace(0, 0.6, 101), 0.68, 0.5) == 0.5
    assert statistics.calibrated_drop(np.linspace(0, 10, 101), 0.95, 1.92) == pytest.approx(9.5)


def test_likelihood_interval_of_a_gaussian_profile():
    x = np.linspace(0, 2, 2001)
    profile = -0.5 * ((x - 1.2) / 0.1) ** 2
    assert statistics.likelihood_interval(x, profile, 0.5) == pytest.approx((1.1, 1.3), abs=2e-3)
    assert statistics.likelihood_interval(x, profile, 1.92) == \
        pytest.approx((1.2 - 0.196, 1.2 + 0.196), abs=2e-3)


def test_flat_top_index_takes_the_middle():
    assert statistics.flat_top_index([0, 1, 3, 3, 3, 1]) == 3
    assert statistics.flat_top_index([5, 1, 0]) == 0
