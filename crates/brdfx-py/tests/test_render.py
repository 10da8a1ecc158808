"""``brdfx.render`` against ``brdfx render``'s linear output of the same scene."""

import pathlib

import numpy as np

import brdfx

EXAMPLES = pathlib.Path(__file__).resolve().parents[3] / "examples"


def read_pfm(path: pathlib.Path) -> np.ndarray:
    """A colour PFM (``PF``) as a float32 ``(H, W, 3)`` array, top row first."""
    data = path.read_bytes()
    header, rest = [], data
    while len(header) < 4:  # "PF", width, height, scale (negative: little-endian)
        line, rest = rest.split(b"\n", 1)
        header += line.split()
    assert header[0] == b"PF", header
    width, height, scale = int(header[1]), int(header[2]), float(header[3])
    dtype = "<f4" if scale < 0 else ">f4"
    image = np.frombuffer(rest, dtype=dtype, count=width * height * 3).reshape(height, width, 3)
    return image[::-1].astype(np.float32)  # PFM stores the bottom row first


def test_default_teapot_equals_the_cli(cli, tmp_path):
    # .pfm holds the same linear float32 radiance as the .exr (Frame::save writes both from
    # the same pixels, untouched by exposure) and needs no EXR reader here.
    out = tmp_path / "teapot.pfm"
    done = cli.run("render", "-o", str(out))
    assert done.returncode == 0, done.stderr
    expected = read_pfm(out)
    image = brdfx.render()
    assert image.shape == expected.shape == (512, 512, 3) and image.dtype == np.float32
    assert image.max() > 0
    np.testing.assert_array_equal(image, expected)


def test_scene_file_text_and_dict_agree(tmp_path):
    path = EXAMPLES / "sphere.toml"
    text = path.read_text().replace("width = 512", "width = 48").replace("height = 512", "height = 32")
    small = tmp_path / "sphere.toml"
    small.write_text(text)
    from_path = brdfx.render(str(small))
    assert from_path.shape == (32, 48, 3)
    assert np.array_equal(from_path, brdfx.render(small))
    assert np.array_equal(from_path, brdfx.render(text))
    scene = {
        "camera": {"position": [0.0, 0.0, 5.0], "look_at": [0.0, 0.0, 0.0], "fov_y_degrees": 30.0, "width": 48, "height": 32},
        "light": [{"kind": "point", "position": [2.0, 3.0, 4.0], "intensity": np.array([10.0, 10.0, 10.0])}],
        "object": {"mesh": "sphere"},
        "material": {"diffuse": (0.5, 0.5, 0.5), "specular_model": "f416", "specular": [1.0, 1.0, 1.0], "params": {"n": 120.0}},
    }
    assert np.array_equal(from_path, brdfx.render(scene))
