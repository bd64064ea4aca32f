"""Meshes, objects, lights and scenes.

A :class:`Mesh` is immutable and shared: adding one mesh to a scene several times draws it
several times but uploads it to the GPU once.
"""

from __future__ import annotations

import io
import math
import os
import re
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from . import _ukiyoe
from ._checks import _f32_rows, _flag, _number, _numbers, _point
from .errors import InputTypeError, _g, _type_error
from .styles import RGB, ColourLike, Fill, Flat, LineStyle, Noise, Preset, check_fill, rgb

if TYPE_CHECKING:
    import trimesh

    from .camera import Camera

__all__ = ["Mesh", "SceneObject", "Light", "Scene", "ObjectEdges", "load_meshes"]

MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")
"""File types :func:`load_meshes` reads (through trimesh)."""

DEFAULT_COLOUR: RGB = (0.17, 0.30, 0.49)


def _array(name: str, value: Any, expected: str, kinds: str) -> np.ndarray:
    """``np.asarray(value)``, whose dtype kind must be one of ``kinds`` (numpy's letters).

    InputTypeError for a scalar or another element type, ValueError for ragged nesting.
    """
    try:
        array = np.asarray(value)
    except ValueError:  # nested sequences of unequal lengths
        raise ValueError(
            f"{name} must be {expected}, got a ragged {type(value).__name__}"
        ) from None
    if array.ndim == 0:
        raise _type_error(name, expected, value)
    if array.dtype.kind not in kinds:
        element = _ELEMENT_NAMES.get(array.dtype.kind, array.dtype.name)
        raise InputTypeError(f"{name} must be {expected}, got {array.shape} {element}")
    return array


_ELEMENT_NAMES = {"U": "str", "S": "bytes", "O": "object", "b": "bool", "c": "complex"}
"""User-facing names of the numpy dtype kinds that are not numbers."""


def _positions(value: Any, name: str = "positions") -> np.ndarray:
    """An ``(n, 3) float32`` C-contiguous copy-if-needed of ``value``.

    InputTypeError for elements that are not real numbers, ValueError for another shape or
    a coordinate that is not finite or beyond what float32 holds.
    """
    expected = "(n, 3) float"
    array = _array(name, value, expected, "fiu")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name} must be {expected}, got {array.shape} {array.dtype}")
    if array.dtype != np.float32:
        _f32_rows(name, array.astype(np.float64, copy=False))
    array = np.ascontiguousarray(array, dtype=np.float32)
    finite = np.isfinite(array)
    if not np.all(finite):
        row = int(np.argwhere(~finite)[0][0])
        shown = ", ".join(_g(c) for c in array[row].tolist())
        raise ValueError(f"{name} must be finite, but row {row} is ({shown})")
    return array


def _faces(value: Any, vertex_count: int) -> np.ndarray:
    """An ``(m, 3) uint32`` C-contiguous array of vertex indices (an empty input gives
    ``(0, 3)``). InputTypeError for elements that are not integers, ValueError for another
    shape or an index that names no vertex, giving the index, its face and the vertex
    count."""
    expected = "(m, 3) int"
    try:
        array = np.asarray(value)
    except ValueError:
        raise ValueError(f"faces must be {expected}, got a ragged {type(value).__name__}") from None
    if array.ndim == 0:
        raise _type_error("faces", expected, value)
    if array.size == 0 and (array.shape == (0,) or array.shape == (0, 3)):
        return np.zeros((0, 3), dtype=np.uint32)
    array = _array("faces", array, expected, "iu")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"faces must be {expected}, got {array.shape} {array.dtype}")
    if int(array.min()) < 0 or int(array.max()) >= vertex_count:
        bad = (array < 0) | (array >= vertex_count)
        row, column = (int(i) for i in np.argwhere(bad)[0])
        raise ValueError(
            f"faces must index vertices 0 to {vertex_count - 1} (there are {vertex_count} "
            f"vertices), got index {int(array[row, column])} in face {row}"
        )
    return np.ascontiguousarray(array, dtype=np.uint32)


def _transform(value: Any, name: str = "transform") -> np.ndarray:
    """A read-only ``(4, 4) float64`` copy of an object-to-world transform.

    InputTypeError for anything but numbers, ValueError for another shape, a non-finite
    entry (or one beyond float32) or a matrix that is not invertible.
    """
    array = _numbers(name, value, "a 4x4 matrix of numbers", (4, 4))
    _f32_rows(name, array)
    # The core's rule (camera::validate_transform), so that it has one home.
    _ukiyoe.validate_transform(tuple(array.astype(np.float32).ravel().tolist()))
    return _readonly(array)


