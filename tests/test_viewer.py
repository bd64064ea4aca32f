"""The interactive viewer (issue 5): under Xvfb it starts, renders the scripted orbit, writes a
screenshot that matches an off-screen render of the same camera, and exits 0; without a
display it fails with a clear error.

Each viewer run is a child process: a process opens the window system once (winit), so runs
with different displays, or with none, cannot share one interpreter.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import ukiyoe as ue
from conftest import REQUIRE_GPU, get_model, torus_and_box_scene
from ukiyoe.viewer import ViewerReport, show

SIZE = (480, 270)
FRAMES = 6

# Screenshot vs off-screen render_frame of the same camera, in 8-bit levels over all RGBA
# channels. Both come from the same renderer drawing into an 8-bit UNORM target (RGBA
# off-screen, BGRA on lavapipe's X11 surface), so on lavapipe they agree to the byte; the
# bounds leave room for a surface that only offers an sRGB format, whose decode/encode
# round trip moves a few levels in dark tones.
TOLERANCE = {"mean_abs": 0.5, "p99_abs": 4.0}


def _scene(model: str) -> ue.Scene:
    if model == "procedural":
        return torus_and_box_scene()
    scene = ue.Scene()
    scene.add_mesh(get_model(model))
    ue.Preset.EDO.apply(scene)
    scene.add_default_light()
    return scene


def _camera(scene: ue.Scene) -> ue.Camera:
    return ue.Camera.fit(scene, azimuth_deg=30.0, elevation_deg=20.0, aspect=SIZE[0] / SIZE[1])


def _child(argv: list[str]) -> int:
    """Child-process entry point: ``show`` twice on one scene (the second reuses the
    process's window-system connection), reports as JSON; or, with no display, the error."""
    mode, model, out = argv
    scene = _scene(model)
    camera = _camera(scene)
    width, height = SIZE
    if mode == "threaded":
        # Python keeps running while the window is open (no GIL held) and drives it.
        import threading

        reports: list[ViewerReport] = []
        viewer = threading.Thread(
            target=lambda: reports.append(
                show(scene, camera, width=width, height=height, vsync=False)
            )
        )
        viewer.start()
        x = _XTest(os.environ["DISPLAY"])
        x.move(width // 2, height // 2)
        x.wait_for_title(" fps | ")
        x.focus(" fps | ")
        x.key("q")
        viewer.join(timeout=60)
        x.close()
        Path(out).write_text(json.dumps({"frames": [r.frames for r in reports]}))
        return 0
    if mode == "interactive":
        shot = Path(out).with_suffix(".png")
        report = show(scene, camera, width=width, height=height, screenshot=shot, vsync=False)
        Path(out).write_text(json.dumps({"frames": report.frames}))
        return 0
    if mode == "no-display":
        try:
            show(scene, camera, width=width, height=height, frames=1)
        except Exception as error:  # the test checks the type and message
            Path(out).write_text(json.dumps({"type": type(error).__name__, "error": str(error)}))
            return 1
        return 0
    reports = []
    for frames, screenshot in ((FRAMES, Path(out).with_suffix(".png")), (2, None)):
        report = show(
            scene,
            camera,
            width=width,
            height=height,
            frames=frames,
            screenshot=screenshot,
            vsync=False,
        )
        reports.append({"frames": report.frames, "fps": report.fps, "ms": report.median_ms})
    Path(out).write_text(json.dumps(reports))
    return 0


# The child imports this file (and conftest beside it) by path.
_CHILD = (
    "import os, runpy, sys; sys.path.insert(0, os.path.dirname(sys.argv[1])); "
    "sys.exit(runpy.run_path(sys.argv[1])['_child'](sys.argv[2:]))"
)


def _child_command(mode: str, model: str, out: Path) -> list[str]:
    return [sys.executable, "-c", _CHILD, __file__, mode, model, str(out)]


def _run_child(
    mode: str, model: str, out: Path, env: dict[str, str]
) -> subprocess.CompletedProcess:
    return subprocess.run(
        _child_command(mode, model, out), env=env, capture_output=True, text=True, timeout=300
    )


def _no_display_env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}


def _need(what: str, reason: str) -> None:
    if REQUIRE_GPU:
        pytest.fail(f"{what} is required (UKIYOE_REQUIRE_GPU=1) but {reason}")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def xvfb() -> Iterator[str]:
    """A private Xvfb server; yields its DISPLAY. Xvfb picks a free display number itself
    and reports it on a pipe once it accepts connections."""
    if shutil.which("Xvfb") is None:
        _need("Xvfb", "Xvfb is not installed (apt-get install xvfb)")
    read_fd, write_fd = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
        pass_fds=(write_fd,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        number = pipe.readline().strip()
    if not number.isdigit():
        server.kill()
        server.wait()
        pytest.fail(f"Xvfb did not start (exit status {server.poll()})")
    try:
        yield f":{number}"
    finally:
        server.terminate()
        server.wait(timeout=10)


def _model(name: str) -> str:
    if name != "procedural":
        get_model(name)
    return name


def _png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA"))


def _diff_stats(a: np.ndarray, b: np.ndarray) -> dict[str, float]:
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16))
    return {"mean_abs": float(diff.mean()), "p99_abs": float(np.percentile(diff, 99))}


