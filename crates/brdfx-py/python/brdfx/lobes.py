"""The paper's specular lobes and joins as vectorised float64 functions of ``c = N·H``.

Romanyuk et al. (2023): ``f416`` joins ``f_4`` in the highlight's epicentre to ``f_16``
beyond ``merge(n)``; ``f_a`` is the cosine-power family; ``lim(n)`` is where ``f_16`` ends.
Lobes are unnormalised (peak 1 at ``c = 1``) and carry no cosine factor; angles are radians.
"""

from ._native import lobes as _lobes

f416 = _lobes.f416
f_a = _lobes.f_a
merge_angle = _lobes.merge_angle
lim = _lobes.lim

__all__ = ["f416", "f_a", "merge_angle", "lim"]
