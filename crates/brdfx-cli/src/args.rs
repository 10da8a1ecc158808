//! The command line, declared with clap. Each subcommand has `--help`.

use clap::{Args, Parser, Subcommand};

#[derive(Parser, Debug)]
#[command(
    name = "brdfx",
    version,
    about = "Reflectance models (BRDFs): evaluate, compare, render, and check the f_416 paper"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Reproduce the paper: Figures 2–9, their CSV data, report.md and summary.json.
    Paper(PaperArgs),
    /// List every model with its parameters (name, kind, range, default).
    Models(ModelsArgs),
    /// Evaluate f(L, V) of one model for one pair of directions.
    Eval(EvalArgs),
    /// Draw directions L from a model's importance sampler for one view; CSV out.
    Sample(SampleArgs),
    /// Measure nanoseconds per evaluation of each lobe and model (medians, one run).
    Bench(BenchArgs),
    /// Render a scene (TOML; without one, the paper's teapot) to .png (8-bit sRGB) or .exr/.pfm (linear).
    Render(RenderArgs),
    /// Convergence of the environment light's sampling strategies (RMSE against a reference).
    Converge(ConvergeArgs),
    /// Print a model as one paste-ready shader function (WGSL, GLSL, HLSL or MSL).
    Shader(ShaderArgs),
    /// Write a built-in model as a Disney BRDF Explorer `.brdf` file.
    ExportBrdf(ExportBrdfArgs),
    /// Directional albedo ∫ f cos θ_L dω_L over incident angles, by Monte Carlo (CSV with errors).
    Albedo(AlbedoArgs),
    /// Write a model into the MERL grid as a `.binary` file (34 992 012 bytes).
    Tabulate(TabulateArgs),
    /// Fit a model to a MERL `.binary` file (Levenberg–Marquardt), or every model to many files (--all).
    Fit(FitArgs),
    /// Open the interactive explorer (a window), or draw one of its views headless (--screenshot).
    Explore(ExploreArgs),
}

#[derive(Args, Debug)]
pub struct ExploreArgs {
    /// Model ids, Disney `.brdf` files or MERL `.binary` files to open (default: f416 and blinn).
    pub files: Vec<String>,
    /// Load this workspace (TOML, as the explorer saves it) after the files.
    #[arg(long)]
    pub workspace: Option<std::path::PathBuf>,
    /// Draw this view without a window into -o (polar, theta-v, theta-h, theta-d, albedo,
    /// lobe-3d, lit-sphere, image-slice, lit-object).
    #[arg(long, value_name = "VIEW")]
    pub screenshot: Option<String>,
    /// The screenshot's file (.png).
    #[arg(short, long, default_value = "view.png")]
    pub output: std::path::PathBuf,
    /// The screenshot's size, WIDTHxHEIGHT pixels.
    #[arg(long, default_value = "900x600")]
    pub size: String,
    /// Print the time to recompute each plot's data for four BRDFs (medians) and exit.
    #[arg(long)]
    pub bench: bool,
    /// Open the real window, time its frames per view (each after a parameter change), print
    /// them and close it (needs a display; on a headless machine, Xvfb).
    #[arg(long)]
    pub bench_window: bool,
    /// What draws the window (and --bench-window's): wgpu, glow (OpenGL), or auto: wgpu on a
    /// hardware GPU, glow on a software one (Mesa's lavapipe/llvmpipe), where it is faster.
    #[arg(long, default_value = "auto", value_parser = brdfx_explorer::WINDOW_RENDERERS)]
    pub renderer: String,
}

#[derive(Args, Debug)]
pub struct TabulateArgs {
    /// Model id (see `brdfx models`).
    pub model: String,
    /// Set a parameter: NAME=VALUE. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output file, ending in .binary.
    #[arg(short, long)]
    pub output: std::path::PathBuf,
}

