"""Bad input, table-driven: every case raises the right type and names the parameter.

The rule: ValueError for a bad value, TypeError for a wrong type (``ukiyoe.errors``'s
InputTypeError, which is also a ValueError), raised where the value enters, with a message
naming the parameter as the caller called it. No message shows core internals (``Mat4 {``)
or a 40-digit expansion of a float limit. None of these cases needs a GPU: renderer options
are checked before a device is opened.

Files are written to ``tmp_path``, so every case takes it.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import ukiyoe as ue
from conftest import cube_arrays

trimesh = pytest.importorskip("trimesh")

Make = Callable[[Path], Any]

TRIANGLE = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
ONE_FACE = [[0, 1, 2]]
NAN = float("nan")
INF = float("inf")


def _case(name: str, make: Make, error: type[Exception], names: str) -> Any:
    """One row: ``make(tmp_path)`` raises ``error`` with a message matching ``names``."""
    return pytest.param(make, error, names, id=name)


def _call(function: Callable[..., Any], *args: Any, **kwargs: Any) -> Make:
    """A case calling ``function(*args, **kwargs)`` (arguments are Any: many are wrong)."""
    return lambda tmp: function(*args, **kwargs)


def _write(tmp: Path, name: str, data: bytes) -> Path:
    path = tmp / name
    path.write_bytes(data)
    return path


def _load(name: str, data: bytes) -> Make:
    return lambda tmp: ue.Scene().add_mesh(_write(tmp, name, data))


def _mesh(positions: Any, faces: Any = ONE_FACE) -> Make:
    return lambda tmp: ue.Mesh(positions, faces)


def _camera(*args: Any, **kwargs: Any) -> Make:
    return _call(ue.Camera.look_at, *args, **kwargs)


def _renderer(**options: Any) -> Make:
    return _call(ue.Renderer, **{"width": 64, "height": 48, **options})


def _set(attribute: str, value: Any) -> Make:
    def make(tmp: Path) -> None:
        (obj,) = ue.Scene().add_mesh(cube_arrays())
        setattr(obj, attribute, value)

    return make


def _scale(*factors: float) -> np.ndarray:
    return np.diag([*factors, 1.0])


_SHEARED_FLAT = np.array([[1, 1, 0, 0], [0, 1e-7, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
"""Its x and y axes are 1e-7 rad apart: a plane, though no axis is short."""

_PLY_BAD_FACE = (
    b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    b"0 0 0\n1 0 0\n0 1 0\n3 0 1 6\n"
)

CASES = [
    # Meshes from arrays.
    _case("positions-nan", _mesh([[0, 0, NAN], *TRIANGLE[1:]]), ValueError, "positions"),
    _case("positions-inf", _mesh([[0, 0, INF], *TRIANGLE[1:]]), ValueError, "positions"),
    _case("positions-huge", _mesh([[0, 0, 1e300], *TRIANGLE[1:]]), ValueError, "positions"),
    _case("positions-shape", _mesh([[0, 0], [1, 0], [0, 1]]), ValueError, "positions"),
    _case("positions-ragged", _mesh([[0, 0], [1, 0, 0]]), ValueError, "positions"),
    _case("positions-empty", _mesh(np.zeros((0, 3))), ValueError, "positions"),
    _case("positions-str", _mesh([["a", "b", "c"]] * 3), TypeError, "positions"),
    _case("positions-none", _mesh(None), TypeError, "positions"),
    _case("positions-complex", _mesh(np.ones((3, 3), complex)), TypeError, "positions"),
    _case("faces-float", _mesh(TRIANGLE, [[0.0, 1.0, 2.0]]), TypeError, "faces"),
    _case("faces-bool", _mesh(TRIANGLE, [[True, False, True]]), TypeError, "faces"),
    _case("faces-str", _mesh(TRIANGLE, "012"), TypeError, "faces"),
    _case("faces-shape", _mesh(TRIANGLE, [[0, 1]]), ValueError, "faces"),
    _case("faces-index", _mesh(TRIANGLE, [[0, 1, 6]]), ValueError, r"faces.*3 vertices.*index 6"),
    _case("faces-negative", _mesh(TRIANGLE, [[0, 1, -1]]), ValueError, r"faces.*index -1"),
    _case("faces-empty", _mesh(TRIANGLE, []), ValueError, "faces"),
    _case("source-int", _call(ue.Scene().add_mesh, 42), TypeError, "source"),
    _case("from-trimesh-int", _call(ue.Mesh.from_trimesh, 42), TypeError, "mesh"),
    # Mesh files.
    _case(
        "file-missing",
        lambda tmp: ue.Scene().add_mesh(tmp / "missing.obj"),
        FileNotFoundError,
        "missing.obj",
    ),
    _case(
        "file-directory",
        lambda tmp: ue.Scene().add_mesh(tmp),
        ValueError,
        "is a directory, expected a mesh file",
    ),
    _case("file-empty", _load("empty.obj", b""), ValueError, r"empty\.obj is empty"),
    _case("file-garbage-obj", _load("noise.obj", bytes(range(256)) * 4), ValueError, r"noise\.obj"),
    _case(
        "file-garbage-glb",
        _load("noise.glb", b"glTF\x02\x00\x00\x00garbage"),
        ValueError,
        r"noise\.glb",
    ),
    _case(
        "file-garbage-stl",
        _load("noise.stl", bytes(range(200, 256)) * 3),
        ValueError,
        r"noise\.stl",
    ),
    _case("file-suffix", _load("model.txt", b"v 0 0 0\n"), ValueError, r"model\.txt"),
    _case(
        "file-obj-face-index",
        _load("bad.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"),
        ValueError,
        r"bad\.obj.*faces.*3 vertices.*vertex 7",
    ),
    _case(
        "file-ply-face-index",
        _load("bad.ply", _PLY_BAD_FACE),
        ValueError,
        r"bad\.ply.*faces.*3 vertices.*index 6",
    ),
    _case("file-path-int", _call(ue.load_meshes, 5), TypeError, "path"),
    # Cameras.
    _case("eye-str", _camera("abc"), TypeError, "eye"),
    _case("eye-none", _camera(None), TypeError, "eye"),
    _case("target-dict", _camera((0, 0, 5), {"x": 0}), TypeError, "target"),
    _case("up-str", _camera((0, 0, 5), up="y"), TypeError, "up"),
    _case("eye-nan", _camera((0, 0, NAN)), ValueError, "eye"),
    _case("eye-shape", _camera((0, 0)), ValueError, "eye"),
    _case("eye-is-target", _camera((1, 2, 3), (1, 2, 3)), ValueError, "eye"),
    _case("camera-eye-is-target", _call(ue.Camera, (1, 2, 3), (1, 2, 3)), ValueError, "eye"),
    _case("up-parallel", _camera((0, 5, 0)), ValueError, "up"),
    _case("fov-nan", _camera((0, 0, 5), fov_y_deg=NAN), ValueError, "fov_y_deg"),
    _case("fov-zero", _camera((0, 0, 5), fov_y_deg=0), ValueError, "fov_y_deg"),
    _case("fov-200", _camera((0, 0, 5), fov_y_deg=200), ValueError, "fov_y_deg"),
    _case("fov-str", _camera((0, 0, 5), fov_y_deg="35"), TypeError, "fov_y_deg"),
    _case("far-below-near", _camera((0, 0, 5), near=2, far=1), ValueError, "far"),
    _case("near-negative", _camera((0, 0, 5), near=-1), ValueError, "near"),
    _case(
        "ortho-height-nan",
        _call(ue.Camera.orthographic, (0, 0, 5), height=NAN),
        ValueError,
        "height",
    ),
    _case(
        "projection-str", _call(ue.Camera, (0, 0, 5), projection="ortho"), TypeError, "projection"
    ),
    _case("fit-scene-str", _call(ue.Camera.fit, "scene.obj"), TypeError, "scene"),
    _case(
        "project-width-float",
        _call(ue.Camera.look_at((0, 0, 5)).project, TRIANGLE, 64.5, 48),
        TypeError,
        "width",
    ),
    # Renderer options (checked before a device is opened).
    _case("renderer-width-float", _renderer(width=64.5), TypeError, "width"),
    _case("renderer-width-zero", _renderer(width=0), ValueError, "width"),
    _case("ref-scale-str", _renderer(reference_scale="1"), TypeError, "reference_scale"),
    _case("ref-scale-nan", _renderer(reference_scale=NAN), ValueError, "reference_scale"),
    _case("ref-scale-10", _renderer(reference_scale=10), ValueError, "reference_scale"),
    _case("paper-str", _renderer(paper="yes"), TypeError, "paper"),
    _case("background-int", _renderer(background=5), TypeError, "background"),
    _case("background-range", _renderer(background=(2, 0, 0)), ValueError, "background"),
    _case("depth-bias-float", _renderer(depth_bias=0.5), TypeError, "depth_bias"),
    _case("depth-bias-huge", _renderer(depth_bias=10**30), ValueError, "depth_bias"),
    _case("slope-huge", _renderer(depth_bias_slope=10**400), ValueError, "depth_bias_slope"),
    _case("slope-negative", _renderer(depth_bias_slope=-1), ValueError, "depth_bias_slope"),
    _case("coherent-str", _renderer(coherent="yes"), TypeError, "coherent"),
    # Styles other than the numeric fields below.
    _case("ink-hex", _call(ue.LineStyle, ink="#zzzzzz"), ValueError, "ink"),
    _case("crease-ink-range", _call(ue.LineStyle, crease_ink=(2, 0, 0)), ValueError, "crease_ink"),
    _case(
        "silhouette-ink-type", _call(ue.LineStyle, silhouette_ink=object()), TypeError, "silhouette"
    ),
    _case("creases-str", _call(ue.LineStyle, creases="yes"), TypeError, "creases"),
    _case("brush-float", _call(ue.LineStyle, brush=np.zeros((4, 4, 4))), TypeError, "brush"),
    _case("motif-int", _call(ue.Pattern, motif=5), TypeError, "motif"),
    _case("shading-str", _call(ue.Bokashi2, shading="phong"), TypeError, "shading"),
    # Lights.
    _case("light-position-int", _call(ue.Scene().add_light, 5), TypeError, "position"),
    _case("light-position-str", _call(ue.Scene().add_light, "abc"), TypeError, "position"),
    _case("light-position-nan", _call(ue.Scene().add_light, (0, NAN, 0)), ValueError, "position"),
    _case("light-strength-nan", _call(ue.Light, (0, 1, 0), NAN), ValueError, "strength"),
    _case("light-strength-negative", _call(ue.Light, (0, 1, 0), -1), ValueError, "strength"),
    _case("light-strength-huge", _call(ue.Light, (0, 1, 0), 1e39), ValueError, "strength"),
    _case("light-strength-str", _call(ue.Light, (0, 1, 0), "60"), TypeError, "strength"),
    # Transforms and other object attributes.
    _case("transform-shape", _set("transform", np.eye(3)), ValueError, "transform"),
    _case("transform-str", _set("transform", "abc"), TypeError, "transform"),
    _case("transform-nan", _set("transform", np.full((4, 4), NAN)), ValueError, "transform"),
    _case("transform-zero", _set("transform", np.zeros((4, 4))), ValueError, "transform"),
    _case("transform-flat", _set("transform", _scale(1, 1, 0)), ValueError, "transform"),
    _case("transform-sheared-flat", _set("transform", _SHEARED_FLAT), ValueError, "transform"),
    _case(
        "transform-underflow",
        _set("transform", _scale(1e-30, 1e-30, 1e-30)),
        ValueError,
        "transform",
    ),
    _case(
        "add-mesh-transform-singular",
        _call(ue.Scene().add_mesh, cube_arrays(), transform=np.zeros((4, 4))),
        ValueError,
        "transform",
    ),
    _case(
        "project-transform-singular",
        _call(ue.Camera.look_at((0, 0, 5)).project, TRIANGLE, 64, 48, np.zeros((4, 4))),
        ValueError,
        "transform",
    ),
    _case("object-mesh-tuple", _set("mesh", cube_arrays()), TypeError, "mesh"),
    _case("object-fill-str", _set("fill", "flat"), TypeError, "fill"),
    _case("object-visible-str", _set("visible", "no"), TypeError, "visible"),
]

# Every numeric style field: NaN, negative (where that is out of range), wrong type, huge.
_FLOAT_FIELDS = [
    (ue.LineStyle, "stroke_width_px", True),
    (ue.LineStyle, "crease_angle_deg", True),
    (ue.LineStyle, "max_link_angle_deg", True),
    (ue.LineStyle, "min_length_px", True),
    (ue.LineStyle, "scale_limit", True),
    (ue.Bokashi1, "strength_mod", False),
    (ue.Bokashi1, "offset", False),
    (ue.Bokashi1, "rate", True),
    (ue.Bokashi1, "view_mod", False),
    (ue.Noise, "strength", True),
    (ue.Noise, "scale", True),
    (ue.Pattern, "scale", True),
]
_INT_FIELDS = ["search_width_px", "max_misses", "link_depth"]


for _cls, _field, _negative_is_bad in _FLOAT_FIELDS:
    _id = f"{_cls.__name__}.{_field}"
    CASES += [
        _case(f"{_id}-nan", _call(_cls, **{_field: NAN}), ValueError, _field),
        _case(f"{_id}-str", _call(_cls, **{_field: "1"}), TypeError, _field),
        _case(f"{_id}-huge", _call(_cls, **{_field: 1e300}), ValueError, _field),
        _case(f"{_id}-huge-int", _call(_cls, **{_field: 10**400}), ValueError, _field),
    ]
    if _negative_is_bad:
        CASES.append(_case(f"{_id}-negative", _call(_cls, **{_field: -1.0}), ValueError, _field))
for _field in _INT_FIELDS:
    _id = f"LineStyle.{_field}"
    CASES += [
        _case(f"{_id}-nan", _call(ue.LineStyle, **{_field: NAN}), TypeError, _field),
        _case(f"{_id}-negative", _call(ue.LineStyle, **{_field: -1}), ValueError, _field),
        _case(f"{_id}-str", _call(ue.LineStyle, **{_field: "2"}), TypeError, _field),
        _case(f"{_id}-huge", _call(ue.LineStyle, **{_field: 2**40}), ValueError, _field),
    ]

_INTERNALS = re.compile(r"Mat4|Vec[234]\(|np\.float|\d{25,}")
"""What a message must not show: core type names, numpy reprs, 40-digit float expansions."""


@pytest.mark.parametrize(("make", "error", "names"), CASES)
def test_bad_input_names_the_parameter(
    tmp_path: Path, make: Make, error: type[Exception], names: str
) -> None:
    with pytest.raises(error, match=names) as caught:
        make(tmp_path)
    message = str(caught.value)
    if error is TypeError:
        assert isinstance(caught.value, ValueError), "a wrong type is also a ValueError"
    elif error is ValueError:
        assert not isinstance(caught.value, TypeError), f"a bad value, not a type: {message}"
    assert not _INTERNALS.search(message), message


# Real-world files and sources that must load.


def _obj(comment: bytes) -> bytes:
    return comment + b"\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


def test_text_that_is_not_utf8_is_read_as_latin1(tmp_path: Path) -> None:
    (obj,) = ue.Scene().add_mesh(_write(tmp_path, "latin.obj", _obj(b"# caf\xe9 cr\xe9\xe9")))
    assert obj.mesh.triangle_count == 1
    # An MTL beside it, in Latin-1 too, still gives its colour.
    _write(tmp_path, "paint.mtl", b"# rouge \xe9carlate\nnewmtl red\nKd 1 0 0\n")
    path = _write(tmp_path, "painted.obj", _obj(b"# caf\xe9\nmtllib paint.mtl\nusemtl red"))
    ((_, _, colour),) = ue.load_meshes(path)
    assert colour == pytest.approx((1.0, 0.0, 0.0))
    # UTF-8 with a byte-order mark.
    (bom,) = ue.Scene().add_mesh(_write(tmp_path, "bom.obj", b"\xef\xbb\xbf" + _obj(b"")))
    assert bom.mesh.triangle_count == 1


def test_latin1_in_ply_and_ascii_stl(tmp_path: Path) -> None:
    box = trimesh.creation.box()
    for encoding in ("ascii", "binary"):
        ply = trimesh.exchange.ply.export_ply(box, encoding=encoding)
        ply = ply.replace(b"end_header", b"comment caf\xe9\nend_header", 1)
        (obj,) = ue.Scene().add_mesh(_write(tmp_path, f"{encoding}.ply", ply))
        assert obj.mesh.triangle_count == 12
    stl = trimesh.exchange.stl.export_stl_ascii(box).replace("solid", "solid caf\xe9", 1)
    (obj,) = ue.Scene().add_mesh(_write(tmp_path, "latin.stl", stl.encode("latin-1")))
    assert obj.mesh.triangle_count == 12
    binary = b"caf\xe9" + trimesh.exchange.stl.export_stl(box)[4:]  # a Latin-1 header
    (obj,) = ue.Scene().add_mesh(_write(tmp_path, "binary.stl", binary))
    assert obj.mesh.triangle_count == 12


def test_a_trimesh_scene_is_a_source_like_a_file() -> None:
    source = trimesh.Scene()
    moved = np.eye(4)
    moved[0, 3] = 2.0
    source.add_geometry(trimesh.creation.box(), node_name="box", transform=moved)
    source.add_geometry(trimesh.creation.icosphere(subdivisions=1), node_name="ball")
    source.add_geometry(trimesh.creation.box(), node_name="hidden", transform=_scale(0, 0, 0))
    scene = ue.Scene()
    objects = scene.add_mesh(source, transform=_scale(1, 2, 1))
    assert sorted(o.mesh.triangle_count for o in objects) == [12, 80]  # scaled to 0: skipped
    assert sorted(float(o.transform[0, 3]) for o in objects) == [0.0, 2.0]
    assert all(o.transform[1, 1] == 2.0 for o in objects)
    assert ue.Mesh.from_trimesh(source).triangle_count == 92
    with pytest.raises(ValueError, match="holds no triangles"):
        scene.add_mesh(trimesh.Scene())


def test_boundary_values_are_accepted() -> None:
    assert ue.Light((0, 1, 0), 0).strength == 0
    assert ue.Light((0, 1, 0), 1e13).strength == 1e13  # squared scene units: scale-free
    assert ue.Light(np.array([0, 1, 0]), np.float32(2)).strength == 2  # type: ignore[arg-type]
    (obj,) = ue.Scene().add_mesh(cube_arrays())
    obj.transform = _scale(-1, 1, 1)  # a mirror
    obj.transform = _scale(1e-6, 1e-6, 1e-6)  # a model in micrometres
    obj.transform = _scale(1, 1, 1e-5)  # a thin decal
    ue.Camera.look_at((0, 0, 5), fov_y_deg=np.float64(170))
