//! The views, one file each behind [`View`], as egui's demo library writes its demos: a view
//! reads the plain [`AppState`] (and writes the user's changes back into it) through a
//! [`ViewContext`], so it can be tested and screenshotted without a window.

pub mod albedo;
mod half_diff;
mod image_slice;
mod lit_common;
pub mod lit_object;
pub mod lit_sphere;
pub mod lobe_3d;
mod plot;
mod polar;
mod theta_v;
mod zones;

use crate::gpu::SharedGpu;
use crate::reflectance::Reflectance;
use crate::state::{AppState, Channel};

/// What a view draws with.
pub struct ViewContext<'a> {
    pub state: &'a mut AppState,
    pub gpu: &'a SharedGpu,
}

/// One BRDF as the views draw it.
#[derive(Clone, Debug)]
pub struct Plotted {
    /// Its index in [`AppState::entries`].
    pub index: usize,
    pub label: String,
    pub colour: egui::Color32,
    pub channel: Channel,
    pub reflectance: Reflectance,
}

impl ViewContext<'_> {
    /// The BRDFs to draw (solo ones, else visible ones), built for their current values; an
    /// entry that cannot be built goes to the error panel and is left out.
    pub fn plotted(&mut self) -> Vec<Plotted> {
        let indices: Vec<usize> = self.state.plotted_entries().map(|(i, _)| i).collect();
        let mut out = Vec::new();
        for index in indices {
            let channel = self.state.entries[index]
                .channel_override
                .unwrap_or(self.state.globals.channel);
            let entry = &mut self.state.entries[index];
            match entry.reflectance(self.gpu) {
                Ok(reflectance) => {
                    let [r, g, b] = entry.colour;
                    out.push(Plotted {
                        index,
                        label: entry.label.clone(),
                        colour: egui::Color32::from_rgb(r, g, b),
                        channel,
                        reflectance,
                    });
                }
                Err(message) => {
                    let message = format!("{}: {message}", entry.label);
                    self.state.report_error(message);
                }
            }
        }
        out
    }
}

/// A view of the explorer.
pub trait View {
    /// The name on the command line (`--screenshot NAME`) and in workspace files.
    fn name(&self) -> &'static str;
    /// The tab's title.
    fn title(&self) -> &'static str;
    /// Draws the view (its own controls first, then its content) into `ui`.
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>);
    /// The plotted data as CSV, for views that plot curves.
    fn csv(&mut self, _ctx: &mut ViewContext<'_>) -> Option<String> {
        None
    }
}

/// Every view, in the order of the tabs.
pub fn all_views() -> Vec<Box<dyn View>> {
    vec![
        Box::new(polar::PolarView),
        Box::new(theta_v::ThetaVView),
        Box::new(half_diff::HalfDiffView(half_diff::Axis::ThetaH)),
        Box::new(half_diff::HalfDiffView(half_diff::Axis::ThetaD)),
        Box::new(albedo::AlbedoView::default()),
        Box::new(lobe_3d::Lobe3dView::default()),
        Box::new(lit_sphere::LitSphereView::default()),
        Box::new(image_slice::ImageSliceView::default()),
        Box::new(lit_object::LitObjectView::default()),
    ]
}

/// The names of every view, as [`View::name`] gives them.
pub fn view_names() -> Vec<&'static str> {
    all_views().iter().map(|v| v.name()).collect()
}
