"""A procedural print, built in code with numpy (no files): Mt Fuji with a snow cap, a great
wave with boats, a five-storey pagoda on an island, three boxes and a red sun.

``ukiyoe demo -o ukiyoe-demo.png`` renders it. The builders (:func:`pagoda`, :func:`boxes`,
...) also make the procedural scenes of the benchmark.
"""

from __future__ import annotations

import math
import os

import numpy as np

from .camera import Camera
from .frame import Frame
from .renderer import Renderer
from .scene import Mesh, Scene
from .styles import Bokashi1, Bokashi2, LineStyle, Noise, Pattern

__all__ = [
    "boat",
    "boxes",
    "demo_camera",
    "demo_scene",
    "great_wave",
    "mount_fuji",
    "pagoda",
    "render_demo",
]

Arrays = tuple[np.ndarray, np.ndarray]


def _grid(points: np.ndarray, wrap: bool = False) -> Arrays:
    """Triangulates a ``(rows, cols, 3)`` grid of points; ``wrap`` joins the last column to
    the first. Faces wind counter-clockwise seen from the side the rows-by-cols order makes
    (rows up, cols to the right)."""
    rows, cols, _ = points.shape
    index = np.arange(rows * cols).reshape(rows, cols)
    right = np.roll(index, -1, axis=1) if wrap else index[:, 1:]
    left = index if wrap else index[:, :-1]
    a, b = left[:-1], right[:-1]
    c, d = right[1:], left[1:]
    faces = np.concatenate(
        [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    )
    return points.reshape(-1, 3), faces


def _merge(*parts: Arrays) -> Arrays:
    positions, faces, offset = [], [], 0
    for p, f in parts:
        positions.append(p)
        faces.append(f + offset)
        offset += len(p)
    return np.concatenate(positions), np.concatenate(faces)


def _fan(ring: np.ndarray, centre: np.ndarray, upward: bool) -> Arrays:
    """Closes a ring of points with a triangle fan about ``centre``."""
    n = len(ring)
    i = np.arange(n)
    faces = np.stack([np.full(n, n), i, (i + 1) % n], -1)
    if not upward:
        faces = faces[:, ::-1]
    return np.concatenate([ring, centre[None]]), faces


def _box(size: tuple[float, float, float]) -> Arrays:
    """An axis-aligned box centred on the origin: 8 vertices, 12 triangles."""
    sx, sy, sz = (s / 2 for s in size)
    corners = np.array(
        [[x, y, z] for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)], dtype=np.float64
    )
    faces = np.array(
        [
            [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5],  # -x, +x
            [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],  # -y, +y
            [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],  # -z, +z
        ]
    )  # fmt: skip
    return corners, faces


