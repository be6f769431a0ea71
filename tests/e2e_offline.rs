//! End to end, without a network: the one-file build opened from disk (file://) in headless
//! Chromium and in Firefox ESR (whose colours are checked against the palette's), and the
//! served site reloaded by its service worker after the server has stopped. WebGL2 throughout.

mod common;
mod support;

use std::time::Duration;

use support::browser::{
    Server, VirtualDisplay, WEBGL_FLAGS, artifacts, assert_no_console_errors,
    assert_peaks_match_cli, dist, page_size, settled_summary, vec3, wait_until_running,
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

/// The colour most pixels of `rect` (`[x, y, width, height]` in image pixels) have.
fn commonest_colour(image: &image::RgbaImage, rect: [f64; 4]) -> [u8; 3] {
    let mut counts = std::collections::HashMap::new();
    let [x, y, width, height] = rect.map(|v| v.max(0.0) as u32);
    for py in y..(y + height).min(image.height()) {
        for px in x..(x + width).min(image.width()) {
            let [r, g, b, _] = image.get_pixel(px, py).0;
            *counts.entry([r, g, b]).or_insert(0_u32) += 1;
        }
    }
    counts
        .into_iter()
        .max_by_key(|&(_, count)| count)
        .map(|(colour, _)| colour)
        .expect("pixels in the rectangle")
}

/// Firefox's WebGL2 (Mesa's, not Chromium's SwiftShader) shows the sRGB colours the app asks
/// for: the 3D view's background (the palette's), the plots' and the panel's (egui's light
/// theme), each the commonest colour of its area, and both cases' curves in their colours. A
/// screenshot goes to target/e2e/firefox_offline.png.
fn assert_colours_are_the_palettes(session: &support::webdriver::Session) {
    let summary = settled_summary(session);
    let png = session.screenshot();
    std::fs::write(artifacts().join("firefox_offline.png"), &png).unwrap();
    let image = image::load_from_memory(&png).unwrap().to_rgba8();
    let (width, height) = page_size(session);
    assert_eq!(
        (f64::from(image.width()), f64::from(image.height())),
        (width, height),
        "a screenshot of the page at one pixel per CSS pixel"
    );
    let rect = |key: &str| support::browser::rect(&summary[key]);
    let view = rect("viewport_px");
    let background = orthoglide::scene::palette::BACKGROUND;
    let visuals = egui::Visuals::light();
    let egui_colour = |colour: egui::Color32| [colour.r(), colour.g(), colour.b()];
    // The plots' own background, and the parameters' panel left of the 3D view (the wide
    // layout, which the window's 1400 px give).
    let charts = rect("charts_px");
    let controls = [0.0, view[1], view[0] - 4.0, view[3]];
    assert!(
        controls[2] > 200.0,
        "the parameters beside the view: {view:?}"
    );
    for (what, area, expected) in [
        (
            "the 3D view's background",
            view,
            [background.r, background.g, background.b],
        ),
        (
            "the plots' background",
            charts,
            egui_colour(visuals.extreme_bg_color),
        ),
        (
            "the parameters' panel",
            controls,
            egui_colour(visuals.panel_fill),
        ),
    ] {
        let colour = commonest_colour(&image, area);
        let gap = (0..3)
            .map(|c| colour[c].abs_diff(expected[c]))
            .max()
            .unwrap();
        assert!(
            gap <= 3,
            "Firefox: {what} is {colour:?}, the palette's {expected:?}"
        );
    }
    // Near-white hardly moves under a wrong gamma; the curves' mid-tones do (sRGB-encoded
    // twice, 0x1F4E9C comes out as 0x6296CD). Each case's curve is drawn in its colour,
    // so the charts hold runs of pixels of exactly that colour, give or take 3 levels.
    for (case, colour) in orthoglide::scene::palette::CASES[..2].iter().enumerate() {
        let expected = [colour.r, colour.g, colour.b];
        let [x, y, w, h] = charts.map(|v| v.max(0.0) as u32);
        let matching = (y..(y + h).min(image.height()))
            .flat_map(|py| (x..(x + w).min(image.width())).map(move |px| (px, py)))
            .filter(|&(px, py)| {
                let pixel = image.get_pixel(px, py).0;
                (0..3).all(|c| pixel[c].abs_diff(expected[c]) <= 3)
            })
            .count();
        assert!(
            matching >= 500,
            "Firefox: {matching} pixels of case {}'s colour {expected:?} in the charts",
            case + 1
        );
    }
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
    assert_colours_are_the_palettes(&session);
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
