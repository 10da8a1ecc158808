"""Every model's ``eval`` against ``brdfx eval``; broadcasting, dtypes and parameters."""

import math

import numpy as np
import pytest

import brdfx
from conftest import CliError

MODELS = [m["id"] for m in brdfx.models()]
# (light θ,φ), (view θ,φ) in degrees, as `brdfx eval` takes them: the mirror pair, an
# off-specular pair, a grazing anisotropic one and one below the horizon.
ANGLES = [((45, 0), (45, 180)), ((30, 20), (50, 170)), ((80, 95), (10, -60)), ((120, 0), (30, 0))]


def other_values(info: dict) -> dict:
    """A non-default value for every parameter, inside its range."""
    out = {}
    for p in info["params"]:
        if p["kind"] == "float":
            lo, hi = p["min"], p["max"]
            out[p["name"]] = lo * (hi / lo) ** 0.3 if lo > 0 else lo + 0.3 * (hi - lo)
        elif p["kind"] == "colour":
            out[p["name"]] = (0.2, 0.3, 0.1)
        elif p["kind"] == "bool":
            out[p["name"]] = not p["default"]
        else:
            out[p["name"]] = p["options"][-1]
    return out


def set_text(value) -> str:
    """A Python parameter value as ``--set`` text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return ",".join(repr(float(x)) for x in value)
    return str(value)


def direction(theta_deg: float, phi_deg: float) -> np.ndarray:
    t, p = math.radians(theta_deg), math.radians(phi_deg)
    return np.array([math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)])


@pytest.mark.parametrize("model_id", MODELS)
def test_contiguous_rows_equal_gathered_columns(model_id):
    """``eval`` of C-contiguous rows runs ``f_triples`` on them in place (float64 converted a
    chunk at a time); any other layout (here Fortran order) gathers columns for ``f_columns``:
    the same values bit for bit, every model, float32 and float64."""
    m = brdfx.Model(model_id)
    rng = np.random.default_rng(11)
    count = 2 * brdfx.PARALLEL_MIN + 7
    l64 = rng.normal(size=(count, 3))
    v64 = rng.normal(size=(count, 3))
    l, v = l64.astype(np.float32), v64.astype(np.float32)
    rows = m.eval(l, v)
    for got in [
        m.eval(l64, v64),
        m.eval(np.asfortranarray(l), np.asfortranarray(v)),
        m.eval(np.asfortranarray(l64), np.asfortranarray(v64)),
        m.eval(l64, v),
    ]:
        assert np.array_equal(rows.view(np.uint32), got.view(np.uint32))


@pytest.mark.parametrize("model_id", MODELS)
def test_contiguous_draws_sample_as_gathered_columns(model_id):
    """``sample`` of C-contiguous rows runs ``sample_rows`` on them in place (float64 converted
    a chunk at a time); any other layout (here Fortran order) gathers columns for
    ``sample_columns``: the same samples bit for bit, every model, float32 and float64,
    refused views (zero, below the horizon) and out-of-range ``u`` among them."""
    m = brdfx.Model(model_id)
    rng = np.random.default_rng(13)
    count = 2 * brdfx.PARALLEL_MIN + 7
    v64 = rng.normal(size=(count, 3))
    v64[:5] = [[0, 0, 0], [0, 0, -1], [1, 0, 0], [0, 0, 1e-30], [3, -4, 1e-3]]
    u64 = rng.uniform(-0.1, 1.1, size=(count, 2))
    v, u = v64.astype(np.float32), u64.astype(np.float32)
    rows = m.sample(v, u)
    for other in [
        m.sample(v64, u64),
        m.sample(np.asfortranarray(v), np.asfortranarray(u)),
        m.sample(v, u64),
    ]:
        for got, want in zip(other, rows):
            assert np.array_equal(got.view(np.uint32), want.view(np.uint32))
    for got, want in zip(m.sample(v[:100], u[:100]), rows):
        assert np.array_equal(got.view(np.uint32), want[:100].view(np.uint32))


@pytest.mark.parametrize("model_id", MODELS)
def test_contiguous_pairs_pdf_as_gathered_columns(model_id):
    """``pdf`` of C-contiguous rows runs ``pdf_rows`` on them in place (float64 converted a
    chunk at a time); any other layout (here Fortran order) gathers columns for
    ``pdf_columns``: the same densities bit for bit, every model, float32 and float64, sampled
    directions and arbitrary ones (below the horizon and zero among them)."""
    m = brdfx.Model(model_id)
    rng = np.random.default_rng(17)
    count = 2 * brdfx.PARALLEL_MIN + 7
    v64 = rng.normal(size=(count, 3))
    v64[:, 2] = np.abs(v64[:, 2])
    v64[:3] = [[0, 0, 0], [0, 0, -1], [3, -4, 1e-3]]
    l64 = rng.normal(size=(count, 3))
    half = count // 2
    drawn, _, _ = m.sample(v64[:half], rng.uniform(size=(half, 2)))
    l64[:half] = drawn
    v, l = v64.astype(np.float32), l64.astype(np.float32)
    rows = m.pdf(v, l)
    assert np.count_nonzero(rows) > count // 3
    for got in [
        m.pdf(v64, l64),
        m.pdf(np.asfortranarray(v), np.asfortranarray(l)),
        m.pdf(v, l64),
    ]:
        assert np.array_equal(got.view(np.uint32), rows.view(np.uint32))
    assert np.array_equal(m.pdf(v[:100], l[:100]).view(np.uint32), rows[:100].view(np.uint32))


@pytest.mark.parametrize("model_id", MODELS)
@pytest.mark.parametrize("configured", [False, True], ids=["defaults", "other"])
def test_eval_equals_cli(cli, model_id, configured):
    info = next(m for m in brdfx.models() if m["id"] == model_id)
    params = other_values(info) if configured else {}
    sets = [f"{k}={set_text(v)}" for k, v in params.items()]
    try:
        model = brdfx.Model(model_id, **params)
    except ValueError as e:
        # The model refuses this combination: the CLI must refuse it with the same message.
        with pytest.raises(CliError) as refused:
            cli.eval_json(model_id, sets, "45,0", "45,180")
        assert str(refused.value) == f"brdfx: error: {e}"
        return
    for (tl, pl), (tv, pv) in ANGLES:
        expected = cli.eval_json(model_id, sets, f"{tl},{pl}", f"{tv},{pv}")["f"]
        got = model.eval_angles(tl, pl, tv, pv, degrees=True)
        assert got.dtype == np.float32 and got.shape == (3,)
        # serde_json prints f32 exactly (shortest round trip): the same bits.
        assert got.tolist() == list(np.float32(expected)), (tl, pl, tv, pv)
        by_vector = model.eval(direction(tl, pl), direction(tv, pv))
        np.testing.assert_allclose(by_vector, expected, rtol=2e-4, atol=1e-6)


def test_defaults_are_declared_values():
    m = brdfx.Model("f416")
    assert m.params == {"n": 120.0, "diffuse": (0.0, 0.0, 0.0), "specular": (1.0, 1.0, 1.0), "join": "exact"}
    m2 = m.with_(n=200, join="chebyshev", diffuse=0.5)
    assert m2.params["n"] == 200.0 and m2.params["join"] == "chebyshev"
    assert m2.params["diffuse"] == (0.5, 0.5, 0.5)
    assert m.params["n"] == 120.0, "with_ leaves the original unchanged"
    assert m.id == "f416" and m.name and m.source
    assert repr(m).startswith("Model('f416', n=120.0")


def test_registry_lists_parameters():
    listed = brdfx.models()
    assert len(listed) == 21 and listed[0]["id"] == "f416"
    n = listed[0]["params"][0]
    assert (n["name"], n["kind"], n["min"], n["max"], n["default"]) == ("n", "float", 1.0, 10000.0, 120.0)
    assert all(isinstance(m["reciprocal"], bool) for m in listed)


def test_broadcasting_shapes():
    m = brdfx.Model("ggx", alpha=0.3)
    rng = np.random.default_rng(1)
    l = rng.normal(size=(4, 1, 3))
    l[..., 2] = np.abs(l[..., 2])
    v = rng.normal(size=(5, 3))
    v[..., 2] = np.abs(v[..., 2])
    f = m.eval(l, v)
    assert f.shape == (4, 5, 3) and f.dtype == np.float32
    for i in range(4):
        for j in range(5):
            assert np.array_equal(f[i, j], m.eval(l[i, 0], v[j]))
    assert m.eval([0, 0, 1], [0, 0, 1]).shape == (3,)
    assert m.eval(np.zeros((0, 3)), [0, 0, 1]).shape == (0, 3)
    # A non-contiguous view (every other row, reversed columns) reads the right numbers.
    big = rng.normal(size=(10, 3))
    big[:, 0] = np.abs(big[:, 0])
    view = big[::2, ::-1]
    assert np.array_equal(m.eval(view, v[0]), m.eval(np.ascontiguousarray(view), v[0]))


def test_dtypes():
    m = brdfx.Model("f416")
    l = np.array([[0.3, 0.1, 0.9], [0.0, 0.2, 1.0]])
    v = np.array([-0.3, -0.1, 0.9])
    f64 = m.eval(l, v)
    f32 = m.eval(l.astype(np.float32), v.astype(np.float32))
    assert f64.dtype == f32.dtype == np.float32
    assert np.array_equal(f64, f32)
    assert np.array_equal(m.eval(l.tolist(), v.tolist()), f32)
    assert np.array_equal(m.eval([0, 0, 1], [0, 0, 1]), m.eval([0.0, 0.0, 1.0], [0.0, 0.0, 1.0]))


def test_large_parallel_matches_serial():
    m = brdfx.Model("f416", n=40, diffuse=0.1)
    rng = np.random.default_rng(2)
    count = 3 * brdfx.PARALLEL_MIN + 17
    l = rng.normal(size=(count, 3)).astype(np.float32)
    v = rng.normal(size=(count, 3)).astype(np.float32)
    whole = m.eval(l, v)
    pieces = np.concatenate([m.eval(l[i : i + 1000], v[i : i + 1000]) for i in range(0, count, 1000)])
    assert np.array_equal(whole, pieces)


def test_below_horizon_and_zero_vectors_give_zero():
    m = brdfx.Model("lambert")
    assert np.all(m.eval([[0, 0, -1], [0, 0, 0]], [0, 0, 1]) == 0)


def test_sample_and_pdf():
    m = brdfx.Model("ggx", alpha=0.2)
    rng = np.random.default_rng(3)
    u = rng.random(size=(1000, 2))
    v = np.array([0.3, 0.0, 0.95])
    l, pdf, weight = m.sample(v, u)
    assert l.shape == (1000, 3) and pdf.shape == (1000,) and weight.shape == (1000, 3)
    drawn = pdf > 0
    assert drawn.mean() > 0.5
    np.testing.assert_allclose(np.linalg.norm(l[drawn], axis=-1), 1, rtol=1e-5)
    # The pdf the sampler reports is the pdf() of the drawn direction, and the weight is
    # f·cosθ/pdf.
    np.testing.assert_allclose(m.pdf(v, l[drawn]), pdf[drawn], rtol=1e-4)
    f = m.eval(l[drawn], v)
    np.testing.assert_allclose(weight[drawn], f * l[drawn, 2:3] / pdf[drawn, None], rtol=1e-3, atol=1e-6)
    below, below_pdf, _ = m.sample([0, 0, -1], [0.5, 0.5])
    assert below_pdf == 0 and np.all(below == 0)
    assert m.pdf([0, 0, 1], [0, 0, -1]) == 0


def ggx_mixture_pdf(v, l, alpha, ior, diffuse, specular):
    """GGX's sampling density in float64 as the paper and the model's doc write it: a one-sample
    mixture of visible normals (Heitz 2018: ``G1(V) D(H) / (4 N·V)`` reflected) chosen with
    ``q = A_s/(A_s + A_d)``, ``A_s = specular · F_Schlick(F0, N·V)``, ``A_d = diffuse``, and
    cosine-weighted directions."""
    v = v / np.linalg.norm(v, axis=-1, keepdims=True)
    l = l / np.linalg.norm(l, axis=-1, keepdims=True)
    cv, cl = v[..., 2], l[..., 2]
    f0 = ((ior - 1) / (ior + 1)) ** 2
    a_s = specular * (f0 + (1 - f0) * (1 - cv) ** 5)
    q = a_s / (a_s + diffuse)
    h = l + v
    h /= np.linalg.norm(h, axis=-1, keepdims=True)
    a2 = alpha * alpha
    d = a2 / (math.pi * (h[..., 2] ** 2 * (a2 - 1) + 1) ** 2)
    lam = 0.5 * (-1 + np.sqrt(1 + a2 * (1 - cv**2) / cv**2))
    visible = d / (1 + lam) / (4 * cv)
    pdf = q * visible + (1 - q) * cl / math.pi
    return np.where((cl > 0) & (cv > 0), pdf, 0.0)


def test_pdf_is_ggx_mixture_density_over_strided_float64_arrays():
    m = brdfx.Model("ggx", alpha=0.3, ior=1.5, diffuse=(0.2, 0.2, 0.2), specular=(0.8, 0.8, 0.8))
    rng = np.random.default_rng(11)
    count = 2 * brdfx.PARALLEL_MIN + 7  # in parallel, a chunk left over
    big = rng.normal(size=(2 * count, 4))
    big[:, 0] = np.abs(big[:, 0]) + 0.1  # l.z, once reversed below
    l = big[::2, 2::-1]  # float64, every other row, three of four columns, reversed
    v = rng.normal(size=(3, count)).T  # float64, transposed
    v[:, 2] = np.abs(v[:, 2]) + 0.1
    got = m.pdf(v, l)
    assert got.dtype == np.float32 and got.shape == (count,)
    np.testing.assert_allclose(got, ggx_mixture_pdf(v, l, 0.3, 1.5, 0.2, 0.8), rtol=2e-4)
    # Read in place: the same numbers as from contiguous float32 copies, and broadcasting.
    assert np.array_equal(got, m.pdf(np.ascontiguousarray(v, np.float32), np.ascontiguousarray(l, np.float32)))
    assert np.array_equal(m.pdf(v[5], l[:50]), m.pdf(np.repeat(v[5:6], 50, axis=0), l[:50]))
    assert np.all(m.pdf(v[:3], -l[:3]) == 0)
    bad = v.copy()
    bad[9, 1] = np.nan
    with pytest.raises(ValueError, match=r"v holds NaN at index \(9,\)"):
        m.pdf(bad, l)


def test_eval_writes_into_out():
    m = brdfx.Model("ggx", alpha=0.3, diffuse=0.1)
    rng = np.random.default_rng(5)
    l = rng.normal(size=(4, 1, 3))
    v = rng.normal(size=(5, 3))
    want = m.eval(l, v)
    out = np.full((4, 5, 3), np.nan, np.float32)
    assert m.eval(l, v, out=out) is out
    assert np.array_equal(out, want)
    # A non-contiguous out (a view of every other row) is filled too.
    wide = np.full((8, 5, 3), -1.0, np.float32)
    assert m.eval(l, v, out=wide[::2]) is not None
    assert np.array_equal(wide[::2], want) and np.all(wide[1::2] == -1)
    with pytest.raises(ValueError, match=r"out must have shape \(4, 5, 3\), got \(5, 3\)"):
        m.eval(l, v, out=np.zeros((5, 3), np.float32))
    with pytest.raises(TypeError, match="out must be a float32 NumPy array"):
        m.eval(l, v, out=np.zeros((4, 5, 3)))
    read_only = np.zeros((4, 5, 3), np.float32)
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="out must be writeable"):
        m.eval(l, v, out=read_only)
    same = np.ones((3, 3), np.float32)
    with pytest.raises(ValueError, match="must not share memory"):
        m.eval(same, same, out=same)


def test_strided_float64_inputs_are_read_in_place():
    m = brdfx.Model("f416", n=60, diffuse=0.2)
    rng = np.random.default_rng(6)
    count = 2 * brdfx.PARALLEL_MIN + 5
    big = rng.normal(size=(2 * count, 4))
    l = big[::2, 2::-1]  # every other row, three of four columns, reversed: float64, strided
    v = rng.normal(size=(3, count)).T  # transposed
    want = m.eval(np.ascontiguousarray(l, np.float32), np.ascontiguousarray(v, np.float32))
    assert np.array_equal(m.eval(l, v), want)
    # A broadcast single row.
    row = np.broadcast_to(v[7], (count, 3))
    assert np.array_equal(m.eval(l, row), m.eval(np.ascontiguousarray(l, np.float32), v[7].astype(np.float32)))


@pytest.mark.parametrize("model_id", MODELS)
def test_every_models_sample_reports_its_pdf_and_weight(model_id):
    m = brdfx.Model(model_id)
    rng = np.random.default_rng(7)
    count = brdfx.PARALLEL_MIN + 3
    v = rng.normal(size=(count, 3))
    v[:, 2] = np.abs(v[:, 2]) + 0.05
    u = rng.random(size=(count, 2))
    l, pdf, weight = m.sample(v, u)
    drawn = pdf > 0
    assert drawn.mean() > 0.5
    assert np.all(l[~drawn] == 0) and np.all(weight[~drawn] == 0)
    assert np.all(np.isfinite(weight)) and np.all(weight >= 0)
    np.testing.assert_allclose(m.pdf(v[drawn], l[drawn]), pdf[drawn], rtol=1e-3)
    f = m.eval(l[drawn], v[drawn])
    np.testing.assert_allclose(weight[drawn], f * l[drawn, 2:3] / pdf[drawn, None], rtol=2e-3, atol=1e-6)
    # Broadcasting: one view for many draws equals the view repeated.
    one, _, _ = m.sample(v[0], u[:100])
    assert np.array_equal(one, m.sample(np.repeat(v[:1], 100, axis=0), u[:100])[0])
