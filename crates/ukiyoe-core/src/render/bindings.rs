//! Bind group layouts shared by every pass (group 0: frame, 1: objects, 2: one texture) and the
//! long-lived resources bound through them: uniform buffers, samplers, built-in textures and the
//! cache of user images. Keep the bindings in sync with `shaders/common.wgsl`.

use std::collections::HashMap;
use std::num::NonZeroU64;
use std::sync::{Arc, OnceLock, Weak};

use crate::error::{Error, Result};
use crate::style::{BuiltinPattern, Image};

use super::context::RenderContext;
use super::gpu_data::{FrameUniforms, ObjectUniforms};
use super::textures::{self, Texels};

/// The layouts of groups 0, 1 and 2.
#[derive(Debug)]
pub(crate) struct Layouts {
    pub frame: wgpu::BindGroupLayout,
    /// One object's values, a uniform at a dynamic offset: for passes that read them in every
    /// fragment, one draw an object (on CPU drivers a uniform read is the cheapest there).
    pub object: wgpu::BindGroupLayout,
    /// Every object's values, a storage array: for passes that read them per vertex, and the
    /// colour and plain passes' runs of objects alike, one draw many objects.
    pub objects: wgpu::BindGroupLayout,
    pub texture: wgpu::BindGroupLayout,
    pub id_texture: wgpu::BindGroupLayout,
    /// An R32Float texture, read with `textureLoad` (the reference pass's biased depth).
    pub float_texture: wgpu::BindGroupLayout,
}

fn texture_entry(binding: u32, sample_type: wgpu::TextureSampleType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type,
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

fn sampler_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
        count: None,
    }
}

const FILTERABLE: wgpu::TextureSampleType = wgpu::TextureSampleType::Float { filterable: true };

impl Layouts {
    pub fn new(device: &wgpu::Device) -> Self {
        let buffer =
            |ty: wgpu::BufferBindingType, dynamic: bool, size: usize| wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty,
                    has_dynamic_offset: dynamic,
                    min_binding_size: NonZeroU64::new(size as u64),
                },
                count: None,
            };
        Self {
            frame: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("frame"),
                entries: &[
                    buffer(
                        wgpu::BufferBindingType::Uniform,
                        false,
                        size_of::<FrameUniforms>(),
                    ),
                    sampler_entry(1),
                    sampler_entry(2),
                    texture_entry(3, FILTERABLE),
                    texture_entry(4, FILTERABLE),
                ],
            }),
            object: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("object"),
                entries: &[buffer(
                    wgpu::BufferBindingType::Uniform,
                    true,
                    size_of::<ObjectUniforms>(),
                )],
            }),
            objects: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("objects"),
                entries: &[buffer(
                    wgpu::BufferBindingType::Storage { read_only: true },
                    false,
                    size_of::<ObjectUniforms>(),
                )],
            }),
            texture: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("texture"),
                entries: &[texture_entry(0, FILTERABLE)],
            }),
            id_texture: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("id texture"),
                entries: &[texture_entry(0, wgpu::TextureSampleType::Uint)],
            }),
            float_texture: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("float texture"),
                entries: &[texture_entry(
                    0,
                    wgpu::TextureSampleType::Float { filterable: false },
                )],
            }),
        }
    }

    /// A pipeline layout over `groups`, in group order.
    pub fn pipeline_layout(
        &self,
        device: &wgpu::Device,
        label: &str,
        groups: &[&wgpu::BindGroupLayout],
    ) -> wgpu::PipelineLayout {
        let groups: Vec<Option<&wgpu::BindGroupLayout>> = groups.iter().map(|&g| Some(g)).collect();
        device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &groups,
            immediate_size: 0,
        })
    }
}

/// The built-in textures' texels, made once per process.
struct BuiltinTexels {
    noise: Texels,
    paper: Texels,
    brush: Texels,
    patterns: [Texels; 3],
}

fn builtin_texels() -> &'static BuiltinTexels {
    static TEXELS: OnceLock<BuiltinTexels> = OnceLock::new();
    TEXELS.get_or_init(|| BuiltinTexels {
        noise: textures::noise(),
        paper: textures::paper(),
        brush: textures::ink_brush(),
        patterns: BuiltinPattern::ALL.map(textures::pattern),
    })
}