#[derive(Args, Debug)]
pub struct FitArgs {
    /// MODEL DATA.binary; with --all, one or more DATA.binary files.
    #[arg(required = true, value_name = "MODEL DATA")]
    pub inputs: Vec<String>,
    /// Fit every built-in model to each file and write a ranking (fits.csv, fits.md) into --out.
    #[arg(long)]
    pub all: bool,
    /// The metric minimised: ngan, low-l2, low-log or relative (see docs/fitting.md).
    #[arg(long, default_value = "ngan")]
    pub metric: String,
    /// Fix a parameter at a value: NAME=VALUE. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Start from this value instead of the default: NAME=VALUE. Repeatable.
    #[arg(long = "init", value_name = "NAME=VALUE")]
    pub init: Vec<String>,
    /// Fit two float parameters as one: A=B (e.g. nu=nv for isotropic data). Repeatable.
    #[arg(long = "tie", value_name = "A=B")]
    pub tie: Vec<String>,
    /// Fit a colour parameter as one grey value (e.g. specular). Repeatable.
    #[arg(long = "grey", value_name = "NAME")]
    pub grey: Vec<String>,
    /// Fit an anisotropic model tied (nu=nv, alpha_x=alpha_y), then untied from that optimum;
    /// keep the untied fit only where it is clearly better (fit --all always does this).
    #[arg(long)]
    pub isotropic: bool,
    /// Starts: the defaults, then every float parameter spread over its range.
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub starts: u32,
    /// The points fitted: the table's own bins (bins, or bins:DxP for one θd bin in D and one
    /// φd bin in P; default bins = bins:3x5), or a regular grid of THETAxPHI cells over the
    /// interpolated table (e.g. 30x60). Errors are reported on the 90x180 grid either way.
    #[arg(long, default_value = "bins")]
    pub grid: String,
    /// Grazing cut-off, degrees: grid points with θi or θo above it are left out.
    #[arg(long, default_value_t = 80.0)]
    pub cutoff: f32,
    /// Write the fit as TOML here (default: standard output).
    #[arg(short, long, conflicts_with = "all")]
    pub output: Option<std::path::PathBuf>,
    /// Draw the fit into this folder: θh slices of data, fit and difference, and θh × θd maps
    /// (fit-slices, fit-data, fit-model, fit-difference; .svg and .png).
    #[arg(long, value_name = "DIR", conflicts_with = "all")]
    pub figures: Option<std::path::PathBuf>,
    /// Folder for the --all table.
    #[arg(long, default_value = "out/fit")]
    pub out: std::path::PathBuf,
}

#[derive(Args, Debug)]
pub struct ModelsArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A direction given as `THETA,PHI` in degrees: `θ` from the normal in `[0, 180]` (beyond 90 is
/// below the horizon), `φ` from the tangent in `[-360, 360]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    pub theta_degrees: f32,
    pub phi_degrees: f32,
}

impl std::str::FromStr for Angles {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let parts: Vec<&str> = text.split(',').collect();
        let [theta, phi] = parts.as_slice() else {
            return Err(format!("expected THETA,PHI in degrees, got '{text}'"));
        };
        let number = |s: &str| -> Result<f32, String> {
            let x: f32 = s
                .trim()
                .parse()
                .map_err(|_| format!("'{s}' is not a number"))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("'{s}' is not a finite angle"))
            }
        };
        let (theta_degrees, phi_degrees) = (number(theta)?, number(phi)?);
        if !(0.0..=180.0).contains(&theta_degrees) {
            return Err(format!(
                "θ = {theta_degrees}° is outside [0, 180] (degrees from the normal; beyond 90 is below the horizon)"
            ));
        }
        if !(-360.0..=360.0).contains(&phi_degrees) {
            return Err(format!(
                "φ = {phi_degrees}° is outside [-360, 360] (degrees from the tangent)"
            ));
        }
        Ok(Self {
            theta_degrees,
            phi_degrees,
        })
    }
}

