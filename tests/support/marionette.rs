//! Firefox ESR driven through Marionette, the remote protocol built into Firefox: the same
//! WebDriver commands as geckodriver would send it, without building geckodriver (2 min of a
//! cold test run on two cores).
//!
//! The wire format: each message is its JSON's length in bytes, a colon and the JSON. A command
//! is `[0, id, name, parameters]`, its answer `[1, id, error or null, result]`.

use std::cell::RefCell;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use super::webdriver::Session;

/// The preferences of the profile Firefox starts with. Marionette itself adds the ones that keep
/// Firefox quiet under automation.
const PREFERENCES: &str = r#"
user_pref("marionette.port", 0);
user_pref("browser.shell.checkDefaultBrowser", false);
user_pref("browser.startup.page", 0);
user_pref("datareporting.policy.dataSubmissionEnabled", false);
user_pref("app.update.disabledForTesting", true);
// Mesa's llvmpipe is a software GL that Firefox would otherwise refuse.
user_pref("webgl.force-enabled", true);
user_pref("webgl.disable-fail-if-major-performance-caveat", true);
"#;

/// A Firefox ESR window on an X display and its Marionette connection, closed on drop.
pub struct Firefox {
    process: Child,
    connection: RefCell<Connection>,
}

struct Connection {
    reader: BufReader<TcpStream>,
    writer: TcpStream,
    next_id: u64,
}

impl Firefox {
    /// Firefox ESR in a window of `display` (e.g. `:99`; headless Firefox has no WebGL here),
    /// with a fresh profile in `profile`, and a Marionette session on it.
    pub fn start(display: &str, profile: &Path) -> Self {
        Self::start_at_scale(display, profile, 1.0)
    }

    /// The same, on a screen of `scale` device pixels per CSS pixel (Firefox's own
    /// `layout.css.devPixelsPerPx`: a dense screen on a plain virtual display).
    pub fn start_at_scale(display: &str, profile: &Path, scale: f64) -> Self {
        let preferences = if scale == 1.0 {
            PREFERENCES.to_owned()
        } else {
            format!("{PREFERENCES}user_pref(\"layout.css.devPixelsPerPx\", \"{scale:.1}\");\n")
        };
        std::fs::write(profile.join("user.js"), preferences).expect("the profile's user.js");
        let process = Command::new("firefox-esr")
            .args([
                "--marionette",
                "--no-remote",
                "--width=1400",
                "--height=900",
            ])
            .arg("--profile")
            .arg(profile)
            .arg("about:blank")
            .env("DISPLAY", display)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|err| panic!("firefox-esr (Debian package firefox-esr) runs: {err}"));
        let stream = connect(&profile.join("MarionetteActivePort"));
        let mut reader = BufReader::new(stream.try_clone().expect("a second handle on the socket"));
        // Marionette greets first: {"applicationType": "gecko", "marionetteProtocol": 3}.
        let hello = read_message(&mut reader);
        assert_eq!(
            hello["marionetteProtocol"], 3,
            "Marionette greeted with {hello}"
        );
        let firefox = Self {
            process,
            connection: RefCell::new(Connection {
                reader,
                writer: stream,
                next_id: 0,
            }),
        };
        firefox.command("WebDriver:NewSession", json!({}));
        firefox
    }

    /// The session that drives this Firefox.
    pub fn session(&self) -> Session<'_> {
        Session::over_marionette(self)
    }

    /// Sends the command `name` with `parameters` and returns its result's value.
    pub(super) fn command(&self, name: &str, parameters: Value) -> Value {
        let mut connection = self.connection.borrow_mut();
        connection.next_id += 1;
        let id = connection.next_id;
        let message = json!([0, id, name, parameters]).to_string();
        write!(connection.writer, "{}:{message}", message.len())
            .unwrap_or_else(|err| panic!("Marionette {name}: {err}"));
        let answer = read_message(&mut connection.reader);
        assert_eq!(
            answer[1], id,
            "Marionette answered another command: {answer}"
        );
        if !answer[2].is_null() {
            panic!(
                "Marionette {name}: {}: {}",
                answer[2]["error"], answer[2]["message"]
            );
        }
        // Commands that return something return {"value": ..}, the others {} or null.
        answer[3].get("value").cloned().unwrap_or(Value::Null)
    }
}

impl Drop for Firefox {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

/// Connects to the port Firefox writes into its profile once Marionette listens (port 0 in the
/// preferences lets Firefox pick a free one).
fn connect(port_file: &Path) -> TcpStream {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let port = std::fs::read_to_string(port_file)
            .ok()
            .and_then(|text| text.trim().parse::<u16>().ok());
        if let Some(stream) = port.and_then(|port| TcpStream::connect(("127.0.0.1", port)).ok()) {
            stream
                .set_read_timeout(Some(Duration::from_secs(120)))
                .expect("a read timeout");
            return stream;
        }
        assert!(
            Instant::now() < deadline,
            "Firefox did not start Marionette: no port in {}",
            port_file.display()
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// One `length:json` message.
fn read_message(reader: &mut BufReader<TcpStream>) -> Value {
    let mut length = Vec::new();
    reader
        .read_until(b':', &mut length)
        .expect("a Marionette message's length");
    let length: usize = std::str::from_utf8(&length)
        .ok()
        .and_then(|text| text.trim_end_matches(':').parse().ok())
        .unwrap_or_else(|| panic!("a Marionette message's length, not {length:?}"));
    let mut body = vec![0; length];
    reader
        .read_exact(&mut body)
        .expect("a whole Marionette message");
    serde_json::from_slice(&body).expect("Marionette messages are JSON")
}
