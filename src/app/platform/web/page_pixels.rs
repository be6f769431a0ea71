//! The page drawn at fewer pixels than the screen has, and at the screen's again: what
//! `quality::page_pixels` decides, done to the page that eframe draws.

use std::cell::RefCell;

use js_sys::{Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use super::recorder::canvas_recording;
use super::{page_visible, window};

/// What the first switch replaced, kept for the way back: each property's own descriptor as
/// the browser defined it, or `undefined` where it had none of its own.
#[derive(Clone)]
struct ScreenPixels {
    /// `window.devicePixelRatio`.
    ratio: JsValue,
    /// `ResizeObserverEntry.prototype.devicePixelContentBoxSize`.
    content_box: JsValue,
}

thread_local! {
    static SCREEN_PIXELS: RefCell<Option<ScreenPixels>> = const { RefCell::new(None) };
}

/// The property eframe reads egui's scale from.
const RATIO_NAME: &str = "devicePixelRatio";
/// The resize observer's box in device pixels, which eframe sizes the canvas by where it has it.
const CONTENT_BOX_NAME: &str = "devicePixelContentBoxSize";

/// Whether the page is drawn at the ratio `draw_page_at` set, rather than the screen's: the
/// window's `devicePixelRatio` is then a plain value of the page's own, where the browser's is
/// a getter (or, in a browser that keeps it elsewhere, none at all).
pub fn page_at_fewer_pixels() -> bool {
    let Some(window) = window() else {
        return false;
    };
    SCREEN_PIXELS.with(|screen| screen.borrow().is_some())
        && Reflect::has(
            &Object::get_own_property_descriptor(window.as_ref(), &RATIO_NAME.into()),
            &"value".into(),
        ) == Ok(true)
}

/// From the next frame on, draws the page at `px_per_css_px` device pixels per CSS pixel, fewer
/// than the screen has (`quality::page_pixels` says when). It runs after this frame is painted,
/// since a frame laid out at one scale and painted at another would show the page at twice its
/// size for a frame, and not if the page is hidden or recording by then;
/// `page_at_fewer_pixels` tells whether it came off.
pub fn draw_page_at(ctx: &egui::Context, px_per_css_px: f32) {
    after_this_frame(ctx, move || {
        if page_visible()
            && !canvas_recording()
            && let Err(what) = switch_page_pixels(f64::from(px_per_css_px))
        {
            log::warn!("the page keeps the screen's pixels: {what}");
        }
    });
}

/// Draws the page at the screen's own pixels again from the next frame on, after `draw_page_at`:
/// the screen's `devicePixelRatio` back, and the canvas at it.
pub fn draw_page_at_screen(ctx: &egui::Context) {
    after_this_frame(ctx, || {
        if page_visible()
            && !canvas_recording()
            && let Err(what) = restore_page_pixels()
        {
            log::warn!("the page keeps its fewer pixels: {what}");
        }
    });
}

/// While the page is at fewer pixels, puts the canvas back at the `devicePixelRatio` set here
/// if something resized it: eframe's handler of a change of screen density scales the canvas
/// by the new ratio over the one at start-up, and after a switch it reads the ratio set here,
/// so moving the window to another screen would halve the canvas where no resize follows.
pub fn keep_page_at_its_ratio(ctx: &egui::Context) {
    let (Some(canvas), Some(ratio)) = (page_canvas(), window().map(|w| w.device_pixel_ratio()))
    else {
        return;
    };
    if canvas_size_at(&canvas, ratio) != (canvas.width(), canvas.height()) {
        after_this_frame(ctx, move || {
            let (width, height) = canvas_size_at(&canvas, ratio);
            canvas.set_width(width);
            canvas.set_height(height);
        });
    }
}

/// Runs `work` once this frame is painted, then asks for a frame.
fn after_this_frame(ctx: &egui::Context, work: impl FnOnce() + 'static) {
    let Some(window) = window() else {
        return;
    };
    let ctx = ctx.clone();
    let callback = wasm_bindgen::closure::Closure::once_into_js(move || {
        work();
        ctx.request_repaint();
    });
    if window
        .set_timeout_with_callback(callback.unchecked_ref())
        .is_err()
    {
        log::warn!("no timer for a change of the page's pixels");
    }
}

fn page_canvas() -> Option<web_sys::HtmlCanvasElement> {
    window()?
        .document()?
        .get_element_by_id(crate::web::CANVAS_ID)?
        .dyn_into()
        .ok()
}

/// The drawing buffer's size for `ratio` device pixels per CSS pixel of the canvas's box, from
/// the box's fractional size: a box 815.5 CSS pixels tall is 816 at one pixel per CSS pixel, as
/// eframe rounds it, and 1631 at two, as the browser's device-pixel box has it (from the whole
/// CSS pixels, 1632: egui then saw a screen half a point taller than it was).
fn canvas_size_at(canvas: &web_sys::HtmlCanvasElement, ratio: f64) -> (u32, u32) {
    let css_box = canvas.get_bounding_client_rect();
    let device_px = |css_px: f64| (css_px * ratio).round().max(0.0) as u32;
    (device_px(css_box.width()), device_px(css_box.height()))
}

/// `ResizeObserverEntry.prototype`, where the device-pixel box is defined.
fn resize_entry_prototype(window: &web_sys::Window) -> Result<Object, &'static str> {
    Reflect::get(window.as_ref(), &"ResizeObserverEntry".into())
        .and_then(|entry| Reflect::get(&entry, &"prototype".into()))
        .ok()
        .and_then(|prototype| prototype.dyn_into::<Object>().ok())
        .ok_or("no ResizeObserverEntry")
}

