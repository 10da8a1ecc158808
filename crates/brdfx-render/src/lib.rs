//! # brdfx-render
//!
//! A CPU renderer for brdfx: triangle meshes (the Utah teapot built in, spheres, planes, any
//! Wavefront OBJ) shaded per pixel with any model of [`brdfx_core::models::REGISTRY`], driven by
//! a TOML [`Scene`].
//!
//! Radiometry: for a point light of radiant intensity `I` (W/sr) at distance `d`, the outgoing
//! radiance is `L_o = f(L, V) · I · max(0, N·L) / d²`; for a directional light of irradiance
//! `E` (W/m², on a surface facing it), `L_o = f(L, V) · E · max(0, N·L)`; summed over the lights,
//! linear RGB. `f` is the model's BRDF in sr⁻¹, evaluated in the local frame built from the
//! interpolated normal and tangent at every pixel (never interpolated from vertices; isotropic
//! models, blind to the tangent, get the cheapest frame around the normal). The background is
//! black.
//!
//! Modules: [`mesh`] (the mesh type and built-in shapes), [`teapot`], [`obj`], [`polygon`]
//! (ear-clipping triangulation of OBJ faces), [`camera`],
//! [`scene`], [`raster`] (visibility), [`bvh`] (shadow rays), [`shade`], [`render`](mod@render) (the frame
//! loop), [`output`] (frames and image files), [`fig9`](mod@fig9) (the data of the paper's Fig. 9),
//! [`bench`](mod@bench) (frame timings).
//!
//! ```no_run
//! use brdfx_render::{Scene, render};
//! let mut scene = Scene::default_teapot();
//! scene.set_model("blinn").unwrap();
//! let frame = render(&scene, &|_| {}).unwrap();
//! frame.save(std::path::Path::new("teapot.png"), scene.output.exposure).unwrap();
//! ```

pub mod bench;
pub mod bvh;
pub mod camera;
pub mod converge;
pub mod environment;
pub mod fig9;
pub mod ibl;
pub mod mesh;
pub mod obj;
pub mod output;
pub mod polygon;
pub mod raster;
pub mod render;
pub mod scene;
pub mod shade;
pub mod teapot;

pub use bench::{FrameTiming, bench_frames, bench_scene};
pub use camera::{Camera, Projection, Ray, RayGenerator};
pub use environment::{Environment, EnvironmentMap, EnvironmentSource, Sky};
pub use fig9::{Fig9Panels, Fig9Report, PixelZone, fig9};
pub use ibl::Sampling;
pub use mesh::{Mesh, MeshError};
pub use output::{AuxBuffers, Frame, ImageFormat, LitSample, OutputError, check_output_path};
pub use render::{
    PreparedScene, RenderError, RenderOptions, render, render_mesh, render_progressive,
    render_rows, render_with,
};
pub use scene::{
    Light, Material, MeshSource, Object, OutputSettings, Scene, SceneError, SuppliedFile,
    parse_image_size,
};
pub use shade::ShadingMode;
