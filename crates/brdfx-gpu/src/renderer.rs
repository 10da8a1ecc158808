//! The GPU renderer: the CPU renderer's scenes (`brdfx_render::Scene`: the same TOML file,
//! camera, lights, mesh and material) drawn offscreen with a wgpu render pipeline to the same
//! [`Frame`] (linear radiance; `Frame::save` writes the `.png` and `.exr` outputs).
//!
//! The fragment shader is `brdfx_render::shade` transcribed: the interpolated normal and
//! tangent are renormalised per pixel, the geometric normal (flat per triangle) is turned to
//! agree with the shading normal, the frame is flipped when the viewer is behind the surface,
//! the tangent is re-orthogonalised against the normal (falling back to `orthogonal_tangent`),
//! `B = N × T`, and `L_o = Σ f(L, V) · E · max(0, N·L)` with `E = I/d²` for point lights and the
//! irradiance for directional ones; `f` is the shader library's `brdf_<id>` in that local
//! frame. Vector maths use the library's glam-ordered helpers.
//!
//! Visibility is the GPU's rasteriser with a 32-bit depth buffer and no culling (both sides are
//! shaded, as on the CPU); sample `s` of a pixel is placed at the CPU renderer's R2 offset by
//! jittering the projection, and samples are averaged.
//!
//! Shadows are the CPU renderer's: for each light that casts shadows
//! (`Light::casts_shadows`), a shadow ray leaves the point lifted onto the smooth surface
//! (Hanika 2021, as in `brdfx_render::shade`), pushed `shade::shadow_offset` along the
//! geometric normal's side facing the light, and ends twice that offset short of a point
//! light; it is traced any-hit through the CPU's own [`Bvh`] (its nodes and edge-form
//! triangles uploaded as storage buffers) with the same slab and Möller–Trumbore tests, the
//! same fixed-size stack and the same order of operations. The fragment learns its triangle
//! from the vertex index (the mesh is drawn unindexed) and its barycentrics by interpolation,
//! and reads the triangle's corners back from the vertex buffer.
//!
//! A `.brdf` file renders like a built-in model ([`RenderMaterial::File`]): its GLSL is
//! compiled by naga, translated to WGSL and called in the same fragment shader.
//!
//! **Within the device's limits, any size.** Everything is checked against the device's limits
//! ([`crate::context`]) before anything is created, and the work is split so that no resource
//! outgrows them ([`Chunking`]): the image is drawn in tiles of at most [`MAX_TILE`]² pixels
//! (each tile's projection is the full image's, scaled and shifted onto the tile); the mesh is
//! drawn in chunks whose vertex data fits one storage binding; and the lights are shaded
//! [`LIGHTS_PER_PASS`] at a time, one render pass each, summed on the host like the samples —
//! drivers stop long shader loops early (lavapipe after 65 535 iterations of a loop with
//! three back edges, i.e. 21 845 lights), so a single loop over every light would silently
//! drop some. The shadow hierarchy must fit one storage binding each (nodes, triangles), else
//! the render is refused with one line that names the limit. The pipeline has an explicit
//! layout, so a material that leaves a binding unused still binds.

use crate::brdf_file::BrdfFile;
use crate::brdf_sampling::BRDF_SAMPLING_WGSL;
use crate::context::GpuContext;
use crate::error::{GpuError, Result};
use crate::measured::{MERL_WGSL, is_trilinear};
use crate::render_cache::{RenderCache, environment_shadows};
pub use crate::renderer_environment::GpuRenderOptions;
use crate::renderer_environment::background;
use crate::sampling::SAMPLING_WGSL;
use crate::shaders::{BlockLayout, function_name, library_prelude, pack_params, shader_source};
use crate::tile_targets::{COLOUR_FORMAT, DEPTH_FORMAT, TEXEL_BYTES, TileTargets};
use brdfx_core::glam::{Mat4, Vec3};
use brdfx_core::measured::Measured;
use brdfx_core::{ModelInfo, ParamValues};
use brdfx_render::render::sample_offset;
use brdfx_render::shade::shadow_offset;
use brdfx_render::{Frame, Light, Mesh, Scene};