def _native_view(scene: Scene, camera: Camera) -> tuple[Any, Any]:
    """The native descriptions of ``scene`` and ``camera``, from the scene's origin."""
    origin = scene._origin()
    return scene._native(origin), camera._native(origin)


def _far_origin(centre: np.ndarray, radius: float) -> np.ndarray:
    """Where to put the origin for something of ``radius`` about ``centre`` (float64), so the
    core's 32-bit floats keep their precision far from the world origin: ``centre`` rounded
    to a grid of the power of two at least 1024 radii, so anything near the origin keeps 0
    (and bit-identical results) and the rest is at most 512 radii from its origin, which is
    exactly representable."""
    step = 2.0 ** math.ceil(math.log2(max(radius, 1e-30) * 1024.0))
    return np.round(np.asarray(centre, dtype=np.float64) / step) * step


def _bounds_origin(points: np.ndarray) -> np.ndarray:
    """:func:`_far_origin` of the bounding box of ``points`` (n, 3)."""
    low = points.min(axis=0).astype(np.float64)
    high = points.max(axis=0).astype(np.float64)
    return _far_origin((low + high) / 2, float(np.max(high - low)) / 2)


def _shifted(origin: np.ndarray) -> np.ndarray:
    """The 4x4 translation by ``origin``."""
    m = np.eye(4)
    m[:3, 3] = origin
    return m


def _matrix_rows(transform: np.ndarray) -> tuple[float, ...]:
    """A checked 4x4 transform (see :func:`_transform`) as 16 row-major floats."""
    return tuple(transform.ravel().tolist())


def _readonly(array: np.ndarray) -> np.ndarray:
    # `setflags` costs half what the `flags` property does, for every array of every stroke.
    array.setflags(write=False)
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
            raise ValueError("positions is empty: the mesh has no vertices")
        triangles = _faces(faces, len(points))
        if len(triangles) == 0:
            raise ValueError("faces is empty: the mesh has no triangles")
        # The float32 bounds tell whether the mesh is far from its origin (see _far_origin);
        # only a far one is re-centred, on bounds and positions taken again in float64.
        self._offset = _bounds_origin(points)
        if self._offset.any():
            wide = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
            self._offset = _bounds_origin(wide)
            points = (wide - self._offset).astype(np.float32)
        # Asked of every object sharing the mesh in every frame: kept rather than recounted.
        self._re_centred = bool(self._offset.any())
        self._native = _ukiyoe.Mesh(points, triangles)

    @classmethod
    def from_trimesh(cls, mesh: trimesh.Trimesh | trimesh.Scene) -> Mesh:
        """A mesh from a ``trimesh.Trimesh``'s vertices and faces, or from every geometry of
        a ``trimesh.Scene`` merged in world space."""
        parts = _trimesh_parts(mesh, "mesh")
        if parts is None:
            raise _type_error("mesh", "a trimesh.Trimesh or trimesh.Scene", mesh)
        return _merged(parts)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Mesh:
        """The one mesh of a file, all its parts merged in world space (see
        :func:`load_meshes` to keep them apart)."""
        return _merged(load_meshes(path))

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
        """Centre of the bounding box, ``(3,) float64``, object units."""
        return _readonly(np.asarray(self._native.centre, dtype=np.float64) + self._offset)

    @property
    def radius(self) -> float:
        """Radius of the sphere about :attr:`centre` holding every vertex, object units."""
        return self._native.radius

    @cached_property
    def positions(self) -> np.ndarray:
        """Welded vertex positions, ``(n, 3) float32``, read-only."""
        local = self._native.positions()
        if not self._re_centred:
            return _readonly(local)
        return _readonly((local + self._offset).astype(np.float32))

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


Part = tuple[Mesh, np.ndarray, Optional[RGB]]
"""One geometry instance: its mesh, its 4x4 object-to-world transform and its colour."""


def _merged(parts: list[Part]) -> Mesh:
    """The parts as one mesh in world space (the one part itself when it is not moved)."""
    if len(parts) == 1 and np.array_equal(parts[0][1], np.eye(4)):
        return parts[0][0]
    positions, faces, offset = [], [], 0
    for mesh, transform, _ in parts:
        points = mesh.positions.astype(np.float64)
        moved = points @ transform[:3, :3].T + transform[:3, 3]
        positions.append(moved)
        faces.append(mesh.triangles.astype(np.int64) + offset)
        offset += len(points)
    return Mesh(np.concatenate(positions), np.concatenate(faces))


