"""Meshes, objects, lights and scenes.

A :class:`Mesh` is immutable and shared: adding one mesh to a scene several times draws it
several times but uploads it to the GPU once.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _ukiyoe
from .styles import (
    RGB,
    ColourLike,
    Fill,
    Flat,
    LineStyle,
    Noise,
    _number,
    check_fill,
    rgb,
)

if TYPE_CHECKING:
    import trimesh

    from .camera import Camera

__all__ = ["Mesh", "SceneObject", "Light", "Scene", "ObjectEdges", "load_meshes"]

MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")
"""File types :func:`load_meshes` reads (through trimesh)."""

DEFAULT_COLOUR: RGB = (0.17, 0.30, 0.49)


def _positions(value: Any, name: str = "positions") -> np.ndarray:
    """An ``(n, 3) float32`` C-contiguous copy-if-needed of ``value``; ValueError otherwise."""
    array = np.asarray(value)
    if (
        array.ndim != 2
        or array.shape[1] != 3
        or not (np.issubdtype(array.dtype, np.floating) or np.issubdtype(array.dtype, np.integer))
    ):
        raise ValueError(f"{name} must be (n, 3) float, got {array.shape} {array.dtype}")
    array = np.ascontiguousarray(array, dtype=np.float32)
    finite = np.isfinite(array)
    if not np.all(finite):
        row = int(np.argwhere(~finite)[0][0])
        raise ValueError(f"{name} must be finite, but row {row} is {array[row].tolist()}")
    return array


def _faces(value: Any, vertex_count: int) -> np.ndarray:
    """An ``(m, 3) uint32`` C-contiguous array of vertex indices; ValueError otherwise."""
    array = np.asarray(value)
    if array.ndim != 2 or array.shape[1] != 3 or not np.issubdtype(array.dtype, np.integer):
        raise ValueError(f"faces must be (m, 3) int, got {array.shape} {array.dtype}")
    if array.size and (int(array.min()) < 0 or int(array.max()) >= vertex_count):
        bad = int(array.min()) if int(array.min()) < 0 else int(array.max())
        raise ValueError(f"faces must index vertices 0 to {vertex_count - 1}, got index {bad}")
    return np.ascontiguousarray(array, dtype=np.uint32)


def _matrix_rows(value: Any) -> tuple[float, ...]:
    """A 4x4 transform as 16 row-major floats; ValueError unless finite and 4x4."""
    array = np.asarray(value, dtype=np.float64)
    if array.shape != (4, 4):
        raise ValueError(f"transform must be a 4x4 matrix, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError("transform must be finite")
    return tuple(float(v) for v in array.ravel())


def _readonly(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


class Mesh:
    """A welded, validated triangle mesh (immutable).

    ``positions`` is ``(n, 3)`` float (float32 or float64), ``faces`` is ``(m, 3)`` int indices
    into it. Vertices at exactly the same position are welded (so UV seams do not become
    boundaries); degenerate triangles are dropped and counted in :attr:`dropped_degenerate`.
    Meshes as they come from the internet are repaired: repeated faces are dropped
    (:attr:`duplicate_faces`) and windings made consistent (:attr:`flipped_faces`,
    :attr:`non_orientable_parts`). ValueError for wrong shapes or dtypes, non-finite
    coordinates, indices out of range and meshes with nothing left to draw.
    """

    def __init__(self, positions: Any, faces: Any) -> None:
        points = _positions(positions)
        if len(points) == 0:
            raise ValueError("mesh has no vertices")
        triangles = _faces(faces, len(points))
        if len(triangles) == 0:
            raise ValueError("mesh has no triangles")
        self._native = _ukiyoe.Mesh(points, triangles)

    @classmethod
    def from_trimesh(cls, mesh: trimesh.Trimesh) -> Mesh:
        """A mesh from a ``trimesh.Trimesh``'s vertices and faces."""
        return cls(mesh.vertices, mesh.faces)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Mesh:
        """The one mesh of a file, all its parts merged in world space (see
        :func:`load_meshes` to keep them apart)."""
        parts = load_meshes(path)
        if len(parts) == 1 and np.array_equal(parts[0][1], np.eye(4)):
            return parts[0][0]
        positions, faces, offset = [], [], 0
        for mesh, transform, _ in parts:
            points = mesh.positions.astype(np.float64)
            moved = points @ transform[:3, :3].T + transform[:3, 3]
            positions.append(moved)
            faces.append(mesh.triangles.astype(np.int64) + offset)
            offset += len(points)
        return cls(np.concatenate(positions), np.concatenate(faces))

    @property
    def id(self) -> int:
        """A process-unique id (the GPU keeps one copy per id)."""
        return self._native.id

    @property
    def vertex_count(self) -> int:
        """Number of welded vertices."""
        return self._native.vertex_count

    @property
    def triangle_count(self) -> int:
        """Number of triangles kept."""
        return self._native.triangle_count

    @property
    def edge_count(self) -> int:
        """Number of edges of the welded edge graph."""
        return self._native.edge_count

    @property
    def dropped_degenerate(self) -> int:
        """Number of input triangles dropped for zero area or a repeated vertex."""
        return self._native.dropped_degenerate

    @property
    def duplicate_faces(self) -> int:
        """Number of input triangles dropped because an earlier one has the same three
        vertices (in any order or winding): doubled faces would draw as boundaries."""
        return self._native.duplicate_faces

    @property
    def flipped_faces(self) -> int:
        """Number of triangles turned round so that each connected part winds one way (the
        way most of its faces did; closed parts counter-clockwise from outside): a flipped
        face would make its edges silhouettes and creases."""
        return self._native.flipped_faces

    @property
    def non_orientable_parts(self) -> int:
        """Number of connected parts with no consistent winding (a Möbius strip); they still
        draw their true outline."""
        return self._native.non_orientable_parts

    @property
    def centre(self) -> np.ndarray:
        """Centre of the bounding box, ``(3,) float32``, object units."""
        return _readonly(np.array(self._native.centre, dtype=np.float32))

    @property
    def radius(self) -> float:
        """Radius of the sphere about :attr:`centre` holding every vertex, object units."""
        return self._native.radius

    @cached_property
    def positions(self) -> np.ndarray:
        """Welded vertex positions, ``(n, 3) float32``, read-only."""
        return _readonly(self._native.positions())

    @cached_property
    def triangles(self) -> np.ndarray:
        """Triangles over welded vertices, ``(m, 3) uint32``, read-only."""
        return _readonly(self._native.triangles())

    @cached_property
    def face_normals(self) -> np.ndarray:
        """Unit normal of each triangle (counter-clockwise winding), ``(m, 3) float32``."""
        return _readonly(self._native.face_normals())

    def __repr__(self) -> str:
        repairs = "".join(
            f", {name}={count}"
            for name in ("dropped_degenerate", "duplicate_faces", "flipped_faces")
            if (count := getattr(self, name))
        )
        return (
            f"Mesh(vertices={self.vertex_count}, triangles={self.triangle_count}, "
            f"edges={self.edge_count}{repairs})"
        )


