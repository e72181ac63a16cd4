"""Naming a measured colour by the nearest reference colour of the ontology, in CIELAB.

A rendered or photographed surface is its albedo times the light it gets, so a measured
colour is compared with each reference after the best brightness gain within a bounded range
(``gain_range``, applied to linear RGB): shading can make white look grey-ish, but no gain in
range turns grey into white or black into grey.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

_D65 = np.array([0.95047, 1.0, 1.08883])
_RGB_TO_XYZ = np.array([[0.4124564, 0.3575761, 0.1804375],
                        [0.2126729, 0.7151522, 0.0721750],
                        [0.0193339, 0.1191920, 0.9503041]])


def srgb_to_linear(rgb: NDArray[np.float64]) -> NDArray[np.float64]:
    """sRGB in 0..1 to linear RGB (IEC 61966-2-1)."""
    c = np.clip(np.asarray(rgb, dtype=np.float64), 0.0, 1.0)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_lab(linear: NDArray[np.float64]) -> NDArray[np.float64]:
    """Linear RGB ``(..., 3)`` to CIELAB (D65)."""
    xyz = np.asarray(linear, dtype=np.float64) @ _RGB_TO_XYZ.T / _D65
    eps = 216.0 / 24389.0
    f = np.where(xyz > eps, np.cbrt(xyz), (24389.0 / 27.0 * xyz + 16.0) / 116.0)
    lab = np.empty_like(f)
    lab[..., 0] = 116.0 * f[..., 1] - 16.0
    lab[..., 1] = 500.0 * (f[..., 0] - f[..., 1])
    lab[..., 2] = 200.0 * (f[..., 1] - f[..., 2])
    return lab


def srgb255_to_lab(rgb: NDArray[np.float64]) -> NDArray[np.float64]:
    """sRGB in 0..255 ``(..., 3)`` to CIELAB."""
    return linear_to_lab(srgb_to_linear(np.asarray(rgb, dtype=np.float64) / 255.0))


class ColourNamer:
    """Names colours by their nearest reference in CIELAB under a bounded brightness gain.

    Args:
        references: colour term to sRGB ``(r, g, b)`` in 0..255.
        gain_range: the smallest and largest brightness gain tried on the measurement.
        steps: number of gains tried in that range (geometric spacing).
    """

    def __init__(self, references: Mapping[str, tuple[int, int, int]],
                 gain_range: tuple[float, float] = (0.8, 2.3), steps: int = 24) -> None:
        self.terms = tuple(references)
        refs = np.array([references[t] for t in self.terms], dtype=np.float64)
        self._ref_lab = srgb255_to_lab(refs)
        self._gains = np.geomspace(gain_range[0], gain_range[1], steps)

    def name(self, rgb: NDArray[np.float64] | tuple[float, float, float]) -> tuple[str, float]:
        """The nearest colour term of a measured sRGB colour (0..255).

        Returns:
            ``(term, delta_e)``: the term and its CIELAB distance after the best gain.
        """
        lin = srgb_to_linear(np.asarray(rgb, dtype=np.float64) / 255.0)
        cand = linear_to_lab(np.clip(self._gains[:, None] * lin[None, :], 0.0, 1.0))
        dist = np.linalg.norm(cand[:, None, :] - self._ref_lab[None, :, :], axis=2).min(axis=0)
        best = int(np.argmin(dist))
        return self.terms[best], float(dist[best])
