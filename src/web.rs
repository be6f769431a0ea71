//! The browser entry point: starts the app on the page's canvas, exposes
//! `window.orthoglide.summary()`, and shows any panic on the page instead of freezing.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::app::{OrthoglideApp, SummarySink};
use crate::physics::sampling::Detail;

/// The page's canvas, which eframe draws into.
pub(crate) const CANVAS_ID: &str = "orthoglide_canvas";

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// Puts text into the page's status element and makes it visible.
fn show_status(text: &str, is_error: bool) {
    let Some(element) = document().and_then(|d| d.get_element_by_id("status")) else {
        return;
    };
    element.set_text_content(Some(text));
    let _ = element.set_attribute("class", if is_error { "error" } else { "" });
    if let Some(canvas) = document().and_then(|d| d.get_element_by_id(CANVAS_ID))
        && is_error
    {
        let _ = canvas.set_attribute("style", "opacity: 0.25");
    }
}

fn hide_status() {
    if let Some(element) = document().and_then(|d| d.get_element_by_id("status")) {
        let _ = element.set_attribute("class", "hidden");
    }
}

/// Chains after eframe's own hook (which logs to the console) and puts the panic on the page.
fn install_panic_display() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        previous(info);
        show_status(
            &format!("The app stopped: {info}. Reload the page to start again."),
            true,
        );
    }));
}

/// `?backend=webgl` or `?backend=webgpu` asks for one; by default WebGPU where the browser has
/// it. A build holds only the backends its features name (web/build.sh makes one with each):
/// asked for one it lacks, it takes what it has.
fn backends(query: &str) -> wgpu::Backends {
    let mut built = wgpu::Backends::empty();
    if cfg!(feature = "webgpu") {
        built |= wgpu::Backends::BROWSER_WEBGPU;
    }
    if cfg!(feature = "webgl") {
        built |= wgpu::Backends::GL;
    }
    let value = query
        .trim_start_matches('?')
        .split('&')
        .find_map(|pair| pair.strip_prefix("backend="));
    let asked = match value {
        Some("webgl") | Some("webgl2") => wgpu::Backends::GL,
        Some("webgpu") => wgpu::Backends::BROWSER_WEBGPU,
        _ => built,
    };
    if asked.intersects(built) {
        asked & built
    } else {
        built
    }
}

#[cfg(not(any(feature = "webgl", feature = "webgpu")))]
compile_error!("the browser build needs a backend: the `webgl` or the `webgpu` feature");

fn expose_summary(sink: SummarySink) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let api = js_sys::Object::new();
    let summary = Closure::<dyn Fn() -> JsValue>::new(move || {
        js_sys::JSON::parse(&sink.borrow()).unwrap_or(JsValue::NULL)
    });
    js_sys::Reflect::set(&api, &"summary".into(), summary.as_ref())?;
    // The page lives as long as the app: the closures are never freed.
    summary.forget();
    // Lets the end-to-end test check that a panic reaches the page instead of freezing it.
    let panic = Closure::<dyn Fn()>::new(|| {
        panic!("panic requested through window.orthoglide.panicForTests()")
    });
    js_sys::Reflect::set(&api, &"panicForTests".into(), panic.as_ref())?;
    panic.forget();
    // The soak test watches the wasm memory: it must stop growing once warm.
    let memory = Closure::<dyn Fn() -> JsValue>::new(|| {
        wasm_bindgen::memory()
            .dyn_into::<js_sys::WebAssembly::Memory>()
            .map(|memory| {
                let buffer: js_sys::ArrayBuffer = memory.buffer().unchecked_into();
                JsValue::from(buffer.byte_length())
            })
            .unwrap_or(JsValue::NULL)
    });
    js_sys::Reflect::set(&api, &"wasmMemoryBytes".into(), memory.as_ref())?;
    memory.forget();
    // And the bytes the app holds in it, which a leak makes grow whatever the allocator's slack.
    let live = Closure::<dyn Fn() -> JsValue>::new(|| JsValue::from(crate::heap::live_bytes()));
    js_sys::Reflect::set(&api, &"heapLiveBytes".into(), live.as_ref())?;
    live.forget();
    // The end-to-end run measures the map's cost in this very browser: the paper's motion from
    // home to every target of an N x N xy slice, both paper cases, `samples` samples each.
    for (name, detail) in [
        ("timeMap", Detail::Loads),
        // The Map tab's actuator power colours, which stream the full samples.
        ("timeMapWithActuators", Detail::Full),
    ] {
        let time_map =
            Closure::<dyn Fn(u32, u32) -> JsValue>::new(move |resolution: u32, samples: u32| {
                time_paper_map(resolution as usize, samples as usize, detail)
                    .map_or(JsValue::NULL, JsValue::from)
            });
        js_sys::Reflect::set(&api, &name.into(), time_map.as_ref())?;
        time_map.forget();
    }
    js_sys::Reflect::set(&window, &"orthoglide".into(), &api)?;
    Ok(())
}

/// Milliseconds for one map of the paper's robot and cases, with the figures `detail` asks
/// for; `None` if it was refused.
fn time_paper_map(resolution: usize, samples: usize, detail: Detail) -> Option<f64> {
    use crate::physics::map::{MapSpec, Plane, map_plane_with};
    use crate::physics::{CaseSpec, MotionRequest, RobotParams};
    let params = RobotParams::default();
    let request = MotionRequest {
        samples,
        ..MotionRequest::paper()
    };
    let spec = MapSpec {
        plane: Plane::Xy,
        at_m: 0.0,
        extent_m: 0.12,
        resolution,
    };
    let performance = web_sys::window()?.performance()?;
    let started = performance.now();
    map_plane_with(&params, &params, &request, &CaseSpec::PAPER, &spec, detail).ok()?;
    Some(performance.now() - started)
}

/// Starts the app on the page's canvas (called once by the entry point).
pub fn start() {
    crate::app::platform::mark_entry();
    crate::heap::reserve();
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let runner = eframe::WebRunner::new();
    install_panic_display();
    let sink: SummarySink = Rc::new(RefCell::new("null".to_string()));
    if let Err(err) = expose_summary(sink.clone()) {
        show_status(
            &format!("could not expose window.orthoglide: {err:?}"),
            true,
        );
    }
    let query = crate::app::platform::initial_query();
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.instance_descriptor.backends = backends(&query);
    let options = eframe::WebOptions {
        wgpu_options: egui_wgpu::WgpuConfiguration {
            wgpu_setup: setup.into(),
            ..Default::default()
        },
        ..Default::default()
    };
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = document()
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_status("the page has no canvas to draw on", true);
            return;
        };
        let result = runner
            .start(
                canvas,
                options,
                Box::new(move |cc| Ok(Box::new(OrthoglideApp::new(cc, &query, Some(sink))))),
            )
            .await;
        match result {
            Ok(()) => hide_status(),
            Err(err) => show_status(&format!("The app could not start: {err:?}"), true),
        }
    });
}
