//! The browser's side: downloads through a Blob, the address bar, the Fullscreen API.

use wasm_bindgen::JsCast;

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// The page's query string (with `?`).
pub fn initial_query() -> String {
    window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default()
}

fn base() -> String {
    window()
        .and_then(|w| {
            let location = w.location();
            Some(format!(
                "{}{}",
                location.origin().ok()?,
                location.pathname().ok()?
            ))
        })
        .unwrap_or_default()
}

/// A link that opens this state: the page's own address with the query.
pub fn share_link(query: &str) -> String {
    format!("{}?{query}", base())
}

/// Keeps the address bar in step with the state, without adding history entries.
pub fn replace_query(query: &str) {
    if let Some(history) = window().and_then(|w| w.history().ok()) {
        let _ = history.replace_state_with_url(
            &wasm_bindgen::JsValue::NULL,
            "",
            Some(&format!("?{query}")),
        );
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

/// Saves bytes for the user as a browser download.
pub fn download(file_name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    let fail = |what: &str| format!("download of {file_name} failed: {what}");
    let document = window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no document"))?;
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("object URL"))?;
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

/// Tells screen readers the state through the page's polite live region.
pub fn announce(text: &str) {
    if let Some(region) = window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("announcer"))
    {
        region.set_text_content(Some(text));
    }
}