@pytest.mark.parametrize("name", ["procedural", "teapot"])
def test_scripted_frames_match_an_offscreen_render(
    name: str, gpu: ue.AdapterInfo, xvfb: str, tmp_path: Path
) -> None:
    model = _model(name)
    out = tmp_path / f"{name}.json"
    env = {**_no_display_env(), "DISPLAY": xvfb}
    result = _run_child("window", model, out, env)
    assert result.returncode == 0, result.stderr

    reports = json.loads(out.read_text())
    assert [r["frames"] for r in reports] == [FRAMES, 2]
    for report in reports:
        assert report["fps"] > 0.0
        # The renderer's stages, then the window's own.
        assert list(report["ms"]) == [*ue.STAGES, "acquire", "present"]
        assert report["ms"]["total"] > 0.0
        # Presented frames are drawn into the window: nothing is read back per frame.
        assert report["ms"]["final_readback"] == 0.0

    shot = _png(out.with_suffix(".png"))
    assert shot.shape == (SIZE[1], SIZE[0], 4)
    scene = _scene(model)
    frame = ue.Renderer(*SIZE).render_frame(scene, _camera(scene))
    assert len(frame.strokes) > 0
    stats = _diff_stats(shot, frame.image)
    for key, bound in TOLERANCE.items():
        assert stats[key] <= bound, f"{key} {stats[key]:.3f} > {bound} ({stats})"
    # The image is not trivially equal: it holds paper, fill and ink.
    assert len(np.unique(shot[..., :3].reshape(-1, 3), axis=0)) > 50


def test_missing_display_is_a_clear_error(tmp_path: Path) -> None:
    out = tmp_path / "error.json"
    result = _run_child("no-display", "procedural", out, _no_display_env())
    assert result.returncode == 1, result.stderr
    error = json.loads(out.read_text())
    assert error["type"] in ("RuntimeError", "DisplayError"), error
    assert "neither DISPLAY nor WAYLAND_DISPLAY is set" in error["error"]
    assert "xvfb-run" in error["error"]


def test_unreachable_display_is_a_clear_error(tmp_path: Path) -> None:
    number = next(n for n in range(9999, 9000, -1) if not Path(f"/tmp/.X11-unix/X{n}").exists())
    out = tmp_path / "error.json"
    env = {**_no_display_env(), "DISPLAY": f":{number}"}
    result = _run_child("no-display", "procedural", out, env)
    assert result.returncode == 1, result.stderr
    error = json.loads(out.read_text())
    assert error["type"] in ("RuntimeError", "DisplayError"), error
    assert f'cannot open the X display ":{number}"' in error["error"]
    assert "xvfb-run" in error["error"]


def test_cli_without_display_exits_non_zero_with_the_reason(tmp_path: Path) -> None:
    model = tmp_path / "tri.obj"
    model.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    result = subprocess.run(
        [sys.executable, "-m", "ukiyoe", "view", str(model), "--frames", "1"],
        env=_no_display_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode not in (0, None)
    assert "neither DISPLAY nor WAYLAND_DISPLAY is set" in result.stderr
    assert "Traceback" not in result.stderr, result.stderr


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"frames": 0}, "frames"),
        ({"width": 0}, "width"),
        ({"vsync": "no"}, "vsync"),
        ({"reference_scale": 9.0}, "reference_scale"),
    ],
)
def test_bad_arguments_are_value_errors(kwargs: dict[str, Any], message: str) -> None:
    scene = torus_and_box_scene()
    with pytest.raises(ValueError, match=message):
        show(scene, **kwargs)


