//! The one place that opens a GPU: instance, adapter choice, device and queue, and the capture
//! of device errors so that none of them panics.

use std::sync::{Arc, Mutex, PoisonError};

use crate::error::{Error, Result};

/// Environment variable that picks an adapter by case-insensitive substring of its name.
pub const ADAPTER_ENV: &str = "UKIYOE_ADAPTER";

/// What the renderer runs on, for reports and tests.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AdapterSummary {
    pub name: String,
    pub backend: String,
    pub driver: String,
    pub driver_info: String,
    pub device_type: String,
    /// The largest texture side the device accepts (the largest output image).
    pub max_texture_side: u32,
    /// The largest buffer the device accepts, in bytes: an image is read back through one.
    pub max_buffer_bytes: u64,
}

/// A device and queue shared by renderers (and by the viewer's surface).
pub struct RenderContext {
    instance: wgpu::Instance,
    adapter: wgpu::Adapter,
    device: wgpu::Device,
    queue: wgpu::Queue,
    summary: AdapterSummary,
    /// Errors raised outside any error scope, and the reason the device was lost.
    uncaptured: Arc<Mutex<Vec<String>>>,
    lost: Arc<Mutex<Option<String>>>,
}

impl std::fmt::Debug for RenderContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RenderContext")
            .field("adapter", &self.summary)
            .finish_non_exhaustive()
    }
}

/// The backend sets to try, in turn: `WGPU_BACKEND` alone when it is set, else the native APIs
/// and, only when they open nothing, GL, so that EGL (and its probing of display servers) is
/// not started when it will not be used.
fn backend_tiers() -> Vec<wgpu::Backends> {
    match wgpu::Backends::from_env() {
        Some(backends) => vec![backends],
        None => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
    }
}

/// An instance of `backends` with the other options from the environment, tied to `display`
/// when it will create surfaces.
pub(crate) fn new_instance(
    backends: wgpu::Backends,
    display: Option<Box<dyn wgpu::wgt::WgpuHasDisplayHandle>>,
) -> wgpu::Instance {
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    descriptor.backends = backends;
    descriptor.display = display;
    wgpu::Instance::new(descriptor)
}

fn describe(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type)
}

/// Real GPUs first, then virtual ones, then CPU rasterisers (lavapipe, llvmpipe).
fn device_type_rank(t: wgpu::DeviceType) -> u8 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Other => 3,
        wgpu::DeviceType::Cpu => 4,
    }
}

/// Native APIs before GL, whose drivers are the least tested here.
fn backend_rank(b: wgpu::Backend) -> u8 {
    match b {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        wgpu::Backend::Gl => 1,
        _ => 2,
    }
}

/// The adapters of `instance`, best first.
fn enumerate(instance: &wgpu::Instance) -> Vec<wgpu::Adapter> {
    let mut adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()));
    // Stable, so equally ranked adapters keep the driver's order.
    adapters.sort_by_key(|a| {
        let info = a.get_info();
        (
            device_type_rank(info.device_type),
            backend_rank(info.backend),
        )
    });
    adapters
}

/// The adapters the renderer chooses from, best first, as "name (backend, device type)":
/// those of the first backend set that has any (so GL is listed only without a native API).
pub fn list_adapters() -> Vec<String> {
    backend_tiers()
        .into_iter()
        .map(|backends| enumerate(&new_instance(backends, None)))
        .find(|adapters| !adapters.is_empty())
        .unwrap_or_default()
        .iter()
        .map(|a| describe(&a.get_info()))
        .collect()
}

/// `UKIYOE_ADAPTER`, lower-cased, when it is set to something.
fn wanted_adapter() -> Option<String> {
    std::env::var(ADAPTER_ENV)
        .ok()
        .map(|w| w.trim().to_lowercase())
        .filter(|w| !w.is_empty())
}

