//! The browser's side: downloads through a Blob, the address bar, the Fullscreen API.

use wasm_bindgen::JsCast;

mod page_pixels;
mod recorder;
pub use page_pixels::{
    draw_page_at, draw_page_at_screen, keep_page_at_its_ratio, page_at_fewer_pixels,
};
pub use recorder::Recorder;

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// The page's state: its query string, or (in the offline file, where the state lives in the
/// fragment) its fragment as a query.
pub fn initial_query() -> String {
    let location = window().map(|w| w.location());
    let search = location
        .as_ref()
        .and_then(|l| l.search().ok())
        .unwrap_or_default();
    let hash = location
        .as_ref()
        .and_then(|l| l.hash().ok())
        .unwrap_or_default();
    match hash.strip_prefix('#') {
        Some(fragment) if !fragment.is_empty() => format!("{search}&{fragment}"),
        _ => search,
    }
}

/// A page opened from disk: its address cannot take a new query, so the state goes into the
/// fragment.
fn from_disk() -> bool {
    window()
        .and_then(|w| w.location().protocol().ok())
        .is_some_and(|protocol| protocol == "file:")
}

/// The page's own address without its query or fragment (works for `file:` pages too, whose
/// origin is opaque).
fn base() -> String {
    let href = window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    href.split(['?', '#'])
        .next()
        .unwrap_or_default()
        .to_string()
}

/// A link that opens this state: the page's own address with the query.
pub fn share_link(query: &str) -> String {
    if from_disk() {
        format!("{}#{query}", base())
    } else {
        format!("{}?{query}", base())
    }
}

/// Keeps the address bar in step with the state, without adding history entries.
pub fn replace_query(query: &str) {
    if let Some(history) = window().and_then(|w| w.history().ok()) {
        let address = if from_disk() {
            format!("#{query}")
        } else {
            format!("?{query}")
        };
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&address));
    }
}

/// Full screen for presentation mode, through the page's Fullscreen API.
pub fn set_fullscreen(_ctx: &egui::Context, on: bool) {
    let Some(document) = window().and_then(|w| w.document()) else {
        return;
    };
    if on {
        if let Some(element) = document.document_element() {
            let _ = element.request_fullscreen();
        }
    } else if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    }
}

thread_local! {
    /// Whether the page was full screen at the last `fullscreen_left`.
    static WAS_FULLSCREEN: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Whether the page left full screen since the last call. A browser keeps Esc for itself while
/// a page is full screen, so the app never sees the key that was meant to leave presentation.
pub fn fullscreen_left() -> bool {
    let now = window()
        .and_then(|w| w.document())
        .is_some_and(|d| d.fullscreen_element().is_some());
    WAS_FULLSCREEN.with(|was| was.replace(now) && !now)
}

/// Whether the page is on screen: a hidden tab draws about once a second, whatever the machine.
pub fn page_visible() -> bool {
    window()
        .and_then(|w| w.document())
        .is_some_and(|d| !d.hidden())
}

/// Saves bytes for the user as a browser download.
pub fn download(file_name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    let fail = |what: &str| format!("download of {file_name} failed: {what}");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("blob"))?;
    download_blob(file_name, &blob)
}

/// Saves a blob for the user as a browser download.
fn download_blob(file_name: &str, blob: &web_sys::Blob) -> Result<String, String> {
    let fail = |what: &str| format!("download of {file_name} failed: {what}");
    let document = window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no document"))?;
    let url = web_sys::Url::create_object_url_with_blob(blob).map_err(|_| fail("object URL"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("element"))?
        .dyn_into()
        .map_err(|_| fail("anchor"))?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(format!("downloaded {file_name}"))
}

/// Milliseconds since the page started loading (the browser's `performance.now()`).
pub fn page_time_ms() -> Option<f64> {
    window().and_then(|w| w.performance()).map(|p| p.now())
}

thread_local! {
    /// `page_time_ms` when the wasm's entry point ran.
    static ENTRY_MS: std::cell::Cell<Option<f64>> = const { std::cell::Cell::new(None) };
}

/// Notes the time the wasm's entry point ran (called once, first thing, by `web::start`).
pub fn mark_entry() {
    ENTRY_MS.with(|entry| entry.set(page_time_ms()));
}

/// `page_time_ms` when the wasm's entry point ran, if it has.
pub fn entry_time_ms() -> Option<f64> {
    ENTRY_MS.with(std::cell::Cell::get)
}

/// Tells the page that the first frame is out (`orthoglide-first-frame` on `window`): the page
/// holds back work that would compete with the start-up, such as the service worker's download
/// of the whole site.
pub fn first_frame_done() {
    let event = web_sys::Event::new("orthoglide-first-frame");
    if let (Some(window), Ok(event)) = (window(), event) {
        let _ = window.dispatch_event(&event);
    }
}

/// Tells screen readers the state through the page's polite live region.
pub fn announce(text: &str) {
    if let Some(region) = window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("announcer"))
    {
        region.set_text_content(Some(text));
    }
}
