//! The explorer driven through its real controls (egui_kittest: the AccessKit tree that a
//! screen reader sees, clicks and values as a user makes them), without a window.

use brdfx_core::ParamValue;
use brdfx_explorer::ExplorerApp;
use brdfx_explorer::curves::{curve, polar};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn harness(files: &[&str]) -> Harness<'static, ExplorerApp> {
    let files: Vec<String> = files.iter().map(|s| s.to_string()).collect();
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_ui_state(
            |ui, app: &mut ExplorerApp| app.show(ui),
            ExplorerApp::new(&files),
        );
    harness.run_steps(2);
    harness
}

/// The polar plot's values of entry 0, as the view computes them from the state.
fn polar_values(app: &mut ExplorerApp) -> Vec<[f64; 2]> {
    let globals = app.state.globals;
    let gpu = brdfx_explorer::gpu::SharedGpu::default();
    let r = app.state.entries[0].reflectance(&gpu).unwrap();
    curve(&r, &polar(&globals), &globals, globals.channel).unwrap()
}

#[test]
fn moving_a_slider_changes_the_value_and_the_plotted_data() {
    let mut h = harness(&["blinn"]);
    let before = polar_values(h.state_mut());
    h.get_by_role_and_label(Role::Slider, "n")
        .set_value_accesskit(400.0);
    h.run_steps(2);
    assert_eq!(
        h.state().state.entries[0].values.get("n"),
        Some(ParamValue::Float(400.0))
    );
    let after = polar_values(h.state_mut());
    assert_ne!(before, after, "the curve did not change with n");
}

#[test]
fn a_value_outside_the_declared_range_is_clamped_by_the_slider() {
    let mut h = harness(&["ggx"]);
    h.get_by_role_and_label(Role::Slider, "alpha")
        .set_value_accesskit(50.0);
    h.run_steps(2);
    let Some(ParamValue::Float(alpha)) = h.state().state.entries[0].values.get("alpha") else {
        panic!("alpha is a float")
    };
    let spec = h.state().state.entries[0]
        .values
        .specs()
        .iter()
        .find(|s| s.name == "alpha")
        .unwrap();
    let brdfx_core::ParamKind::Float { max, .. } = spec.kind else {
        panic!()
    };
    assert_eq!(alpha, max);
}

#[test]
fn global_toggles_reach_the_state() {
    let mut h = harness(&[]);
    h.get_by_label("log plot").click();
    h.get_by_label("× N·L").click();
    h.get_by_label("red").click();
    h.run_steps(2);
    let g = h.state().state.globals;
    assert!(g.log_plot && g.multiply_n_dot_l);
    assert_eq!(g.channel, brdfx_explorer::state::Channel::Red);
    // Log plot makes every plotted value log10(1 + x).
    let values = polar_values(h.state_mut());
    assert!(values.iter().all(|[_, y]| *y >= 0.0 && *y < 3.0));
}

#[test]
fn solo_and_visible_choose_the_plotted_brdfs() {
    let mut h = harness(&[]);
    assert_eq!(h.state().state.plotted_entries().count(), 2);
    h.get_all_by_label("solo").next().unwrap().click();
    h.run_steps(2);
    let plotted: Vec<usize> = h.state().state.plotted_entries().map(|(i, _)| i).collect();
    assert_eq!(plotted, vec![0]);
    h.get_all_by_label("solo").next().unwrap().click();
    h.get_all_by_label("visible").nth(1).unwrap().click();
    h.run_steps(2);
    let plotted: Vec<usize> = h.state().state.plotted_entries().map(|(i, _)| i).collect();
    assert_eq!(plotted, vec![0]);
}