#[derive(Args, Debug)]
pub struct EvalArgs {
    /// Model id (see `brdfx models`), a MERL `.binary` file, or a Disney `.brdf` file
    /// (evaluated on the GPU).
    pub model: String,
    /// Set a parameter: NAME=VALUE (colours as R,G,B). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Direction to the light: polar angle from the normal and azimuth, degrees.
    #[arg(
        long,
        value_name = "THETA,PHI",
        allow_hyphen_values = true,
        default_value = "45,0"
    )]
    pub light: Angles,
    /// Direction to the viewer: polar angle from the normal and azimuth, degrees.
    #[arg(
        long,
        value_name = "THETA,PHI",
        allow_hyphen_values = true,
        default_value = "45,180"
    )]
    pub view: Angles,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Evaluate on the GPU as well and print both (built-in models).
    #[arg(long)]
    pub gpu: bool,
    /// Also print the density (sr⁻¹) with which the model's sampler draws L for V (built-in
    /// models, CPU).
    #[arg(long)]
    pub pdf: bool,
}

/// The most samples `brdfx sample` draws in one run.
pub const MAX_SAMPLES: u32 = 100_000_000;

#[derive(Args, Debug)]
pub struct SampleArgs {
    /// Model id (see `brdfx models`).
    pub model: String,
    /// Set a parameter: NAME=VALUE (colours as R,G,B). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Direction to the viewer: polar angle from the normal and azimuth, degrees.
    #[arg(
        long,
        value_name = "THETA,PHI",
        allow_hyphen_values = true,
        default_value = "45,180"
    )]
    pub view: Angles,
    /// Number of draws (draws that fall below the horizon print no row).
    #[arg(short = 'n', long = "samples", default_value_t = 1000, value_parser = clap::value_parser!(u32).range(1..=MAX_SAMPLES as i64))]
    pub samples: u32,
    /// Seed of the counter-based random numbers (the same seed prints the same rows).
    #[arg(long, default_value_t = 0)]
    pub seed: u32,
}

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print JSON instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Fewer repeats and inputs: a rough result in about a second.
    #[arg(long)]
    pub quick: bool,
    /// Shininess used for every lobe.
    #[arg(long, default_value_t = 120.0)]
    pub n: f32,
    /// Measure the lobes on the GPU instead (throughput and SPIR-V instruction counts).
    #[arg(long)]
    pub gpu: bool,
    /// Measure fitting instead: every metric on the 90x90x180 grid, one fit, and every model
    /// fitted to 10 tabulated materials (minutes; --quick: 2 materials, 3 models).
    #[arg(long, conflicts_with = "gpu")]
    pub fit: bool,
}

/// Shader languages `brdfx shader` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ShaderLang {
    /// Compiled by naga in every stage in the tests.
    Wgsl,
    /// Compiled by naga and glslang in the tests.
    Glsl,
    /// Not compiled by any test (no HLSL compiler in CI): check it with dxc before use.
    Hlsl,
    /// Not compiled by any test (no Metal compiler in CI): check it with Xcode before use.
    Msl,
}

/// Where `brdfx shader` code may run: `any` prints the function alone (it compiles in every
/// stage); a stage prints a whole shader of that stage around it (`--style module`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ShaderStage {
    Any,
    Vertex,
    Fragment,
    Compute,
}

/// What `brdfx shader` prints: the function to paste, or a whole compilable shader.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ShaderStyle {
    Function,
    Module,
}

/// GLSL dialects of `brdfx shader --style module --lang glsl`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum GlslDialect {
    #[value(name = "410")]
    Core410,
    #[value(name = "450")]
    Core450,
    #[value(name = "300es")]
    Es300,
}