/// The largest side of a tile, in pixels (a 2048² tile's colour target, depth buffer and
/// read-back buffer take 64, 16 and 32 MiB).
pub const MAX_TILE: u32 = 2048;
/// Lights shaded by one render pass (far below the loop caps of drivers; see the module
/// documentation).
pub const LIGHTS_PER_PASS: usize = 4096;
/// The narrowest vertical field of view the GPU renders, degrees: below about 1e-7° the
/// clip-space coordinates (focal length ~1e9) exceed what the rasteriser resolves and part of
/// the image stays black (lavapipe: a quarter lit at 1e-12°); agreement with the CPU is tested
/// down to 1e-3°, and measured down to 1e-6°.
pub const MIN_FOV_DEGREES: f32 = 1e-4;
/// Bytes of vertex data per triangle (three vertices of 12 floats).
const TRIANGLE_BYTES: u64 = 3 * 12 * 4;
/// Bytes per light in the light buffer (two `vec4<f32>`).
const LIGHT_BYTES: u64 = 32;

/// How a render is split: tile side, lights per pass, triangles per mesh chunk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Chunking {
    pub tile: u32,
    pub lights: usize,
    pub triangles: usize,
}

impl Chunking {
    /// The largest pieces this device holds: tiles of at most [`MAX_TILE`] (and the texture
    /// and buffer limits), [`LIGHTS_PER_PASS`] lights, and as many triangles as one storage
    /// binding of vertex data holds.
    pub fn for_device(ctx: &GpuContext) -> Chunking {
        let limits = &ctx.limits;
        let buffer = limits.max_buffer_size;
        let storage = limits.max_storage_buffer_binding_size.min(buffer);
        // A square tile's read-back buffer: 16 B a texel, rows padded to 256 B.
        let by_buffer = ((buffer / u64::from(TEXEL_BYTES)) as f64).sqrt() as u32;
        let tile = MAX_TILE
            .min(limits.max_texture_dimension_2d)
            .min(by_buffer.saturating_sub(16))
            .max(1);
        Chunking {
            tile,
            lights: LIGHTS_PER_PASS.min((storage / LIGHT_BYTES) as usize).max(1),
            triangles: ((storage / TRIANGLE_BYTES) as usize).max(1),
        }
    }
}

/// What the renderer shades with: a built-in model or a `.brdf` file, with its values, or
/// measured data (a MERL table, looked up by `shaders/merl.wgsl`).
#[derive(Clone, Copy, Debug)]
pub enum RenderMaterial<'a> {
    Builtin(&'static ModelInfo, &'a ParamValues),
    File(&'a BrdfFile, &'a ParamValues),
    Measured(&'a Measured),
}