#[test]
fn brdfs_are_added_duplicated_and_removed() {
    let mut h = harness(&[]);
    assert_eq!(h.state().state.entries.len(), 2);
    h.get_by_label("add model").click();
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 3);
    assert_eq!(h.state().state.entries[2].values.model_id(), "f416");
    h.get_all_by_label("duplicate").next().unwrap().click();
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 4);
    assert!(h.state().state.entries[1].label.ends_with("(copy)"));
    for _ in 0..4 {
        h.get_all_by_label("remove").next().unwrap().click();
        h.run_steps(2);
    }
    assert!(h.state().state.entries.is_empty());
    // The views cope with nothing to draw.
    for title in ["Lit sphere", "Albedo", "3D lobe", "Polar plot"] {
        h.get_by_label(title).click();
        h.run_steps(2);
    }
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
}

#[test]
fn a_malformed_brdf_file_shows_in_the_error_panel_and_the_app_keeps_running() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.brdf");
    std::fs::write(
        &path,
        "analytic\n::begin parameters\nfloat n 1 oops 10\n::end parameters\n",
    )
    .unwrap();
    let path = path.display().to_string();
    let mut h = harness(&["ggx", &path]);
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 1);
    assert_eq!(
        h.state().state.errors.len(),
        1,
        "{:?}",
        h.state().state.errors
    );
    let message = h.state().state.errors[0].clone();
    assert!(
        message.contains("broken.brdf") && message.contains(":3"),
        "{message}"
    );
    h.get_by_label_contains("broken.brdf");
    // Still running: the controls work, and the message is dismissed.
    h.get_by_label("log plot").click();
    h.get_by_label("dismiss errors").click();
    h.run_steps(2);
    assert!(h.state().state.globals.log_plot);
    assert!(h.state().state.errors.is_empty());
}

#[test]
fn a_workspace_saved_through_the_ui_loads_back_to_the_same_state() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.toml").display().to_string();
    let mut h = harness(&["ggx", "f416"]);
    h.get_by_role_and_label(Role::Slider, "alpha")
        .set_value_accesskit(0.35);
    h.get_by_label("log plot").click();
    h.get_by_label("Albedo").click();
    h.run_steps(2);
    h.state_mut().workspace_path = path.clone();
    h.get_by_label("save workspace").click();
    h.run_steps(2);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    let saved_values: Vec<_> = h
        .state()
        .state
        .entries
        .iter()
        .map(|e| e.values.clone())
        .collect();
    let saved_globals = h.state().state.globals;
    // Change everything, then load.
    h.get_by_label("log plot").click();
    h.get_all_by_label("remove").next().unwrap().click();
    h.run_steps(2);
    h.get_by_label("load workspace").click();
    h.run_steps(2);
    let s = &h.state().state;
    assert_eq!(
        s.entries
            .iter()
            .map(|e| e.values.clone())
            .collect::<Vec<_>>(),
        saved_values
    );
    assert_eq!(s.globals, saved_globals);
    assert_eq!(s.active_view, "albedo");
}

#[test]
fn a_missing_workspace_is_an_error_not_a_crash() {
    let mut h = harness(&[]);
    h.state_mut().workspace_path = "/no/such/dir/w.toml".to_string();
    h.get_by_label("load workspace").click();
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 2, "the state was kept");
    assert!(h.state().state.errors[0].contains("/no/such/dir/w.toml"));
}

#[test]
fn compare_mode_plots_the_error_against_the_reference() {
    let mut h = harness(&["f416", "blinn"]);
    h.get_all_by_label("compare against this")
        .next()
        .unwrap()
        .click();
    h.run_steps(2);
    assert_eq!(h.state().state.reference, Some(0));
    h.get_by_label_contains("error against f416");
    // Removing an entry before the reference keeps the reference on the same BRDF.
    h.get_all_by_label("compare against this")
        .nth(1)
        .unwrap()
        .click();
    h.run_steps(2);
    assert_eq!(h.state().state.reference, Some(1));
    h.get_all_by_label("remove").next().unwrap().click();
    h.run_steps(2);
    assert_eq!(h.state().state.reference, Some(0));
    assert_eq!(h.state().state.entries[0].values.model_id(), "blinn");
}

