"""The paper's lobes against an independent NumPy implementation of their formulas."""

import math

import numpy as np

import brdfx

# x* of f_416: (1 − x/16)^16 − (1 − x/4)^4 = 1/128, solved by bisection in Python (the same
# value brdfx-core's join tests hold): 0.330073752796608.
X_STAR = 0.330073752796608


def f_a(c, n, a):
    return np.maximum(0.0, 1.0 - (n / a) * (1.0 - np.minimum(c, 1.0))) ** a


def test_join_x_solved_independently():
    lo, hi = 0.0, 4.0 * 0.5
    gap = lambda x: (1 - x / 16) ** 16 - (1 - x / 4) ** 4 - 1 / 128  # noqa: E731
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) < 0 else (lo, mid)
    assert abs(lo - X_STAR) < 1e-12


def test_f_a_matches_the_formula():
    c = np.linspace(0.5, 1.0, 101)
    for a in (2, 4, 8, 16, 32, 64):
        np.testing.assert_allclose(brdfx.lobes.f_a(c, 120.0, a), f_a(c, 120.0, a), rtol=1e-12, atol=1e-300)


def test_f416_matches_the_formula_away_from_the_join():
    n = np.array([[16.0], [120.0], [1000.0]])
    c = np.linspace(0.9, 1.0, 2001)
    x = n * (1 - c)
    expected = np.where(x <= X_STAR, f_a(c, n, 4), f_a(c, n, 16))
    got = brdfx.lobes.f416(c, n)
    assert got.shape == (3, 2001) and got.dtype == np.float64
    away = np.abs(x - X_STAR) > 1e-4
    np.testing.assert_allclose(got[away], expected[away], rtol=1e-12)
    # Across the join the two pieces differ by δ = 1/128 at most.
    assert np.max(np.abs(got - expected)) <= 1 / 128 + 1e-6


def test_merge_and_lim():
    n = np.array([1.0, 8.0, 120.0, 1000.0])
    np.testing.assert_allclose(brdfx.lobes.merge_angle(n), np.arccos((n - X_STAR) / n), rtol=1e-12)
    # The paper's approximation stays within 2e-4 relative of the exact join (join.rs tests).
    approx = brdfx.lobes.merge_angle(n, join="chebyshev")
    assert np.all(np.abs(approx - brdfx.lobes.merge_angle(n)) < 0.05)
    lim = brdfx.lobes.lim([4.0, 8.0, 16.0, 120.0])
    assert math.isnan(lim[0]) and math.isnan(lim[1])
    np.testing.assert_allclose(lim[2:], np.arccos((np.array([16.0, 120.0]) - 16) / [16.0, 120.0]), rtol=1e-12)


def test_f416_model_uses_the_lobe():
    # At N·H = c with diffuse 0, specular 1, the model f416 is the bare lobe.
    m = brdfx.Model("f416", n=120)
    gamma = np.radians(np.linspace(0, 10, 50))
    # Light and view symmetric about the normal in the x-z plane: H = N rotated by... the
    # half vector of (θ, 0) and (θ, 180) is the normal, so tilt both by γ instead.
    theta = 40.0
    l = np.stack([np.sin(np.radians(theta) + gamma), 0 * gamma, np.cos(np.radians(theta) + gamma)], -1)
    v = np.stack([-np.sin(np.radians(theta) - gamma), 0 * gamma, np.cos(np.radians(theta) - gamma)], -1)
    f = m.eval(l, v)[:, 0]
    np.testing.assert_allclose(f, brdfx.lobes.f416(np.cos(gamma), 120.0), rtol=2e-4, atol=1e-6)
