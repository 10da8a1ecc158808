//! What the GPU renderer keeps from one render to the next ([`RenderCache`]): the object's
//! geometry on the device (mesh chunks and the shadow hierarchy), the environment map with
//! its buffers, and the material's model (whose sampling plan may hold a table: Beard-Maxwell's,
//! a measured material's sampler) with its storage table (a MERL table is 17.5 MB).
//!
//! A progressive viewer renders the same scene frame after frame with a new seed, and a slider
//! drag changes one value: with a cache, each render rebuilds only what its change touches.
//! Each entry is keyed by everything it is made from, so a cached render is the uncached one.

use crate::context::GpuContext;
use crate::error::{GpuError, Result};
use crate::measured::table_floats;
use crate::renderer::{Chunking, RenderMaterial};
use crate::renderer_environment::EnvironmentBuffers;
use brdfx_core::Brdf;
use brdfx_core::measured::Measured;
use brdfx_core::sampling::plan::SamplingPlan;
use brdfx_render::bvh::Bvh;
use brdfx_render::{EnvironmentMap, Mesh, Scene};
use std::sync::Arc;

/// One cached value and the key it was made for.
type Keyed<T> = Option<(String, Arc<T>)>;

/// The GPU renderer's resources kept between renders (see the module documentation); pass the
/// same cache to [`crate::renderer::render_gpu_cached`] for every render of a view.
#[derive(Default)]
pub struct RenderCache {
    geometry: Keyed<Geometry>,
    environment_map: Keyed<Option<EnvironmentMap>>,
    material: Keyed<MaterialResources>,
    environment: Keyed<EnvironmentBuffers>,
}

/// The value under `key` in `slot`, made by `make` when the slot holds another key.
fn get_or_make<T>(
    slot: &mut Keyed<T>,
    key: String,
    make: impl FnOnce() -> Result<T>,
) -> Result<Arc<T>> {
    if let Some((k, value)) = slot
        && *k == key
    {
        return Ok(Arc::clone(value));
    }
    let value = Arc::new(make()?);
    *slot = Some((key, Arc::clone(&value)));
    Ok(value)
}

impl RenderCache {
    /// The scene's environment map (`None` without one), built once per environment.
    pub(crate) fn environment_map(&mut self, scene: &Scene) -> Result<Arc<Option<EnvironmentMap>>> {
        get_or_make(
            &mut self.environment_map,
            format!("{:?}", scene.environment),
            || {
                scene
                    .environment
                    .as_ref()
                    .map(|e| e.build())
                    .transpose()
                    .map_err(|e| GpuError::Render(e.to_string()))
            },
        )
    }

    /// The object's geometry on the device, built once per object, shadow need and chunking.
    pub(crate) fn geometry(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        chunking: Chunking,
    ) -> Result<Arc<Geometry>> {
        let shadows = needs_shadow_hierarchy(scene);
        let key = format!("{:?}|{shadows}|{}", scene.object, chunking.triangles);
        get_or_make(&mut self.geometry, key, || {
            Geometry::build(ctx, scene, shadows, chunking)
        })
    }

    /// The material's model and table, made once per material (the model only where the
    /// scene has an environment light, whose BRDF strategy follows its plan).
    pub(crate) fn material(
        &mut self,
        ctx: &GpuContext,
        material: &RenderMaterial<'_>,
        with_model: bool,
    ) -> Result<Arc<MaterialResources>> {
        let key = format!("{}|{with_model}", material_key(material));
        get_or_make(&mut self.material, key, || {
            MaterialResources::build(ctx, material, with_model)
        })
    }

    /// The environment light's buffers for `map` and the material's plan.
    pub(crate) fn environment(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        material: &RenderMaterial<'_>,
        map: Option<&EnvironmentMap>,
        resources: &MaterialResources,
        shadows: bool,
    ) -> Result<Arc<EnvironmentBuffers>> {
        let key = format!(
            "{:?}|{}|{shadows}",
            scene.environment,
            material_key(material)
        );
        get_or_make(&mut self.environment, key, || {
            let plan = resources
                .model
                .as_ref()
                .map_or(SamplingPlan::DIFFUSE, |m| m.sampling_plan());
            EnvironmentBuffers::new(ctx, map, &plan, shadows)
        })
    }
}

/// What identifies a material's resources. A measured table is identified by its address,
/// which stays its own while the cache holds a clone of it ([`MaterialResources`]).
fn material_key(material: &RenderMaterial<'_>) -> String {
    match material {
        RenderMaterial::Builtin(info, values) => format!("builtin|{}|{values:?}", info.id),
        RenderMaterial::File(file, values) => format!("file|{}|{values:?}", file.id()),
        RenderMaterial::Measured(m) => format!(
            "measured|{:p}|{}",
            m.table(),
            crate::measured::is_trilinear(m)
        ),
    }
}

/// Whether some light (or the environment) casts shadows, so the hierarchy is uploaded.
pub(crate) fn needs_shadow_hierarchy(scene: &Scene) -> bool {
    scene
        .lights
        .iter()
        .any(|l| l.casts_shadows(scene.output.shadows))
        || environment_shadows(scene)
}

/// Whether the scene's environment light (if any) is shadowed by the mesh.
pub(crate) fn environment_shadows(scene: &Scene) -> bool {
    scene
        .environment
        .as_ref()
        .is_some_and(|e| e.shadows.unwrap_or(scene.output.shadows))
}

