"""Benchmark: ``Model.eval``, ``Model.sample`` and ``Model.pdf`` over 10⁶ direction pairs for
every model, beside pure-NumPy versions of ``ggx`` and ``f416`` and, when ``mitsuba`` is
importable, Mitsuba 3's ``roughconductor`` (GGX) in its ``llvm_ad_rgb`` variant, all timed side
by side in this one process, alternating, medians of the repeats.

Run from an environment with the package installed (``pip install ./crates/brdfx-py``):

    python bench/bench_eval.py [--pairs 1000000] [--repeats 7] [--models ggx,f416] [--json]

Mitsuba is optional (``pip install mitsuba``, never a test dependency). Its LLVM variant needs a
libLLVM newer than lavapipe's 15: on Debian ``apt-get install libllvm19`` and
``DRJIT_LIBLLVM_PATH=/usr/lib/x86_64-linux-gnu/libLLVM-19.so``. Its kernels run asynchronously:
each timing ends with ``dr.eval`` and ``dr.sync_thread()``, or it would measure only the launch.
Mitsuba's ``eval`` includes the cosine factor and its ``sample`` returns ``f cos / pdf``; brdfx's
``eval`` has no cosine and its ``sample`` returns ``(l, pdf, weight)``: the same work within a
multiply. The NumPy versions are checked against ``Model.eval`` first, so both compute the same
numbers.
"""

import argparse
import json
import os
import statistics
import time

import numpy as np

import brdfx


def normalise(d):
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def numpy_ggx(l, v, alpha=0.2, ior=1.5, diffuse=(0.0, 0.0, 0.0), specular=(1.0, 1.0, 1.0)):
    """GGX as brdfx-core computes it (Walter et al. 2007; height-correlated Smith G, Heitz
    2014; Schlick's Fresnel from ``ior``), in float32, with ``Brdf::f``'s horizon rule."""
    f32 = np.float32
    l, v = normalise(l.astype(f32)), normalise(v.astype(f32))
    lz, vz = l[:, 2], v[:, 2]
    h = normalise(l + v)
    a2 = f32(alpha * alpha)
    d = h[:, 2] ** 2 * (a2 - 1) + 1
    D = a2 / (f32(np.pi) * d * d)

    def lam(c):
        c2 = c * c
        return f32(0.5) * (-1 + np.sqrt(1 + a2 * np.maximum(1 - c2, 0) / c2))

    with np.errstate(divide="ignore", invalid="ignore"):
        G = 1 / (1 + lam(lz) + lam(vz))
        f0 = f32(((ior - 1) / (ior + 1)) ** 2)
        m = np.clip(1 - np.sum(l * h, axis=-1), 0, 1)
        F = f0 + (1 - f0) * m**5
        spec = D * G * F / (4 * lz * vz)
    out = np.asarray(diffuse, f32) / f32(np.pi) + np.asarray(specular, f32) * spec[:, None]
    above = (lz > 0) & (vz > 0)
    return np.where(above[:, None] & np.isfinite(out), np.maximum(out, 0), f32(0))


X_STAR = 0.330073752796608  # f_416's join in x = n(1 − c), see docs/paper.md §4


def numpy_f416(l, v, n=120.0, diffuse=(0.0, 0.0, 0.0), specular=(1.0, 1.0, 1.0)):
    """The paper's f_416 model, ``diffuse/π + specular · f_416(N·H)``, exact join, float32."""
    f32 = np.float32
    l, v = normalise(l.astype(f32)), normalise(v.astype(f32))
    c = normalise(l + v)[:, 2]
    x = f32(n) * (1 - np.minimum(c, 1))
    t4 = np.maximum(1 - x / 4, 0)
    t16 = np.maximum(1 - x / 16, 0)
    t4 = t4 * t4
    t4 = t4 * t4
    for _ in range(4):
        t16 = t16 * t16
    lobe = np.where(x <= f32(X_STAR), t4, t16)
    out = np.asarray(diffuse, f32) / f32(np.pi) + np.asarray(specular, f32) * lobe[:, None]
    above = (l[:, 2] > 0) & (v[:, 2] > 0)
    return np.where(above[:, None], out, f32(0))


