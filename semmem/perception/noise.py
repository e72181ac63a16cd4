"""Camera noise for robustness runs: depth noise and dropouts, colour jitter, lighting.

Depth noise grows with the square of the distance, as for a stereo or structured-light
sensor (``depth_sigma`` is the standard deviation at ``reference_depth``); colour jitter is a
per-frame gain and offset per channel plus per-pixel noise; lighting is a random light
direction given to the renderer. Every draw comes from the generator passed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from semmem.perception.frame import RGBDFrame


@dataclass(frozen=True)
class CameraNoise:
    """How much noise to add to a frame.

    Attributes:
        depth_sigma: depth standard deviation at ``reference_depth``, metres.
        reference_depth: the distance of ``depth_sigma``, metres.
        dropout: fraction of pixels that lose their depth.
        gain_jitter: standard deviation of the per-channel colour gain (around 1).
        offset_jitter: standard deviation of the per-channel colour offset, 0..255 units.
        pixel_sigma: per-pixel colour noise, 0..255 units.
        light_elevation_deg: the light's elevation range, degrees above the table.
    """

    depth_sigma: float = 0.001
    reference_depth: float = 0.62
    dropout: float = 0.01
    gain_jitter: float = 0.06
    offset_jitter: float = 4.0
    pixel_sigma: float = 4.0
    light_elevation_deg: tuple[float, float] = (45.0, 85.0)

    def light_direction(self, rng: np.random.Generator) -> tuple[float, float, float]:
        """A random direction towards the light, base frame."""
        elev = math.radians(float(rng.uniform(*self.light_elevation_deg)))
        azim = float(rng.uniform(-math.pi, math.pi))
        return (math.cos(elev) * math.cos(azim), math.cos(elev) * math.sin(azim),
                math.sin(elev))

    def apply(self, frame: RGBDFrame, rng: np.random.Generator) -> RGBDFrame:
        """A noisy copy of ``frame``."""
        depth = frame.depth.astype(np.float64)
        sigma = self.depth_sigma * (depth / self.reference_depth) ** 2
        noisy = depth + rng.standard_normal(depth.shape) * sigma
        noisy[rng.random(depth.shape) < self.dropout] = 0.0
        noisy[depth <= 0] = 0.0
        gain = 1.0 + rng.standard_normal(3) * self.gain_jitter
        offset = rng.standard_normal(3) * self.offset_jitter
        rgb = frame.rgb.astype(np.float64) * gain + offset
        rgb += rng.standard_normal(rgb.shape) * self.pixel_sigma
        return replace(frame, rgb=np.clip(rgb, 0, 255).astype(np.uint8),
                       depth=noisy.astype(np.float32))