#[derive(Args, Debug)]
pub struct ShaderArgs {
    /// Model id (see `brdfx models`); not with --all.
    #[arg(required_unless_present = "all")]
    pub model: Option<String>,
    /// Set a parameter: NAME=VALUE. Choices (e.g. join=chebyshev) pick the code; other values
    /// are used with --bake and in --style module. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Inline the parameter values as literals (no parameter struct).
    #[arg(long)]
    pub bake: bool,
    /// Target language. WGSL and GLSL are compiled in the tests; HLSL and MSL are not.
    #[arg(long, value_enum, default_value = "wgsl")]
    pub lang: ShaderLang,
    /// `function` (default): the function alone, for any stage; `module`: a whole shader.
    #[arg(long, value_enum, default_value = "function")]
    pub style: ShaderStyle,
    /// `any` (default): the function alone, which compiles in every stage; a stage: a whole
    /// shader of that stage around it (implies --style module; module alone means fragment).
    #[arg(long, value_enum, default_value = "any")]
    pub stage: ShaderStage,
    /// GLSL version of a module.
    #[arg(long, value_enum, default_value = "450")]
    pub glsl_version: GlslDialect,
    /// Write every model in every language and as .brdf into the folder given by -o (the
    /// generated docs/shaders/).
    #[arg(long, requires = "output", conflicts_with = "model")]
    pub all: bool,
    /// Output file (a folder with --all; default: standard output).
    #[arg(short, long)]
    pub output: Option<std::path::PathBuf>,
}

#[derive(Args, Debug)]
pub struct ExportBrdfArgs {
    /// Model id (see `brdfx models`).
    pub model: String,
    /// Set a parameter's default in the file: NAME=VALUE. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output file (default: standard output).
    #[arg(short, long)]
    pub output: Option<std::path::PathBuf>,
}

#[derive(Args, Debug)]
pub struct PaperArgs {
    /// Directory to write into (created if missing).
    #[arg(long, default_value = "out/paper")]
    pub out: std::path::PathBuf,
    /// Skip the timing measurements (faster; the cost table then has no nanoseconds).
    #[arg(long)]
    pub no_timing: bool,
}

#[derive(Args, Debug)]
pub struct ConvergeArgs {
    /// Folder for converge.csv and the log-log plot converge.svg/.png.
    #[arg(long, default_value = "out/converge")]
    pub out: std::path::PathBuf,
    /// Image side in pixels of the study's renders.
    #[arg(long, default_value_t = 64)]
    pub size: u32,
    /// Samples per pixel of the reference.
    #[arg(long, default_value_t = 16384)]
    pub reference_spp: u32,
    /// Largest samples per pixel of each strategy's sweep (powers of two up to it).
    #[arg(long, default_value_t = 1024)]
    pub max_spp: u32,
    /// Image side of the samples-per-second measurement.
    #[arg(long, default_value_t = 512)]
    pub rate_size: u32,
    /// Samples per pixel of the samples-per-second measurement.
    #[arg(long, default_value_t = 8)]
    pub rate_spp: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u32,
}

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Scene file (TOML). Without one, the paper's teapot with f416, n = 120.
    pub scene: Option<std::path::PathBuf>,
    /// Output image: .png (8-bit sRGB after exposure), .exr or .pfm (linear radiance).
    #[arg(short, long, default_value = "out/render.png")]
    pub output: std::path::PathBuf,
    /// Model id, or a Disney `.brdf` file (rendered on the GPU).
    #[arg(long)]
    pub model: Option<String>,
    /// Set a material parameter: NAME=VALUE. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Mesh: teapot, sphere, plane or a path to an .obj file.
    #[arg(long)]
    pub mesh: Option<String>,
    /// Image size, WIDTHxHEIGHT (e.g. 1024x1024).
    #[arg(long)]
    pub size: Option<String>,
    /// Samples per pixel, 1 ..= 65536 (1: one sample at each pixel centre); each also draws
    /// the environment light's directions.
    #[arg(long)]
    pub spp: Option<u32>,
    /// How the environment light is sampled: brdf, light or mis (one of each, power heuristic).
    #[arg(long, default_value = "mis")]
    pub sampling: brdfx_render::Sampling,
    /// Seed of the environment light's random numbers (same seed, same image, any thread count).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub seed: u32,
    /// Exposure in stops for the .png (overrides the scene's).
    #[arg(long, allow_hyphen_values = true)]
    pub exposure: Option<f32>,
    /// Render on the GPU (wgpu) instead of the CPU.
    #[arg(long)]
    pub gpu: bool,
}

/// Polar angles `START:END:STEP` in degrees, within `[0, 90]`, e.g. `0:90:5` (both ends
/// included when the step reaches them); a single number is one angle.
#[derive(Clone, Debug, PartialEq)]
pub struct DegreeRange(pub Vec<f32>);