impl RenderMaterial<'_> {
    fn label(&self) -> &str {
        match self {
            RenderMaterial::Builtin(info, _) => info.id,
            RenderMaterial::File(file, _) => file.id(),
            RenderMaterial::Measured(_) => "measured",
        }
    }

    /// WGSL defining the material uniform at `@group(0) @binding(1)` and
    /// `fn shade_brdf(L, V) -> vec3<f32>`, after the library prelude.
    fn shading_wgsl(&self) -> Result<String> {
        match self {
            RenderMaterial::Builtin(info, _) => {
                let source = shader_source(info.id, BlockLayout::WithDerived)?;
                let brdf = function_name(info.id);
                Ok(format!(
                    "{source}\n@group(0) @binding(1) var<uniform> material: ParamBlock;\n\
                     fn shade_brdf(L: vec3<f32>, V: vec3<f32>) -> vec3<f32> {{\n\
                     \x20   return {brdf}(L, V, material);\n\
                     }}\n"
                ))
            }
            RenderMaterial::File(file, _) => Ok(format!(
                "{}\n{}",
                library_prelude(),
                file.wgsl_function("shade_brdf", 0, 1)?
            )),
            RenderMaterial::Measured(_) => Ok(format!(
                "{}\n@group(0) @binding(1) var<uniform> material: ParamBlock;\n\
                 @group(0) @binding(10) var<storage, read> merl_table: array<f32>;\n\
                 fn merl_value(i: u32) -> f32 {{\n\
                 \x20   return merl_table[i];\n\
                 }}\n\
                 {MERL_WGSL}\n\
                 fn shade_brdf(L: vec3<f32>, V: vec3<f32>) -> vec3<f32> {{\n\
                 \x20   return merl_brdf(L, V, material[0].x != 0.0);\n\
                 }}\n",
                library_prelude()
            )),
        }
    }

    /// Whether the shading frame's tangent follows the mesh, as the CPU renderer decides it:
    /// for anisotropic built-in models (an isotropic one gets glam's `any_orthonormal_pair`
    /// around the normal, on both renderers, so that BRDF samples line up) and for `.brdf`
    /// files, whose use of the tangent is unknown.
    fn follows_tangents(&self) -> bool {
        match self {
            RenderMaterial::Builtin(info, _) => info.anisotropic,
            RenderMaterial::File(..) => true,
            RenderMaterial::Measured(_) => false,
        }
    }

    /// The bytes of the material uniform.
    fn uniform_bytes(&self) -> Result<Vec<u8>> {
        match self {
            RenderMaterial::Builtin(_, values) => {
                Ok(bytemuck::cast_slice(&pack_params(values)?).to_vec())
            }
            RenderMaterial::File(file, values) => file.uniform_bytes(values),
            RenderMaterial::Measured(m) => {
                let mut block = [0.0f32; 64];
                block[0] = f32::from(u8::from(is_trilinear(m)));
                Ok(bytemuck::cast_slice(&block).to_vec())
            }
        }
    }
}

/// The WGSL of the renderer for a material.
pub fn renderer_source(material: &RenderMaterial<'_>) -> Result<String> {
    Ok(format!(
        "{}\n{RENDER_WGSL}\nconst BVH_STACK_SIZE: u32 = {}u;\n{SAMPLING_WGSL}\n{ENVIRONMENT_BINDINGS}{BRDF_SAMPLING_WGSL}\n{ENVIRONMENT_WGSL}",
        material.shading_wgsl()?,
        brdfx_render::bvh::Bvh::STACK_SIZE
    ))
}

const ENVIRONMENT_WGSL: &str = include_str!("../shaders/environment.wgsl");

/// The bindings `shaders/environment.wgsl` reads (see `renderer_environment`).
const ENVIRONMENT_BINDINGS: &str = "
@group(0) @binding(6) var<storage, read> env_texels: array<vec4<f32>>;
@group(0) @binding(7) var<storage, read> distribution_table: array<f32>;
fn distribution_value(i: u32) -> f32 { return distribution_table[i]; }
@group(0) @binding(8) var<uniform> environment: Environment;
@group(0) @binding(9) var<uniform> brdf_sampling: BrdfSampling;
";

/// The vertex and fragment shaders: bindings 0–5, `vs_main` and `fs_main` (see the module
/// documentation).
const RENDER_WGSL: &str = include_str!("../shaders/render.wgsl");

/// `[where, power]` pairs of the scene's lights (see the WGSL `GpuLight`), 8 floats a light.
fn light_data(scene: &Scene) -> Vec<f32> {
    let mut data = Vec::new();
    for light in &scene.lights {
        let shadows = if light.casts_shadows(scene.output.shadows) {
            1.0
        } else {
            0.0
        };
        match *light {
            Light::Point {
                position,
                intensity,
                ..
            } => {
                data.extend_from_slice(&[position.x, position.y, position.z, 0.0]);
                data.extend_from_slice(&[intensity.x, intensity.y, intensity.z, shadows]);
            }
            Light::Directional {
                direction,
                irradiance,
                ..
            } => {
                let towards = -direction.normalize_or_zero();
                data.extend_from_slice(&[towards.x, towards.y, towards.z, 1.0]);
                data.extend_from_slice(&[irradiance.x, irradiance.y, irradiance.z, shadows]);
            }
        }
    }
    data
}