/// A user image on the GPU, bound as group 2; dropped once the image data is dropped.
#[derive(Debug)]
struct UserTexture {
    data: Weak<Vec<u8>>,
    bind_group: wgpu::BindGroup,
}

/// Group 0 (frame uniforms, samplers, noise and paper) and the group-2 textures.
#[derive(Debug)]
pub(crate) struct Bindings {
    frame_buffer: wgpu::Buffer,
    pub frame: wgpu::BindGroup,
    objects_gpu: ObjectBuffers,
    /// Group 1 for one object a draw, at [`Bindings::object_offset`].
    pub object: wgpu::BindGroup,
    /// Group 1 for many objects a draw.
    pub objects: wgpu::BindGroup,
    /// The frame's draw order (visible objects' indices), for instanced draws of runs of it
    /// ([`super::pipelines::DRAW_ORDER_LAYOUT`]).
    pub draw_order: Option<wgpu::Buffer>,
    pub brush: wgpu::BindGroup,
    /// In [`BuiltinPattern::ALL`] order.
    pub patterns: [wgpu::BindGroup; 3],
    /// Bound as the pattern of fills that have none.
    pub no_pattern: wgpu::BindGroup,
    user: HashMap<usize, UserTexture>,
}

fn texture_group(
    device: &wgpu::Device,
    layouts: &Layouts,
    label: &str,
    texture: &wgpu::Texture,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout: &layouts.texture,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::TextureView(&texture.create_view(&Default::default())),
        }],
    })
}

impl Bindings {
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, layouts: &Layouts) -> Self {
        let texels = builtin_texels();
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("frame uniforms"),
            size: size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let sampler = |mode: wgpu::AddressMode| {
            device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("sampler"),
                address_mode_u: mode,
                address_mode_v: mode,
                address_mode_w: mode,
                mag_filter: wgpu::FilterMode::Linear,
                min_filter: wgpu::FilterMode::Linear,
                mipmap_filter: wgpu::MipmapFilterMode::Linear,
                ..Default::default()
            })
        };
        let repeat = sampler(wgpu::AddressMode::Repeat);
        let clamp = sampler(wgpu::AddressMode::ClampToEdge);
        let noise = textures::upload(device, queue, "noise", &texels.noise, true);
        let paper = textures::upload(device, queue, "paper", &texels.paper, false);
        let frame = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame"),
            layout: &layouts.frame,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&repeat),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&clamp),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(
                        &noise.create_view(&Default::default()),
                    ),
                },
                wgpu::BindGroupEntry {
                    binding: 4,
                    resource: wgpu::BindingResource::TextureView(
                        &paper.create_view(&Default::default()),
                    ),
                },
            ],
        });
        let align = device.limits().min_uniform_buffer_offset_alignment as u64;
        let stride = (size_of::<ObjectUniforms>() as u64).div_ceil(align) * align;
        let (objects_gpu, object, objects) = ObjectBuffers::new(device, layouts, stride, 1);
        let brush = textures::upload(device, queue, "ink brush", &texels.brush, true);
        let patterns = std::array::from_fn(|i| {
            let name = BuiltinPattern::ALL[i].name();
            let t = textures::upload(device, queue, name, &texels.patterns[i], true);
            texture_group(device, layouts, name, &t)
        });
        let blank = textures::upload(
            device,
            queue,
            "no pattern",
            &Texels {
                width: 1,
                height: 1,
                rgba: vec![255; 4],
            },
            false,
        );
        Self {
            frame_buffer,
            frame,
            objects_gpu,
            object,
            objects,
            draw_order: None,
            brush: texture_group(device, layouts, "ink brush", &brush),
            patterns,
            no_pattern: texture_group(device, layouts, "no pattern", &blank),
            user: HashMap::new(),
        }
    }

    pub fn write_frame(&self, queue: &wgpu::Queue, frame: &FrameUniforms) {
        queue.write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(frame));
    }

    /// Writes every object's values, as uniform slots and as the storage array, growing the
    /// buffers (and their bind groups) as needed.
    pub fn write_objects(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layouts: &Layouts,
        objects: &[ObjectUniforms],
    ) {
        let gpu = &self.objects_gpu;
        if objects.len() > gpu.capacity {
            let capacity = objects.len().next_power_of_two();
            (self.objects_gpu, self.object, self.objects) =
                ObjectBuffers::new(device, layouts, gpu.stride, capacity);
        }
        if objects.is_empty() {
            return;
        }
        let gpu = &self.objects_gpu;
        queue.write_buffer(&gpu.array, 0, bytemuck::cast_slice(objects));
        let stride = gpu.stride as usize;
        let mut slots = vec![0u8; stride * objects.len()];
        for (slot, o) in slots.chunks_mut(stride).zip(objects) {
            slot[..size_of::<ObjectUniforms>()].copy_from_slice(bytemuck::bytes_of(o));
        }
        queue.write_buffer(&gpu.slots, 0, &slots);
    }

    /// Uploads the draw order the passes' [`SceneDraw::order`] will be.
    ///
    /// [`SceneDraw::order`]: super::pipelines::SceneDraw::order
    pub fn write_draw_order(&mut self, context: &RenderContext, order: &[usize]) {
        let order: Vec<u32> = order.iter().map(|&i| i as u32).collect();
        context.upload(
            &mut self.draw_order,
            "draw order",
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&order),
        );
    }

    /// The dynamic offset of object `index`'s uniform slot.
    pub fn object_offset(&self, index: usize) -> u32 {
        (index as u64 * self.objects_gpu.stride) as u32
    }

    pub fn pattern(&self, p: BuiltinPattern) -> &wgpu::BindGroup {
        let i = BuiltinPattern::ALL
            .iter()
            .position(|&q| q == p)
            .unwrap_or(0);
        &self.patterns[i]
    }

    /// Uploads a user image once (with mips) and forgets images whose data has been dropped.
    /// Fails when a side exceeds the device's texture limit.
    pub fn prepare_user_image(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layouts: &Layouts,
        what: &'static str,
        image: &Image,
    ) -> Result<()> {
        let max = device.limits().max_texture_dimension_2d;
        if image.width > max || image.height > max {
            return Err(Error::param(
                what,
                format!("{}x{}", image.width, image.height),
                format!("at most {max} pixels on each side on this device"),
            ));
        }
        let key = Arc::as_ptr(&image.rgba) as usize;
        if self
            .user
            .get(&key)
            .is_some_and(|u| u.data.strong_count() > 0)
        {
            return Ok(());
        }
        let texels = Texels {
            width: image.width,
            height: image.height,
            rgba: image.rgba.as_ref().clone(),
        };
        let texture = textures::upload(device, queue, what, &texels, true);
        self.user.insert(
            key,
            UserTexture {
                data: Arc::downgrade(&image.rgba),
                bind_group: texture_group(device, layouts, what, &texture),
            },
        );
        Ok(())
    }

    /// The bind group of a user image given to [`Bindings::prepare_user_image`] this frame.
    pub fn user_image(&self, image: &Image) -> Option<&wgpu::BindGroup> {
        self.user
            .get(&(Arc::as_ptr(&image.rgba) as usize))
            .map(|u| &u.bind_group)
    }

    /// Drops user textures whose image data no longer exists.
    pub fn forget_dropped_images(&mut self) {
        self.user.retain(|_, u| u.data.strong_count() > 0);
    }
}