#[test]
fn exports_write_csv_shader_and_brdf_files() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = harness(&["f416"]);
    h.state_mut().state.export_dir = dir.path().display().to_string();
    h.get_by_label("plot data as CSV").click();
    h.get_by_label("save .brdf").click();
    h.get_by_label("save shader").click();
    h.run_steps(2);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    let csv = std::fs::read_to_string(dir.path().join("polar.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("theta_v_deg,f416"));
    assert_eq!(lines.count(), brdfx_explorer::curves::STEPS);
    let brdf = std::fs::read_to_string(dir.path().join("f416.brdf")).unwrap();
    assert!(
        brdf.contains("::begin shader") && brdf.contains("float n"),
        "{brdf}"
    );
    let glsl = std::fs::read_to_string(dir.path().join("f416.glsl")).unwrap();
    assert!(glsl.contains("vec3"), "{glsl}");
    // The exported .brdf file opens in the explorer again.
    let path = dir.path().join("f416.brdf").display().to_string();
    assert!(brdfx_explorer::entry::BrdfEntry::open(&path, [0; 3]).is_ok());
}

#[test]
fn the_theta_h_view_marks_f416_zones() {
    let mut h = harness(&["f416"]);
    h.get_by_label("θH").click();
    h.run_steps(2);
    let zones = brdfx_explorer::curves::plotted_zones(&h.state().state);
    assert_eq!(zones.len(), 1);
    assert!(zones[0].merge_deg > 0.0 && zones[0].lim_deg.unwrap() > zones[0].merge_deg);
    h.get_by_label_contains("epicentre ends");
    // The θV plot marks them too.
    h.get_by_label("θV").click();
    h.run_steps(2);
    h.get_by_label_contains("epicentre ends");
}

#[test]
fn two_views_show_side_by_side() {
    let mut h = harness(&["f416"]);
    h.state_mut().state.second_view = Some("theta-h".to_string());
    h.get_by_label("θV").click();
    h.run_steps(2);
    // Both views' own controls are on screen.
    h.get_by_label("lock φV to φi + 180°");
    // Each of the two plots (θV and θH) marks the f416 epicentre.
    assert_eq!(h.get_all_by_label_contains("epicentre ends").count(), 2);
    assert_eq!(h.state().state.active_view, "theta-v");
    // The two lit views share widget labels ("BRDF drawn", "exposure"): no id clash (egui
    // would paint a warning, which this harness refuses).
    h.state_mut().state.second_view = Some("lit-object".to_string());
    h.state_mut().state.active_view = "lit-sphere".to_string();
    h.run_steps(2);
    assert_eq!(h.get_all_by_label("BRDF drawn").count(), 2);
}

#[test]
fn a_bparam_file_saved_from_the_list_opens_with_its_values() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = harness(&["ggx"]);
    h.state_mut().state.export_dir = dir.path().display().to_string();
    h.get_by_role_and_label(Role::Slider, "alpha")
        .set_value_accesskit(0.42);
    h.run_steps(2);
    h.get_by_label("save .bparam").click();
    h.run_steps(2);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    let path = dir.path().join("ggx.bparam").display().to_string();
    h.state_mut().open(&path);
    h.run_steps(2);
    let entries = &h.state().state.entries;
    assert_eq!(entries.len(), 2);
    assert_eq!(entries[1].label, "ggx.bparam");
    assert_eq!(entries[1].values, entries[0].values);
}

#[test]
fn compare_mode_on_the_lit_sphere_shows_the_reference_and_an_error_map() {
    let mut h = harness(&["f416", "blinn"]);
    h.get_all_by_label("compare against this")
        .nth(1)
        .unwrap()
        .click();
    h.get_by_label("Lit sphere").click();
    h.run_steps(3);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    h.get_by_label_contains("|ΔY| from 0 to");
}