def load_meshes(
    path: str | os.PathLike[str],
) -> list[tuple[Mesh, np.ndarray, RGB | None]]:
    """Reads a mesh file (OBJ, PLY, STL, OFF, GLB or GLTF) through trimesh.

    Returns one ``(mesh, transform, colour)`` per geometry instance in the file, in the file's
    order: ``transform`` is the 4x4 object-to-world matrix of the file's scene graph and
    ``colour`` the material's main colour, or None. FileNotFoundError for a missing file,
    ValueError for an unsupported, corrupt or empty one.
    """
    import trimesh

    file = Path(path)
    if not file.is_file():
        raise FileNotFoundError(f"no such mesh file: {file}")
    suffix = file.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise ValueError(
            f"unsupported mesh file type {suffix or '(none)'!r} for {file}; "
            f"expected one of {', '.join(MESH_SUFFIXES)}"
        )
    try:
        loaded = trimesh.load_scene(file, process=False)
    except Exception as error:  # trimesh raises many types for bad files
        raise ValueError(f"cannot read {file}: {error}") from error
    result = []
    for node in loaded.graph.nodes_geometry:
        transform, geometry_name = loaded.graph[node]
        geometry = loaded.geometry.get(geometry_name)
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue
        mesh = Mesh(geometry.vertices, geometry.faces)
        result.append((mesh, np.asarray(transform, dtype=np.float64), _material_colour(geometry)))
    if not result:
        raise ValueError(f"{file} holds no triangles")
    return result


def _material_colour(geometry: trimesh.Trimesh) -> RGB | None:
    material = getattr(geometry.visual, "material", None)
    colour = getattr(material, "main_color", None)
    if colour is None:
        return None
    r, g, b = (float(c) / 255.0 for c in np.asarray(colour)[:3])
    return (r, g, b)


