//! End to end, without a network: the one-file build opened from disk (file://) in headless
//! Chromium and in Firefox ESR, and the served site reloaded by its service worker after the
//! server has stopped. WebGL2 throughout.

mod common;
mod support;

use std::time::Duration;

use support::browser::{
    Server, VirtualDisplay, WEBGL_FLAGS, assert_no_console_errors, assert_peaks_match_cli, dist,
    vec3, wait_until_running,
};
use support::marionette::Firefox;
use support::webdriver::Driver;

/// One browser at a time on two cores.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn the_offline_file_runs_from_disk_like_the_served_app() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let dist = dist();
    let offline = dist.join("orthoglide-offline.html");
    assert!(
        offline.is_file(),
        "web/build.sh writes {}",
        offline.display()
    );
    // The wasm travels gzipped inside it: base64 of the bare wasm would make the file a third
    // larger than the wasm, a gzipped one makes it about half the wasm's size.
    let file_bytes = std::fs::metadata(&offline).unwrap().len();
    let wasm_bytes = std::fs::metadata(dist.join("orthoglide_bg.wasm"))
        .unwrap()
        .len();
    assert!(
        file_bytes < wasm_bytes * 2 / 3,
        "the offline file is {file_bytes} bytes for a wasm of {wasm_bytes}"
    );
    let server = Server::start(&dist);
    let driver = Driver::start();
    let profile = common::scratch_dir("offline");
    let session = driver.session(WEBGL_FLAGS, &profile);
    let state = "to=0.05,-0.06,0.04&duration=0.8&case2=com-line/s-curve:0.3";

    session.navigate(&format!("{}?backend=webgl&{state}", server.url));
    let served = wait_until_running(&session);
    // The served page registers its service worker once idle after its first frame; the server
    // stays until the worker controls the page, or the worker's own fetches fail in the console.
    session.wait_for(
        "return navigator.serviceWorker.controller !== null;",
        Duration::from_secs(90),
    );
    drop(server);

    let file_url = format!("file://{}", offline.display());
    session.navigate(&format!("{file_url}?backend=webgl&{state}"));
    let from_disk = wait_until_running(&session);
    for key in [
        "from",
        "to",
        "duration_s",
        "cases",
        "force_reduction_percent",
    ] {
        assert_eq!(from_disk[key], served[key], "{key}");
    }
    assert!(from_disk["message"].is_null(), "{}", from_disk["message"]);
    // The state may also come in the fragment, as the offline file's shared links carry it.
    session.navigate(&format!("{file_url}?backend=webgl#to=0.02,0.03,-0.04"));
    let fragment = wait_until_running(&session);
    assert_eq!(vec3(&fragment["to"]), [0.02, 0.03, -0.04]);
    let frames = fragment["frames"].as_u64().unwrap();
    session.wait_for(
        &format!("return window.orthoglide.summary().frames > {frames};"),
        Duration::from_secs(20),
    );
    assert_no_console_errors(&session, "offline file");
}

#[test]
fn a_site_opened_once_keeps_working_with_the_server_stopped() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let server = Server::start(&dist());
    let driver = Driver::start();
    let profile = common::scratch_dir("service-worker");
    let session = driver.session(WEBGL_FLAGS, &profile);
    let url = format!("{}?backend=webgl", server.url);
    session.navigate(&url);
    wait_until_running(&session);
    // The worker has installed its build's cache and controls the page.
    let cache = session.wait_for(
        "caches.keys().then((keys) => { window.cacheKeys = keys; }); \
         return navigator.serviceWorker.controller && window.cacheKeys && \
                window.cacheKeys.find((k) => k.startsWith('orthoglide-')) || null;",
        // The worker fetches the whole site, both builds' 6.9 MB of wasm included, past the
        // HTTP cache.
        Duration::from_secs(90),
    );
    assert!(cache.as_str().unwrap_or_default().len() > "orthoglide-".len());
    // The manifest that makes the site installable is linked only once the first frame is up
    // (it held up the start), and the browser then fetched it.
    let manifest = session.wait_for(
        "const link = document.querySelector('link[rel=manifest]'); \
         const fetched = performance.getEntriesByType('resource') \
           .find((e) => e.name.endsWith('/manifest.webmanifest')); \
         const first = window.orthoglide.summary().first_frame_ms; \
         return link && fetched ? [link.getAttribute('href'), fetched.startTime, first] : null;",
        Duration::from_secs(30),
    );
    assert_eq!(manifest[0], "manifest.webmanifest");
    assert!(
        manifest[1].as_f64().unwrap() > manifest[2].as_f64().unwrap(),
        "the manifest was fetched before the first frame: {manifest}"
    );
    drop(server);
    session.navigate(&format!("{url}&to=0.05,-0.06,0.04"));
    let offline = wait_until_running(&session);
    assert_eq!(vec3(&offline["to"]), [0.05, -0.06, 0.04]);
}

#[test]
fn the_offline_file_runs_from_disk_in_firefox() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let offline = dist().join("orthoglide-offline.html");
    let display = VirtualDisplay::start();
    let profile = common::scratch_dir("firefox");
    let firefox = Firefox::start(&display.name, &profile);
    let session = firefox.session();
    let file_url = format!("file://{}", offline.display());
    session.navigate(&format!(
        "{file_url}?backend=webgl&to=0.05,-0.06,0.04&duration=0.8&case2=com-line/s-curve:0.3"
    ));
    let summary = wait_until_running(&session);
    assert_eq!(summary["backend"], "webgl2", "{summary}");
    assert_eq!(vec3(&summary["to"]), [0.05, -0.06, 0.04]);
    assert_eq!(summary["duration_s"], 0.8);
    assert!(summary["message"].is_null(), "{}", summary["message"]);
    // Firefox's arithmetic gives the CLI's peaks, as Chromium's does.
    assert_peaks_match_cli(&summary);
    session.navigate(&format!("{file_url}?backend=webgl#to=0.02,0.03,-0.04"));
    let fragment = wait_until_running(&session);
    assert_eq!(vec3(&fragment["to"]), [0.02, 0.03, -0.04]);
    // Marionette has no console log; the page shows any load failure in its status line.
    let status = session.execute("const s = document.getElementById('status'); return s ? s.className + ': ' + s.textContent : '';");
    assert!(
        !status.as_str().unwrap_or_default().starts_with("error"),
        "{status}"
    );
}