#[test]
fn the_lit_object_takes_an_obj_file_and_reports_a_bad_one() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("tri.obj");
    std::fs::write(&good, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let mut h = harness(&["lambert"]);
    h.get_by_label("Lit object").click();
    h.run_steps(2);
    h.get_by_label("OBJ").focus();
    h.get_by_label("OBJ").type_text(&good.display().to_string());
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(
        h.state().state.settings.object_mesh,
        brdfx_explorer::state::ObjectMesh::Obj(good.display().to_string())
    );
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    h.state_mut().state.settings.object_mesh =
        brdfx_explorer::state::ObjectMesh::Obj("/no/such.obj".to_string());
    h.run_steps(2);
    assert!(
        h.state()
            .state
            .errors
            .iter()
            .any(|e| e.contains("/no/such.obj")),
        "{:?}",
        h.state().state.errors
    );
}

#[test]
fn double_theta_and_chroma_reach_the_state() {
    let mut h = harness(&["ggx"]);
    h.get_by_label("Lit sphere").click();
    h.run_steps(2);
    h.get_by_label("double θ").click();
    h.get_by_label("Image slice").click();
    h.run_steps(2);
    h.get_by_label("chroma").click();
    h.run_steps(2);
    let s = &h.state().state.settings;
    assert!(s.sphere_double_theta && s.slice_chroma);
}

/// A file on disk as the native integration hands a dropped file to egui.
#[derive(Debug)]
struct FileOnDisk(std::path::PathBuf);

impl egui::DroppedFile for FileOnDisk {
    fn path(&self) -> &std::path::Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// Drops `path` on the window, as the platform reports a file dragged onto it.
fn drop_file(h: &mut Harness<'static, ExplorerApp>, path: &std::path::Path) {
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(FileOnDisk(path.to_path_buf())));
    h.run_steps(2);
}

#[test]
fn dropped_files_open_and_a_bad_one_shows_its_error() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = harness(&["ggx"]);
    h.state_mut().state.export_dir = dir.path().display().to_string();
    h.get_by_role_and_label(Role::Slider, "alpha")
        .set_value_accesskit(0.3);
    h.run_steps(2);
    h.get_by_label("save .bparam").click();
    h.run_steps(2);
    drop_file(&mut h, &dir.path().join("ggx.bparam"));
    let entries = &h.state().state.entries;
    assert_eq!(entries.len(), 2, "{:?}", h.state().state.errors);
    assert_eq!(entries[1].label, "ggx.bparam");
    assert_eq!(entries[1].values, entries[0].values);
    // Dropped once, opened once: the next frames do not open it again.
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 2);

    let broken = dir.path().join("dropped.brdf");
    std::fs::write(&broken, "analytic\n::begin parameters\nfloat\n").unwrap();
    drop_file(&mut h, &broken);
    assert_eq!(h.state().state.entries.len(), 2);
    h.get_by_label_contains("dropped.brdf");
    h.get_by_label("log plot").click();
    h.run_steps(1);
    assert!(h.state().state.globals.log_plot, "the app keeps running");
}

/// The lit sphere's pixels, rendered headless, with the zone switch as `zones` says.
fn lit_sphere_pixels(model: &str, zones: bool) -> Option<image::RgbaImage> {
    if !brdfx_gpu::skips::adapter_available() {
        brdfx_gpu::skips::record_skipped_gpu_test();
        return None;
    }
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_ui_state(
            |ui, app: &mut ExplorerApp| app.show(ui),
            ExplorerApp::new(&[model.to_string()]),
        );
    // Whole frames in one step (a CPU render, as "auto" picks on a software GPU, would
    // otherwise be spread over frames by its time budget, and the two pictures caught at
    // different points of it).
    h.state_mut().state.frame_budget = None;
    h.run_steps(2);
    h.get_by_label("Lit sphere").click();
    h.run_steps(3);
    if !zones {
        h.get_by_label("zones").click();
        h.run_steps(3);
    }
    assert_eq!(h.state().state.settings.lit_zones, zones);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    Some(h.render().unwrap())
}