class SceneObject:
    """One drawn object: a shared :class:`Mesh` placed by a 4x4 ``transform`` (object to
    world), with its colour block (``colour``, ``fill``, ``noise``) and keyblock (``lines``).

    Attributes may be changed between frames; each is checked when set.
    """

    __slots__ = ("mesh", "transform", "colour", "fill", "noise", "lines", "visible", "name")

    mesh: Mesh
    transform: np.ndarray
    colour: RGB
    fill: Fill
    noise: Noise
    lines: LineStyle
    visible: bool
    name: str

    def __init__(
        self,
        mesh: Mesh,
        transform: Any = None,
        colour: ColourLike = DEFAULT_COLOUR,
        fill: Fill | None = None,
        noise: Noise | None = None,
        lines: LineStyle | None = None,
        visible: bool = True,
        name: str = "",
    ) -> None:
        self.mesh = mesh
        self.transform = np.eye(4) if transform is None else transform
        self.colour = rgb(colour, "colour")
        self.fill = Flat() if fill is None else fill
        self.noise = Noise() if noise is None else noise
        self.lines = LineStyle() if lines is None else lines
        self.visible = visible
        self.name = name

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "mesh" and not isinstance(value, Mesh):
            raise ValueError(f"mesh must be a ukiyoe.Mesh, got {type(value).__name__}")
        if name == "transform":
            _matrix_rows(value)
            value = _readonly(np.array(value, dtype=np.float64))
        elif name == "colour":
            value = rgb(value, "colour")
        elif name == "fill":
            value = check_fill(value)
        elif name == "noise" and not isinstance(value, Noise):
            raise ValueError(f"noise must be a Noise, got {type(value).__name__}")
        elif name == "lines" and not isinstance(value, LineStyle):
            raise ValueError(f"lines must be a LineStyle, got {type(value).__name__}")
        elif name == "visible":
            value = bool(value)
        elif name == "name":
            value = str(value)
        object.__setattr__(self, name, value)

    def _native(self) -> tuple[Any, ...]:
        return (
            self.mesh._native,
            _matrix_rows(self.transform),
            (self.colour, self.fill._native(), self.noise._native()),
            self.lines._native(),
            self.visible,
        )

    def __repr__(self) -> str:
        label = f"{self.name!r}, " if self.name else ""
        return f"SceneObject({label}{self.mesh!r}, fill={self.fill!r})"


@dataclass(frozen=True)
class Light:
    """A point light for the bokashi fills.

    ``strength`` is s in the paper's eq. 8 and 10, which falls off with the squared distance;
    None gives full strength at the scene's centre (the squared distance to it).
    """

    position: tuple[float, float, float]
    strength: float | None = None

    def __post_init__(self) -> None:
        from .camera import _point

        object.__setattr__(self, "position", _point("light position", self.position))
        if self.strength is not None:
            strength = _number("light strength", self.strength)
            if strength < 0:
                raise ValueError(f"light strength must be at least 0, got {strength}")
            object.__setattr__(self, "strength", strength)


@dataclass(frozen=True, eq=False)
class ObjectEdges:
    """The important edges of one object for one view (paper Algorithm 1).

    ``ids`` are local edge ids ``(k,) uint32`` ascending, ``kinds`` their flags ``(k,) uint8``
    (1 boundary, 2 crease, 4 silhouette; or-ed), ``id_offset`` what turns a local id ``e``
    into the id-image value ``id_offset + e + 1``.
    """

    object: int
    id_offset: int
    ids: np.ndarray
    kinds: np.ndarray

    BOUNDARY = 1
    CREASE = 2
    SILHOUETTE = 4

    def __repr__(self) -> str:
        return (
            f"ObjectEdges(object={self.object}, id_offset={self.id_offset}, {len(self.ids)} edges)"
        )


