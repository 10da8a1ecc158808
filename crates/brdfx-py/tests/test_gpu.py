"""The GPU from Python: ``read_brdf``, ``Model.eval(gpu=True)`` and ``render(gpu=True)``,
against the CLI. Skipped only where no adapter exists and ``BRDFX_REQUIRE_GPU`` does not demand
one (set, non-empty and not ``0``: ``_native.gpu_required``, the Rust tests' own rule)."""

import numpy as np
import pytest

import brdfx

from conftest import small_sphere
from test_render import read_pfm

BRDF_TEXT = """analytic
::begin parameters
float shine 1 200 40
color tint 0.9 0.6 0.3
bool mirror 0
::end parameters
::begin shader
vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)
{
    vec3 H = normalize(L + V);
    float s = pow(max(dot(N, H), 0.0), shine);
    return tint / 3.14159265 + vec3(mirror ? 0.0 : s);
}
::end shader
"""


@pytest.fixture(scope="module")
def gpu():
    """Skips the module when there is no adapter, unless ``BRDFX_REQUIRE_GPU`` demands one."""
    try:
        brdfx.Model("lambert").eval([0, 0, 1], [0, 0, 1], gpu=True)
    except RuntimeError as e:
        if brdfx._native.gpu_required():
            raise
        pytest.skip(f"no GPU: {e}")


@pytest.mark.parametrize(
    "value, required", [(None, False), ("", False), ("0", False), ("1", True), ("yes", True)]
)
def test_require_gpu_reads_as_in_rust(monkeypatch, value, required):
    if value is None:
        monkeypatch.delenv("BRDFX_REQUIRE_GPU", raising=False)
    else:
        monkeypatch.setenv("BRDFX_REQUIRE_GPU", value)
    assert brdfx._native.gpu_required() is required


@pytest.fixture
def brdf_file(tmp_path):
    path = tmp_path / "toy.brdf"
    path.write_text(BRDF_TEXT)
    return path


def test_read_brdf_needs_no_gpu(brdf_file):
    f = brdfx.read_brdf(brdf_file)
    assert f.params == {"shine": 40.0, "tint": pytest.approx((0.9, 0.6, 0.3)), "mirror": False}
    assert "pow(" in f.shader and f.warnings == []
    assert f.with_(shine=100).params["shine"] == 100.0
    with pytest.raises(ValueError, match="shine"):
        f.with_(shine=1e6)
    assert "toy.brdf" in repr(f) and f.path.endswith("toy.brdf")


def test_brdf_file_evaluates_as_the_cli(cli, gpu, brdf_file):
    f = brdfx.read_brdf(brdf_file).with_(shine=80)
    pairs = [("30,0", "30,180"), ("10,20", "50,200"), ("70,90", "5,0")]
    for light, view in pairs:
        expected = cli.eval_json(str(brdf_file), ["shine=80"], light, view)["f_gpu"]
        tl, pl = np.radians([float(x) for x in light.split(",")])
        tv, pv = np.radians([float(x) for x in view.split(",")])
        sph = lambda t, p: [np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)]
        value = f.eval(np.array(sph(tl, pl)), np.array(sph(tv, pv)))
        np.testing.assert_allclose(value, expected, rtol=1e-5, atol=1e-7)
    # Broadcasting, and zero below the horizon.
    l = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    out = f.eval(l, [0.0, 0.6, 0.8])
    assert out.shape == (2, 3) and out.dtype == np.float32
    assert np.all(out[0] > 0) and np.array_equal(out[1], np.zeros(3))


def test_builtin_models_on_the_gpu_match_the_cpu(gpu):
    rng = np.random.default_rng(9)
    l = rng.normal(size=(500, 3))
    v = rng.normal(size=(500, 3))
    l[:, 2], v[:, 2] = np.abs(l[:, 2]), np.abs(v[:, 2])
    for model in [brdfx.Model("ggx", alpha=0.4), brdfx.Model("f416", n=300)]:
        np.testing.assert_allclose(model.eval(l, v, gpu=True), model.eval(l, v), rtol=2e-3, atol=1e-5)


def test_render_on_the_gpu_equals_the_cli(cli, gpu, tmp_path):
    scene = small_sphere(tmp_path, 64, 48)
    out = tmp_path / "gpu.pfm"
    done = cli.run("render", str(scene), "--gpu", "-o", str(out))
    assert done.returncode == 0, done.stderr
    image = brdfx.render(scene, gpu=True)
    assert image.shape == (48, 64, 3) and image.max() > 0
    np.testing.assert_allclose(image, read_pfm(out), rtol=1e-5, atol=1e-6)
    # And close to the CPU renderer's.
    cpu = brdfx.render(scene)
    assert np.abs(image - cpu).mean() < 0.01 * cpu.mean()


def test_a_brdf_file_as_the_material(gpu, brdf_file, tmp_path):
    scene = small_sphere(tmp_path, 32, 32)
    image = brdfx.render(scene, material=brdfx.read_brdf(brdf_file))
    assert image.shape == (32, 32, 3) and np.isfinite(image).all() and image.max() > 0


def test_bad_brdf_files(tmp_path):
    with pytest.raises(OSError, match="missing.brdf"):
        brdfx.read_brdf(tmp_path / "missing.brdf")
    bad = tmp_path / "bad.brdf"
    bad.write_text("analytic\n::begin parameters\nfloat x 2 1 0\n::end parameters\n")
    with pytest.raises(ValueError, match="bad.brdf"):
        brdfx.read_brdf(bad)