/// The objects' values twice over: uniform slots `stride` apart (the dynamic offset
/// alignment) and a tight storage array, each for `capacity` objects.
#[derive(Debug)]
struct ObjectBuffers {
    slots: wgpu::Buffer,
    array: wgpu::Buffer,
    stride: u64,
    capacity: usize,
}

impl ObjectBuffers {
    /// The buffers with their bind groups (one object, many objects).
    fn new(
        device: &wgpu::Device,
        layouts: &Layouts,
        stride: u64,
        capacity: usize,
    ) -> (Self, wgpu::BindGroup, wgpu::BindGroup) {
        let buffer = |label, size, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let slots = buffer(
            "object uniforms",
            stride * capacity as u64,
            wgpu::BufferUsages::UNIFORM,
        );
        let array = buffer(
            "objects",
            (size_of::<ObjectUniforms>() * capacity) as u64,
            wgpu::BufferUsages::STORAGE,
        );
        let group = |label, layout, resource| {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(label),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource,
                }],
            })
        };
        let object = group(
            "object",
            &layouts.object,
            wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer: &slots,
                offset: 0,
                size: NonZeroU64::new(size_of::<ObjectUniforms>() as u64),
            }),
        );
        let objects = group("objects", &layouts.objects, array.as_entire_binding());
        let buffers = Self {
            slots,
            array,
            stride,
            capacity,
        };
        (buffers, object, objects)
    }
}
