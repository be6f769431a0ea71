//! A minimal W3C WebDriver client over plain HTTP, enough to drive chromedriver and geckodriver
//! in tests.

use std::net::TcpListener;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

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

/// A running chromedriver or geckodriver, stopped on drop.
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

    /// geckodriver drawing on the X display `display` (e.g. `:99`), for `firefox_session`.
    pub fn start_gecko(display: &str) -> Self {
        let port = free_port();
        let mut command = Command::new("geckodriver");
        command
            .args(["--port", &port.to_string()])
            .env("DISPLAY", display);
        Self::launch(command, port, "geckodriver (cargo install geckodriver)")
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

    /// Firefox ESR in a window of the driver's display (headless Firefox has no WebGL here),
    /// with geckodriver's fresh profile.
    pub fn firefox_session(&self) -> Session<'_> {
        let capabilities = json!({
            "capabilities": {
                "alwaysMatch": {
                    "browserName": "firefox",
                    "moz:firefoxOptions": {
                        "binary": "/usr/bin/firefox-esr",
                        "args": ["--width=1400", "--height=900"],
                        // Mesa's llvmpipe is a software GL that Firefox would otherwise refuse.
                        "prefs": {
                            "webgl.force-enabled": true,
                            "webgl.disable-fail-if-major-performance-caveat": true,
                        },
                    },
                }
            }
        });
        self.new_session(&capabilities)
    }

    fn new_session(&self, capabilities: &Value) -> Session<'_> {
        let response = self.post_json(&format!("{}/session", self.base), capabilities);
        let id = response["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {response}"))
            .to_string();
        Session {
            driver: self,
            url: format!("{}/session/{id}", self.base),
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
    driver: &'a Driver,
    url: String,
}

impl Session<'_> {
    fn command(&self, path: &str, body: Value) -> Value {
        let response = self
            .driver
            .post_json(&format!("{}/{path}", self.url), &body);
        if let Some(error) = response["value"].get("error") {
            panic!(
                "WebDriver {path}: {error}: {}",
                response["value"]["message"]
            );
        }
        response["value"].clone()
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
        let response = self
            .driver
            .agent
            .get(&format!("{}/screenshot", self.url))
            .call()
            .and_then(|mut r| r.body_mut().read_json::<Value>())
            .expect("a screenshot");
        use base64::Engine;
        let encoded = response["value"].as_str().expect("base64 PNG");
        base64::engine::general_purpose::STANDARD
            .decode(encoded)
            .expect("valid base64")
    }

    /// Presses the primary button at `from`, moves through `steps` to `to`, releases (CSS px).
    pub fn drag(&self, from: [f64; 2], to: [f64; 2], steps: usize) {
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
        let response = self
            .driver
            .post_json(&format!("{}/se/log", self.url), &json!({"type": "browser"}));
        response["value"].as_array().cloned().unwrap_or_default()
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        let _ = self.driver.agent.delete(&self.url).call();
    }
}