/// Near and far planes that enclose the mesh as seen from the camera.
fn depth_range(scene: &Scene, mesh: &Mesh) -> (f32, f32) {
    let basis = scene.camera.basis();
    let depths = mesh
        .positions
        .iter()
        .map(|p| (*p - scene.camera.position).dot(basis.forward));
    let (lo, hi) = depths.fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), d| {
        (lo.min(d), hi.max(d))
    });
    let span = (hi - lo).max(1e-3);
    let far = hi + 0.01 * span;
    let near = (lo - 0.01 * span).max(far * 1e-5);
    (near, far)
}

/// Renders `scene` (with its material) on the GPU; see the module documentation for what is
/// not supported.
pub fn render_gpu(ctx: &GpuContext, scene: &Scene) -> Result<Frame> {
    let material = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
    render_gpu_with(ctx, scene, &material)
}

/// Renders `scene` on the GPU with `material` in place of the scene's (e.g. a `.brdf` file).
pub fn render_gpu_with(
    ctx: &GpuContext,
    scene: &Scene,
    material: &RenderMaterial<'_>,
) -> Result<Frame> {
    render_gpu_with_options(ctx, scene, material, GpuRenderOptions::default())
}

/// [`render_gpu_with`] with the environment's sampling strategy and the seed.
pub fn render_gpu_with_options(
    ctx: &GpuContext,
    scene: &Scene,
    material: &RenderMaterial<'_>,
    options: GpuRenderOptions,
) -> Result<Frame> {
    render_gpu_cached(ctx, &mut RenderCache::default(), scene, material, options)
}

/// [`render_gpu_with_options`] keeping the geometry, environment and material resources in
/// `cache` for the next render (a viewer's next frame), the same image as without it.
/// Blocks until the image is read back: not in a browser (see [`render_gpu_cached_async`]).
pub fn render_gpu_cached(
    ctx: &GpuContext,
    cache: &mut RenderCache,
    scene: &Scene,
    material: &RenderMaterial<'_>,
    options: GpuRenderOptions,
) -> Result<Frame> {
    pollster::block_on(render_gpu_cached_async(
        ctx, cache, scene, material, options,
    ))
}

/// [`render_gpu_cached`] as a future, for a browser, whose read-backs resolve from the page's
/// event loop ([`GpuContext::read_buffer_async`]); on the desktop it is ready when first
/// polled.
pub async fn render_gpu_cached_async(
    ctx: &GpuContext,
    cache: &mut RenderCache,
    scene: &Scene,
    material: &RenderMaterial<'_>,
    options: GpuRenderOptions,
) -> Result<Frame> {
    let chunking = Chunking::for_device(ctx);
    render_chunked_with(ctx, cache, scene, material, chunking, options).await
}

/// Compiles the renderer's WGSL `source` into its pipeline and bind-group layout.
fn build_render_pipeline(
    ctx: &GpuContext,
    label: &str,
    source: &str,
) -> Result<crate::context::CachedPipeline> {
    let device = &ctx.device;
    ctx.validated("render pipeline", || {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let layout = render_layout(device);
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("brdfx render"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32x3];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("brdfx render"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: 48,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &attributes,
                })],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOUR_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        (pipeline, layout)
    })
}