def translation(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 translation matrix."""
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def rotation_y(degrees: float) -> np.ndarray:
    """A 4x4 rotation about +Y (counter-clockwise seen from above)."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    m = np.eye(4)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
    return m


def rotation_x(degrees: float) -> np.ndarray:
    """A 4x4 rotation about +X."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    m = np.eye(4)
    m[1, 1], m[1, 2], m[2, 1], m[2, 2] = c, -s, s, c
    return m


def scaling(s: float) -> np.ndarray:
    """A 4x4 uniform scale."""
    m = np.eye(4)
    m[0, 0] = m[1, 1] = m[2, 2] = s
    return m


def _fuji_surface(theta: np.ndarray, t: np.ndarray, radius: float, height: float) -> np.ndarray:
    """Points of the mountain's concave slope at azimuths ``theta`` and heights ``t`` in
    [0, 1] (base to summit rim); ridges come from a few fixed sines."""
    ridge = 1.0 + (0.035 * np.sin(7 * theta + 0.4) + 0.02 * np.sin(17 * theta + 1.3)) * (1 - t)
    s = 1.0 - 0.9 * t  # radius fraction: the rim is 10% of the base
    r = radius * s * ridge
    y = height * ((1.0 - s) / 0.9) ** 0.55
    x, y, z = np.broadcast_arrays(r * np.cos(theta), y, -r * np.sin(theta))
    return np.stack([x, y, z], -1)


def mount_fuji(
    radius: float = 24.0, height: float = 14.0, segments: int = 160
) -> tuple[Arrays, Arrays]:
    """The mountain and its snow cap, as ``((positions, faces), (positions, faces))``.

    The slope is concave like Fuji's; the snow line zigzags down the ridges.
    """
    theta = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    t = np.linspace(0.0, 1.0, 28)
    body = _grid(_fuji_surface(theta[None, :], t[:, None], radius, height), wrap=True)
    rim = _fuji_surface(theta, np.ones_like(theta), radius, height)
    crater = np.array([0.0, height * 0.97, 0.0])
    mountain = _merge(body, _fan(rim, crater, upward=True))

    # The snow starts lower down the ridges and has a jagged lower edge.
    line = 0.62 + 0.08 * np.sin(7 * theta + 0.4 + np.pi) + 0.05 * np.sin(23 * theta + 2.0)
    line += 0.04 * np.where(np.arange(segments) % 2 == 0, 1.0, -1.0)
    rows = np.linspace(0.0, 1.0, 10)[:, None]
    t_snow = line[None, :] + (1.0 - line[None, :]) * rows
    snow_points = _fuji_surface(theta[None, :], t_snow, radius * 1.004, height)
    snow_points[..., 1] += height * 0.004
    snow = _merge(
        _grid(snow_points, wrap=True),
        _fan(snow_points[-1], crater + [0.0, height * 0.004, 0.0], upward=True),
    )
    return mountain, snow


def great_wave(length: float = 9.0, samples: int = 44, stations: int = 36) -> tuple[Arrays, Arrays]:
    """A curling wave swept along z: ``(body, crest)``, the crest being the white lip.

    The profile, in the (x, y) plane, rises from the sea as a concave face and curls forward
    (+x) and down. The wave is tallest at its near end (+z), which is capped so the curl
    shows there in section, and sinks below the sea towards its far end.
    """
    s = np.linspace(0.0, 1.0, samples)
    rise = s < 0.35
    u = np.where(rise, s / 0.35, 0.0) * (np.pi / 2)
    # Spiral about (0.6, 2.4): from the left of the centre over the top and down in front.
    k = np.where(rise, 0.0, (s - 0.35) / 0.65)
    phi = np.pi - k * 1.55 * np.pi
    rho = 2.4 * (1.0 - 0.62 * k)
    x = np.where(rise, -7.0 + 5.2 * np.sin(u), 0.6 + rho * np.cos(phi))
    y = np.where(rise, 2.4 * (1.0 - np.cos(u)), 2.4 + rho * np.sin(phi))
    outer = np.stack([x, y], -1)
    tangent = np.gradient(outer, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.stack([tangent[:, 1], -tangent[:, 0]], -1)  # to the right of travel: inside
    thickness = 0.55 * (1.0 - s) ** 1.3 + 0.02
    inner = outer + normal * thickness[:, None]

    z = np.linspace(-length / 2, length / 2, stations)
    envelope = np.sin(np.linspace(0.0, np.pi / 2, stations)) ** 1.5
    sway = 0.35 * np.sin(np.linspace(0, 3 * np.pi, stations))

    def sweep(profile: np.ndarray) -> np.ndarray:
        px = profile[None, :, 0] * (0.55 + 0.45 * envelope[:, None]) + sway[:, None]
        py = profile[None, :, 1] * envelope[:, None] - (1.0 - envelope[:, None]) * 1.2
        pz = np.broadcast_to(z[:, None], px.shape)
        return np.stack([px, py, pz], -1)

    split = int(samples * 0.8)

    def solid(lo: int, hi: int) -> Arrays:
        out, inn = sweep(outer[lo:hi]), sweep(inner[lo:hi])
        # One closed loop per station: along the outside, back along the inside.
        shell = _grid(np.concatenate([out, inn[:, ::-1]], axis=1), wrap=True)
        # The near end's section: the band between the outside and the inside.
        cap = _grid(np.stack([inn[-1], out[-1]]))
        return _merge(shell, cap)

    return solid(0, split + 1), solid(split, samples)


def boat(length: float = 5.0, width: float = 1.0, depth: float = 0.5) -> Arrays:
    """A long oshiokuri-bune along x: a closed hull with a flat deck and a row of crouching
    rowers (small blocks)."""
    stations = 24
    t = np.linspace(0.0, 1.0, stations)
    half_width = (np.sin(np.pi * t) ** 0.6) * width / 2
    sheer = depth * (0.6 * (2 * t - 1) ** 4)  # bow and stern rise
    a = np.linspace(0.0, np.pi, 9)
    section = np.stack([-np.cos(a), -np.sin(a) * 0.9], -1)  # U from left gunwale to right
    pts = np.empty((stations, len(a), 3))
    pts[..., 0] = ((t - 0.5) * length)[:, None]
    pts[..., 1] = section[None, :, 1] * depth + sheer[:, None]
    pts[..., 2] = section[None, :, 0] * half_width[:, None]
    parts = [_grid(pts, wrap=True)]
    for x in np.linspace(-0.3, 0.3, 5) * length:
        p, f = _box((0.28, 0.3, 0.34))
        parts.append((p + [x, 0.15, 0.0], f))
    return _merge(*parts)


def pagoda(tiers: int = 5, perimeter: int = 48) -> tuple[Arrays, Arrays]:
    """A five-storey pagoda of a few thousand triangles: ``(walls, roofs)``.

    Each storey is a box under a hipped roof whose eaves curve up at the corners; a spire
    with rings crowns it.
    """
    walls, roofs = [], []
    base = 0.0
    side = np.linspace(0.0, 4.0, perimeter, endpoint=False)

    def square(half: float, lift_at_corner: float, y: float) -> np.ndarray:
        # A square ring sampled evenly along its perimeter, lifted towards the corners.
        edge = np.floor(side).astype(int)
        f = side - edge
        corners = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1], [1, 1]], dtype=np.float64)
        xz = corners[edge] + (corners[edge + 1] - corners[edge]) * f[:, None]
        to_corner = np.minimum(f, 1.0 - f) * 2.0  # 0 at a corner, 1 mid-side
        yy = y + lift_at_corner * (1.0 - to_corner) ** 3
        return np.stack([xz[:, 0] * half, yy, -xz[:, 1] * half], -1)

    for tier in range(tiers):
        w = 1.25 * (1.0 - 0.11 * tier)
        storey = 0.85 if tier == 0 else 0.62
        body_p, body_f = _box((2 * w * 0.72, storey, 2 * w * 0.72))
        body_p = body_p + [0.0, base + storey / 2, 0.0]
        walls.append((body_p, body_f))
        eave_y = base + storey
        rows = np.linspace(0.0, 1.0, 6)
        ring = [
            square(w * (1.7 - 0.95 * r), 0.28 * (1.0 - r) ** 1.5, eave_y + 0.42 * r**0.8)
            for r in rows
        ]
        top = _grid(np.stack(ring)[:, ::-1], wrap=True)
        under_ring = [
            square(w * (1.7 - (1.7 - 0.72) * r), 0.28 * (1.0 - r) ** 2, eave_y - 0.06 * (1 - r))
            for r in np.linspace(0.0, 1.0, 3)
        ]
        under = _grid(np.stack(under_ring), wrap=True)
        cap = _fan(ring[-1], np.array([0.0, eave_y + 0.42, 0.0]), upward=True)
        roofs.append(_merge(top, under, cap))
        base = eave_y + 0.42 - 0.05

    # The spire: a thin shaft with nine rings.
    theta = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
    heights = np.linspace(base, base + 2.2, 40)
    radii = 0.06 + 0.07 * (np.sin(np.linspace(0, 9 * np.pi, 40)) > 0.6)
    shaft = np.stack(
        [
            radii[:, None] * np.cos(theta)[None],
            np.broadcast_to(heights[:, None], (40, 12)),
            -radii[:, None] * np.sin(theta)[None],
        ],
        -1,
    )
    spire = _merge(
        _grid(shaft, wrap=True), _fan(shaft[-1], np.array([0.0, base + 2.4, 0.0]), upward=True)
    )
    roofs.append(spire)
    return _merge(*walls), _merge(*roofs)


def boxes() -> list[tuple[Arrays, np.ndarray]]:
    """The paper's "Boxes" scene: three boxes (36 triangles) with their transforms."""
    return [
        (_box((1.0, 1.0, 1.0)), translation(0.0, 0.5, 0.0) @ rotation_y(20)),
        (_box((0.7, 0.7, 0.7)), translation(1.1, 0.35, 0.5) @ rotation_y(-15)),
        (_box((0.5, 0.5, 0.5)), translation(0.45, 1.25, 0.1) @ rotation_y(40)),
    ]


def _disc(radius: float, segments: int = 64) -> Arrays:
    a = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a), np.zeros_like(a)], -1)
    return _fan(ring, np.zeros(3), upward=True)