/// eframe takes egui's scale from `window.devicePixelRatio` and the canvas's size from the
/// device-pixel box the browser's resize observer reports, or, where a browser reports none,
/// from the CSS box times `devicePixelRatio`; it reads the pointer in CSS pixels. With the
/// ratio set to `ratio` and the device-pixel box gone, the canvas, egui's scale and the pointer
/// agree at `ratio`, and the layout in CSS pixels stays as it is. Each step is checked before
/// the next, so a failure leaves the page as it was (at worst without the device-pixel box,
/// whose fallback gives the same canvas at the screen's own ratio, to a pixel).
fn switch_page_pixels(ratio: f64) -> Result<(), &'static str> {
    let window = window().ok_or("no window")?;
    let canvas = page_canvas().ok_or("no canvas")?;
    let window_object: &Object = window.as_ref();
    let prototype = resize_entry_prototype(&window)?;
    SCREEN_PIXELS.with(|screen| {
        screen.borrow_mut().get_or_insert_with(|| ScreenPixels {
            ratio: Object::get_own_property_descriptor(window_object, &RATIO_NAME.into()),
            content_box: Object::get_own_property_descriptor(&prototype, &CONTENT_BOX_NAME.into()),
        });
    });
    let box_name = JsValue::from_str(CONTENT_BOX_NAME);
    let _ = Reflect::delete_property(&prototype, &box_name);
    if Reflect::has(&prototype, &box_name) != Ok(false) {
        return Err("the resize observer's device-pixel box stays");
    }
    let descriptor = Object::new();
    let described = Reflect::set(&descriptor, &"value".into(), &ratio.into())
        .and_then(|_| Reflect::set(&descriptor, &"configurable".into(), &true.into()));
    if described != Ok(true)
        || Reflect::define_property(window_object, &RATIO_NAME.into(), &descriptor) != Ok(true)
    {
        return Err("devicePixelRatio cannot be set");
    }
    let (width, height) = canvas_size_at(&canvas, ratio);
    canvas.set_width(width);
    canvas.set_height(height);
    Ok(())
}

/// Defines `name` on `object` as `original` describes it, or removes the one set here where
/// the object had none of its own. Whether it came off.
fn put_back(object: &Object, name: &str, original: &JsValue) -> bool {
    match original.dyn_ref::<Object>() {
        Some(descriptor) => Reflect::define_property(object, &name.into(), descriptor) == Ok(true),
        None => Reflect::delete_property(object, &name.into()) == Ok(true),
    }
}

/// Puts back what `switch_page_pixels` replaced, the browser's own `window.devicePixelRatio`
/// and the resize observer's device-pixel box, and the canvas at the ratio the browser gives.
/// (Sized here from the CSS box, the canvas may differ from the device-pixel box by a pixel at
/// a ratio such as 1.5; eframe's next resize sizes it by that box again.)
fn restore_page_pixels() -> Result<(), &'static str> {
    let window = window().ok_or("no window")?;
    let canvas = page_canvas().ok_or("no canvas")?;
    let prototype = resize_entry_prototype(&window)?;
    let original = SCREEN_PIXELS
        .with(|screen| screen.borrow().clone())
        .ok_or("the page never switched")?;
    if !put_back(window.as_ref(), RATIO_NAME, &original.ratio) {
        return Err("the screen's devicePixelRatio cannot be put back");
    }
    let ratio = window.device_pixel_ratio();
    if !ratio.is_finite() || ratio <= 0.0 {
        return Err("the screen's devicePixelRatio is not a ratio");
    }
    if !put_back(&prototype, CONTENT_BOX_NAME, &original.content_box) {
        log::warn!("the resize observer's device-pixel box stays gone");
    }
    let (width, height) = canvas_size_at(&canvas, ratio);
    canvas.set_width(width);
    canvas.set_height(height);
    Ok(())
}