/// The bind-group layout of the render pipeline (see the WGSL bindings).
fn render_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    use crate::evaluator::buffer_entry;
    use wgpu::{BufferBindingType as Ty, ShaderStages as St};
    let storage = Ty::Storage { read_only: true };
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("brdfx render"),
        entries: &[
            buffer_entry(0, St::VERTEX_FRAGMENT, Ty::Uniform),
            buffer_entry(1, St::FRAGMENT, Ty::Uniform),
            buffer_entry(2, St::FRAGMENT, storage),
            buffer_entry(3, St::FRAGMENT, storage),
            buffer_entry(4, St::FRAGMENT, storage),
            buffer_entry(5, St::FRAGMENT, storage),
            buffer_entry(6, St::FRAGMENT, storage),
            buffer_entry(7, St::FRAGMENT, storage),
            buffer_entry(8, St::FRAGMENT, Ty::Uniform),
            buffer_entry(9, St::FRAGMENT, Ty::Uniform),
            buffer_entry(10, St::FRAGMENT, storage),
        ],
    })
}

/// The matrix that maps the full image's clip space onto the tile `(x0, y0, w, h)` of a
/// `width` × `height` image (pixel rows from the top, NDC `y` up).
fn tile_matrix(width: u32, height: u32, tile: (u32, u32, u32, u32)) -> Mat4 {
    let (x0, y0, w, h) = tile;
    let (fw, fh) = (width as f32, height as f32);
    let (w, h) = (w as f32, h as f32);
    let sx = fw / w;
    let sy = fh / h;
    let tx = (fw - 2.0 * x0 as f32) / w - 1.0;
    let ty = 1.0 - (fh - 2.0 * y0 as f32) / h;
    Mat4::from_cols_array(&[
        sx, 0.0, 0.0, 0.0, //
        0.0, sy, 0.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, //
        tx, ty, 0.0, 1.0,
    ])
}

/// [`render_gpu_with`] split as `chunking` says (tests use small pieces).
#[cfg(test)]
pub(crate) fn render_chunked(
    ctx: &GpuContext,
    scene: &Scene,
    material: &RenderMaterial<'_>,
    chunking: Chunking,
) -> Result<Frame> {
    let cache = &mut RenderCache::default();
    pollster::block_on(render_chunked_with(
        ctx,
        cache,
        scene,
        material,
        chunking,
        Default::default(),
    ))
}

