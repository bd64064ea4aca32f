"""Cameras. A Camera holds parameters only; the projection maths are the core's.

The world is right-handed with +Y up. Image pixels have x to the right, y down, and pixel
``(i, j)`` has its centre at ``(i + 0.5, j + 0.5)``.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _ukiyoe
from ._checks import Vec3, _count, _number, _point
from .errors import _type_error
from .scene import Scene, _matrix_rows, _positions, _shifted, _transform

__all__ = ["Camera", "Projection"]


class Projection(enum.Enum):
    """How a camera projects."""

    PERSPECTIVE = "perspective"
    """A pinhole camera with a vertical field of view."""
    ORTHOGRAPHIC = "orthographic"
    """Parallel projection showing a fixed world height."""
    OBLIQUE = "oblique"
    """Oblique parallel projection (the "blown-off roof" view of ukiyo-e): orthographic, with
    the view direction drawn as a receding axis at ``angle_deg`` on screen, ``depth_scale`` of
    its length (cavalier 1, cabinet 0.5)."""
    REVERSE = "reverse"
    """Reverse perspective: the centre of projection lies beyond the scene, so farther things
    are drawn larger, by ``strength`` ([0, 1); 0 is parallel)."""


@dataclass(frozen=True)
class Camera:
    """A camera at ``eye`` looking at ``target``.

    ``size`` is the vertical field of view in degrees for :attr:`Projection.PERSPECTIVE`
    ([1, 170]) and the visible world height (at the target's depth) for the parallel
    projections. ``angle_deg`` ([-360, 360], anticlockwise from the image's x axis) and
    ``depth_scale`` ([0, 4]) draw the receding axis of :attr:`Projection.OBLIQUE`: a point one
    unit deeper than the target moves ``depth_scale`` units that way on screen. For
    :attr:`Projection.REVERSE` a point at depth z appears 1 / (1 - ``strength`` (z - d) / d)
    times as large as at the target's depth d, the centre of projection at depth
    d (1 + 1 / strength), which ``far`` must stay before. ``near`` and ``far`` bound the
    visible depth (world units, 0 < near < far). ValueError when ``eye``
    equals ``target``, ``up`` is along the view or a number is out of range;
    :class:`ukiyoe.errors.InputTypeError` (a TypeError) for a point or number of the wrong type.
    """

    eye: Vec3
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    projection: Projection = Projection.PERSPECTIVE
    size: float = 35.0
    near: float = 0.1
    far: float = 1000.0
    angle_deg: float = 45.0
    depth_scale: float = 0.5
    strength: float = 0.5

    def __post_init__(self) -> None:
        for name in ("eye", "target", "up"):
            object.__setattr__(self, name, _point(name, getattr(self, name)))
        for name in ("size", "near", "far", "angle_deg", "depth_scale", "strength"):
            object.__setattr__(self, name, _number(name, getattr(self, name)))
        if not isinstance(self.projection, Projection):
            raise _type_error("projection", "a ukiyoe.Projection", self.projection)
        # Checked about its own target, as the core sees it far from the world origin.
        _ukiyoe.validate_camera(self._native(np.asarray(self.target)))

    @classmethod
    def look_at(
        cls,
        eye: Any,
        target: Any = (0.0, 0.0, 0.0),
        up: Any = (0.0, 1.0, 0.0),
        *,
        fov_y_deg: float = 35.0,
        near: float | None = None,
        far: float | None = None,
    ) -> Camera:
        """A perspective camera; ``near`` and ``far`` default to 1/1000 and 1000 times the
        eye-to-target distance."""
        size = _number("fov_y_deg", fov_y_deg)
        return cls._aimed(eye, target, up, Projection.PERSPECTIVE, size, near, far)

    @classmethod
    def orthographic(
        cls,
        eye: Any,
        target: Any = (0.0, 0.0, 0.0),
        up: Any = (0.0, 1.0, 0.0),
        *,
        height: float,
        near: float | None = None,
        far: float | None = None,
    ) -> Camera:
        """An orthographic camera showing ``height`` world units vertically."""
        size = _number("height", height)
        return cls._aimed(eye, target, up, Projection.ORTHOGRAPHIC, size, near, far)

    @classmethod
    def oblique(
        cls,
        eye: Any,
        target: Any = (0.0, 0.0, 0.0),
        up: Any = (0.0, 1.0, 0.0),
        *,
        height: float,
        angle_deg: float = 45.0,
        depth_scale: float = 0.5,
        near: float | None = None,
        far: float | None = None,
    ) -> Camera:
        """An oblique parallel camera looking from ``eye`` at ``target``, showing ``height``
        world units vertically at the target's depth, its receding axis at ``angle_deg`` and
        ``depth_scale`` (0.5 cabinet, 1 cavalier; see :attr:`Projection.OBLIQUE`)."""
        size = _number("height", height)
        camera = cls._aimed(eye, target, up, Projection.OBLIQUE, size, near, far)
        return dataclasses.replace(camera, angle_deg=angle_deg, depth_scale=depth_scale)

    @classmethod
    def reverse_perspective(
        cls,
        eye: Any,
        target: Any = (0.0, 0.0, 0.0),
        up: Any = (0.0, 1.0, 0.0),
        *,
        height: float,
        strength: float = 0.5,
        near: float | None = None,
        far: float | None = None,
    ) -> Camera:
        """A reverse-perspective camera looking from ``eye`` at ``target``: ``height`` world
        units show vertically at the target's depth, and farther things are larger by
        ``strength`` (see :attr:`Projection.REVERSE`). ``far`` defaults to just before the
        centre of projection (1000 times the distance for strength 0)."""
        size = _number("height", height)
        s = _number("strength", strength)
        distance = _distance(eye, target)
        if far is None:
            far = distance * 1e3 if s <= 0 else 0.99 * distance * (1.0 + 1.0 / s)
        near = distance * 1e-3 if near is None else near
        return cls(eye, target, up, Projection.REVERSE, size, near, far, strength=s)

    @classmethod
    def _aimed(
        cls,
        eye: Any,
        target: Any,
        up: Any,
        projection: Projection,
        size: float,
        near: float | None,
        far: float | None,
    ) -> Camera:
        """A camera at ``eye`` looking at ``target``; ``near`` and ``far`` default to 1/1000
        and 1000 times the eye-to-target distance."""
        distance = _distance(eye, target)
        near = distance * 1e-3 if near is None else near
        far = distance * 1e3 if far is None else far
        return cls(eye, target, up, projection, size, near, far)

    @classmethod
    def fit(
        cls,
        scene: Scene,
        azimuth_deg: float = 30.0,
        elevation_deg: float = 20.0,
        aspect: float = 16 / 9,
        *,
        fov_y_deg: float = 35.0,
        projection: Projection = Projection.PERSPECTIVE,
        angle_deg: float = 45.0,
        depth_scale: float = 0.5,
        strength: float = 0.5,
    ) -> Camera:
        """A camera that frames every visible object of ``scene``.

        It sits on a sphere about the scene's centre, ``azimuth_deg`` around +Y (0 looks down
        -Z from +Z) and ``elevation_deg`` above the horizon ((-90, 90)), for images of
        width/height ``aspect``. ValueError for a scene with no visible object.
        """
        if not isinstance(scene, Scene):
            raise _type_error("scene", "a ukiyoe.Scene", scene)
        if not isinstance(projection, Projection):
            raise _type_error("projection", "a ukiyoe.Projection", projection)
        origin = scene._origin()
        bounds = scene.bounds()
        if bounds is None:
            raise ValueError("cannot fit a camera to a scene with no visible objects")
        centre, radius = bounds
        desc = _ukiyoe.fit_camera(
            tuple((centre - origin).tolist()),
            radius,
            _number("azimuth_deg", azimuth_deg),
            _number("elevation_deg", elevation_deg),
            projection.value,
            _number("fov_y_deg", fov_y_deg),
            _number("angle_deg", angle_deg),
            _number("depth_scale", depth_scale),
            _number("strength", strength),
            _number("aspect", aspect),
        )
        return cls._from_native(desc, origin)

    @classmethod
    def _from_native(cls, desc: tuple[Any, ...], origin: np.ndarray | None = None) -> Camera:
        eye, target, up, kind, size, near, far, angle_deg, depth_scale, strength = desc
        if origin is not None:
            eye, target = (tuple((np.asarray(p) + origin).tolist()) for p in (eye, target))
        projection = Projection(kind)
        return cls(eye, target, up, projection, size, near, far, angle_deg, depth_scale, strength)

    def project(
        self,
        points: Any,
        width: int,
        height: int,
        transform: Any = None,
    ) -> np.ndarray:
        """Projects ``(n, 3)`` points (of an object placed by ``transform``, a 4x4 matrix;
        default identity) into a ``width`` x ``height`` image.

        Returns ``(n, 3) float32``: pixel x, pixel y and depth in [0, 1]; rows of NaN for
        points outside the near/far range.
        """
        array = _positions(points, "points")
        origin = np.asarray(self.target)
        placed = np.eye(4) if transform is None else _transform(transform)
        rows = _matrix_rows(_shifted(-origin) @ placed)
        return _ukiyoe.project_points(
            self._native(origin), rows, array, _count("width", width), _count("height", height)
        )

    def _native(self, origin: np.ndarray) -> dict[str, Any]:
        """The description the native module takes, in coordinates from ``origin`` (a scene's
        :meth:`Scene._origin`, so that both are seen from the same place)."""
        eye, target = (tuple((np.asarray(p) - origin).tolist()) for p in (self.eye, self.target))
        return {
            "eye": eye,
            "target": target,
            "up": self.up,
            "projection": self.projection.value,
            "size": self.size,
            "near": self.near,
            "far": self.far,
            "angle_deg": self.angle_deg,
            "depth_scale": self.depth_scale,
            "strength": self.strength,
        }


def _distance(eye: Any, target: Any) -> float:
    e, t = _point("eye", eye), _point("target", target)
    distance = math.dist(e, t)
    if distance == 0.0:
        raise ValueError(f"eye must differ from target, both are {e}")
    return distance
