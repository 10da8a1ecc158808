"""``Model.albedo`` against ``brdfx albedo`` and against known albedos."""

import numpy as np
import pytest

import brdfx


def cli_albedo(cli, model, sets, samples, strategy, seed):
    """``brdfx albedo`` over θ = 0, 20, …, 80 as an array of rows θ, ρ_rgb, stderr_rgb."""
    args = ["albedo", model, "--theta", "0:80:20", "--samples", str(samples)]
    args += ["--strategy", strategy, "--seed", str(seed)]
    for s in sets:
        args += ["--set", s]
    done = cli.run(*args)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.strip().splitlines()
    assert lines[0].startswith("theta_deg,albedo_r")
    return np.array([[float(x) for x in line.split(",")] for line in lines[1:]])


@pytest.mark.parametrize(
    "model_id, keywords, sets",
    [
        ("ggx", {"alpha": 0.3}, ["alpha=0.3"]),
        ("f416", {"n": 120}, ["n=120"]),
        ("oren_nayar", {}, []),
    ],
)
@pytest.mark.parametrize("strategy", ["uniform", "cosine", "brdf", "mis"])
def test_albedo_equals_the_cli(cli, model_id, keywords, sets, strategy):
    rows = cli_albedo(cli, model_id, sets, 512, strategy, 7)
    m = brdfx.Model(model_id, **keywords)
    mean, err = m.albedo(rows[:, 0], samples=512, strategy=strategy, seed=7, degrees=True)
    assert mean.shape == err.shape == (5, 3) and mean.dtype == np.float32
    # The CLI prints six decimals.
    np.testing.assert_allclose(mean, rows[:, 1:4], atol=5.1e-7, rtol=0)
    np.testing.assert_allclose(err, rows[:, 4:7], atol=5.1e-7, rtol=0)


def test_lambert_albedo_is_its_diffuse_colour():
    m = brdfx.Model("lambert", diffuse=(0.2, 0.5, 0.8))
    theta = np.radians([[0.0, 30.0], [60.0, 85.0]])
    mean, err = m.albedo(theta, strategy="cosine", samples=64)
    assert mean.shape == (2, 2, 3)
    np.testing.assert_allclose(mean, np.broadcast_to([0.2, 0.5, 0.8], (2, 2, 3)), rtol=1e-5)
    assert np.all(err < 1e-6)  # cosine sampling of a Lambertian has no variance
    mean, err = m.albedo(theta, strategy="uniform", samples=20000)
    assert np.all(np.abs(mean - [0.2, 0.5, 0.8]) < 5 * err + 1e-6)


def test_phi_broadcasts_and_a_seed_fixes_the_estimate():
    m = brdfx.Model("ashikhmin_shirley")
    a, _ = m.albedo(np.radians(40.0), np.radians([0.0, 45.0, 90.0]), samples=256, seed=1)
    assert a.shape == (3, 3)
    b, _ = m.albedo(np.radians(40.0), np.radians([0.0, 45.0, 90.0]), samples=256, seed=1)
    assert np.array_equal(a, b)
    c, _ = m.albedo(np.radians(40.0), np.radians([0.0, 45.0, 90.0]), samples=256, seed=2)
    assert not np.array_equal(a, c)


def test_albedo_arguments_checked():
    m = brdfx.Model("ggx")
    with pytest.raises(ValueError, match="unknown albedo strategy 'importance'"):
        m.albedo(0.5, strategy="importance")
    with pytest.raises(ValueError, match="samples = 1"):
        m.albedo(0.5, samples=1)
    with pytest.raises(ValueError, match=r"theta_v holds NaN at index \(1,\)"):
        m.albedo(np.array([0.1, np.nan]))
    # Below the horizon: zero, not NaN.
    mean, err = m.albedo(np.radians([95.0, 180.0]), samples=16)
    assert np.array_equal(mean, np.zeros((2, 3))) and np.all(np.isfinite(err))
