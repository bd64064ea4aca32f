//! The window and its event loop: winit events to orbit, keys and frames.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::dpi::{PhysicalPosition, PhysicalSize};
use winit::error::EventLoopError;
use winit::event::{ElementState, KeyEvent, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key as WinitKey, NamedKey};
use winit::platform::run_on_demand::EventLoopExtRunOnDemand;
use winit::platform::x11::EventLoopBuilderExtX11;
use winit::window::{Window, WindowId};

use crate::camera::{Camera, Projection};
use crate::error::{Error, Result};
use crate::frame::{RenderOptions, MAX_IMAGE_SIDE};
use crate::render::DebugView;
use crate::scene::Scene;

use super::controls::{action_for_key, status_text, Action, Controls, Key, ViewMode, KEY_HELP};
use super::orbit::{scripted_camera, Bounds, Orbit};
use super::png::save_rgba;
use super::stats::{summary_text, FrameStats, RunReport};
use super::surface::Presenter;

/// How the viewer runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewerConfig {
    /// Window title prefix (the model's name, say).
    pub title: String,
    /// Render options; `width` and `height` are the window's initial size in pixels.
    pub options: RenderOptions,
    /// Wait for the display's vertical blank (off to measure the frame rate).
    pub vsync: bool,
    /// Run this many frames of the scripted orbit, then exit (tests, fps measurement).
    pub frames: Option<u32>,
    /// Where S saves, and where the last scripted frame is saved.
    pub screenshot: Option<PathBuf>,
}

impl Default for ViewerConfig {
    fn default() -> Self {
        Self {
            title: "ukiyoe".into(),
            options: RenderOptions::default(),
            vsync: true,
            frames: None,
            screenshot: None,
        }
    }
}

impl ViewerConfig {
    /// Checks the options and the frame count.
    pub fn validate(&self) -> Result<()> {
        self.options.validate()?;
        if self.frames == Some(0) {
            return Err(Error::param("frames", 0, "at least 1"));
        }
        Ok(())
    }
}

/// The first camera when none is given: the whole scene from the front right, above.
pub fn default_camera(scene: &Scene, aspect: f32) -> Result<Camera> {
    let (centre, radius) = scene.bounding_sphere().unwrap_or((glam::Vec3::ZERO, 1.0));
    Camera::fit(centre, radius, 30.0, 20.0, Projection::default(), aspect)
}

/// Opens a window showing `scene` from `camera` (or [`default_camera`]) and runs until it is
/// closed, Esc/Q is pressed, or the scripted frames are done. Returns what it measured.
///
/// Fails with [`Error::Display`] when no display can be opened, and with
/// [`Error::NoAdapter`] when no GPU can present to the window.
pub fn run(scene: Scene, camera: Option<Camera>, config: ViewerConfig) -> Result<RunReport> {
    scene.validate()?;
    config.validate()?;
    let aspect = config.options.width as f32 / config.options.height as f32;
    let home = match camera {
        Some(camera) => {
            camera.validate()?;
            camera
        }
        None => default_camera(&scene, aspect)?,
    };
    let mut app = App::new(scene, home, config);
    with_event_loop(|event_loop| {
        event_loop
            .run_app_on_demand(&mut app)
            .map_err(|e| Error::Display(format!("the window's event loop failed: {e}")))
    })?;
    // Release the window and the GPU before reporting, whatever ended the run.
    app.close();
    match app.error.take() {
        Some(error) => Err(error),
        None => Ok(app.stats.report()),
    }
}

thread_local! {
    /// winit allows one event loop per process; it is kept so the viewer can be opened again
    /// (from Python, say) on the thread that first opened it.
    static EVENT_LOOP: RefCell<Option<EventLoop<()>>> = const { RefCell::new(None) };
}

/// Why the process's one event loop could not be opened, kept for later attempts.
static OPEN_FAILURE: Mutex<Option<String>> = Mutex::new(None);

fn with_event_loop(run: impl FnOnce(&mut EventLoop<()>) -> Result<()>) -> Result<()> {
    EVENT_LOOP.with(|slot| {
        let mut slot = slot
            .try_borrow_mut()
            .map_err(|_| Error::Display("the viewer is already running on this thread".into()))?;
        let event_loop = match &mut *slot {
            Some(event_loop) => event_loop,
            empty => empty.insert(open_event_loop()?),
        };
        run(event_loop)
    })
}

/// The fix offered with every missing-display error.
const DISPLAY_HINT: &str = "run it in an X11 session, or under a virtual X server \
                            (`xvfb-run -a ukiyoe view MODEL`)";