/// A device opened by [`open_device`], with the instance and per-instance state it came from.
pub(crate) struct Opened<S> {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// The viewer's surface; nothing (and unread) for an offscreen renderer.
    #[cfg_attr(not(feature = "viewer"), allow(dead_code))]
    pub state: S,
}

/// Opens a device on the best adapter that `usable` accepts and whose name contains
/// `UKIYOE_ADAPTER` (case-insensitive) when that is set, trying each backend set of
/// [`backend_tiers`] in turn. `instance_for` makes a set's instance and what belongs to it (the
/// viewer's surface); `usable_means` says in the error what `usable` asked for.
pub(crate) fn open_device<S>(
    mut instance_for: impl FnMut(wgpu::Backends) -> (wgpu::Instance, S),
    usable: impl Fn(&wgpu::Adapter, &S) -> bool,
    usable_means: &str,
) -> Result<Opened<S>> {
    let wanted = wanted_adapter();
    let mut found = Vec::new();
    let mut failures = Vec::new();
    for backends in backend_tiers() {
        let (instance, state) = instance_for(backends);
        let adapters = enumerate(&instance);
        found.extend(adapters.iter().map(|a| describe(&a.get_info())));
        let candidates = adapters.into_iter().filter(|a| {
            usable(a, &state)
                && wanted
                    .as_ref()
                    .is_none_or(|w| a.get_info().name.to_lowercase().contains(w))
        });
        for adapter in candidates {
            let info = adapter.get_info();
            match pollster::block_on(adapter.request_device(&device_descriptor(&adapter))) {
                Ok((device, queue)) => {
                    return Ok(Opened {
                        instance,
                        adapter,
                        device,
                        queue,
                        state,
                    })
                }
                Err(e) => failures.push(format!("{}: {e}", describe(&info))),
            }
        }
    }
    let found = if found.is_empty() {
        "no adapters at all".to_string()
    } else {
        format!("found {}", found.join(", "))
    };
    let tried = match (&wanted, failures.is_empty()) {
        (_, false) => format!("{found}; could not open {}", failures.join("; ")),
        (None, true) if usable_means.is_empty() => found,
        (wanted, true) => {
            let named = wanted.as_ref().map_or(String::new(), |w| {
                format!(" named like {ADAPTER_ENV}={w:?}")
            });
            format!("no adapter{named}{usable_means}; {found}")
        }
    };
    Err(Error::NoAdapter { tried })
}

impl RenderContext {
    /// Opens the best adapter (real GPUs before software ones, native APIs before GL), or the
    /// one whose name contains `UKIYOE_ADAPTER` (case-insensitive) when that is set.
    pub fn new() -> Result<Arc<Self>> {
        let opened = open_device(
            |backends| (new_instance(backends, None), ()),
            |_, _| true,
            "",
        )?;
        Ok(Self::from_wgpu(
            opened.instance,
            opened.adapter,
            opened.device,
            opened.queue,
        ))
    }