/// The object on the device: the mesh (kept for the depth range and the shadow offset), its
/// chunks as vertex-and-storage buffers with their vertex counts, and the shadow hierarchy.
pub(crate) struct Geometry {
    pub mesh: Mesh,
    pub chunks: Vec<(wgpu::Buffer, u32)>,
    pub bvh_nodes: wgpu::Buffer,
    pub bvh_triangles: wgpu::Buffer,
    pub bvh_node_count: u32,
}

impl Geometry {
    fn build(ctx: &GpuContext, scene: &Scene, shadows: bool, chunking: Chunking) -> Result<Self> {
        let (mesh, _) = scene
            .object
            .build_mesh()
            .map_err(|e| GpuError::Render(e.to_string()))?;
        let (node_data, triangle_data, bvh_node_count) = bvh_data(&mesh, shadows);
        let storage = wgpu::BufferUsages::STORAGE;
        let shadows_hint = "(set shadows = false in [output] or render on the CPU)";
        for (what, bytes) in [
            ("shadow hierarchy's node buffer", 4 * node_data.len() as u64),
            (
                "shadow hierarchy's triangle buffer",
                4 * triangle_data.len() as u64,
            ),
        ] {
            ctx.check_buffer(what, bytes, storage).map_err(|e| {
                GpuError::Limit(format!(
                    "{} {shadows_hint}",
                    e.to_string().trim_start_matches("GPU: ")
                ))
            })?;
        }
        let vertices = vertex_data(&mesh);
        let floats_per_chunk = chunking.triangles.max(1) * 36;
        let mut chunks = Vec::new();
        for chunk in vertices.chunks(floats_per_chunk) {
            let count = u32::try_from(chunk.len() / 12)
                .map_err(|_| GpuError::Render("a mesh chunk has too many vertices".to_string()))?;
            let buffer = ctx.buffer_init(
                "mesh chunk",
                bytemuck::cast_slice(chunk),
                wgpu::BufferUsages::VERTEX | storage,
            )?;
            chunks.push((buffer, count));
        }
        Ok(Self {
            chunks,
            bvh_nodes: ctx.buffer_init(
                "shadow hierarchy's node buffer",
                bytemuck::cast_slice(&node_data),
                storage,
            )?,
            bvh_triangles: ctx.buffer_init(
                "shadow hierarchy's triangle buffer",
                bytemuck::cast_slice(&triangle_data),
                storage,
            )?,
            bvh_node_count,
            mesh,
        })
    }
}

/// Per-vertex data of the expanded (non-indexed) mesh: position, normal, tangent, face normal.
fn vertex_data(mesh: &Mesh) -> Vec<f32> {
    let mut data = Vec::with_capacity(mesh.triangles.len() * 36);
    for tri in &mesh.triangles {
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
        let face = (b - a).cross(c - a).normalize_or_zero();
        for &i in tri {
            let i = i as usize;
            for v in [mesh.positions[i], mesh.normals[i], mesh.tangents[i], face] {
                data.extend_from_slice(&v.to_array());
            }
        }
    }
    data
}

/// The storage-buffer contents of the shadow hierarchy (see the WGSL `BvhNode` and
/// `bvh_triangles`): `(nodes, triangles, node count)`, built only if `shadows`, else one
/// unused placeholder of each and a count of 0.
fn bvh_data(mesh: &Mesh, shadows: bool) -> (Vec<u32>, Vec<f32>, u32) {
    let bvh = shadows.then(|| Bvh::build(mesh));
    let (nodes, triangles) = bvh
        .as_ref()
        .map_or((&[][..], &[][..]), |b| (b.nodes(), b.triangles()));
    let mut node_data = Vec::with_capacity(8 * nodes.len().max(1));
    for node in nodes {
        node_data.extend(node.min.to_array().map(f32::to_bits));
        node_data.push(node.start_or_right);
        node_data.extend(node.max.to_array().map(f32::to_bits));
        node_data.push(node.count);
    }
    let mut triangle_data = Vec::with_capacity(12 * triangles.len().max(1));
    for corner in triangles.iter().flatten() {
        triangle_data.extend_from_slice(&corner.extend(0.0).to_array());
    }
    let count = nodes.len() as u32;
    if node_data.is_empty() {
        node_data.resize(8, 0);
    }
    if triangle_data.is_empty() {
        triangle_data.resize(4, 0.0);
    }
    (node_data, triangle_data, count)
}

/// The material's model (for its sampling plan; `None` for a `.brdf` file or without an
/// environment light) and the buffer at binding 10 (a MERL table, or a placeholder).
pub(crate) struct MaterialResources {
    pub model: Option<Box<dyn Brdf>>,
    pub table: wgpu::Buffer,
    /// A measured material's clone, so that its table's address (its key) stays its own.
    _measured: Option<Measured>,
}

impl MaterialResources {
    fn build(ctx: &GpuContext, material: &RenderMaterial<'_>, with_model: bool) -> Result<Self> {
        let model = match material {
            RenderMaterial::Builtin(info, values) if with_model => Some(info.instantiate(values)?),
            RenderMaterial::Measured(m) if with_model => {
                Some(Box::new((*m).clone()) as Box<dyn Brdf>)
            }
            _ => None,
        };
        let storage = wgpu::BufferUsages::STORAGE;
        let (floats, measured) = match material {
            RenderMaterial::Measured(m) => (table_floats(m.table()), Some((*m).clone())),
            _ => (vec![0.0; 4], None),
        };
        let bytes: &[u8] = bytemuck::cast_slice(&floats);
        ctx.check_buffer("measured table", bytes.len() as u64, storage)?;
        Ok(Self {
            model,
            table: ctx.buffer_init("measured table", bytes, storage)?,
            _measured: measured,
        })
    }
}