/// [`render_chunked`] with the environment's sampling options, keeping resources in `cache`;
/// a future that waits for each tile's read-back.
pub(crate) async fn render_chunked_with(
    ctx: &GpuContext,
    cache: &mut RenderCache,
    scene: &Scene,
    material: &RenderMaterial<'_>,
    chunking: Chunking,
    options: GpuRenderOptions,
) -> Result<Frame> {
    check_scene(scene)?;
    let camera = &scene.camera;
    let environment_map = cache.environment_map(scene)?;
    let environment_map = environment_map.as_ref().as_ref();
    let (width, height) = (camera.width, camera.height);
    let tile_side = chunking.tile.max(1);
    // Check what depends only on the scene before building anything.
    ctx.check_texture("colour target", tile_side.min(width), tile_side.min(height))?;
    let label = material.label();
    let material_bytes = material.uniform_bytes()?;
    ctx.check_buffer(
        "material parameter block",
        material_bytes.len() as u64,
        wgpu::BufferUsages::UNIFORM,
    )?;
    // The plan only serves the environment light: without one, a tabulated model's table
    // (Beard-Maxwell's, a measured material's) is not built.
    let resources = cache.material(ctx, material, environment_map.is_some())?;
    let geometry = cache.geometry(ctx, scene, chunking)?;
    let source = renderer_source(material)?;
    let light_chunks = light_buffers(ctx, scene, chunking.lights)?;
    let environment = cache.environment(
        ctx,
        scene,
        material,
        environment_map,
        &resources,
        environment_shadows(scene),
    )?;
    let material_buffer = ctx.buffer_init(
        "material parameter block",
        &material_bytes,
        wgpu::BufferUsages::UNIFORM,
    )?;
    let globals = ctx.buffer(
        "render globals",
        128,
        wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    )?;
    let (pipeline, layout) = ctx.pipeline(&source, || {
        crate::shaders::parse_wgsl(label, &source)?;
        build_render_pipeline(ctx, label, &source)
    })?;
    // One bind group per light chunk and mesh chunk, the buffers in binding order (see
    // `render_layout`).
    let mut bind_groups = Vec::with_capacity(light_chunks.len());
    for (light_buffer, _) in &light_chunks {
        let mut row = Vec::with_capacity(geometry.chunks.len());
        for (vertex_buffer, _) in &geometry.chunks {
            let buffers = [
                &globals,
                &material_buffer,
                light_buffer,
                vertex_buffer,
                &geometry.bvh_nodes,
                &geometry.bvh_triangles,
                &environment.texels,
                &environment.distribution,
                &environment.uniform,
                &environment.brdf_sampling,
                &resources.table,
            ];
            row.push(bind_group(ctx, &layout, &buffers)?);
        }
        bind_groups.push(row);
    }
    let (tile_w, tile_h) = (tile_side.min(width), tile_side.min(height));
    let targets = TileTargets::new(ctx, tile_w, tile_h)?;

    let pass_globals = PassGlobals::new(scene, &geometry.mesh, material, geometry.bvh_node_count);
    let spp = scene.samples_per_pixel.max(1);
    let rays = camera.ray_generator();
    let mut frame = Frame::black(width, height);
    for y0 in (0..height).step_by(tile_side as usize) {
        for x0 in (0..width).step_by(tile_side as usize) {
            let (w, h) = (tile_w.min(width - x0), tile_h.min(height - y0));
            let to_tile = tile_matrix(width, height, (x0, y0, w, h));
            for sample in 0..spp {
                // Move the sample point (i + ox, j + oy) onto the pixel centre the rasteriser
                // samples.
                let (ox, oy) = sample_offset(sample);
                let jitter = Mat4::from_translation(Vec3::new(
                    (0.5 - ox) * 2.0 / width as f32,
                    -(0.5 - oy) * 2.0 / height as f32,
                    0.0,
                ));
                let matrix = to_tile * jitter * pass_globals.view_proj;
                for (chunk, ((_, light_count), groups)) in
                    light_chunks.iter().zip(&bind_groups).enumerate()
                {
                    // The environment is shaded (and the background seen) in the first pass.
                    let first_pass = chunk == 0;
                    environment.write_pass(ctx, options, first_pass, sample, (x0, y0), width);
                    ctx.queue
                        .write_buffer(&globals, 0, &pass_globals.bytes(matrix, *light_count));
                    let draws = geometry
                        .chunks
                        .iter()
                        .zip(groups)
                        .map(|((buffer, count), group)| (buffer, *count, group));
                    targets.draw(ctx, &pipeline, draws, (w, h))?;
                    targets
                        .read(ctx, (w, h), |y, row| {
                            let start = (y0 as usize + y) * width as usize + x0 as usize;
                            let pixels = &mut frame.pixels[start..start + w as usize];
                            for (x, (pixel, rgba)) in
                                pixels.iter_mut().zip(row.chunks(4)).enumerate()
                            {
                                let mut value = [rgba[0], rgba[1], rgba[2]];
                                if let Some(map) = environment_map
                                    && first_pass
                                    && rgba[3] == 0.0
                                {
                                    let seen = background(
                                        map,
                                        &rays,
                                        (x0 as usize + x) as f32 + ox,
                                        (y0 as usize + y) as f32 + oy,
                                    );
                                    value = seen.to_array();
                                }
                                for c in 0..3 {
                                    pixel[c] += value[c] / spp as f32;
                                }
                            }
                        })
                        .await?;
                }
            }
        }
    }
    Ok(frame)
}

/// The scene's own checks, and the narrowest field of view the GPU resolves.
fn check_scene(scene: &Scene) -> Result<()> {
    scene
        .validate()
        .map_err(|e| GpuError::Render(e.to_string()))?;
    if let brdfx_render::Projection::Perspective { fov_y_degrees } = scene.camera.projection
        && fov_y_degrees.is_nan() | (fov_y_degrees < MIN_FOV_DEGREES)
    {
        return Err(GpuError::Render(format!(
            "camera.fov_y_degrees = {fov_y_degrees} is narrower than {MIN_FOV_DEGREES}°, the narrowest the GPU rasteriser resolves (render it on the CPU)"
        )));
    }
    Ok(())
}