def load_meshes(path: str | os.PathLike[str]) -> list[Part]:
    """Reads a mesh file (OBJ, PLY, STL, OFF, GLB or GLTF) through trimesh.

    Returns one ``(mesh, transform, colour)`` per geometry instance in the file, in the file's
    order: ``transform`` is the 4x4 object-to-world matrix of the file's scene graph and
    ``colour`` the material's main colour, or None. Text that is not UTF-8 (e.g. a Latin-1
    comment) is read as Latin-1. FileNotFoundError for a missing file, ValueError for a
    directory or an unsupported, corrupt or empty file.
    """
    import trimesh

    if not isinstance(path, (str, os.PathLike)):
        raise _type_error("path", "a file path", path)
    file = Path(path)
    suffix = file.suffix.lower()
    if file.is_dir():
        raise ValueError(
            f"{file} is a directory, expected a mesh file ({', '.join(MESH_SUFFIXES)})"
        )
    if not file.exists():
        raise FileNotFoundError(f"no such mesh file: {file}")
    if not file.is_file():
        raise ValueError(f"{file} is not a regular file, expected a mesh file")
    if suffix not in MESH_SUFFIXES:
        raise ValueError(
            f"unsupported mesh file type {suffix or '(none)'!r} for {file}; "
            f"expected one of {', '.join(MESH_SUFFIXES)}"
        )
    data = file.read_bytes()
    if not data.strip():
        raise ValueError(f"{file} is empty, expected a mesh")
    try:
        loaded = trimesh.load_scene(
            io.BytesIO(_utf8_source(data, suffix)),
            file_type=suffix[1:],
            resolver=_resolver(file),
            process=False,
        )
    except Exception as error:  # trimesh raises many types for bad files
        raise ValueError(f"cannot read {file}: {_load_failure(error, suffix)}") from error
    parts = _trimesh_parts(loaded, str(file))
    assert parts is not None  # load_scene returns a trimesh.Scene
    return parts


def _trimesh_parts(source: Any, origin: str) -> list[Part] | None:
    """The parts of a ``trimesh.Scene`` (each geometry instance with its scene-graph
    transform and material colour) or of a ``trimesh.Trimesh`` (or anything else with
    ``vertices`` and ``faces``); None for anything else.

    ``origin`` names the source in messages. ValueError when nothing has triangles.
    """
    trimesh = sys.modules.get("trimesh")  # a trimesh object means trimesh is imported
    if trimesh is None or not isinstance(source, trimesh.Scene):
        if hasattr(source, "vertices") and hasattr(source, "faces"):
            return [(_mesh_of(source, origin), np.eye(4), None)]
        return None
    result = []
    for node in source.graph.nodes_geometry:
        transform, geometry_name = source.graph[node]
        geometry = source.geometry.get(geometry_name)
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue
        try:
            place = _transform(transform, f"{origin}, transform of node {node!r}")
        except ValueError:
            if np.all(np.isfinite(transform)):
                continue  # scaled to nothing (how some files hide a part): nothing to draw
            raise
        mesh = _mesh_of(geometry, f"{origin}, geometry {geometry_name!r}")
        result.append((mesh, place, _material_colour(geometry)))
    if not result:
        raise ValueError(f"{origin} holds no triangles")
    return result


def _mesh_of(geometry: Any, origin: str) -> Mesh:
    """A trimesh geometry's mesh; its checks' messages say where it came from."""
    try:
        return Mesh(geometry.vertices, geometry.faces)
    except ValueError as error:
        raise type(error)(f"{origin}: {error}") from None


def _utf8(data: bytes) -> bytes:
    """Text as UTF-8 without a byte-order mark: as it is when it is UTF-8, else read as
    Latin-1 (which decodes any bytes), so trimesh never has to guess an encoding."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1").encode("utf-8")
    return text[1:].encode("utf-8") if text.startswith("\ufeff") else data


def _utf8_source(data: bytes, suffix: str) -> bytes:
    """A mesh file's bytes with its text parts as UTF-8 (binary parts are left alone)."""
    if suffix in (".obj", ".off", ".gltf"):
        return _utf8(data)
    if suffix == ".ply":  # an ASCII header, then ASCII or binary data
        end = data.find(b"end_header")
        return _utf8(data[:end]) + data[end:] if end > 0 else data
    if suffix == ".stl":
        # trimesh's test: binary when the 84-byte header's face count gives the length.
        binary = len(data) >= 84 and len(data) - 84 == 50 * int.from_bytes(data[80:84], "little")
        return data if binary else _utf8(data)
    return data


