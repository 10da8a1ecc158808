"""Benchmark: ``Model.eval`` over 10⁶ direction pairs against pure-NumPy implementations of the
same models (``ggx`` and ``f416``), and the per-call overhead for one pair.

Run from an environment with the package installed (``pip install ./crates/brdfx-py``):

    python crates/brdfx-py/bench/bench_eval.py [--pairs 1000000] [--repeats 15]

Prints medians of repeated timings measured in this one run; the NumPy versions are checked
against ``Model.eval`` first, so both compute the same numbers.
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


def median_seconds(fn, repeats):
    fn()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    l = normalise(rng.normal(size=(args.pairs, 3))).astype(np.float32)
    v = normalise(rng.normal(size=(args.pairs, 3))).astype(np.float32)
    l[:, 2], v[:, 2] = np.abs(l[:, 2]), np.abs(v[:, 2])

    results = {"pairs": args.pairs, "cpus": os.cpu_count(), "models": {}}
    for model_id, reference in (("ggx", numpy_ggx), ("f416", numpy_f416)):
        m = brdfx.Model(model_id)
        np.testing.assert_allclose(reference(l[:10000], v[:10000]), m.eval(l[:10000], v[:10000]), rtol=2e-3, atol=1e-5)
        native = median_seconds(lambda: m.eval(l, v), args.repeats)
        pure = median_seconds(lambda: reference(l, v), max(3, args.repeats // 3))
        one_l, one_v = l[0], v[0]
        per_call = median_seconds(lambda: [m.eval(one_l, one_v) for _ in range(1000)], args.repeats) / 1000
        results["models"][model_id] = {
            "brdfx_ms": native * 1e3,
            "numpy_ms": pure * 1e3,
            "speedup": pure / native,
            "brdfx_ns_per_pair": native / args.pairs * 1e9,
            "one_pair_call_us": per_call * 1e6,
        }
    if args.json:
        print(json.dumps(results, indent=2))
        return
    print(f"{args.pairs} pairs, medians of {args.repeats} runs, {results['cpus']} CPUs")
    print(f"{'model':<6} {'brdfx ms':>9} {'numpy ms':>9} {'speed-up':>9} {'ns/pair':>8} {'1-pair call µs':>15}")
    for model_id, r in results["models"].items():
        print(
            f"{model_id:<6} {r['brdfx_ms']:9.2f} {r['numpy_ms']:9.2f} {r['speedup']:8.1f}× "
            f"{r['brdfx_ns_per_pair']:8.2f} {r['one_pair_call_us']:15.2f}"
        )


if __name__ == "__main__":
    main()
