#!/usr/bin/python3
"""Statistics for the report, in NumPy only, so results do not depend on whether SciPy is
installed (tests/test_reproduce_report.cpp compares them with SciPy where it is):

- describe: n, median and quartiles (linear interpolation, h = (n - 1) p: R type 7, NumPy's
  default and summary.csv's), min, max, mean, sd;
- one-way ANOVA (the thesis' test, §3.4.3): F and its p from the F distribution;
- Mann–Whitney U (two-sided; normal approximation with tie and continuity correction, SciPy's
  method="asymptotic");
- Cliff's delta, P(X > Y) − P(X < Y) (= the rank-biserial correlation 2U/(nm) − 1), with
  Romano et al.'s magnitude labels;
- bootstrap_ci: a percentile bootstrap interval from a fixed seed (COMPARE.md).
"""
import math

import numpy as np


def clean(values):
    a = np.asarray(values, dtype=float)
    return a[~np.isnan(a)]


def describe(values):
    a = clean(values)
    if a.size == 0:
        return {"n": 0}
    q1, med, q3 = np.percentile(a, [25, 50, 75])
    return {
        "n": int(a.size),
        "median": float(med),
        "q1": float(q1),
        "q3": float(q3),
        "min": float(a.min()),
        "max": float(a.max()),
        "mean": float(a.mean()),
        "sd": float(a.std(ddof=1)) if a.size > 1 else math.nan,
    }


def _betacf(a, b, x):
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 1000):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    """Regularized incomplete beta I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def f_sf(f, d1, d2):
    """P(F > f) for the F distribution with (d1, d2) degrees of freedom."""
    if math.isnan(f):
        return math.nan
    if math.isinf(f):
        return 0.0
    if f <= 0:
        return 1.0
    return betainc(d2 / 2.0, d1 / 2.0, d2 / (d2 + d1 * f))


def anova(groups):
    """One-way ANOVA over groups (NaNs dropped): {"F", "p", "df"} or None if undefined."""
    gs = [clean(g) for g in groups]
    gs = [g for g in gs if g.size > 0]
    k = len(gs)
    n = sum(g.size for g in gs)
    if k < 2 or n <= k:
        return None
    grand = np.concatenate(gs).mean()
    ssb = sum(g.size * (g.mean() - grand) ** 2 for g in gs)
    ssw = sum(((g - g.mean()) ** 2).sum() for g in gs)
    d1, d2 = k - 1, n - k
    if ssw == 0:
        f = math.inf if ssb > 0 else math.nan
    else:
        f = (ssb / d1) / (ssw / d2)
    return {"F": float(f), "p": f_sf(f, d1, d2), "df": (d1, d2)}


def rankdata(a):
    """Average ranks (1-based), ties sharing their mean rank."""
    order = np.argsort(a, kind="mergesort")
    ranks = np.empty(a.size, dtype=float)
    sorted_a = a[order]
    i = 0
    while i < a.size:
        j = i
        while j + 1 < a.size and sorted_a[j + 1] == sorted_a[i]:
            j += 1
        ranks[order[i : j + 1]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return ranks


def mann_whitney(x, y):
    """Two-sided Mann–Whitney U of x against y: {"U" (x's), "p"} or None if a side is empty."""
    x, y = clean(x), clean(y)
    n1, n2 = x.size, y.size
    if n1 == 0 or n2 == 0:
        return None
    both = np.concatenate([x, y])
    ranks = rankdata(both)
    u1 = ranks[:n1].sum() - n1 * (n1 + 1) / 2.0
    n = n1 + n2
    _, counts = np.unique(both, return_counts=True)
    tie = (counts ** 3 - counts).sum()
    var = n1 * n2 / 12.0 * ((n + 1) - tie / (n * (n - 1))) if n > 1 else 0.0
    if var <= 0:
        return {"U": float(u1), "p": 1.0}
    z = (abs(u1 - n1 * n2 / 2.0) - 0.5) / math.sqrt(var)
    p = math.erfc(max(z, 0.0) / math.sqrt(2.0))
    return {"U": float(u1), "p": min(1.0, p)}


def cliffs_delta(x, y):
    """P(X > Y) − P(X < Y) over all pairs, or NaN if a side is empty."""
    x, y = clean(x), clean(y)
    if x.size == 0 or y.size == 0:
        return math.nan
    gt = (x[:, None] > y[None, :]).sum()
    lt = (x[:, None] < y[None, :]).sum()
    return float(gt - lt) / (x.size * y.size)


def delta_magnitude(d):
    if math.isnan(d):
        return ""
    d = abs(d)
    return "negligible" if d < 0.147 else "small" if d < 0.33 else "medium" if d < 0.474 else "large"


# Bootstrap intervals (COMPARE.md, scripts/plots/compare_planners.py): the percentile method
# (Efron & Tibshirani 1993, §13.3) over BOOTSTRAP_RESAMPLES resamples drawn by NumPy's PCG64
# from BOOTSTRAP_SEED, a fresh generator per interval, so an interval depends only on its data,
# not on which other intervals were computed before it. 10,000 resamples put the Monte-Carlo
# error of a 2.5 % quantile well under the interval's width for the 30 trials per variant of
# scenarios/compare-your-planner.yaml; the seed is arbitrary (the thesis' year) and fixed.
BOOTSTRAP_SEED = 2014
BOOTSTRAP_RESAMPLES = 10000


def bootstrap_ci(values, statistic=np.mean, level=0.95, resamples=BOOTSTRAP_RESAMPLES, seed=BOOTSTRAP_SEED):
    """Percentile bootstrap interval (lo, hi) of statistic over values (NaNs dropped), or
    (nan, nan) without values. statistic takes an array and axis=1 (np.mean, np.median)."""
    a = clean(values)
    if a.size == 0:
        return math.nan, math.nan
    rng = np.random.Generator(np.random.PCG64(seed))
    stats = np.empty(resamples)
    chunk = max(1, 2_000_000 // a.size)  # bounded memory for long runs
    for start in range(0, resamples, chunk):
        k = min(chunk, resamples - start)
        stats[start : start + k] = statistic(a[rng.integers(0, a.size, size=(k, a.size))], axis=1)
    tail = 100.0 * (1.0 - level) / 2.0
    lo, hi = np.percentile(stats, [tail, 100.0 - tail])
    return float(lo), float(hi)
