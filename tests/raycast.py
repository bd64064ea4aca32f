"""A CPU ray cast of a mesh's visible feature edges under any of ukiyoe's projections, to check
the renderer's strokes against (independent of its id image and linker): the lines of sight
of a parallel camera all run along its view direction; those of a reverse perspective run
from the viewer towards its centre of projection beyond the scene."""

from __future__ import annotations

import numpy as np
import ukiyoe as ue


def lines_of_sight(camera: ue.Camera) -> tuple[np.ndarray | None, np.ndarray | None]:
    """``(direction, None)`` for a parallel camera (into the scene), ``(None, centre)`` for a
    reverse perspective (perspective cameras are ``../shared/oracle``'s)."""
    if camera.projection is ue.Projection.PERSPECTIVE:
        raise ValueError("a perspective camera's lines of sight start at its eye; use the oracle")
    forward = np.subtract(camera.target, camera.eye)
    depth = np.linalg.norm(forward)
    forward /= depth
    right = np.cross(forward, camera.up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    if camera.projection is ue.Projection.REVERSE and camera.strength > 0:
        return None, np.asarray(camera.eye) + forward * depth * (1 + 1 / camera.strength)
    if camera.projection is ue.Projection.OBLIQUE:
        angle = np.radians(camera.angle_deg)
        k = camera.depth_scale * np.array([np.cos(angle), np.sin(angle)])
        return forward - k[0] * right - k[1] * up, None
    return forward, None


def _towards_viewer(points: np.ndarray, camera: ue.Camera) -> np.ndarray:
    direction, centre = lines_of_sight(camera)
    if centre is not None:
        away = points - centre
        return away / np.linalg.norm(away, axis=1, keepdims=True)
    return np.broadcast_to(-direction / np.linalg.norm(direction), points.shape)


def feature_edges(mesh: ue.Mesh, camera: ue.Camera, crease_deg: float) -> np.ndarray:
    """``(k, 2)`` vertex pairs of the boundary, crease and silhouette edges."""
    p, t = mesh.positions.astype(np.float64), mesh.triangles.astype(np.int64)
    normals = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    # A face is seen from its front when it faces the viewer along its line of sight.
    facing = np.einsum("ij,ij->i", normals, _towards_viewer(p[t[:, 0]], camera))
    faces_of: dict[tuple[int, int], list[int]] = {}
    for f, tri in enumerate(t):
        for i in range(3):
            a, b = sorted((int(tri[i]), int(tri[(i + 1) % 3])))
            faces_of.setdefault((a, b), []).append(f)
    cos_crease = np.cos(np.radians(crease_deg))
    edges = []
    for (a, b), fs in faces_of.items():
        if len(fs) != 2:
            edges.append((a, b))
            continue
        f0, f1 = fs
        if normals[f0] @ normals[f1] <= cos_crease or facing[f0] * facing[f1] <= 0:
            edges.append((a, b))
    return np.array(edges, dtype=np.int64)


def visible_mask(
    mesh: ue.Mesh, camera: ue.Camera, width: int, height: int, crease_deg: float
) -> np.ndarray:
    """``(height, width)`` bool: pixels of the feature edges' visible parts, each sample of
    an edge seen when no triangle but the edge's own lies between it and the viewer."""
    p, t = mesh.positions.astype(np.float64), mesh.triangles.astype(np.int64)
    mask = np.zeros((height, width), dtype=bool)
    edges = feature_edges(mesh, camera, crease_deg)
    a, b = p[edges[:, 0]], p[edges[:, 1]]
    screen = camera.project(np.concatenate([a, b]).astype(np.float32), width, height)[:, :2]
    length = np.linalg.norm(screen[: len(a)] - screen[len(a) :], axis=1)
    counts = np.maximum(np.ceil(length / 0.5).astype(int), 1) + 1
    owner = np.repeat(np.arange(len(edges)), counts)
    s = np.concatenate([np.linspace(0, 1, c) for c in counts])
    points = a[owner] + (b[owner] - a[owner]) * s[:, None]
    rays = _towards_viewer(points, camera)
    v0, e1, e2 = p[t[:, 0]], p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]
    hidden = np.zeros(len(points), dtype=bool)
    scale = np.linalg.norm(p.max(axis=0) - p.min(axis=0))
    for start in range(0, len(points), 256):
        o, d = points[start : start + 256, None], rays[start : start + 256, None]
        # Moller-Trumbore against every triangle.
        h = np.cross(d, e2[None])
        det = np.einsum("ijk,jk->ij", h, e1)
        inv = np.where(np.abs(det) > 1e-14, 1.0 / np.where(det == 0, 1, det), 0.0)
        sv = o - v0[None]
        u = np.einsum("ijk,ijk->ij", sv, h) * inv
        q = np.cross(sv, e1[None])
        v = np.einsum("ijk,ijk->ij", d, q) * inv
        dist = np.einsum("jk,ijk->ij", e2, q) * inv
        hit = (u >= -1e-9) & (v >= -1e-9) & (u + v <= 1 + 1e-9) & (dist > 1e-6 * scale)
        # An edge's own faces (those with both its ends) never hide it.
        own = edges[owner[start : start + 256]]
        mine = ((t[None, :, :, None] == own[:, None, None, :]).any(axis=2)).all(axis=2)
        hidden[start : start + 256] = (hit & ~mine & (np.abs(det) > 1e-14)).any(axis=1)
    xy = camera.project(points[~hidden].astype(np.float32), width, height)[:, :2]
    x, y = np.floor(xy).astype(int).T
    inside = (x >= 0) & (x < width) & (y >= 0) & (y < height)
    mask[y[inside], x[inside]] = True
    return mask
