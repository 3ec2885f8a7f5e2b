"""Least-squares fits of the studies' tables (numpy.polyfit and numpy.linalg.lstsq): a line, a
rise that stops (a broken stick), a broken line with two slopes, an exponential decline."""
import math

import numpy as np


def linear_fit(x, y):
    """y = a + b x: intercept, slope, R^2 and the largest residual; None for fewer than two
    distinct x."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 2 or np.ptp(x) == 0:
        return None
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (intercept + slope * x)
    syy = float(((y - y.mean()) ** 2).sum())
    sse = float((residual ** 2).sum())
    return dict(intercept=float(intercept), slope=float(slope),
                r2=1 - sse / syy if syy > 0 else 1.0, maxResidual=float(np.abs(residual).max()))


def least_squares(columns, y):
    """Coefficients c minimising |A c - y|^2 for the matrix A of `columns` (one row per point),
    and the sum of squared residuals; None when the columns are dependent."""
    a, y = np.asarray(columns, float), np.asarray(y, float)
    c, _, rank, _ = np.linalg.lstsq(a, y, rcond=None)
    if rank < a.shape[1]:
        return None
    return c, float(((a @ c - y) ** 2).sum())


def plateau_fit(x, y):
    """Broken stick y = a + b min(x, xc): where y stops rising (xc), by least squares over xc on
    a fine grid between the second and the second-to-last x. None for fewer than four points."""
    if len(x) < 4:
        return None
    x, y = np.asarray(x, float), np.asarray(y, float)
    xs = np.sort(x)
    best = None
    for xc in np.linspace(xs[1], xs[-2], 401):
        f = least_squares(np.column_stack([np.ones_like(x), np.minimum(x, xc)]), y)
        if f is not None and (best is None or f[1] < best[0] - 1e-15):
            best = (f[1], xc, f[0])
    if best is None:
        return None
    sse, xc, (a, b) = best
    return dict(breakpoint=float(xc), intercept=float(a), slope=float(b),
                plateau=float(a + b * xc), rmsResidual=math.sqrt(sse / len(x)))


def two_slope_fit(x, y):
    """Continuous broken line y = a + b1 min(x, xc) + b2 max(x - xc, 0): how fast y still rises
    beyond xc (b2 = 0 is the plateau). xc by least squares on a grid from the second x to the
    third-to-last, so that each slope rests on at least two points, then on a finer grid around
    the best. None for fewer than five points."""
    if len(x) < 5:
        return None
    x, y = np.asarray(x, float), np.asarray(y, float)
    xs = np.sort(x)
    best = None
    lo, hi, steps = xs[1], xs[-3], 400
    for _ in range(2):
        for xc in np.linspace(lo, hi, steps + 1):
            f = least_squares(np.column_stack([np.ones_like(x), np.minimum(x, xc),
                                               np.maximum(x - xc, 0.0)]), y)
            if f is not None and (best is None or f[1] < best[0] - 1e-15):
                best = (f[1], xc, f[0])
        if best is None:
            return None
        h = (hi - lo) / steps
        lo, hi = max(xs[1], best[1] - h), min(xs[-3], best[1] + h)
    sse, xc, (a, b1, b2) = best
    return dict(breakpoint=float(xc), intercept=float(a), slope=float(b1),
                slopeBeyond=float(b2), valueAtBreak=float(a + b1 * xc),
                rmsResidual=math.sqrt(sse / len(x)))


def exponential_fit(u, t):
    """t = A exp(-u / U) by least squares on ln t: A [s], U [m/s]; None unless t declines."""
    if len(u) < 2:
        return None
    f = linear_fit(u, np.log(np.asarray(t, float)))
    if f is None or f["slope"] >= 0:
        return None
    return dict(amplitude=math.exp(f["intercept"]), decayVelocity=-1 / f["slope"],
                r2Log=f["r2"])