def test_bad_scene_or_camera_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="scene must be a ukiyoe.Scene"):
        show("teapot.obj")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="camera must be a ukiyoe.Camera"):
        show(torus_and_box_scene(), camera=(0, 0, 5))  # type: ignore[arg-type]


def test_report_text_lists_every_stage() -> None:
    report = ViewerReport(3, 12.5, {stage: 1.0 for stage in ue.STAGES})
    text = str(report)
    assert text.startswith("3 frames, 12.5 fps; median ms: important_edges 1.00")
    assert all(stage in text for stage in ue.STAGES)


class _XTest:
    """Just enough Xlib and XTest through ctypes to read window titles and to type and drag
    into the viewer like a user (no window manager: the pointer position gives focus)."""

    def __init__(self, display: str) -> None:
        import ctypes
        import ctypes.util

        self.c = ctypes
        paths = {name: ctypes.util.find_library(name) for name in ("X11", "Xtst")}
        missing = [name for name, path in paths.items() if path is None]
        if missing:
            _need("libX11 and libXtst", f"lib{', lib'.join(missing)} not found")
        self.x = ctypes.CDLL(paths["X11"])
        self.xtst = ctypes.CDLL(paths["Xtst"])
        self.x.XOpenDisplay.restype = ctypes.c_void_p
        self.x.XOpenDisplay.argtypes = [ctypes.c_char_p]
        self.dpy = self.x.XOpenDisplay(display.encode())
        assert self.dpy, f"cannot open {display}"
        vp, ul, ui = ctypes.c_void_p, ctypes.c_ulong, ctypes.c_uint
        self.x.XDefaultRootWindow.restype = ul
        self.x.XDefaultRootWindow.argtypes = [vp]
        self.x.XInternAtom.restype = ul
        self.x.XInternAtom.argtypes = [vp, ctypes.c_char_p, ctypes.c_int]
        self.x.XQueryTree.argtypes = [vp, ul, *[ctypes.POINTER(ul)] * 2]
        self.x.XQueryTree.argtypes += [ctypes.POINTER(ctypes.POINTER(ul)), ctypes.POINTER(ui)]
        self.x.XGetWindowProperty.argtypes = [vp, ul, ul, ctypes.c_long, ctypes.c_long]
        self.x.XGetWindowProperty.argtypes += [ctypes.c_int, ul, ctypes.POINTER(ul)]
        self.x.XGetWindowProperty.argtypes += [ctypes.POINTER(ctypes.c_int)]
        self.x.XGetWindowProperty.argtypes += [ctypes.POINTER(ul)] * 2
        self.x.XGetWindowProperty.argtypes += [ctypes.POINTER(ctypes.c_void_p)]
        self.x.XFree.argtypes = [vp]
        self.x.XFlush.argtypes = [vp]
        self.x.XSync.argtypes = [vp, ctypes.c_int]
        self.x.XStringToKeysym.restype = ul
        self.x.XStringToKeysym.argtypes = [ctypes.c_char_p]
        self.x.XKeysymToKeycode.restype = ctypes.c_ubyte
        self.x.XKeysymToKeycode.argtypes = [vp, ul]
        self.x.XCloseDisplay.argtypes = [vp]
        self.x.XSetInputFocus.argtypes = [vp, ul, ctypes.c_int, ul]
        self.x.XResizeWindow.argtypes = [vp, ul, ui, ui]
        self.xtst.XTestFakeKeyEvent.argtypes = [vp, ui, ctypes.c_int, ul]
        self.xtst.XTestFakeButtonEvent.argtypes = [vp, ui, ctypes.c_int, ul]
        self.xtst.XTestFakeMotionEvent.argtypes = [vp, ctypes.c_int, ctypes.c_int, ctypes.c_int]
        self.xtst.XTestFakeMotionEvent.argtypes += [ul]
        self.root = self.x.XDefaultRootWindow(self.dpy)
        self.name_atom = self.x.XInternAtom(self.dpy, b"_NET_WM_NAME", 0)
        self.utf8 = self.x.XInternAtom(self.dpy, b"UTF8_STRING", 0)

    def titles(self) -> list[str]:
        """The _NET_WM_NAME of every top-level window."""
        return [title for _, title in self.windows()]

    def focus(self, wanted: str) -> None:
        """Gives the keyboard to the window whose title holds ``wanted``."""
        for window, title in self.windows():
            if wanted in title:
                self.x.XSetInputFocus(self.dpy, window, 1, 0)
                self.x.XSync(self.dpy, 0)
                return
        raise AssertionError(f"no window titled like {wanted!r}")

    def resize(self, wanted: str, width: int, height: int) -> None:
        """Resizes the window whose title holds ``wanted``, as a user dragging its border."""
        for window, title in self.windows():
            if wanted in title:
                self.x.XResizeWindow(self.dpy, window, width, height)
                self.x.XSync(self.dpy, 0)
                return
        raise AssertionError(f"no window titled like {wanted!r}")

    def windows(self) -> list[tuple[int, str]]:
        """Every top-level window with its _NET_WM_NAME."""
        c = self.c
        root, parent, count = c.c_ulong(), c.c_ulong(), c.c_uint()
        children = c.POINTER(c.c_ulong)()
        self.x.XSync(self.dpy, 0)
        if not self.x.XQueryTree(
            self.dpy, self.root, c.byref(root), c.byref(parent), c.byref(children), c.byref(count)
        ):
            return []
        names = []
        for i in range(count.value):
            kind, fmt, n, rest = c.c_ulong(), c.c_int(), c.c_ulong(), c.c_ulong()
            data = c.c_void_p()
            found = self.x.XGetWindowProperty(
                self.dpy, children[i], self.name_atom, 0, 4096, 0, self.utf8,
                c.byref(kind), c.byref(fmt), c.byref(n), c.byref(rest), c.byref(data),
            )  # fmt: skip
            if found == 0 and data.value:
                title = c.string_at(data.value, n.value).decode("utf-8", "replace")
                names.append((children[i], title))
                self.x.XFree(data)
        if count.value:
            self.x.XFree(children)
        return names

    def wait_for_title(self, wanted: str, timeout_s: float = 60.0) -> str:
        import time

        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            for title in self.titles():
                if wanted in title:
                    return title
            time.sleep(0.05)
        raise AssertionError(f"no window title with {wanted!r} in {timeout_s} s: {self.titles()}")

    def key(self, name: str, shift: bool = False) -> None:
        shift_code = self.x.XKeysymToKeycode(self.dpy, self.x.XStringToKeysym(b"Shift_L"))
        code = self.x.XKeysymToKeycode(self.dpy, self.x.XStringToKeysym(name.encode()))
        assert code, f"no keycode for {name}"
        if shift:
            self.xtst.XTestFakeKeyEvent(self.dpy, shift_code, 1, 0)
        self.xtst.XTestFakeKeyEvent(self.dpy, code, 1, 0)
        self.xtst.XTestFakeKeyEvent(self.dpy, code, 0, 0)
        if shift:
            self.xtst.XTestFakeKeyEvent(self.dpy, shift_code, 0, 0)
        self.x.XFlush(self.dpy)

    def move(self, x: int, y: int) -> None:
        self.xtst.XTestFakeMotionEvent(self.dpy, -1, x, y, 0)
        self.x.XFlush(self.dpy)

    def drag(self, button: int, start: tuple[int, int], end: tuple[int, int]) -> None:
        self.move(*start)
        self.xtst.XTestFakeButtonEvent(self.dpy, button, 1, 0)
        for step in range(1, 11):
            x = start[0] + (end[0] - start[0]) * step // 10
            y = start[1] + (end[1] - start[1]) * step // 10
            self.move(x, y)
        self.xtst.XTestFakeButtonEvent(self.dpy, button, 0, 0)
        self.x.XFlush(self.dpy)

    def click(self, button: int) -> None:
        """Presses and releases ``button`` (4 and 5 are the wheel's up and down)."""
        self.xtst.XTestFakeButtonEvent(self.dpy, button, 1, 0)
        self.xtst.XTestFakeButtonEvent(self.dpy, button, 0, 0)
        self.x.XFlush(self.dpy)

    def close(self) -> None:
        self.x.XCloseDisplay(self.dpy)


