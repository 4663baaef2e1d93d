"""Interpolated SDF (eq. 2) and the shaping functions of Property 1 (eq. 6)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ccdrake.errors import SettingsError
from ccdrake.geometry import ConvexObject, ExponentialShaping, LinearShaping, interpolated_sdf
from problems import box




@pytest.mark.parametrize("shaping", [ExponentialShaping(15.0), ExponentialShaping(40.0), LinearShaping()])
def test_property1(shaping):
    s = np.linspace(-1, 1, 2001)
    f = shaping.value(s)
    assert shaping.value(np.array(0.0)) == 0.0
    assert np.all(np.diff(f) >= 0)
    assert np.all(np.diff(f, 2) >= -1e-12 * np.abs(f).max())  # convex (relative to rounding)
    fd = (shaping.value(s + 1e-7) - shaping.value(s - 1e-7)) / 2e-7
    np.testing.assert_allclose(shaping.derivative(s), fd, rtol=1e-5, atol=1e-8)


def test_exponential_is_finite_for_any_input():
    f = ExponentialShaping(40.0)
    s = np.array([-1e300, -1e3, 0.0, 1e3, 1e300])
    assert np.all(np.isfinite(f.value(s[:-1]))) and np.all(np.isfinite(f.derivative(s)))
    # Above the cap the continuation is the tangent line: still increasing and C^1.
    z = np.array([f.cap / f.eta - 1e-9, f.cap / f.eta + 1e-9])
    assert np.diff(f.value(z))[0] > 0
    np.testing.assert_allclose(*f.derivative(z), rtol=1e-6)
    with pytest.raises(SettingsError, match="eta"):
        ExponentialShaping(0.0)


def test_threshold_makes_endpoints_exact():
    f = ExponentialShaping(20.0)
    d_hat = 0.01
    v1, v2 = box([0, 0, 0], [1, 1, 1]), box([0.8, 0, 0], [2, 1, 1])
    x = np.random.default_rng(0).uniform(-1, 3, size=(5000, 3))
    for alpha, v in ((0.0, v1), (1.0, v2)):
        val, _ = interpolated_sdf(v1, v2, alpha, x, f)
        np.testing.assert_array_equal(val >= f.threshold(d_hat), v.signed_distance(x) >= d_hat)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.floats(0, 1), st.sampled_from([5.0, 20.0, 60.0]))
def test_proposition1_containment_and_convexity(seed, alpha, eta):
    rng = np.random.default_rng(seed)
    c = rng.normal(size=3) * 0.2
    v1 = ConvexObject.from_points(rng.normal(size=(15, 3)) * 0.3)
    v2 = ConvexObject.from_points(c + rng.normal(size=(15, 3)) * 0.3)
    f = ExponentialShaping(eta)
    x = rng.uniform(-1.2, 1.2, size=(4000, 3))
    val, _ = interpolated_sdf(v1, v2, alpha, x, f)
    s1, s2 = v1.signed_distance(x), v2.signed_distance(x)
    if not np.any((s1 <= 0) & (s2 <= 0)):
        return  # not intersecting: Proposition 1 does not apply
    occ = val <= 0
    assert np.all(occ[(s1 <= 0) & (s2 <= 0)])  # v1 ∩ v2 ⊆ v^alpha
    assert np.all((s1 <= 1e-12) | (s2 <= 1e-12) | ~occ)  # v^alpha ⊆ v1 ∪ v2
    # Convexity of the occupied set: midpoints of occupied pairs are occupied.
    idx = np.flatnonzero(occ)
    if idx.size > 2:
        a, b = rng.choice(idx, size=(2, 300))
        mid_val, _ = interpolated_sdf(v1, v2, alpha, 0.5 * (x[a] + x[b]), f)
        assert np.all(mid_val <= 1e-12)


def test_gradient_finite_difference():
    rng = np.random.default_rng(5)
    v1, v2 = box([0, 0, 0], [1, 1, 1]), box([0.5, 0.2, 0.1], [1.7, 0.9, 0.8])
    x = rng.uniform(-0.5, 2, size=(300, 3))
    f = ExponentialShaping(15.0)
    _, g = interpolated_sdf(v1, v2, 0.37, x, f)
    h = 1e-6
    fd = np.stack([(interpolated_sdf(v1, v2, 0.37, x + h * e, f)[0]
                    - interpolated_sdf(v1, v2, 0.37, x - h * e, f)[0]) / (2 * h) for e in np.eye(3)], 1)
    scale = np.linalg.norm(fd, axis=1)
    err = np.linalg.norm(fd - g, axis=1)
    ok = err < 1e-3 * scale  # kinks (face ties inside, medial axes) excluded
    assert ok.mean() > 0.8
    assert np.median(err / scale) < 1e-6


def test_alpha_out_of_range():
    b = box([0, 0, 0], [1, 1, 1])
    with pytest.raises(SettingsError, match="alpha"):
        interpolated_sdf(b, b, 1.5, np.zeros((1, 3)))