def _resolver(file: Path) -> Any:
    """trimesh's resolver for the files ``file`` names (an OBJ's MTL, a glTF's buffers),
    reading material libraries as UTF-8 or Latin-1 like the file itself."""
    import trimesh

    class Utf8Resolver(trimesh.resolvers.FilePathResolver):
        def get(self, name: str) -> bytes:
            data = super().get(name)
            return _utf8(data) if str(name).lower().endswith(".mtl") else data

    return Utf8Resolver(str(file))


_OUT_OF_BOUNDS = re.compile(r"index (-?\d+) is out of bounds for axis 0 with size (\d+)")


def _load_failure(error: Exception, suffix: str) -> str:
    """What went wrong reading a file, in the file's terms where trimesh's are numpy's."""
    found = _OUT_OF_BOUNDS.fullmatch(str(error))
    if isinstance(error, IndexError) and found and suffix == ".obj":
        # trimesh indexes the vertices with the faces' (0-based) indices and numpy fails.
        index, count = int(found[1]), int(found[2])
        given = f"vertex {index + 1}" if index >= 0 else "a relative index before vertex 1"
        return f"faces must name vertices 1 to {count} (the file has {count} vertices), got {given}"
    if isinstance(error, (KeyError, IndexError, TypeError, AttributeError)):
        # trimesh's own words would be a bare key or a note about its internals
        return f"the file is malformed ({type(error).__name__}: {error})"
    return str(error) or type(error).__name__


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

    __slots__ = (
        "mesh",
        "transform",
        "colour",
        "fill",
        "noise",
        "lines",
        "visible",
        "name",
        "_core",
        "_rows",
    )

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
            raise _type_error("mesh", "a ukiyoe.Mesh", value)
        if name == "transform":
            value = _transform(value)
        elif name == "colour":
            value = rgb(value, "colour")
        elif name == "fill":
            value = check_fill(value)
        elif name == "noise" and not isinstance(value, Noise):
            raise _type_error("noise", "a ukiyoe.Noise", value)
        elif name == "lines" and not isinstance(value, LineStyle):
            raise _type_error("lines", "a ukiyoe.LineStyle", value)
        elif name == "visible":
            value = _flag("visible", value)
        elif name == "name":
            value = str(value)
        object.__setattr__(self, name, value)
        # What the core reads each frame, kept until what it is made of changes.
        if name == "transform":
            object.__setattr__(self, "_rows", _matrix_rows(value))
        elif name != "name":
            object.__setattr__(self, "_core", None)

    def _world_centre(self) -> np.ndarray:
        """The mesh's centre in world units, float64."""
        return self.transform[:3, :3] @ self.mesh.centre + self.transform[:3, 3]

    def _native(
        self, origin: np.ndarray, at_world_origin: bool
    ) -> tuple[_ukiyoe.SceneObject, tuple[float, ...]]:
        """The object as the native module takes it: its mesh and styles converted (once, until
        one of them is set again) and its transform composed in float64 relative to the
        frame's origin (``at_world_origin`` when that is the world origin), so the core's f32
        matrix holds only what is near (the mesh's own offset and the object's place cancel
        the origin)."""
        core = self._core
        if core is None:
            core = _ukiyoe.SceneObject(self)
            object.__setattr__(self, "_core", core)
        if at_world_origin and not self.mesh._re_centred:
            return (core, self._rows)
        placed = _shifted(-origin) @ self.transform @ _shifted(self.mesh._offset)
        return (core, _matrix_rows(placed))

    def __repr__(self) -> str:
        label = f"{self.name!r}, " if self.name else ""
        return f"SceneObject({label}{self.mesh!r}, fill={self.fill!r})"


