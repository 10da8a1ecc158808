"""Bad input raises a clear Python exception with the CLI's message, never a crash."""

import numpy as np
import pytest

import brdfx
from conftest import CliError


@pytest.mark.parametrize(
    "model_id, keywords, sets",
    [
        ("f416", {"n": 0}, ["n=0"]),
        ("f416", {"n": float("nan")}, ["n=NaN"]),
        ("f416", {"n": float("inf")}, ["n=inf"]),
        ("f416", {"shininess": 3}, ["shininess=3"]),
        ("f416", {"diffuse": (0.5, 2, 0.5)}, ["diffuse=0.5,2,0.5"]),
        ("f416", {"diffuse": 2}, ["diffuse=2"]),
        ("f416", {"diffuse": (0.1, 0.2)}, ["diffuse=0.1,0.2"]),
        ("f416", {"join": "fastest"}, ["join=fastest"]),
        ("ggx", {"alpha": -1}, ["alpha=-1"]),
    ],
)
def test_keywords_refused_as_the_cli_refuses_them(cli, model_id, keywords, sets):
    with pytest.raises(ValueError) as py_error:
        brdfx.Model(model_id, **keywords)
    with pytest.raises(CliError) as cli_error:
        cli.eval_json(model_id, sets, "45,0", "45,180")
    assert str(cli_error.value) == f"brdfx: error: {py_error.value}"


def test_unknown_model():
    with pytest.raises(ValueError, match="unknown model 'nope' \\(known: f416, fab"):
        brdfx.Model("nope")


def test_wrong_keyword_type():
    with pytest.raises(TypeError, match="parameter 'n'"):
        brdfx.Model("f416", n={"a": 1})


def test_nan_directions_name_the_index():
    m = brdfx.Model("f416")
    l = np.tile([0.0, 0.0, 1.0], (4, 2, 1))
    l[2, 1, 0] = np.nan
    with pytest.raises(ValueError, match=r"l holds NaN at index \(2, 1\)"):
        m.eval(l, [0, 0, 1])
    with pytest.raises(ValueError, match=r"v holds inf"):
        m.eval([0, 0, 1], [0, np.inf, 1])
    big = np.tile([0.0, 0.0, 1.0], (brdfx.PARALLEL_MIN * 2, 1))
    big[-1, 2] = np.nan
    with pytest.raises(ValueError, match=rf"l holds NaN at index \({brdfx.PARALLEL_MIN * 2 - 1},\)"):
        m.eval(big, [0, 0, 1])
    # Contiguous rows are read where they lie (no gathering): the same errors, float64
    # (a number beyond float32's range reads as infinite, as NumPy converts it) and float32.
    with pytest.raises(ValueError, match=rf"l holds NaN at index \({brdfx.PARALLEL_MIN * 2 - 1},\)"):
        m.eval(big, np.ones_like(big))
    huge = np.ones_like(big)
    huge[7, 1] = 1e39
    with pytest.raises(ValueError, match=r"v holds inf at index \(7,\)"):
        m.eval(np.ones_like(big), huge)
    rows = big.astype(np.float32)
    with pytest.raises(ValueError, match=rf"l holds NaN at index \({brdfx.PARALLEL_MIN * 2 - 1},\)"):
        m.eval(rows, np.ones_like(rows))
    rows[-1, 2] = 1.0
    rows[5, 0] = -np.inf
    with pytest.raises(ValueError, match=r"v holds -inf at index \(5,\)"):
        m.eval(np.ones_like(rows), rows)
    # sample's rows path (float32 C-contiguous v and u): the same errors, for either input.
    u = np.full((rows.shape[0], 2), 0.5, np.float32)
    with pytest.raises(ValueError, match=r"v holds -inf at index \(5,\)"):
        m.sample(rows, u)
    u[-2, 1] = np.nan
    with pytest.raises(ValueError, match=rf"u holds NaN at index \({brdfx.PARALLEL_MIN * 2 - 2},\)"):
        m.sample(np.ones_like(rows), u)
    # pdf's rows path (C-contiguous v and l, float32 and float64): the same errors.
    with pytest.raises(ValueError, match=r"l holds -inf at index \(5,\)"):
        m.pdf(np.ones_like(rows), rows)
    with pytest.raises(ValueError, match=r"v holds inf at index \(7,\)"):
        m.pdf(huge, np.ones_like(big))


@pytest.mark.parametrize(
    "l, v, message",
    [
        (np.zeros((4, 2)), np.zeros(3), r"l must have shape \(\.\.\., 3\), got \(4, 2\)"),
        (np.zeros(3), np.float64(1.0), r"v must have shape \(\.\.\., 3\), got \(\)"),
        (np.zeros((4, 3)), np.zeros((5, 3)), r"shapes do not broadcast: l \[4\], v \[5\]"),
    ],
)
def test_wrong_shapes(l, v, message):
    with pytest.raises(ValueError, match=message):
        brdfx.Model("ggx").eval(l, v)


def test_non_numeric_arrays():
    m = brdfx.Model("ggx")
    with pytest.raises(TypeError, match="l must be an array of real numbers"):
        m.eval(["a", "b", "c"], [0, 0, 1])
    with pytest.raises(TypeError, match="v must be an array of real numbers"):
        m.eval([0, 0, 1], np.array([1j, 0, 1]))
    with pytest.raises(TypeError):
        m.eval([0, 0, 1], [[0, 0], [1]])


def test_sample_shapes_checked():
    with pytest.raises(ValueError, match=r"u must have shape \(\.\.\., 2\)"):
        brdfx.Model("ggx").sample([0, 0, 1], [0.5, 0.5, 0.5])


def test_lobe_arguments_checked():
    with pytest.raises(ValueError, match="the shininess must be positive"):
        brdfx.lobes.f416(0.9, 0)
    with pytest.raises(ValueError, match="n holds NaN"):
        brdfx.lobes.lim([10, np.nan])
    with pytest.raises(ValueError, match="a = 3 is not one of"):
        brdfx.lobes.f_a(0.9, 10, 3)
    with pytest.raises(ValueError, match="join 'best' is not one of exact|chebyshev|pow2"):
        brdfx.lobes.merge_angle(10, join="best")


def test_scene_errors():
    with pytest.raises(ValueError, match="fov_y_degrees"):
        brdfx.render({"camera": {"fov_y_degrees": 500.0, "width": 8, "height": 8}})
    with pytest.raises(OSError):
        brdfx.render("/nonexistent/scene.toml")
    with pytest.raises(ValueError):
        brdfx.render("[camera]\nwidth = 'wide'\n")
    with pytest.raises(TypeError, match="scene must be"):
        brdfx.render(3)


def test_cyclic_or_deep_scene_dicts_are_refused():
    camera = {"width": 8, "height": 8}
    camera["again"] = camera
    with pytest.raises(ValueError, match=r"'camera.again': the dict contains itself"):
        brdfx.render({"camera": camera})
    lights = [{"colour": [1.0, 1.0, 1.0]}]
    lights.append(lights)
    with pytest.raises(ValueError, match=r"'lights\[1\]': the list contains itself"):
        brdfx.render({"lights": lights})
    deep = inner = {}
    for _ in range(100_000):
        inner["a"] = {}
        inner = inner["a"]
    with pytest.raises(ValueError, match="nested deeper than 32 levels"):
        brdfx.render(deep)
