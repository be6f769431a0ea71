//! A minimal W3C WebDriver client, enough to drive Chromium through chromedriver (plain HTTP) and
//! Firefox through its own Marionette socket (`support::marionette`).

use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use super::marionette::Firefox;

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(Duration::from_secs(120)))
        .build()
        .into()
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .and_then(|listener| listener.local_addr())
        .map(|address| address.port())
        .expect("a free port")
}

/// A running chromedriver, stopped on drop.
pub struct Driver {
    process: Child,
    base: String,
    agent: ureq::Agent,
}

impl Driver {
    /// chromedriver, for `session`.
    pub fn start() -> Self {
        let port = free_port();
        let mut command = Command::new("chromedriver");
        command.arg(format!("--port={port}"));
        Self::launch(
            command,
            port,
            "chromedriver (Debian package chromium-driver)",
        )
    }

    fn launch(mut command: Command, port: u16, what: &str) -> Self {
        let process = command
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|err| panic!("{what} runs: {err}"));
        let driver = Self {
            process,
            base: format!("http://127.0.0.1:{port}"),
            agent: agent(),
        };
        let deadline = Instant::now() + Duration::from_secs(30);
        while Instant::now() < deadline {
            let ready = driver
                .agent
                .get(&format!("{}/status", driver.base))
                .call()
                .ok()
                .and_then(|mut r| r.body_mut().read_json::<Value>().ok())
                .is_some_and(|v| v["value"]["ready"] == true);
            if ready {
                return driver;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        panic!("{what} did not become ready");
    }

    fn new_session(&self, capabilities: &Value) -> Session<'_> {
        let response = self.post_json(&format!("{}/session", self.base), capabilities);
        let id = response["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {response}"))
            .to_string();
        Session {
            link: Link::WebDriver {
                driver: self,
                url: format!("{}/session/{id}", self.base),
            },
        }
    }

    /// A headless Chromium with the given extra flags and a fresh profile.
    pub fn session(&self, flags: &[&str], profile: &std::path::Path) -> Session<'_> {
        let mut args: Vec<String> = [
            "--headless",
            "--no-sandbox",
            "--disable-background-networking",
            "--disable-component-update",
            "--no-first-run",
            "--window-size=1400,900",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        args.extend(flags.iter().map(|s| s.to_string()));
        args.push(format!("--user-data-dir={}", profile.display()));
        let capabilities = json!({
            "capabilities": {
                "alwaysMatch": {
                    "browserName": "chrome",
                    "goog:chromeOptions": {"binary": "/usr/bin/chromium", "args": args},
                    "goog:loggingPrefs": {"browser": "ALL"},
                }
            }
        });
        self.new_session(&capabilities)
    }

    fn post_json(&self, url: &str, body: &Value) -> Value {
        self.agent
            .post(url)
            .send_json(body)
            .and_then(|mut r| r.body_mut().read_json::<Value>())
            .unwrap_or_else(|err| panic!("POST {url}: {err}"))
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

/// One browser session, closed on drop.
pub struct Session<'a> {
    link: Link<'a>,
}