@dataclass(frozen=True)
class Light:
    """A point light for the bokashi fills.

    ``strength`` is s in the paper's eq. 8 and 10, which falls off with the squared distance:
    at least 0, in squared scene units, so any size a float32 holds; None gives full strength
    at the scene's centre (the squared distance to it).
    """

    position: tuple[float, float, float]
    strength: float | None = None

    def __post_init__(self) -> None:

        object.__setattr__(self, "position", _point("light position", self.position))
        if self.strength is not None:
            strength = _number("light strength", self.strength)
            if strength < 0:
                raise ValueError(f"light strength must be at least 0, got {_g(strength)}")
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

    @classmethod
    def from_model(
        cls, source: str | os.PathLike[str] | Mesh | trimesh.Trimesh, preset: Preset = Preset.EDO
    ) -> Scene:
        """A scene of one model (a file's parts become objects) styled by ``preset``, with
        the default light: what ``ukiyoe render``, ``ukiyoe view`` and the benchmarks draw."""
        if not isinstance(preset, Preset):
            raise _type_error("preset", "a ukiyoe.Preset (e.g. Preset.EDO)", preset)
        scene = cls()
        scene.add_mesh(source)
        preset.apply(scene)
        scene.add_default_light()
        return scene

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
        ``trimesh.Trimesh``, a ``trimesh.Scene`` (like a file) or a ``(positions, faces)``
        pair. ``transform`` (4x4, finite and invertible) places the objects in the world,
        applied after the file's own transforms. ``colour`` defaults to the file's material
        colour, else Prussian blue.
        """
        place = np.eye(4) if transform is None else _transform(transform)
        parts = self._parts(source)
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
    def _parts(source: Any) -> list[Part]:
        if isinstance(source, Mesh):
            return [(source, np.eye(4), None)]
        if isinstance(source, (str, os.PathLike)):
            return load_meshes(source)
        if isinstance(source, tuple) and len(source) == 2:
            return [(Mesh(*source), np.eye(4), None)]
        parts = _trimesh_parts(source, "source")
        if parts is None:
            raise _type_error(
                "source",
                "a file path, a ukiyoe.Mesh, a trimesh.Trimesh or Scene or (positions, faces)",
                source,
            )
        return parts

    def add_light(self, position: Any, strength: float | None = None) -> Light:
        """Adds a point light (see :class:`Light`) and returns it."""
        light = Light(position, strength)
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
        offset = np.asarray(_ukiyoe.DEFAULT_LIGHT_OFFSET, dtype=np.float64)
        return self.add_light(np.asarray(centre, dtype=np.float64) + radius * offset)

    def bounds(self) -> tuple[np.ndarray, float] | None:
        """``(centre (3,) float32, radius)`` of a sphere holding every visible object, in
        world units; None when nothing is visible."""
        origin = self._origin()
        found = _ukiyoe.scene_bounds({"objects": self._native_objects(origin), "lights": []})
        if found is None:
            return None
        centre, radius = found
        return _readonly(np.asarray(centre, dtype=np.float64) + origin), radius

    def _origin(self) -> np.ndarray:
        """The world point the core's coordinates are taken from (float64): near the first
        visible object when the scene is far from the world origin (see
        :func:`_far_origin`), else the world origin itself."""
        for obj in self.objects:
            if obj.visible:
                scale = float(np.max(np.linalg.norm(obj.transform[:3, :3], axis=0)))
                return _far_origin(obj._world_centre(), obj.mesh.radius * scale)
        return np.zeros(3)

    def important_edges(self, camera: Camera) -> list[ObjectEdges]:
        """The important edges of every object seen by ``camera`` (Algorithm 1)."""
        edges = _ukiyoe.important_edges(*_native_view(self, camera))
        return [
            ObjectEdges(obj, offset, _readonly(ids), _readonly(kinds))
            for obj, offset, ids, kinds in edges
        ]

    def _native_objects(
        self, origin: np.ndarray
    ) -> list[tuple[_ukiyoe.SceneObject, tuple[float, ...]]]:
        at_world_origin = not origin.any()
        return [obj._native(origin, at_world_origin) for obj in self.objects]

    def _native(self, origin: np.ndarray | None = None) -> dict[str, Any]:
        """The description the native module takes: ``objects`` and ``lights``, in
        coordinates from ``origin`` (default :meth:`_origin`; a camera must be given the
        same)."""
        if origin is None:
            origin = self._origin()
        # A strength of None is full strength at the centre of the visible objects, which the
        # core finds from the objects it has already read.
        lights = [
            (tuple((np.asarray(li.position, dtype=np.float64) - origin).tolist()), li.strength)
            for li in self.lights
        ]
        return {"objects": self._native_objects(origin), "lights": lights}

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