    /// Wraps a device opened elsewhere (the viewer's). Installs handlers that record device
    /// errors and loss instead of panicking; they are reported by the next render call.
    pub fn from_wgpu(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> Arc<Self> {
        let info = adapter.get_info();
        let summary = AdapterSummary {
            name: info.name.clone(),
            backend: format!("{:?}", info.backend),
            driver: info.driver.clone(),
            driver_info: info.driver_info.clone(),
            device_type: format!("{:?}", info.device_type),
            max_texture_side: device.limits().max_texture_dimension_2d,
            max_buffer_bytes: device.limits().max_buffer_size,
        };
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let lost = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            sink.lock()
                .unwrap_or_else(PoisonError::into_inner)
                .push(e.to_string());
        }));
        let lost_sink = Arc::clone(&lost);
        device.set_device_lost_callback(move |reason, message| {
            *lost_sink.lock().unwrap_or_else(PoisonError::into_inner) =
                Some(format!("device lost ({reason:?}): {message}"));
        });
        Arc::new(Self {
            instance,
            adapter,
            device,
            queue,
            summary,
            uncaptured,
            lost,
        })
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    pub fn adapter(&self) -> &wgpu::Adapter {
        &self.adapter
    }

    pub fn instance(&self) -> &wgpu::Instance {
        &self.instance
    }

    /// Name, backend, driver and limits of the adapter.
    pub fn summary(&self) -> &AdapterSummary {
        &self.summary
    }

    /// Fails with [`Error::Device`] if the device was lost or raised an error outside a scope
    /// since the last call.
    pub(crate) fn check_health(&self) -> Result<()> {
        if let Some(reason) = self
            .lost
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
        {
            return Err(Error::Device(reason));
        }
        let errors: Vec<String> = self
            .uncaptured
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .drain(..)
            .collect();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(Error::Device(errors.join("; ")))
        }
    }

    /// Runs `work` with every wgpu validation, out-of-memory and internal error it causes turned
    /// into [`Error::Device`]. A device error wins over the result of `work`, which may only be a
    /// consequence of it.
    pub(crate) fn capture<T>(&self, work: impl FnOnce() -> Result<T>) -> Result<T> {
        self.check_health()?;
        let scopes = [
            self.device.push_error_scope(wgpu::ErrorFilter::Internal),
            self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory),
            self.device.push_error_scope(wgpu::ErrorFilter::Validation),
        ];
        let result = work();
        let mut errors = Vec::new();
        // Scopes pop innermost first.
        for scope in scopes.into_iter().rev() {
            if let Some(e) = pollster::block_on(scope.pop()) {
                errors.push(e.to_string());
            }
        }
        if !errors.is_empty() {
            return Err(Error::Device(errors.join("; ")));
        }
        self.check_health()?;
        result
    }

    /// Blocks until the queue's work so far is done (and map callbacks have run).
    pub(crate) fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| Error::Device(format!("waiting for the GPU: {e}")))
    }

    /// Blocks until `submission` is done (and its map callbacks have run); later submissions
    /// may still be running.
    pub(crate) fn wait_for(&self, submission: wgpu::SubmissionIndex) -> Result<()> {
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(submission),
                timeout: None,
            })
            .map(|_| ())
            .map_err(|e| Error::Device(format!("waiting for the GPU: {e}")))
    }

    /// Writes `bytes` to the start of `buffer`, first replacing it with a larger one (a power
    /// of two, at least 1 KiB, with `usage` and copies in) when they do not fit.
    pub(crate) fn upload(
        &self,
        buffer: &mut Option<wgpu::Buffer>,
        label: &str,
        usage: wgpu::BufferUsages,
        bytes: &[u8],
    ) {
        if buffer
            .as_ref()
            .is_none_or(|b| b.size() < bytes.len() as u64)
        {
            *buffer = Some(self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: (bytes.len() as u64).next_power_of_two().max(1024),
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        if let (Some(b), false) = (buffer, bytes.is_empty()) {
            self.queue.write_buffer(b, 0, bytes);
        }
    }

    /// Compiles one pass's shader; a compile error becomes [`Error::Shader`].
    pub(crate) fn shader(&self, pass: &'static str) -> Result<wgpu::ShaderModule> {
        let source = super::shaders::source(pass).ok_or_else(|| Error::Shader {
            pass,
            message: "no such pass".into(),
        })?;
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(pass),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(Error::Shader {
                pass,
                message: e.to_string(),
            }),
            None => Ok(module),
        }
    }
}

/// Downlevel-safe limits, raised to the adapter's texture and buffer sizes so large prints
/// (and their readback) are possible.
fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    let supported = adapter.limits();
    let limits = wgpu::Limits {
        max_buffer_size: supported.max_buffer_size,
        ..wgpu::Limits::downlevel_defaults().using_resolution(supported)
    };
    wgpu::DeviceDescriptor {
        label: Some("ukiyoe"),
        required_features: wgpu::Features::empty(),
        required_limits: limits,
        ..Default::default()
    }
}