/// Checks the environment names a display before winit is asked, so that a later call with a
/// display set can still open one (winit opens at most one event loop per process).
pub fn check_display_env(display: Option<&str>, wayland: Option<&str>) -> Result<()> {
    let set = |v: Option<&str>| v.is_some_and(|v| !v.is_empty());
    match (set(display), set(wayland)) {
        (true, _) => Ok(()),
        (false, true) => Err(Error::Display(format!(
            "WAYLAND_DISPLAY is set but DISPLAY is not; the viewer needs X11 (XWayland sets \
             DISPLAY); {DISPLAY_HINT}"
        ))),
        (false, false) => Err(Error::Display(format!(
            "no display: neither DISPLAY nor WAYLAND_DISPLAY is set; {DISPLAY_HINT}"
        ))),
    }
}

fn open_event_loop() -> Result<EventLoop<()>> {
    let display = std::env::var("DISPLAY").ok();
    check_display_env(
        display.as_deref(),
        std::env::var("WAYLAND_DISPLAY").ok().as_deref(),
    )?;
    let display = display.unwrap_or_default();
    // A panic in the windowing library (a missing system library, say) is an error here.
    let built = std::panic::catch_unwind(|| {
        EventLoop::builder()
            .with_x11()
            .with_any_thread(true)
            .build()
    });
    let failure = match built {
        Ok(Ok(event_loop)) => return Ok(event_loop),
        Ok(Err(EventLoopError::RecreationAttempt)) => {
            let earlier = OPEN_FAILURE
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .clone();
            return Err(Error::Display(match earlier {
                Some(reason) => format!(
                    "the display could not be opened earlier in this process ({reason}); the \
                     window system is opened once per process, so restart it with a working \
                     DISPLAY"
                ),
                None => "the window system was opened by another thread of this process; open \
                         the viewer from that thread"
                    .into(),
            }));
        }
        Ok(Err(e)) => format!(
            "cannot open the X display {display:?}: {}",
            os_error_reason(&e.to_string())
        ),
        Err(_) => format!("the window system failed to start on display {display:?}"),
    };
    *OPEN_FAILURE.lock().unwrap_or_else(PoisonError::into_inner) = Some(failure.clone());
    Err(Error::Display(format!("{failure}; {DISPLAY_HINT}")))
}

/// winit's OS errors read "os error at FILE:LINE: REASON"; the reason is what a user needs.
fn os_error_reason(text: &str) -> &str {
    match text.strip_prefix("os error at ") {
        Some(rest) => rest.split_once(": ").map_or(text, |(_, reason)| reason),
        None => text,
    }
}

/// The render's debug view for a view mode.
fn debug_view(view: ViewMode) -> DebugView {
    match view {
        ViewMode::Print => DebugView::Print,
        ViewMode::ReferenceIds => DebugView::ReferenceIds,
        ViewMode::PolylinesOnly => DebugView::PolylinesOnly,
    }
}

/// A winit key as the viewer's [`Key`].
fn key_of(event: &KeyEvent) -> Option<Key> {
    match &event.logical_key {
        WinitKey::Named(NamedKey::Escape) => Some(Key::Escape),
        WinitKey::Named(NamedKey::Tab) => Some(Key::Tab),
        WinitKey::Character(text) => text.chars().next().map(Key::Char),
        _ => None,
    }
}

/// The first `ukiyoe-screenshot-NNN.png` in the working folder that does not exist yet.
fn next_screenshot_path() -> PathBuf {
    (1u32..)
        .map(|n| PathBuf::from(format!("ukiyoe-screenshot-{n:03}.png")))
        .find(|p| !p.exists())
        .unwrap_or_else(|| PathBuf::from("ukiyoe-screenshot.png"))
}

#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
enum Drag {
    #[default]
    None,
    Orbit,
    Pan,
}

struct App {
    config: ViewerConfig,
    scene: Scene,
    options: RenderOptions,
    home: Camera,
    camera: Camera,
    orbit: Orbit,
    controls: Controls,
    stats: FrameStats,
    clock: Instant,
    frames_presented: u32,
    window: Option<Arc<Window>>,
    presenter: Option<Presenter>,
    drag: Drag,
    cursor: Option<PhysicalPosition<f64>>,
    shift: bool,
    timing_text: String,
    screenshot_wanted: bool,
    error: Option<Error>,
}

impl App {
    fn new(scene: Scene, home: Camera, config: ViewerConfig) -> Self {
        let (centre, radius) = scene.bounding_sphere().unwrap_or((glam::Vec3::ZERO, 1.0));
        let bounds = Bounds { centre, radius };
        Self {
            options: config.options,
            controls: Controls::new(&scene),
            orbit: Orbit::from_camera(&home, bounds),
            camera: home,
            home,
            config,
            scene,
            stats: FrameStats::default(),
            clock: Instant::now(),
            frames_presented: 0,
            window: None,
            presenter: None,
            drag: Drag::None,
            cursor: None,
            shift: false,
            timing_text: "starting".into(),
            screenshot_wanted: false,
            error: None,
        }
    }

