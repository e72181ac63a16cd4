"""The cell's camera: intrinsics, extrinsics and rendering an RGB-D frame from PyBullet.

The default camera hangs above the middle of the table and looks straight down, with the top
of the image pointing away from the robot (+x). Rendering uses PyBullet's TinyRenderer
(no display needed); the OpenGL depth buffer is turned into metric depth along the optical
axis. Every PyBullet call names its client (``physicsClientId``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from semmem.errors import BadInputError, MissingDependencyError
from semmem.perception.frame import CameraIntrinsics, FloatArray, RGBDFrame, look_at

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class CellCamera:
    """A pinhole camera of the simulated cell.

    Attributes:
        eye: camera centre in the robot base frame, metres.
        target: a point on the optical axis.
        up: base-frame direction that points up in the image.
        width: image width, pixels.
        height: image height, pixels.
        vertical_fov_deg: vertical field of view, degrees.
        near: near clipping distance, metres.
        far: far clipping distance, metres.
    """

    eye: Vec3 = (0.42, 0.0, 0.62)
    target: Vec3 = (0.42, 0.0, 0.0)
    up: Vec3 = (1.0, 0.0, 0.0)
    width: int = 640
    height: int = 480
    vertical_fov_deg: float = 40.0
    near: float = 0.05
    far: float = 2.0

    def __post_init__(self) -> None:
        if self.width < 8 or self.height < 8:
            raise BadInputError(
                f"expected an image of at least 8x8 pixels, got {self.width}x{self.height}"
            )
        if not 1.0 < self.vertical_fov_deg < 170.0:
            raise BadInputError(
                f"expected a vertical field of view in (1, 170) degrees, got "
                f"{self.vertical_fov_deg}"
            )
        if not 0 < self.near < self.far:
            raise BadInputError(f"expected 0 < near < far, got near={self.near}, far={self.far}")

    def scaled(self, width: int, height: int) -> CellCamera:
        """The same camera with another image size (same vertical field of view)."""
        return replace(self, width=width, height=height)

    def intrinsics(self) -> CameraIntrinsics:
        """Pinhole intrinsics matching PyBullet's projection (square pixels).

        PyBullet's pixel (column i, row j) has its centre at normalised device coordinates
        ``(2i + 1) / W - 1``, hence the principal point at ``(W - 1) / 2``.
        """
        f = (self.height / 2.0) / math.tan(math.radians(self.vertical_fov_deg) / 2.0)
        return CameraIntrinsics(
            width=self.width,
            height=self.height,
            fx=f,
            fy=f,
            cx=(self.width - 1) / 2.0,
            cy=(self.height - 1) / 2.0,
        )

    def camera_to_base(self) -> FloatArray:
        """The camera pose (OpenCV axes) in the robot base frame, ``(4, 4)``."""
        return look_at(self.eye, self.target, self.up)

    def render(
        self, client_id: int, *, light_direction: Vec3 | None = None, shadow: bool = False
    ) -> RGBDFrame:
        """Render one RGB-D frame of the cell.

        Args:
            client_id: the PyBullet client to render.
            light_direction: direction towards the light, base frame; PyBullet's default
                when None.
            shadow: whether TinyRenderer draws shadows.

        Returns:
            The frame, with metric depth (0 where nothing was hit).

        Raises:
            MissingDependencyError: when pybullet is not installed.
        """
        from semmem.noise import quiet_import

        try:
            p = quiet_import("pybullet")  # its build-time banner is written from C at import
        except ImportError as exc:  # pragma: no cover - depends on the installation
            raise MissingDependencyError("pybullet", "sim") from exc
        view = p.computeViewMatrix(
            cameraEyePosition=self.eye,
            cameraTargetPosition=self.target,
            cameraUpVector=self.up,
            physicsClientId=client_id,
        )
        proj = p.computeProjectionMatrixFOV(
            fov=self.vertical_fov_deg,
            aspect=self.width / self.height,
            nearVal=self.near,
            farVal=self.far,
            physicsClientId=client_id,
        )
        kwargs: dict[str, object] = {"shadow": int(shadow)}
        if light_direction is not None:
            kwargs["lightDirection"] = list(light_direction)
        _, _, rgba, zbuf, _ = p.getCameraImage(
            self.width,
            self.height,
            viewMatrix=view,
            projectionMatrix=proj,
            renderer=p.ER_TINY_RENDERER,
            physicsClientId=client_id,
            **kwargs,
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3]
        zb = np.asarray(zbuf, dtype=np.float64).reshape(self.height, self.width)
        depth = self.far * self.near / (self.far - (self.far - self.near) * zb)
        depth[zb >= 1.0 - 1e-7] = 0.0
        return RGBDFrame(
            rgb=np.ascontiguousarray(rgb),
            depth=depth.astype(np.float32),
            intrinsics=self.intrinsics(),
            camera_to_base=self.camera_to_base(),
        )