#[test]
fn the_zones_switch_overlays_f416s_zones_on_the_lit_sphere() {
    let changed = |model: &str| {
        let on = lit_sphere_pixels(model, true)?;
        let off = lit_sphere_pixels(model, false)?;
        Some(
            on.pixels()
                .zip(off.pixels())
                .filter(|(a, b)| a != b)
                .count(),
        )
    };
    let (Some(f416), Some(ggx)) = (changed("f416"), changed("ggx")) else {
        return;
    };
    // For ggx (no zones) only the check box and its tooltip change.
    println!("pixels changed: f416 {f416}, ggx {ggx}");
    assert!(ggx < 2_000, "ggx: {ggx} pixels changed");
    assert!(f416 > ggx + 1_000, "f416: {f416} pixels changed, ggx {ggx}");
}

/// The file `examples/{example}` as a browser delivers it: its bytes under `name`.
fn example_as_bytes(example: &str, name: &str) -> brdfx_explorer::platform::Arrival {
    let path = format!("{}/../../examples/{example}", env!("CARGO_MANIFEST_DIR"));
    brdfx_explorer::platform::Arrival::Bytes {
        name: name.to_string(),
        bytes: std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}")),
    }
}

/// An OBJ file given to the page (bytes, no path) is drawn in the lit object view, read from
/// its bytes.
#[test]
fn an_obj_file_that_arrives_as_bytes_is_the_lit_object() {
    let mut h = harness(&["ggx"]);
    h.state()
        .inbox()
        .push(example_as_bytes("torus.obj", "bytes-test-torus.obj"));
    h.run_steps(3);
    let state = &h.state().state;
    assert_eq!(state.active_view, "lit-object");
    assert!(state.errors.is_empty(), "{:?}", state.errors);
    let scene = brdfx_explorer::views::lit_object::object_scene(&state.settings, 64, 48);
    let brdfx_render::MeshSource::SuppliedObj(file) = &scene.object.mesh else {
        panic!("not read from the supplied bytes: {:?}", scene.object.mesh);
    };
    assert_eq!(file.name, "bytes-test-torus.obj");
    let (mesh, _) = scene.object.build_mesh().unwrap();
    assert!(mesh.triangle_count() > 100, "{}", mesh.triangle_count());
}

/// What a browser delivers: files by name and bytes, with no path (see
/// `brdfx_explorer::platform`); the same arrivals drive the desktop app here.
#[test]
fn files_that_arrive_as_bytes_open_by_name_and_find_each_other() {
    use brdfx_explorer::platform::Arrival;
    let mut h = harness(&["ggx"]);
    let inbox = h.state().inbox();
    inbox.push(example_as_bytes("glossy.brdf", "bytes-test-glossy.brdf"));
    // A .bparam naming the .brdf by a path of the machine it was saved on.
    inbox.push(Arrival::Bytes {
        name: "bytes-test-glossy.bparam".to_string(),
        bytes: b"bparam /home/someone/brdfs/bytes-test-glossy.brdf\n\n::begin parameters\n::end parameters\n"
            .to_vec(),
    });
    inbox.push(Arrival::Failed(
        "broken.binary: the browser could not read it".to_string(),
    ));
    h.run_steps(2);
    let state = &h.state().state;
    let labels: Vec<&str> = state.entries.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(
        labels,
        ["ggx", "bytes-test-glossy.brdf", "bytes-test-glossy.bparam"],
        "{:?}",
        state.errors
    );
    assert_eq!(
        state.errors,
        ["broken.binary: the browser could not read it"]
    );

    // A workspace arriving as bytes replaces the state; its files are the ones supplied.
    let workspace = "[view]\nactive = \"theta-v\"\n\n[[brdf]]\nsource = \"/elsewhere/bytes-test-glossy.brdf\"\n";
    inbox.push(Arrival::Bytes {
        name: "bytes-test-workspace.toml".to_string(),
        bytes: workspace.as_bytes().to_vec(),
    });
    h.run_steps(2);
    let state = &h.state().state;
    assert_eq!(state.active_view, "theta-v");
    assert_eq!(state.entries.len(), 1, "{:?}", state.errors);
    assert_eq!(state.entries[0].label, "bytes-test-glossy.brdf");
}