def _island(radius: float = 4.0, height: float = 1.0) -> Arrays:
    theta = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
    t = np.linspace(0.0, 1.0, 8)
    r = radius * np.cos(t * np.pi / 2)[:, None] * (1 + 0.05 * np.sin(5 * theta))[None]
    y = height * np.sin(t * np.pi / 2)[:, None] ** 0.7 + 0 * theta[None] - 0.15
    pts = np.stack([r * np.cos(theta)[None], y, -r * np.sin(theta)[None]], -1)
    return _merge(
        _grid(pts[:-1], wrap=True), _fan(pts[-2], np.array([0.0, height - 0.15, 0.0]), True)
    )


_INK = LineStyle(stroke_width_px=2.6)
_FINE = LineStyle(stroke_width_px=1.6, crease_angle_deg=50)


def demo_scene() -> Scene:
    """The demo print as a :class:`Scene` (about 25k triangles, 15 objects)."""
    scene = Scene()
    edges_only = LineStyle(creases=False, silhouettes=False, stroke_width_px=2.0)
    sea_p = np.array([[-120, 0, 30], [120, 0, 30], [120, 0, -90], [-120, 0, -90]], float)
    scene.add_mesh(
        (sea_p, [[0, 1, 2], [0, 2, 3]]),
        name="sea",
        colour=(0.16, 0.31, 0.50),
        fill=Pattern("seigaiha", ink=(0.80, 0.86, 0.90), scale=0.1),
        noise=Noise(strength=0.25),
        lines=edges_only,
    )
    scene.add_mesh(
        _disc(5.0),
        name="sun",
        colour=(0.84, 0.30, 0.22),
        noise=Noise(strength=0.15),
        lines=LineStyle(enabled=False),
        transform=translation(24.0, 19.0, -88.0),
    )
    mountain, snow = mount_fuji()
    fuji_at = translation(-1.0, -2.5, -58.0)
    scene.add_mesh(
        mountain,
        name="fuji",
        colour=(0.47, 0.58, 0.74),
        fill=Bokashi1(shade=(0.12, 0.18, 0.34), rate=0.9, offset=0.2),
        lines=_INK,
        transform=fuji_at,
    )
    scene.add_mesh(
        snow,
        name="snow",
        colour=(0.98, 0.97, 0.94),
        fill=Bokashi2(shade=(0.72, 0.78, 0.88)),
        noise=Noise(strength=0.15),
        lines=LineStyle(stroke_width_px=2.2, creases=False),
        transform=fuji_at,
    )
    body, crest = great_wave()
    wave_at = translation(-8.5, -0.3, -8.0) @ rotation_y(-12) @ scaling(1.5)
    scene.add_mesh(
        body,
        name="wave",
        colour=(0.22, 0.42, 0.66),
        fill=Bokashi1(shade=(0.07, 0.13, 0.30), rate=0.8),
        lines=_INK,
        transform=wave_at,
    )
    scene.add_mesh(
        crest,
        name="crest",
        colour=(0.96, 0.96, 0.92),
        noise=Noise(strength=0.2),
        lines=_INK,
        transform=wave_at,
    )
    hull = boat()
    for i, (x, y, z, yaw, roll) in enumerate(
        [(-2.5, 0.2, 3.0, 18, 6), (2.0, 0.15, -2.5, -10, -4), (-0.5, 0.15, -12.0, 8, 3)]
    ):
        scene.add_mesh(
            hull,
            name=f"boat{i}",
            colour=(0.86, 0.70, 0.42),
            fill=Bokashi2(shade=(0.45, 0.32, 0.17)),
            lines=_INK,
            transform=translation(x, y, z) @ rotation_y(yaw) @ rotation_x(roll),
        )
    island_at = translation(9.0, 0.0, -10.0)
    scene.add_mesh(
        _island(),
        name="island",
        colour=(0.50, 0.60, 0.42),
        fill=Bokashi2(shade=(0.22, 0.30, 0.20)),
        lines=_INK,
        transform=island_at,
    )
    walls, roofs = pagoda()
    pagoda_at = island_at @ translation(0.3, 0.78, -0.5) @ rotation_y(25) @ scaling(1.35)
    scene.add_mesh(
        walls,
        name="pagoda walls",
        colour=(0.80, 0.33, 0.22),
        fill=Bokashi2(shade=(0.45, 0.14, 0.10)),
        lines=_FINE,
        transform=pagoda_at,
    )
    scene.add_mesh(
        roofs,
        name="pagoda roofs",
        colour=(0.28, 0.30, 0.31),
        fill=Bokashi2(shade=(0.10, 0.11, 0.12)),
        lines=_FINE,
        transform=pagoda_at,
    )
    palette = [(0.84, 0.66, 0.36), (0.86, 0.55, 0.55), (0.55, 0.53, 0.50)]
    for i, ((p, f), place) in enumerate(boxes()):
        scene.add_mesh(
            Mesh(p, f),
            name=f"box{i}",
            colour=palette[i],
            lines=_INK,
            transform=island_at
            @ translation(-3.3, 0.35, 1.9)
            @ rotation_y(-20)
            @ scaling(1.2)
            @ place,
        )
    scene.add_light((-30.0, 60.0, 40.0), strength=None)
    return scene


def demo_camera() -> Camera:
    """The demo's view: low over the water towards Fuji (composed for 16:9)."""
    return Camera.look_at((0.0, 2.6, 15.0), (0.0, 4.2, -20.0), fov_y_deg=42.0, near=0.5, far=300.0)


def render_demo(
    path: str | os.PathLike[str] | None = None, width: int = 1280, height: int = 720
) -> Frame:
    """Renders the demo print, saving it to ``path`` when given."""
    renderer = Renderer(width, height)
    frame = renderer.render_frame(demo_scene(), demo_camera())
    if path is not None:
        frame.save(path)
    return frame