def timed(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


# Seconds of rest before each timed run. Mitsuba's worker threads keep spinning for tens of
# milliseconds after its kernel returns and take one of a 2-core machine's cores from whatever
# runs next: brdfx's eval(out=) measured 6.3 ns/pair straight after a Mitsuba call (and 1 or
# 10 ms after it) but 3.3 after 0.1 s, as alone. So every contender starts on a quiet machine.
PAUSE = 0.2


def alternate(contenders, repeats):
    """Median seconds of each of ``contenders`` ({label: fn}), run in turn ``repeats`` times after
    one warm-up round, each run after a ``PAUSE``."""
    for fn in contenders.values():
        fn()
    times = {label: [] for label in contenders}
    for _ in range(repeats):
        for label, fn in contenders.items():
            time.sleep(PAUSE)
            times[label].append(timed(fn))
    return {label: statistics.median(t) for label, t in times.items()}


def mitsuba_contenders(l, v, u, alpha):
    """Mitsuba 3's GGX ``roughconductor`` (LLVM): evaluate and sample on data already in its
    arrays, and evaluate converted from and to NumPy; ``{}`` when Mitsuba is not importable."""
    try:
        import drjit as dr
        import mitsuba as mi

        mi.set_variant("llvm_ad_rgb")
    except Exception as error:  # ImportError, or no LLVM for the variant
        print(f"(Mitsuba 3 not measured: {error})")
        return {}
    bsdf = mi.load_dict({"type": "roughconductor", "distribution": "ggx", "alpha": alpha})
    ctx = mi.BSDFContext()

    def interaction(view):
        si = dr.zeros(mi.SurfaceInteraction3f)
        si.wi = view
        si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
        return si

    wo, wi = mi.Vector3f(l.T), mi.Vector3f(v.T)
    sample1, sample2 = mi.Float(u[:, 0]), mi.Point2f(u.T)
    si = interaction(wi)
    dr.eval(wo, wi, sample1, sample2, si)

    def evaluate():
        value = bsdf.eval(ctx, si, wo)
        dr.eval(value)
        dr.sync_thread()

    def sample():
        bs, weight = bsdf.sample(ctx, si, sample1, sample2)
        dr.eval(bs.wo, bs.pdf, weight)
        dr.sync_thread()

    def evaluate_from_numpy():
        value = bsdf.eval(ctx, interaction(mi.Vector3f(v.T)), mi.Vector3f(l.T))
        np.array(value)

    return {
        "mitsuba_eval": evaluate,
        "mitsuba_sample": sample,
        "mitsuba_eval_numpy": evaluate_from_numpy,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--models", default="", help="comma-separated ids (default: every model)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    l = normalise(rng.normal(size=(args.pairs, 3))).astype(np.float32)
    v = normalise(rng.normal(size=(args.pairs, 3))).astype(np.float32)
    l[:, 2], v[:, 2] = np.abs(l[:, 2]), np.abs(v[:, 2])
    u = rng.random(size=(args.pairs, 2)).astype(np.float32)
    out = np.empty_like(l)
    per_pair = 1e9 / args.pairs

    results = {"pairs": args.pairs, "repeats": args.repeats, "cpus": os.cpu_count(), "models": {}}
    # GGX, α = 0.3, side by side with Mitsuba 3 and NumPy.
    ggx = brdfx.Model("ggx", alpha=0.3, ior=1.5)
    np.testing.assert_allclose(
        numpy_ggx(l[:10000], v[:10000], alpha=0.3), ggx.eval(l[:10000], v[:10000]), rtol=2e-3, atol=1e-5
    )
    contenders = {
        "brdfx_eval": lambda: ggx.eval(l, v),
        "brdfx_eval_out": lambda: ggx.eval(l, v, out=out),
        "brdfx_sample": lambda: ggx.sample(v, u),
        **mitsuba_contenders(l, v, u, 0.3),
    }
    ggx_times = alternate(contenders, args.repeats)
    ggx_times["numpy_eval"] = alternate({"numpy": lambda: numpy_ggx(l, v, alpha=0.3)}, 3)["numpy"]
    results["ggx_side_by_side_ns_per_pair"] = {k: t * per_pair for k, t in ggx_times.items()}

    # Every model (or those asked for): eval (new array, and into out=), sample and pdf.
    ids = args.models.split(",") if args.models else [m["id"] for m in brdfx.models()]
    references = {"f416": numpy_f416, "ggx": numpy_ggx}
    for model_id in ids:
        m = brdfx.Model(model_id)
        contenders = {
            "eval": lambda: m.eval(l, v),
            "eval_out": lambda: m.eval(l, v, out=out),
            "sample": lambda: m.sample(v, u),
            "pdf": lambda: m.pdf(v, l),
        }
        row = {k: t * per_pair for k, t in alternate(contenders, args.repeats).items()}
        if model_id in references:
            reference = references[model_id]
            np.testing.assert_allclose(reference(l[:10000], v[:10000]), m.eval(l[:10000], v[:10000]), rtol=2e-3, atol=1e-5)
            row["numpy_eval"] = alternate({"numpy": lambda: reference(l, v)}, 3)["numpy"] * per_pair
        one_l, one_v = l[0], v[0]
        row["one_pair_call_us"] = alternate({"one": lambda: [m.eval(one_l, one_v) for _ in range(1000)]}, 3)["one"] * 1e3
        results["models"][model_id] = row

    if args.json:
        print(json.dumps(results, indent=2))
        return
    print(f"{args.pairs} pairs, (N, 3) float32, medians of {args.repeats} alternating runs, {results['cpus']} CPUs")
    print("GGX, α = 0.3, side by side (ns per pair):")
    for label, ns in results["ggx_side_by_side_ns_per_pair"].items():
        print(f"  {label:<20} {ns:8.2f}")
    print(f"{'model':<18} {'eval':>7} {'eval out=':>9} {'sample':>7} {'pdf':>7} {'numpy':>7} {'1-pair call µs':>15}")
    for model_id, r in results["models"].items():
        numpy_ns = f"{r['numpy_eval']:7.2f}" if "numpy_eval" in r else f"{'–':>7}"
        print(
            f"{model_id:<18} {r['eval']:7.2f} {r['eval_out']:9.2f} {r['sample']:7.2f} {r['pdf']:7.2f} {numpy_ns} "
            f"{r['one_pair_call_us']:15.2f}"
        )


if __name__ == "__main__":
    main()
