//! Adapter and device: prefer a hardware GPU, fall back to a software one (lavapipe).

use crate::error::{GpuError, Result};
use std::any::Any;
use std::sync::{Arc, Mutex};

/// An open device and its queue, and the pipelines built for it.
pub struct Gpu {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What the adapter says of itself.
    pub info: wgpu::AdapterInfo,
    /// The adapter's limits as granted.
    pub limits: wgpu::Limits,
    /// Whether 4x MSAA works for the render target format.
    pub msaa4: bool,
    /// Pipelines built once per device, by type (see [`Gpu::cached`]).
    cache: Mutex<Vec<Arc<dyn Any + Send + Sync>>>,
}

impl core::fmt::Debug for Gpu {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Gpu")
            .field("adapter", &adapter_summary(&self.info))
            .field("msaa4", &self.msaa4)
            .finish_non_exhaustive()
    }
}

/// `name (backend, type)` of an adapter.
#[must_use]
pub fn adapter_summary(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type)
}

impl Gpu {
    /// Opens a device. `wanted` picks the first adapter whose name contains it (case
    /// insensitive); otherwise hardware adapters come before software ones. `WGPU_BACKEND`
    /// limits the backends searched.
    ///
    /// # Errors
    /// [`GpuError::NoAdapter`] listing what was found, [`GpuError::Device`].
    pub fn new(wanted: Option<&str>) -> Result<Self> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::all());
        let adapters = pollster::block_on(instance.enumerate_adapters(backends));
        let rank = |info: &wgpu::AdapterInfo| match info.device_type {
            wgpu::DeviceType::DiscreteGpu => 0,
            wgpu::DeviceType::IntegratedGpu => 1,
            wgpu::DeviceType::VirtualGpu => 2,
            wgpu::DeviceType::Other => 3,
            wgpu::DeviceType::Cpu => 4,
        };
        let mut candidates: Vec<(wgpu::Adapter, wgpu::AdapterInfo)> = adapters
            .into_iter()
            .map(|a| {
                let info = a.get_info();
                (a, info)
            })
            .collect();
        // Vulkan before GL for the same kind: lavapipe's Vulkan path is the tested one.
        candidates.sort_by_key(|(_, i)| (rank(i), i.backend != wgpu::Backend::Vulkan));
        let found = if candidates.is_empty() {
            "none".to_string()
        } else {
            candidates
                .iter()
                .map(|(_, i)| adapter_summary(i))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let chosen = match wanted {
            Some(w) => {
                let w = w.to_lowercase();
                candidates
                    .into_iter()
                    .find(|(_, i)| i.name.to_lowercase().contains(&w))
            }
            None => candidates.into_iter().next(),
        };
        let Some((adapter, info)) = chosen else {
            return Err(GpuError::NoAdapter {
                wanted: wanted
                    .map(|w| format!(" matching {w:?}"))
                    .unwrap_or_default(),
                found,
            });
        };
        let limits = adapter.limits();
        let msaa4 = adapter
            .get_texture_format_features(wgpu::TextureFormat::Rgba8UnormSrgb)
            .flags
            .sample_count_supported(4);
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("poisson-gpu"),
            required_features: wgpu::Features::empty(),
            required_limits: limits.clone(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| GpuError::Device(e.to_string()))?;
        Ok(Self::from_parts(device, queue, info, limits, msaa4))
    }

    /// A `Gpu` over a device opened elsewhere (the viewer's, from eframe).
    #[must_use]
    pub fn from_parts(
        device: wgpu::Device,
        queue: wgpu::Queue,
        info: wgpu::AdapterInfo,
        limits: wgpu::Limits,
        msaa4: bool,
    ) -> Self {
        Self {
            device,
            queue,
            info,
            limits,
            msaa4,
            cache: Mutex::new(Vec::new()),
        }
    }

    /// The value of type `T` made for this device, made by `make` on first use and kept:
    /// pipelines are built once, so a second render or spectrum times the work alone, not
    /// shader compilation. One value per type; wrap it in a type of your own to keep several.
    pub fn cached<T: Send + Sync + 'static>(&self, make: impl FnOnce(&Self) -> T) -> Arc<T> {
        let found = self
            .cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .iter()
            .find_map(|v| Arc::clone(v).downcast::<T>().ok());
        if let Some(v) = found {
            return v;
        }
        // Made outside the lock: `make` may itself ask for other cached values.
        let v = Arc::new(make(self));
        self.cache
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .push(v.clone());
        v
    }

    /// Blocks until the queue is idle.
    ///
    /// # Errors
    /// [`GpuError::Readback`] when the device is lost.
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| GpuError::Readback(e.to_string()))
    }

    /// Copies a buffer to the host.
    ///
    /// # Errors
    /// [`GpuError::Readback`].
    pub fn read_buffer(&self, buffer: &wgpu::Buffer) -> Result<Vec<u8>> {
        let slice = buffer.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.wait()?;
        rx.recv()
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let data = slice
            .get_mapped_range()
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .to_vec();
        buffer.unmap();
        Ok(data)
    }

    /// A bind group of whole buffers at bindings 0, 1, 2, ... of group 0 of `pipeline`.
    #[must_use]
    pub fn bind_buffers(
        &self,
        label: &str,
        pipeline: &wgpu::ComputePipeline,
        buffers: &[&wgpu::Buffer],
    ) -> wgpu::BindGroup {
        let entries: Vec<wgpu::BindGroupEntry<'_>> = buffers
            .iter()
            .enumerate()
            .map(|(i, b)| wgpu::BindGroupEntry {
                binding: i as u32,
                resource: b.as_entire_binding(),
            })
            .collect();
        self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        })
    }

    /// A buffer of `size` bytes to copy results into and map for reading
    /// ([`read_buffer`](Self::read_buffer)).
    #[must_use]
    pub fn readback_buffer(&self, label: &str, size: u64) -> wgpu::Buffer {
        self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        })
    }

    /// Checks that a storage buffer of `bytes` fits this adapter (its storage binding and
    /// buffer size limits); otherwise a [`GpuError::Parameter`] naming `device`, whose text
    /// is `message(limit, limit's name)`.
    ///
    /// # Errors
    /// As above.
    pub fn check_buffer(&self, bytes: u64, message: impl Fn(u64, &str) -> String) -> Result<()> {
        let limits = [
            (
                "max_storage_buffer_binding_size",
                self.limits.max_storage_buffer_binding_size,
            ),
            ("max_buffer_size", self.limits.max_buffer_size),
        ];
        for (name, limit) in limits {
            if bytes > limit {
                return Err(GpuError::parameter_error("device", message(limit, name)));
            }
        }
        Ok(())
    }
}