    fn scripted(&self) -> bool {
        self.config.frames.is_some()
    }

    /// Drops the GPU (surface, renderer, device) and then the window.
    fn close(&mut self) {
        self.presenter = None;
        self.window = None;
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, error: Error) {
        self.error.get_or_insert(error);
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let attributes = Window::default_attributes()
            .with_title(self.config.title.clone())
            .with_inner_size(PhysicalSize::new(self.options.width, self.options.height));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| Error::Display(format!("cannot create a window: {e}")))?,
        );
        // The window manager may not give the size asked for.
        let size = window.inner_size();
        if size.width > 0 && size.height > 0 {
            self.options.width = size.width.min(MAX_IMAGE_SIDE);
            self.options.height = size.height.min(MAX_IMAGE_SIDE);
        }
        let presenter = Presenter::new(
            Arc::clone(&window),
            event_loop.owned_display_handle(),
            self.options,
            self.config.vsync,
        )?;
        if !self.scripted() {
            println!(
                "ukiyoe viewer on {} ({:?}); press H for the keys",
                presenter.adapter_name(),
                presenter.present_mode()
            );
        }
        self.presenter = Some(presenter);
        self.window = Some(window);
        self.update_title();
        Ok(())
    }

    fn update_title(&self) {
        if let Some(window) = &self.window {
            let status = status_text(&self.controls, &self.scene, &self.options);
            window.set_title(&format!(
                "{} — {} | {status}",
                self.config.title, self.timing_text
            ));
        }
    }

    fn aspect(&self) -> f32 {
        self.options.width as f32 / self.options.height as f32
    }

    fn set_camera_from_orbit(&mut self) {
        self.camera = self.orbit.camera();
    }

    fn apply_options(&mut self) -> Result<()> {
        if let Some(presenter) = &mut self.presenter {
            presenter.set_options(self.options)?;
        }
        Ok(())
    }

    fn on_key(&mut self, event_loop: &ActiveEventLoop, event: &KeyEvent) -> Result<()> {
        if event.state != ElementState::Pressed {
            return Ok(());
        }
        let Some(action) = key_of(event).and_then(|k| action_for_key(k, self.shift)) else {
            return Ok(());
        };
        // Held keys repeat only the stepping edits.
        let repeatable = matches!(action, Action::Edit(super::controls::Edit::Step(..)));
        if event.repeat && !repeatable {
            return Ok(());
        }
        match action {
            Action::Quit => event_loop.exit(),
            Action::Help => {
                for (keys, what) in KEY_HELP {
                    println!("  {keys:<22} {what}");
                }
            }
            Action::Screenshot => self.screenshot_wanted = true,
            // The scripted orbit owns the camera.
            Action::ResetCamera | Action::FitCamera | Action::CycleProjection
                if self.scripted() => {}
            Action::CycleProjection => {
                self.orbit.cycle_projection();
                self.set_camera_from_orbit();
            }
            Action::ResetCamera => {
                self.orbit = Orbit::from_camera(&self.home, self.orbit_bounds());
                self.camera = self.home;
                // The first view again, drawn as it was first drawn.
                if let Some(presenter) = &mut self.presenter {
                    presenter.reset_strokes();
                }
            }
            Action::FitCamera => {
                self.orbit.fit(self.aspect());
                self.set_camera_from_orbit();
            }
            Action::Edit(edit) => {
                let before = self.options;
                if self
                    .controls
                    .apply(edit, &mut self.scene, &mut self.options)
                {
                    if self.options != before {
                        self.apply_options()?;
                    }
                    self.update_title();
                }
            }
        }
        Ok(())
    }

    fn orbit_bounds(&self) -> Bounds {
        let (centre, radius) = self
            .scene
            .bounding_sphere()
            .unwrap_or((glam::Vec3::ZERO, 1.0));
        Bounds { centre, radius }
    }

    fn on_cursor(&mut self, position: PhysicalPosition<f64>) {
        let last = self.cursor.replace(position);
        let Some(last) = last else { return };
        if self.scripted() {
            return;
        }
        let (dx, dy) = ((position.x - last.x) as f32, (position.y - last.y) as f32);
        match self.drag {
            Drag::None => return,
            Drag::Orbit => self.orbit.rotate(dx, dy),
            Drag::Pan => self.orbit.pan(dx, dy, self.options.height),
        }
        self.set_camera_from_orbit();
    }

    fn on_resize(&mut self, size: PhysicalSize<u32>) -> Result<()> {
        // A minimised window has no pixels; keep the last size until it comes back.
        if size.width == 0 || size.height == 0 {
            return Ok(());
        }
        self.options.width = size.width.min(MAX_IMAGE_SIDE);
        self.options.height = size.height.min(MAX_IMAGE_SIDE);
        self.apply_options()
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let (Some(window), Some(presenter)) = (&self.window, &mut self.presenter) else {
            return Ok(());
        };
        let last_scripted = self
            .config
            .frames
            .is_some_and(|n| self.frames_presented + 1 >= n);
        let camera = match self.config.frames {
            Some(n) => scripted_camera(&self.home, self.frames_presented, n),
            None => self.camera,
        };
        let capture_last = last_scripted && self.config.screenshot.is_some();
        let capture = self.screenshot_wanted || capture_last;
        let Some(presented) = presenter.present(
            window,
            &self.scene,
            &camera,
            debug_view(self.controls.view),
            capture,
        )?
        else {
            return Ok(());
        };
        self.frames_presented += 1;
        if let Some(pixels) = presented.capture {
            let path = match (&self.config.screenshot, capture_last) {
                (Some(path), true) => path.clone(),
                (Some(path), false) if !self.scripted() => path.clone(),
                _ => next_screenshot_path(),
            };
            self.save(&path, &pixels)?;
            self.screenshot_wanted = false;
        }
        let now = self.clock.elapsed().as_secs_f64();
        if let Some(summary) = self.stats.record(now, presented.times) {
            self.timing_text = summary_text(&summary);
            self.update_title();
        }
        if last_scripted {
            event_loop.exit();
        }
        Ok(())
    }

    fn save(&self, path: &Path, pixels: &[u8]) -> Result<()> {
        save_rgba(path, self.options.width, self.options.height, pixels)?;
        if !self.scripted() {
            println!("saved {}", path.display());
        }
        Ok(())
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        event_loop.set_control_flow(ControlFlow::Poll);
        if self.window.is_none() && self.error.is_none() {
            if let Err(e) = self.open(event_loop) {
                self.fail(event_loop, e);
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let result = match event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                Ok(())
            }
            WindowEvent::Resized(size) => self.on_resize(size),
            WindowEvent::ModifiersChanged(modifiers) => {
                self.shift = modifiers.state().shift_key();
                Ok(())
            }
            WindowEvent::KeyboardInput { event, .. } => self.on_key(event_loop, &event),
            WindowEvent::MouseInput { state, button, .. } => {
                self.drag = match (state, button) {
                    (ElementState::Pressed, MouseButton::Left) => Drag::Orbit,
                    (ElementState::Pressed, MouseButton::Right | MouseButton::Middle) => Drag::Pan,
                    (ElementState::Released, _) => Drag::None,
                    (_, _) => self.drag,
                };
                Ok(())
            }
            WindowEvent::CursorMoved { position, .. } => {
                self.on_cursor(position);
                Ok(())
            }
            WindowEvent::CursorLeft { .. } => {
                self.cursor = None;
                Ok(())
            }
            WindowEvent::MouseWheel { delta, .. } if !self.scripted() => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => (p.y / 50.0) as f32,
                };
                self.orbit.zoom(steps);
                self.set_camera_from_orbit();
                Ok(())
            }
            WindowEvent::RedrawRequested => self.redraw(event_loop),
            _ => Ok(()),
        };
        if let Err(e) = result {
            self.fail(event_loop, e);
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if event_loop.exiting() {
            return;
        }
        if let Some(window) = &self.window {
            window.request_redraw();
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        self.close();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_display_is_a_clear_error() {
        let err = check_display_env(None, None).unwrap_err();
        assert!(
            matches!(&err, Error::Display(m) if m.contains("neither DISPLAY nor WAYLAND_DISPLAY")),
            "{err}"
        );
        assert!(err.to_string().contains("xvfb-run"), "{err}");
        let empty = check_display_env(Some(""), Some("")).unwrap_err();
        assert!(matches!(empty, Error::Display(_)));
        let wayland = check_display_env(None, Some("wayland-0")).unwrap_err();
        assert!(wayland.to_string().contains("needs X11"), "{wayland}");
        assert!(check_display_env(Some(":99"), None).is_ok());
    }

    #[test]
    fn os_errors_lose_their_source_location() {
        assert_eq!(
            os_error_reason("os error at /src/linux/mod.rs:788: Failed to open connection"),
            "Failed to open connection"
        );
        assert_eq!(
            os_error_reason("EventLoop can't be recreated"),
            "EventLoop can't be recreated"
        );
    }

    #[test]
    fn config_and_default_camera_are_checked() {
        let config = ViewerConfig {
            frames: Some(0),
            ..Default::default()
        };
        assert!(matches!(
            config.validate(),
            Err(Error::InvalidParam { name: "frames", .. })
        ));
        ViewerConfig::default().validate().unwrap();
        // An empty scene still gets a usable camera.
        let camera = default_camera(&Scene::default(), 16.0 / 9.0).unwrap();
        camera.validate().unwrap();
        assert_eq!(camera.target, glam::Vec3::ZERO);
    }
}
