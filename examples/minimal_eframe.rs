//! The yardstick for the app's frame rate: a bare eframe app (a heading and one 1001-point
//! egui_plot line, repainted every frame) built with the same crates and wasm profile. The
//! end-to-end test measures both in the same browser at the same sizes (scripts/build-minimal.sh
//! builds it into target/minimal-site/).

/// What the yardstick draws each frame.
struct MinimalApp {
    points: Vec<[f64; 2]>,
}

impl MinimalApp {
    fn new() -> Self {
        let points = (0..1001)
            .map(|k| {
                let t_s = k as f64 / 1000.0;
                [t_s, (std::f64::consts::TAU * t_s).sin()]
            })
            .collect();
        Self { points }
    }
}

impl eframe::App for MinimalApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading("A bare eframe app");
            egui_plot::Plot::new("line").show(ui, |plot| {
                plot.line(egui_plot::Line::new("sine", self.points.clone()));
            });
        });
        ui.ctx().request_repaint();
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use wasm_bindgen::JsCast;
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    // The comparison is on WebGL2, as the app's on a machine without WebGPU.
    setup.instance_descriptor.backends = wgpu::Backends::GL;
    let options = eframe::WebOptions {
        wgpu_options: egui_wgpu::WgpuConfiguration {
            wgpu_setup: setup.into(),
            ..Default::default()
        },
        ..Default::default()
    };
    wasm_bindgen_futures::spawn_local(async move {
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("minimal_canvas"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            log::error!("the page has no canvas");
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                options,
                Box::new(|_| Ok(Box::new(MinimalApp::new()))),
            )
            .await;
        if let Err(err) = started {
            log::error!("the yardstick could not start: {err:?}");
        }
    });
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    let options = eframe::NativeOptions::default();
    if let Err(err) = eframe::run_native(
        "A bare eframe app",
        options,
        Box::new(|_| Ok(Box::new(MinimalApp::new()))),
    ) {
        eprintln!("the yardstick needs a display: {err}");
        std::process::exit(2);
    }
}
