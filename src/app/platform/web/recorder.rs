//! Recording the page's canvas as WebM with the browser's MediaRecorder.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

/// A recording in progress; `stop` ends it and the browser downloads the file.
pub struct Recorder {
    recorder: web_sys::MediaRecorder,
}

/// The WebM flavours to try, best first; the browser picks what it can encode.
const MIME_TYPES: [&str; 3] = [
    "video/webm;codecs=vp9",
    "video/webm;codecs=vp8",
    "video/webm",
];

impl Recorder {
    /// Starts recording the app's canvas at 30 frames per second; `file_name` is what the
    /// download will be called.
    pub fn start(file_name: &str) -> Result<Self, String> {
        let canvas: web_sys::HtmlCanvasElement = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.query_selector("canvas").ok().flatten())
            .and_then(|e| e.dyn_into().ok())
            .ok_or("no canvas to record")?;
        let stream = canvas
            .capture_stream_with_frame_request_rate(30.0)
            .map_err(|_| "this browser cannot capture the canvas")?;
        let mime = MIME_TYPES
            .into_iter()
            .find(|m| web_sys::MediaRecorder::is_type_supported(m))
            .ok_or("this browser records no WebM")?;
        let options = web_sys::MediaRecorderOptions::new();
        options.set_mime_type(mime);
        let recorder = web_sys::MediaRecorder::new_with_media_stream_and_media_recorder_options(
            &stream, &options,
        )
        .map_err(|_| "the browser refused to record")?;
        let chunks = js_sys::Array::new();
        let collect = {
            let chunks = chunks.clone();
            Closure::<dyn FnMut(web_sys::BlobEvent)>::new(move |event: web_sys::BlobEvent| {
                if let Some(data) = event.data() {
                    chunks.push(&data);
                }
            })
        };
        recorder.set_ondataavailable(Some(collect.as_ref().unchecked_ref()));
        let name = file_name.to_string();
        let save = Closure::<dyn FnMut()>::new(move || {
            let options = web_sys::BlobPropertyBag::new();
            options.set_type("video/webm");
            if let Ok(blob) = web_sys::Blob::new_with_blob_sequence_and_options(&chunks, &options) {
                let _ = super::download_blob(&name, &blob);
            }
        });
        recorder.set_onstop(Some(save.as_ref().unchecked_ref()));
        // The recorder calls them after `stop` returns, when the Rust side has moved on: they
        // live as long as the page (two small closures per recording).
        collect.forget();
        save.forget();
        recorder
            .start()
            .map_err(|_| "the recording did not start")?;
        Ok(Self { recorder })
    }

    /// Ends the recording; the file is downloaded once the browser has encoded the last frame.
    pub fn stop(self) {
        let _ = self.recorder.stop();
    }
}
