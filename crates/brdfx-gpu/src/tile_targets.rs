//! The renderer's offscreen targets for one tile: a linear `Rgba32Float` colour target, a
//! 32-bit depth buffer and the buffer the colour is read back through, sized once for the
//! largest tile and reused by every pass ([`crate::renderer`]).
//!
//! A pass clears both targets, draws the mesh chunks with their bind groups, and copies the
//! drawn part of the colour target into the read-back buffer, whose rows are padded to
//! `wgpu::COPY_BYTES_PER_ROW_ALIGNMENT`.

use crate::context::GpuContext;
use crate::error::Result;

pub(crate) const COLOUR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Bytes per texel of the colour target.
pub(crate) const TEXEL_BYTES: u32 = 16;

/// One draw of a pass: a mesh chunk's vertex buffer, its vertex count and its bind group.
pub(crate) type Draw<'a> = (&'a wgpu::Buffer, u32, &'a wgpu::BindGroup);

pub(crate) struct TileTargets {
    colour: wgpu::Texture,
    colour_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    /// Bytes per row of the read-back buffer (padded).
    row_bytes: u32,
    /// Rows of the largest tile (the read-back buffer's height).
    rows: u32,
}

impl TileTargets {
    /// Targets for tiles of at most `width` × `height` pixels; each resource is checked against
    /// the device's limits and validated.
    pub(crate) fn new(ctx: &GpuContext, width: u32, height: u32) -> Result<TileTargets> {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let target = |format, usage, what: &str| {
            ctx.validated(what, || {
                ctx.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(what),
                    size,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
            })
        };
        let colour = target(
            COLOUR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            "colour target",
        )?;
        let depth = target(
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
            "depth buffer",
        )?;
        let row_bytes = (TEXEL_BYTES * width).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = ctx.buffer(
            "colour read-back buffer",
            u64::from(row_bytes) * u64::from(height),
            wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC,
        )?;
        Ok(TileTargets {
            colour_view: colour.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            colour,
            readback,
            row_bytes,
            rows: height,
        })
    }

    /// One render pass over the top-left `w` × `h` pixels of the targets: cleared (colour to
    /// transparent black, depth to 1), `draws` drawn with `pipeline`, and the colour copied to
    /// the read-back buffer.
    pub(crate) fn draw<'a>(
        &self,
        ctx: &GpuContext,
        pipeline: &wgpu::RenderPipeline,
        draws: impl IntoIterator<Item = Draw<'a>>,
        (w, h): (u32, u32),
    ) -> Result<()> {
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("brdfx render"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.colour_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
            pass.set_scissor_rect(0, 0, w, h);
            for (vertex_buffer, count, group) in draws {
                pass.set_bind_group(0, group, &[]);
                pass.set_vertex_buffer(0, vertex_buffer.slice(..));
                pass.draw(0..count, 0..1);
            }
        }
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.colour,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.row_bytes),
                    rows_per_image: Some(self.rows),
                },
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        ctx.submit("render pass", encoder)
    }

    /// The last pass's `w` × `h` pixels, row `y` (from the top) given to `row` as `4 · w`
    /// floats (RGBA; alpha 0 where no triangle was drawn). A future: see
    /// [`GpuContext::read_buffer_async`].
    pub(crate) async fn read(
        &self,
        ctx: &GpuContext,
        (w, h): (u32, u32),
        mut row: impl FnMut(usize, &[f32]),
    ) -> Result<()> {
        let data = ctx
            .read_buffer_async(&self.readback, u64::from(self.row_bytes) * u64::from(h))
            .await?;
        let stride = self.row_bytes as usize;
        for y in 0..h as usize {
            let start = y * stride;
            row(
                y,
                bytemuck::cast_slice(&data[start..start + (TEXEL_BYTES * w) as usize]),
            );
        }
        Ok(())
    }
}