/// How a session's commands reach the browser.
enum Link<'a> {
    /// chromedriver's endpoint for the session, `{base}/session/{id}`.
    WebDriver { driver: &'a Driver, url: String },
    /// Firefox's Marionette socket, which takes the same commands under other names.
    Marionette(&'a Firefox),
}

impl<'a> Session<'a> {
    pub(super) fn over_marionette(firefox: &'a Firefox) -> Self {
        Self {
            link: Link::Marionette(firefox),
        }
    }

    /// Runs the WebDriver command at `path` (relative to the session) and returns its value.
    fn command(&self, path: &str, body: Value) -> Value {
        match &self.link {
            Link::WebDriver { driver, url } => {
                let response = driver.post_json(&format!("{url}/{path}"), &body);
                if let Some(error) = response["value"].get("error") {
                    panic!(
                        "WebDriver {path}: {error}: {}",
                        response["value"]["message"]
                    );
                }
                response["value"].clone()
            }
            Link::Marionette(firefox) => firefox.command(marionette_name(path), body),
        }
    }

    /// chromedriver's own endpoints, which Firefox has no counterpart of here.
    fn chromedriver(&self, what: &str) -> (&'a Driver, &str) {
        match &self.link {
            Link::WebDriver { driver, url } => (driver, url),
            Link::Marionette(_) => panic!("{what} is written for chromedriver only"),
        }
    }

    /// Runs `source` in every page this session opens from now on, before the page's own
    /// scripts (Chromium only: a DevTools command through chromedriver).
    pub fn run_before_each_page(&self, source: &str) {
        self.command(
            "goog/cdp/execute",
            json!({"cmd": "Page.addScriptToEvaluateOnNewDocument", "params": {"source": source}}),
        );
    }

    pub fn navigate(&self, url: &str) {
        self.command("url", json!({ "url": url }));
    }

    /// Runs `script` (a function body) and returns its value.
    pub fn execute(&self, script: &str) -> Value {
        self.command("execute/sync", json!({ "script": script, "args": [] }))
    }

    /// Runs `script` (a function body) that hands its value to the callback it gets as its last
    /// argument, and returns that value: a wait inside the page, without a command per poll.
    pub fn execute_async(&self, script: &str) -> Value {
        self.command("execute/async", json!({ "script": script, "args": [] }))
    }

    /// Polls `script` until it returns something other than null/false, or panics after `timeout`.
    pub fn wait_for(&self, script: &str, timeout: Duration) -> Value {
        let deadline = Instant::now() + timeout;
        loop {
            let value = self.execute(script);
            if !value.is_null() && value != false {
                return value;
            }
            if Instant::now() > deadline {
                panic!("timed out waiting for: {script}");
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// A PNG of the viewport.
    pub fn screenshot(&self) -> Vec<u8> {
        self.try_screenshot()
            .unwrap_or_else(|refusal| panic!("a screenshot, not {refusal}"))
    }

    /// A PNG of the viewport, or what the browser said instead (chromedriver gives up after
    /// 10 s without a frame from the page, as a very slow software renderer can take).
    pub fn try_screenshot(&self) -> Result<Vec<u8>, Value> {
        let encoded = match &self.link {
            Link::WebDriver { driver, url } => driver
                .agent
                .get(&format!("{url}/screenshot"))
                .call()
                .and_then(|mut r| r.body_mut().read_json::<Value>())
                .expect("an answer to a screenshot")["value"]
                .clone(),
            // The same picture under Marionette's name: the page's viewport, not the window.
            Link::Marionette(firefox) => firefox.command(
                "WebDriver:TakeScreenshot",
                json!({"full": false, "hash": false, "scroll": false}),
            ),
        };
        use base64::Engine;
        let text = encoded.as_str().ok_or_else(|| encoded.clone())?;
        Ok(base64::engine::general_purpose::STANDARD
            .decode(text)
            .expect("valid base64"))
    }

    /// Presses the primary button at `from`, moves through `steps` to `to`, releases (CSS px).
    pub fn drag(&self, from: [f64; 2], to: [f64; 2], steps: usize) {
        // When the page saw the release, by its own clock (`released_at_ms`).
        self.execute(
            "window.releasedAtMs = null; \
             window.addEventListener('pointerup', () => { window.releasedAtMs = performance.now(); }, \
               { capture: true, once: true }); \
             return true;",
        );
        let mut actions = vec![
            json!({"type": "pointerMove", "duration": 0, "x": from[0].round() as i64, "y": from[1].round() as i64}),
            json!({"type": "pointerDown", "button": 0}),
        ];
        for k in 1..=steps {
            let f = k as f64 / steps as f64;
            actions.push(json!({
                "type": "pointerMove",
                "duration": 16,
                "x": (from[0] + (to[0] - from[0]) * f).round() as i64,
                "y": (from[1] + (to[1] - from[1]) * f).round() as i64,
            }));
        }
        actions.push(json!({"type": "pointerUp", "button": 0}));
        self.command(
            "actions",
            json!({"actions": [{"type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"}, "actions": actions}]}),
        );
    }

    /// The page's `performance.now()` when the last `drag` released its button, if it has.
    pub fn released_at_ms(&self) -> Option<f64> {
        self.execute("return window.releasedAtMs;").as_f64()
    }

    /// Resizes the window (CSS pixels; headless Chromium has no frame around the page).
    pub fn set_window_size(&self, width: u32, height: u32) {
        self.command("window/rect", json!({ "width": width, "height": height }));
    }

    /// Presses and releases one key, given as a WebDriver key code (e.g. "\u{E014}", right).
    pub fn press_key(&self, key: &str) {
        self.command(
            "actions",
            json!({"actions": [{"type": "key", "id": "keyboard", "actions": [
                {"type": "keyDown", "value": key},
                {"type": "keyUp", "value": key},
            ]}]}),
        );
    }

    /// Browser console entries since the last call (chromedriver's log endpoint).
    pub fn console(&self) -> Vec<Value> {
        let (driver, url) = self.chromedriver("console");
        let response = driver.post_json(&format!("{url}/se/log"), &json!({"type": "browser"}));
        response["value"].as_array().cloned().unwrap_or_default()
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        // A Marionette session ends with its Firefox.
        if let Link::WebDriver { driver, url } = &self.link {
            let _ = driver.agent.delete(url).call();
        }
    }
}

/// Marionette's name for the WebDriver command at `path`: the same command, the same body.
fn marionette_name(path: &str) -> &'static str {
    match path {
        "url" => "WebDriver:Navigate",
        "execute/sync" => "WebDriver:ExecuteScript",
        "actions" => "WebDriver:PerformActions",
        "window/rect" => "WebDriver:SetWindowRect",
        _ => panic!("no Marionette command for {path} here"),
    }
}