def test_show_runs_off_the_main_thread_without_the_gil(
    gpu: ue.AdapterInfo, xvfb: str, tmp_path: Path
) -> None:
    _XTest(xvfb).close()  # skips without libXtst
    out = tmp_path / "threaded.json"
    result = _run_child("threaded", "procedural", out, {**_no_display_env(), "DISPLAY": xvfb})
    assert result.returncode == 0, result.stderr
    frames = json.loads(out.read_text())["frames"]
    assert len(frames) == 1 and frames[0] > 0, frames


def _wait_for_new_file(path: Path, after_ns: int, timeout_s: float = 60.0) -> np.ndarray:
    import time

    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.is_file() and path.stat().st_mtime_ns > after_ns:
            try:
                return _png(path)
            except OSError:
                pass  # still being written
        time.sleep(0.05)
    raise AssertionError(f"{path} was not (re)written in {timeout_s} s")


def test_keys_and_mouse_drive_the_window(gpu: ue.AdapterInfo, xvfb: str, tmp_path: Path) -> None:
    """Types and drags into a live window: the title shows each change, S saves what the
    window shows, left drag turns the view, right drag pans, the wheel zooms, R resets it,
    a resize changes the image size, Q quits with status 0."""
    x = _XTest(xvfb)
    out = tmp_path / "interactive.json"
    shot = out.with_suffix(".png")
    env = {**_no_display_env(), "DISPLAY": xvfb}
    viewer = subprocess.Popen(
        _child_command("interactive", "procedural", out), env=env, stderr=subprocess.PIPE
    )
    try:
        # The window sits at the root's origin (no window manager); the pointer in it
        # gives it the keyboard.
        x.move(SIZE[0] // 2, SIZE[1] // 2)
        title = x.wait_for_title(" fps | ")
        x.focus(" fps | ")
        assert "obj 1/2 flat lines BCS | depth 3 misses 2 width 2 crease 40°" in title, title
        for key, shift, wanted in [
            ("1", False, "lines -CS"),
            ("c", False, "obj 1/2 pattern"),
            ("l", False, "depth 4"),
            ("m", True, "misses 1"),
            ("w", False, "width 3"),
            ("a", False, "crease 45°"),
            ("b", True, "stroke 2.5"),
            ("i", True, "ref ×0.75"),
            ("p", False, "paper off"),
            ("Tab", False, "obj 2/2 flat lines BCS"),
            ("d", False, "view reference ids"),
            ("t", False, "view polylines"),
            ("t", False, "view print"),
        ]:
            x.key(key, shift)
            x.wait_for_title(wanted, timeout_s=30.0)

        # Strokes follow the frames before them; R resets the view and the strokes, so the
        # first view is compared as R draws it.
        x.key("r")
        before_ns = shot.stat().st_mtime_ns if shot.exists() else 0
        x.key("s")
        first = _wait_for_new_file(shot, before_ns)
        assert first.shape == (SIZE[1], SIZE[0], 4)
        x.drag(1, (SIZE[0] // 2, SIZE[1] // 2), (SIZE[0] // 2 + 120, SIZE[1] // 2 + 40))
        x.key("s")
        turned = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        assert _diff_stats(first, turned)["mean_abs"] > 1.0, "the drag did not move the view"
        centre = (SIZE[0] // 2, SIZE[1] // 2)
        x.drag(3, centre, (centre[0] - 60, centre[1] + 30))
        x.key("s")
        panned = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        assert _diff_stats(turned, panned)["mean_abs"] > 1.0, "the right drag did not pan"
        for _ in range(3):
            x.click(4)
        x.key("s")
        zoomed = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        assert _diff_stats(panned, zoomed)["mean_abs"] > 1.0, "the wheel did not zoom"
        x.key("r")
        x.key("s")
        reset = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        # Which frame after R a screenshot catches depends on timing: a still view gives the
        # same frame every time.
        assert np.array_equal(reset, first), "R did not return to the first view"
        # E gives the selected object's folds the iron-red ink: they redden where they change.
        x.key("e")
        x.key("s")
        inked = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        changed = np.abs(inked[..., :3].astype(int) - reset[..., :3].astype(int)).sum(-1) > 30
        assert changed.sum() > 50, "E did not change the inks"
        redness = inked[..., 0].astype(int) - inked[..., 2].astype(int)
        was = reset[..., 0].astype(int) - reset[..., 2].astype(int)
        assert redness[changed].mean() > was[changed].mean() + 20
        x.resize(" fps | ", 400, 300)
        x.key("s")
        resized = _wait_for_new_file(shot, shot.stat().st_mtime_ns)
        assert resized.shape == (300, 400, 4)
        x.key("q")
        assert viewer.wait(timeout=60) == 0
    finally:
        if viewer.poll() is None:
            viewer.kill()
        _, stderr = viewer.communicate()
        x.close()
    assert json.loads(out.read_text())["frames"] > 0, stderr
