"""MERL data from Python: ``tabulate``, ``read_merl`` and ``fit``, against the CLI."""

import json

import numpy as np
import pytest

import brdfx

from conftest import small_sphere
from test_render import read_pfm

MERL_BYTES = 34_992_012


@pytest.fixture(scope="module")
def lambert_file(tmp_path_factory):
    """A Lambertian of albedo (0.2, 0.4, 0.6) tabulated into the MERL grid by Python."""
    path = tmp_path_factory.mktemp("merl") / "lambert.binary"
    unmeasured = brdfx.tabulate(brdfx.Model("lambert", diffuse=(0.2, 0.4, 0.6)), path)
    assert unmeasured >= 0
    assert path.stat().st_size == MERL_BYTES
    return path


def test_tabulate_writes_what_the_cli_writes(cli, lambert_file, tmp_path):
    out = tmp_path / "cli.binary"
    done = cli.run("tabulate", "lambert", "--set", "diffuse=0.2,0.4,0.6", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert out.read_bytes() == lambert_file.read_bytes()


def test_read_merl_evaluates_as_the_cli(cli, lambert_file):
    data = brdfx.read_merl(lambert_file)
    assert data.id == "merl" and data.name == "lambert" and data.params == {}
    assert "lambert.binary" in repr(data)
    for light, view in [("30,0", "45,180"), ("10,20", "70,100"), ("60,90", "5,0")]:
        expected = cli.eval_json(str(lambert_file), [], light, view)["f"]
        tl, pl = (float(x) for x in light.split(","))
        tv, pv = (float(x) for x in view.split(","))
        f = data.eval_angles(tl, pl, tv, pv, degrees=True)
        assert np.array_equal(f, np.float32(expected)), (light, view, f, expected)
    f = data.eval_angles(np.radians(30), 0, np.radians(45), np.pi)
    np.testing.assert_allclose(f, np.array([0.2, 0.4, 0.6]) / np.pi, rtol=1e-5)
    mean, _ = data.albedo(np.radians([0.0, 40.0]), samples=256, strategy="cosine")
    np.testing.assert_allclose(mean, [[0.2, 0.4, 0.6]] * 2, rtol=1e-4)


def test_fit_recovers_the_tabulated_model(lambert_file):
    data = brdfx.read_merl(lambert_file)
    found = brdfx.fit("lambert", data, grid=(10, 20), starts=2, report=True)
    fitted = found["model"]
    assert fitted.id == "lambert"
    np.testing.assert_allclose(fitted.params["diffuse"], (0.2, 0.4, 0.6), rtol=0.01)
    assert found["metric"] == "ngan" and found["error"] < 1e-3
    assert found["set"].startswith("--set diffuse=")
    assert set(found["errors"]) == {"ngan", "low-l2", "low-log", "relative"}
    assert found["errors"]["relative"] < 0.01


def test_fit_to_an_analytic_model_and_with_fixed_parameters():
    reference = brdfx.Model("blinn", n=60)
    start = brdfx.Model("blinn", n=20)
    found = brdfx.fit(start, reference, grid=(12, 24), fixed=["diffuse"], starts=1)
    assert found["model"].params["diffuse"] == start.params["diffuse"]
    assert found["model"].params["n"] == pytest.approx(60, rel=0.02)


def test_fit_with_ties_grey_colours_and_bounds():
    reference = brdfx.Model("ashikhmin_shirley", nu=150, nv=150, diffuse=0.3)
    found = brdfx.fit(
        "ashikhmin_shirley", reference, grid=(12, 24), starts=1, tie=["nu=nv"], grey=["specular"]
    )
    params = found["model"].params
    assert params["nu"] == params["nv"] == pytest.approx(150, rel=0.02)
    assert len(set(params["specular"])) == 1
    # A lobe-free reference: the lobe's scale ends at its lower bound, and the result says so.
    flat = brdfx.fit("blinn", brdfx.Model("lambert", diffuse=0.5), grid=(8, 16), starts=1)
    names = {b["name"]: b for b in flat["at_bounds"]}
    assert names["specular.r"]["side"] == "lower" and names["specular.r"]["bound"] == 0.0
    with pytest.raises(ValueError, match="tie expects two parameter names"):
        brdfx.fit("ashikhmin_shirley", reference, tie=["nu"])
    with pytest.raises(ValueError, match="not a free colour"):
        brdfx.fit("ashikhmin_shirley", reference, grey=["nu"])


def test_measured_errors():
    with pytest.raises(OSError, match="missing.binary"):
        brdfx.read_merl("missing.binary")
    with pytest.raises(ValueError, match="unknown interpolation"):
        brdfx.read_merl("missing.binary", interpolation="cubic")
    with pytest.raises(ValueError, match="must end in .binary"):
        brdfx.tabulate(brdfx.Model("ggx"), "out.merl")
    with pytest.raises(ValueError, match="no parameter 'shine'"):
        brdfx.fit("ggx", brdfx.Model("ggx"), fixed=["shine"])
    with pytest.raises(ValueError, match="unknown metric 'l1'"):
        brdfx.fit("ggx", brdfx.Model("ggx"), metric="l1")
    with pytest.raises(ValueError, match="grid 1x60"):
        brdfx.fit("ggx", brdfx.Model("ggx"), grid=(1, 60))


def test_a_truncated_file_is_refused(tmp_path):
    path = tmp_path / "short.binary"
    path.write_bytes(b"\x00" * 100)
    with pytest.raises(ValueError, match="short.binary"):
        brdfx.read_merl(path)


def test_measured_data_has_no_parameters(lambert_file):
    data = brdfx.read_merl(lambert_file)
    with pytest.raises(ValueError, match="has no parameters"):
        data.with_(n=3)
    with pytest.raises(ValueError, match="has no parameters"):
        brdfx.fit(data, data)
    with pytest.raises(ValueError, match="has no parameters"):
        brdfx.tabulate(data, "copy.binary")


def test_render_measured_data_as_the_cli(cli, lambert_file, tmp_path):
    scene = small_sphere(tmp_path, 40, 30)
    out = tmp_path / "merl.pfm"
    done = cli.run("render", str(scene), "--model", str(lambert_file), "-o", str(out))
    assert done.returncode == 0, done.stderr
    image = brdfx.render(scene, material=brdfx.read_merl(lambert_file))
    assert image.shape == (30, 40, 3) and image.max() > 0
    np.testing.assert_array_equal(image, read_pfm(out))
    with pytest.raises(ValueError, match="has no parameters"):
        brdfx.render(scene, material=brdfx.read_merl(lambert_file), gpu=True)


def test_read_brdf_reads_merl_files_too(lambert_file):
    data = brdfx.read_brdf(lambert_file)
    assert isinstance(data, brdfx.Model) and data.id == "merl"
    nearest = brdfx.read_brdf(str(lambert_file), interpolation="nearest")
    assert "Nearest" in nearest.source
    np.testing.assert_allclose(
        nearest.eval_angles(0.5, 0, 0.5, np.pi), data.eval_angles(0.5, 0, 0.5, np.pi), rtol=1e-5
    )
