//! Recording the page's canvas as WebM with the browser's MediaRecorder.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

thread_local! {
    /// The latest recording's recorder, for `canvas_recording`.
    static LATEST: std::cell::RefCell<Option<web_sys::MediaRecorder>> =
        const { std::cell::RefCell::new(None) };
}

/// Whether the canvas is being recorded now, by the browser's own state of the recorder: a
/// change of the page's pixels scheduled before a recording began must not resize it halfway.
pub(super) fn canvas_recording() -> bool {
    LATEST.with(|latest| {
        latest
            .borrow()
            .as_ref()
            .is_some_and(|recorder| recorder.state() != web_sys::RecordingState::Inactive)
    })
}

/// A recording in progress; `stop` ends it and the browser downloads the file.
pub struct Recorder {
    recorder: web_sys::MediaRecorder,
    /// Set when the browser reports that recording has begun, which on a loaded machine can
    /// be seconds after `start`: the recorded loops are counted from then.
    started: std::rc::Rc<std::cell::Cell<bool>>,
}

/// The WebM flavours to try, in order. VP8 first: a machine without a GPU encodes it in
/// software fast enough to keep up with the frames, where VP9 can fall behind and lose them.
const MIME_TYPES: [&str; 3] = [
    "video/webm;codecs=vp8",
    "video/webm;codecs=vp9",
    "video/webm",
];

/// The recorder hands over what it has encoded this often, so that stopping loses little.
const TIME_SLICE_MS: i32 = 250;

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
        let this = recorder.clone();
        // Called once, after `stop` has returned and the Rust side has moved on; it frees
        // itself, and the collector with it: the last chunk arrives before the stop event.
        let save = Closure::once_into_js(move || {
            this.set_ondataavailable(None);
            drop(collect);
            let options = web_sys::BlobPropertyBag::new();
            options.set_type("video/webm");
            if let Ok(blob) = web_sys::Blob::new_with_blob_sequence_and_options(&chunks, &options) {
                let _ = super::download_blob(&name, &blob);
            }
        });
        recorder.set_onstop(Some(save.unchecked_ref()));
        let started = std::rc::Rc::new(std::cell::Cell::new(false));
        let mark = {
            let started = started.clone();
            Closure::once_into_js(move || started.set(true))
        };
        recorder.set_onstart(Some(mark.unchecked_ref()));
        recorder
            .start_with_time_slice(TIME_SLICE_MS)
            .map_err(|_| "the recording did not start")?;
        LATEST.with(|latest| *latest.borrow_mut() = Some(recorder.clone()));
        Ok(Self { recorder, started })
    }

    /// Whether the browser has begun recording.
    pub fn has_started(&self) -> bool {
        self.started.get()
    }

    /// Ends the recording; the file is downloaded once the browser has encoded the last frame.
    pub fn stop(self) {
        let _ = self.recorder.stop();
    }
}
