"""Statistics of the studies: means and spreads of a run's events and of a variant's seeds, the
parametric bootstrap, and intervals where a profile log-likelihood stays near its maximum."""
import numpy as np


def mean(values):
    return float(np.mean(list(values)))


def sd(values):
    """The sample standard deviation (n - 1 in the denominator)."""
    return float(np.std(list(values), ddof=1))


def median(values):
    return float(np.median(list(values)))


def mean_sd_sem(values):
    """Mean, sample standard deviation and standard error (None where too few values)."""
    v = np.asarray([x for x in values if x is not None], float)
    if len(v) == 0:
        return None, None, None
    mean = float(v.mean())
    if len(v) < 2:
        return mean, None, None
    sd = float(v.std(ddof=1))
    return mean, sd, sd / np.sqrt(len(v))


def spread(values):
    """Mean, standard deviation (None for one value) and count of the values that are not None."""
    v = [x for x in values if x is not None]
    mean, sd, _ = mean_sd_sem(v)
    return mean, sd, len(v)


def parametric_bootstrap(draw, statistic, resamples, seed=1):
    """The statistic on `resamples` data sets drawn from a fitted model: draw(rng) makes one data
    set, statistic(data) reduces it to a number. Seeded, so that a run repeats its numbers."""
    rng = np.random.default_rng(seed)
    return np.array([statistic(draw(rng)) for _ in range(resamples)], float)


def calibrated_drop(ratios, level, floor):
    """The drop of the log-likelihood that a `level` interval needs: the level's quantile of the
    bootstrap's likelihood ratios, but not less than the chi-squared limit `floor` (0.5 for 68 %,
    1.92 for 95 %), which holds when there are many trials."""
    if len(ratios) == 0:
        return floor
    return max(floor, float(np.quantile(ratios, level)))


def likelihood_interval(xs, profile, drop):
    """Where the profile log-likelihood stays within `drop` of its maximum (grid resolution)."""
    xs, profile = np.asarray(xs), np.asarray(profile)
    inside = xs[profile >= profile.max() - drop]
    return float(inside.min()), float(inside.max())


def flat_top_index(profile):
    """The index of the maximum; of the middle of a flat top (trials that a step separates
    leave the centre free anywhere between the last miss and the first take-off)."""
    profile = np.asarray(profile)
    top = np.flatnonzero(profile >= profile.max() - 1e-9)
    return int(top[len(top) // 2])