/// A link opened in the running page (`hashchange`) replaces the workspace; a fragment that
/// is not a link changes nothing; a broken one is one line in the error panel.
#[test]
fn a_link_opened_in_the_running_app_replaces_the_workspace() {
    use brdfx_explorer::platform::Arrival;
    let mut h = harness(&["ggx"]);
    let inbox = h.state().inbox();
    inbox.push(Arrival::Link("section-3".to_string()));
    h.run_steps(2);
    assert_eq!(h.state().state.entries.len(), 1);
    inbox.push(Arrival::Link(
        "workspace=%5Bview%5D%0Aactive%20%3D%20%22albedo%22%0A%0A%5B%5Bbrdf%5D%5D%0Asource%20%3D%20%22f416%22%0A"
            .to_string(),
    ));
    h.run_steps(2);
    let state = &h.state().state;
    assert_eq!(state.active_view, "albedo");
    assert_eq!(state.entries.len(), 1);
    assert_eq!(state.entries[0].label, "f416");
    inbox.push(Arrival::Link("workspace=%5Bview".to_string()));
    h.run_steps(2);
    let state = &h.state().state;
    assert_eq!(state.entries[0].label, "f416", "the state is kept");
    assert_eq!(state.errors.len(), 1);
    assert!(
        state.errors[0].starts_with("the link's workspace: "),
        "{:?}",
        state.errors
    );
}

/// A workspace (here a link) naming a file the explorer cannot open keeps the entry: listed
/// as missing, still in the workspace written back, and restored with its values and place
/// when the file is given.
#[test]
fn a_missing_file_of_a_workspace_is_kept_and_restored_when_given() {
    use brdfx_explorer::platform::Arrival;
    let mut h = harness(&["ggx"]);
    let inbox = h.state().inbox();
    let workspace = "[[brdf]]\nsource = \"ggx\"\n\n\
        [[brdf]]\nsource = \"/their/disk/restore-test.brdf\"\nlabel = \"theirs\"\nparams = { n = \"777\" }\n\n\
        [[brdf]]\nsource = \"blinn\"\n";
    let fragment = format!(
        "workspace={}",
        workspace
            .bytes()
            .map(|b| format!("%{b:02X}"))
            .collect::<String>()
    );
    inbox.push(Arrival::Link(fragment));
    h.run_steps(2);
    let state = &h.state().state;
    let labels: Vec<&str> = state.entries.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["ggx", "blinn"]);
    assert_eq!(state.missing.len(), 1);
    assert!(
        state.errors[0].contains("restore-test.brdf"),
        "{:?}",
        state.errors
    );
    h.get_by_label("open the missing files…");
    let written = brdfx_explorer::workspace::to_toml(state).unwrap();
    assert!(
        written.contains("/their/disk/restore-test.brdf"),
        "{written}"
    );

    inbox.push(example_as_bytes("glossy.brdf", "restore-test.brdf"));
    h.run_steps(2);
    let state = &h.state().state;
    let labels: Vec<&str> = state.entries.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["ggx", "theirs", "blinn"], "{:?}", state.errors);
    assert_eq!(
        state.entries[1].values.get("n"),
        Some(ParamValue::Float(777.0))
    );
    assert!(state.missing.is_empty());
    assert!(
        state.notices.iter().any(|n| n.contains("restored")),
        "{:?}",
        state.notices
    );
}