impl std::str::FromStr for DegreeRange {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let number = |s: &str| -> Result<f32, String> {
            s.trim()
                .parse::<f32>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("'{s}' is not a finite number of degrees"))
        };
        let parts: Vec<&str> = text.split(':').collect();
        let (start, end, step) = match parts.as_slice() {
            [one] => (number(one)?, number(one)?, 1.0),
            [start, end, step] => (number(start)?, number(end)?, number(step)?),
            _ => return Err(format!("expected START:END:STEP in degrees, got '{text}'")),
        };
        for angle in [start, end] {
            if !(0.0..=90.0).contains(&angle) {
                return Err(format!("θ = {angle}° is outside [0, 90]"));
            }
        }
        if end < start {
            return Err(format!("the range {text} ends before it starts"));
        }
        if step <= 0.0 || (end - start) / step > 100_000.0 {
            return Err(format!(
                "the step {step}° must be positive and give at most 100000 angles"
            ));
        }
        let count = ((end - start) / step + 1e-4).floor() as usize + 1;
        Ok(Self((0..count).map(|k| start + k as f32 * step).collect()))
    }
}

/// `brdfx albedo --strategy`: how directions are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AlbedoStrategyArg {
    Uniform,
    Cosine,
    Brdf,
    Mis,
}

#[derive(Args, Debug)]
pub struct AlbedoArgs {
    /// Model id (see `brdfx models`) or a MERL `.binary` file.
    pub model: String,
    /// Set a parameter: NAME=VALUE (colours as R,G,B). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Incident polar angles θ_V in degrees, START:END:STEP (90 is the horizon: 0 by convention).
    #[arg(long, default_value = "0:90:5")]
    pub theta: DegreeRange,
    /// Incident azimuth φ_V in degrees (matters for anisotropic models).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub phi: f32,
    /// Directions drawn per angle (MIS: half from each strategy).
    #[arg(long, default_value_t = 65_536, value_parser = clap::value_parser!(u32).range(2..=100_000_000))]
    pub samples: u32,
    /// uniform, cosine, brdf (the model's sampler) or mis (cosine + brdf, power heuristic).
    #[arg(long, value_enum, default_value = "mis")]
    pub strategy: AlbedoStrategyArg,
    /// Seed of the random numbers (the output is a function of the arguments).
    #[arg(long, default_value_t = 0)]
    pub seed: u32,
    /// Write the CSV here instead of standard output.
    #[arg(short, long)]
    pub output: Option<std::path::PathBuf>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_are_bounded() {
        let ok: Angles = "30,-180".parse().unwrap();
        assert_eq!((ok.theta_degrees, ok.phi_degrees), (30.0, -180.0));
        assert!(
            "120,0".parse::<Angles>().is_ok(),
            "below the horizon is defined"
        );
        for bad in ["1e9,0", "-1,0", "181,0", "30,1e9", "30,-361", "nan,0", "30"] {
            assert!(bad.parse::<Angles>().is_err(), "{bad}");
        }
        let err = "1e9,0".parse::<Angles>().unwrap_err();
        assert!(err.contains("outside [0, 180]"), "{err}");
    }

    #[test]
    fn degree_ranges_include_both_ends_and_refuse_nonsense() {
        let r: DegreeRange = "0:90:5".parse().unwrap();
        assert_eq!(r.0.len(), 19);
        assert_eq!((r.0[0], r.0[18]), (0.0, 90.0));
        assert_eq!("30".parse::<DegreeRange>().unwrap().0, vec![30.0]);
        assert_eq!(
            "0:10:4".parse::<DegreeRange>().unwrap().0,
            vec![0.0, 4.0, 8.0]
        );
        for bad in [
            "0:90:0",
            "0:90:-5",
            "0:91:5",
            "50:10:5",
            "0:90",
            "a:b:c",
            "nan",
            "0:90:1e-9",
        ] {
            assert!(bad.parse::<DegreeRange>().is_err(), "{bad}");
        }
    }
}