class Scene:
    """Objects and lights.

    >>> scene = Scene()
    >>> scene.add_mesh("teapot.obj", colour="#2b4c7e")  # doctest: +SKIP
    """

    def __init__(self) -> None:
        self.objects: list[SceneObject] = []
        self.lights: list[Light] = []

    def add_mesh(
        self,
        source: str | os.PathLike[str] | Mesh | trimesh.Trimesh | tuple[Any, Any],
        *,
        colour: ColourLike | None = None,
        fill: Fill | None = None,
        noise: Noise | None = None,
        lines: LineStyle | None = None,
        transform: Any = None,
        visible: bool = True,
        name: str | None = None,
    ) -> list[SceneObject]:
        """Adds a mesh and returns the objects made from it.

        ``source`` is a file path (see :func:`load_meshes`; a file with several geometries
        becomes several objects, each with its transform from the file), a :class:`Mesh`, a
        ``trimesh.Trimesh`` or a ``(positions, faces)`` pair. ``transform`` (4x4) places
        the objects in the world, applied after the file's own transforms. ``colour``
        defaults to the file's material colour, else Prussian blue.
        """
        parts = self._parts(source)
        place = np.eye(4) if transform is None else np.asarray(transform, dtype=np.float64)
        _matrix_rows(place)
        added = []
        for index, (mesh, own, file_colour) in enumerate(parts):
            label = name if name is not None else _default_name(source)
            if len(parts) > 1:
                label = f"{label}[{index}]"
            obj = SceneObject(
                mesh,
                transform=place @ own,
                colour=colour if colour is not None else file_colour or DEFAULT_COLOUR,
                fill=fill,
                noise=noise,
                lines=lines,
                visible=visible,
                name=label,
            )
            added.append(obj)
        self.objects.extend(added)
        return added

    @staticmethod
    def _parts(source: Any) -> list[tuple[Mesh, np.ndarray, RGB | None]]:
        if isinstance(source, Mesh):
            return [(source, np.eye(4), None)]
        if isinstance(source, (str, os.PathLike)):
            return load_meshes(source)
        if isinstance(source, tuple) and len(source) == 2:
            return [(Mesh(*source), np.eye(4), None)]
        if hasattr(source, "vertices") and hasattr(source, "faces"):
            return [(Mesh(source.vertices, source.faces), np.eye(4), None)]
        raise ValueError(
            "source must be a file path, a ukiyoe.Mesh, a trimesh.Trimesh or "
            f"(positions, faces), got {type(source).__name__}"
        )

    def add_light(self, position: Any, strength: float | None = None) -> Light:
        """Adds a point light (see :class:`Light`) and returns it."""
        light = Light(tuple(position), strength)
        self.lights.append(light)
        return light

    def add_default_light(self) -> Light:
        """Adds a light above, left of and in front of the visible objects (the classic
        print's sun), at full strength at their centre. ValueError when nothing is
        visible."""
        bounds = self.bounds()
        if bounds is None:
            raise ValueError("cannot place a default light in a scene with no visible objects")
        centre, radius = bounds
        position = np.asarray(centre, dtype=np.float64) + radius * np.array([-2.0, 3.0, 2.5])
        return self.add_light(position)

    def bounds(self) -> tuple[np.ndarray, float] | None:
        """``(centre (3,) float32, radius)`` of a sphere holding every visible object, in
        world units; None when nothing is visible."""
        found = _ukiyoe.scene_bounds((self._native_objects(), []))
        if found is None:
            return None
        centre, radius = found
        return _readonly(np.array(centre, dtype=np.float32)), radius

    def important_edges(self, camera: Camera) -> list[ObjectEdges]:
        """The important edges of every object seen by ``camera`` (Algorithm 1)."""
        edges = _ukiyoe.important_edges(self._native(), camera._native())
        return [
            ObjectEdges(obj, offset, _readonly(ids), _readonly(kinds))
            for obj, offset, ids, kinds in edges
        ]

    def _native_objects(self) -> list[tuple[Any, ...]]:
        return [obj._native() for obj in self.objects]

    def _native(self) -> tuple[list[tuple[Any, ...]], list[tuple[Any, ...]]]:
        """The description the native module takes: objects and lights."""
        objects = self._native_objects()
        lights = []
        centre = None
        for light in self.lights:
            strength = light.strength
            if strength is None:
                if centre is None:
                    found = _ukiyoe.scene_bounds((objects, []))
                    centre = np.zeros(3) if found is None else np.asarray(found[0])
                strength = max(float(np.sum((np.asarray(light.position) - centre) ** 2)), 1e-6)
            lights.append((light.position, strength))
        return (objects, lights)

    def __len__(self) -> int:
        return len(self.objects)

    def __iter__(self) -> Iterator[SceneObject]:
        return iter(self.objects)

    def __repr__(self) -> str:
        return f"Scene({len(self.objects)} objects, {len(self.lights)} lights)"


def _default_name(source: Any) -> str:
    if isinstance(source, (str, os.PathLike)):
        return Path(source).stem
    return "mesh"
