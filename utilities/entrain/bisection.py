"""The threshold search's logic, apart from any solver: a bracket [lower, upper] of u* without
and with entrainment, narrowed by rounds of trials spread evenly inside it, until it is no wider
than the tolerance. The trials are a function, so that tests give one with a known threshold."""


class BracketError(Exception):
    """A bound on the wrong side of the threshold; the message says which (runStudy moves the
    bracket when it reads 'at the lower bound' or 'at the upper bound')."""


def interior_points(lower, upper, n):
    """n friction velocities spread evenly inside (lower, upper), the ends left out."""
    return [lower + (upper - lower) * (k + 1) / (n + 1) for k in range(n)]


def narrowed(lower, upper, rows):
    """The bracket after some trials: upper falls to the lowest u* with entrainment, lower rises
    to the highest u* without it below that upper. Also the u* without entrainment above the new
    upper (a response that is not monotonic within the window)."""
    upper = min([upper] + [r["uStar"] for r in rows if r["entrained"]])
    lower = max([lower] + [r["uStar"] for r in rows if not r["entrained"] and r["uStar"] < upper])
    inverted = sorted(r["uStar"] for r in rows if not r["entrained"] and r["uStar"] > upper)
    return lower, upper, inverted


def search(trials, lower, upper, tolerance, per_round, note=lambda message: None, window=None):
    """Bisection by rounds of `per_round` trials. trials(list of u*) returns one dict per u* with
    at least uStar and entrained (a count). Returns (threshold, lower, upper, rows): the middle of
    the final bracket, the bracket, and every trial's row in the order run."""
    if not (lower < upper and tolerance > 0 and per_round >= 1):
        raise ValueError("need lower < upper, tolerance > 0 and at least one trial per round")
    rows = list(trials([lower, upper]))
    if rows[0]["entrained"]:
        raise BracketError("grains take off at the lower bound %g m/s: lower it" % lower)
    if not rows[1]["entrained"]:
        raise BracketError("no grain takes off at the upper bound %g m/s%s: raise it or lengthen "
                           "endTime" % (upper, "" if window is None else " within %g s" % window))
    lo, hi = lower, upper
    while hi - lo > tolerance * (1 + 1e-9):  # (a bracket of exactly the tolerance is done)
        rows += trials(interior_points(lo, hi, per_round))
        lo, hi, inverted = narrowed(lo, hi, rows)
        if inverted:
            note("note: no take-off at u* = %s above a u* with take-off (%g): the response is "
                 "not monotonic at this window" % (inverted, hi))
        note("bracket now [%.5f, %.5f] m/s" % (lo, hi))
    return 0.5 * (lo + hi), lo, hi, rows