/// The scene's lights in chunks of at most `per_pass`, each its own storage buffer with its
/// light count (one placeholder buffer, count 0, where there is no light).
fn light_buffers(
    ctx: &GpuContext,
    scene: &Scene,
    per_pass: usize,
) -> Result<Vec<(wgpu::Buffer, u32)>> {
    let storage = wgpu::BufferUsages::STORAGE;
    let lights = light_data(scene);
    let mut chunks = Vec::new();
    for chunk in lights.chunks(8 * per_pass.max(1)) {
        let buffer = ctx.buffer_init("light buffer", bytemuck::cast_slice(chunk), storage)?;
        chunks.push((buffer, (chunk.len() / 8) as u32));
    }
    if chunks.is_empty() {
        let buffer = ctx.buffer_init("light buffer", &[0u8; LIGHT_BYTES as usize], storage)?;
        chunks.push((buffer, 0));
    }
    Ok(chunks)
}

/// A bind group of the render layout with `buffers[i]` at binding `i`.
fn bind_group(
    ctx: &GpuContext,
    layout: &wgpu::BindGroupLayout,
    buffers: &[&wgpu::Buffer],
) -> Result<wgpu::BindGroup> {
    let entries: Vec<wgpu::BindGroupEntry<'_>> = (0u32..)
        .zip(buffers)
        .map(|(binding, buffer)| wgpu::BindGroupEntry {
            binding,
            resource: buffer.as_entire_binding(),
        })
        .collect();
    ctx.validated("render bind group", || {
        ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("brdfx render"),
            layout,
            entries: &entries,
        })
    })
}

/// What the WGSL `Globals` uniform holds that stays the same for a whole render.
struct PassGlobals {
    view_proj: Mat4,
    eye: Vec3,
    perspective: bool,
    towards_camera: Vec3,
    bvh_node_count: u32,
    follow_tangents: bool,
    shadow_offset: f32,
}

impl PassGlobals {
    fn new(
        scene: &Scene,
        mesh: &Mesh,
        material: &RenderMaterial<'_>,
        bvh_node_count: u32,
    ) -> PassGlobals {
        let camera = &scene.camera;
        let (near, far) = depth_range(scene, mesh);
        PassGlobals {
            view_proj: camera.projection_matrix(near, far) * camera.view_matrix(),
            eye: camera.position,
            perspective: camera.ray_generator().is_perspective(),
            towards_camera: -camera.basis().forward,
            bvh_node_count,
            follow_tangents: material.follows_tangents(),
            shadow_offset: shadow_offset(mesh),
        }
    }

    /// The uniform's bytes for a pass drawn with `matrix` (the tile's jittered projection)
    /// shading `light_count` lights.
    fn bytes(&self, matrix: Mat4, light_count: u32) -> Vec<u8> {
        let mut floats: Vec<f32> = matrix.to_cols_array().to_vec();
        floats.extend_from_slice(
            &self
                .eye
                .extend(f32::from(u8::from(self.perspective)))
                .to_array(),
        );
        floats.extend_from_slice(&self.towards_camera.extend(0.0).to_array());
        let mut bytes: Vec<u8> = bytemuck::cast_slice(&floats).to_vec();
        bytes.extend_from_slice(bytemuck::cast_slice(&[
            light_count,
            self.bvh_node_count,
            u32::from(self.follow_tangents),
            0,
        ]));
        bytes.extend_from_slice(bytemuck::cast_slice(&[self.shadow_offset, 0.0, 0.0, 0.0]));
        bytes
    }
}

#[cfg(test)]
#[path = "renderer_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "renderer_environment_tests.rs"]
mod environment_tests;
