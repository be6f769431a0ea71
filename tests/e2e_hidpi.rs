//! End to end, screens with more than one device pixel per CSS pixel, as most laptops and every
//! phone have: the page draws at the screen's own resolution, reports its layout in CSS
//! pixels, and a drag moves the target as it does on a plain screen; where frames stay very
//! slow with the 3D view at its lowest quality, the page switches to a pixel per CSS pixel and
//! keeps its layout and its pointer, takes the screen's pixels back once the picture is still,
//! and leaves them again when playback resumes; in Firefox at 2x as in Chromium. WebGL2 on
//! SwiftShader (Chromium) and llvmpipe (Firefox); screenshots and figures go to target/e2e/.

mod common;
mod support;

use serde_json::Value;
use support::browser::{
    Server, VirtualDisplay, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, page_size,
    point, rect, set_page_size, settled_summary, vec3, wait_until_running, x_handle_grip,
};
use support::marionette::Firefox;
use support::webdriver::{Driver, Session};

/// One browser at a time: the machine has two cores.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// How far the x handle is dragged along its own direction on screen, in CSS pixels.
const DRAG_CSS_PX: f64 = 60.0;

/// Where one screen's drag took the target from and to, and its handles on the page (CSS px).
struct Dragged {
    from_m: [f64; 3],
    to_m: [f64; 3],
    handles_css_px: [[f64; 2]; 4],
}

/// A WebGL2 browser session on a screen of `scale` device pixels per CSS pixel.
fn dense_session<'a>(driver: &'a Driver, scale: f64, name: &str) -> Session<'a> {
    let profile = common::scratch_dir(name);
    let scale_flag = format!("--force-device-scale-factor={scale}");
    let flags: Vec<&str> = WEBGL_FLAGS.iter().copied().chain([&*scale_flag]).collect();
    driver.session(&flags, &profile)
}

/// The canvas's drawing buffer, its size in CSS pixels, and the page's `devicePixelRatio`.
fn canvas(session: &Session) -> [f64; 5] {
    let canvas = session.execute(
        "const c = document.querySelector('canvas'); const r = c.getBoundingClientRect(); \
         return [c.width, c.height, r.width, r.height, window.devicePixelRatio];",
    );
    std::array::from_fn(|i| canvas[i].as_f64().unwrap())
}

/// Keeps a screenshot as target/e2e/NAME.png where the browser gives one: at 3x a phone's page is
/// 3 million pixels, and with the machine's two cores busy a frame can take longer than
/// chromedriver waits for one.
fn keep_screenshot(session: &Session, name: &str) {
    match session.try_screenshot() {
        Ok(png) => std::fs::write(artifacts().join(format!("{name}.png")), png).unwrap(),
        Err(refusal) => eprintln!("{name}: no screenshot: {}", refusal["message"]),
    }
}

/// The page's frames per second over the next `seconds`, by its own frame count and clock.
fn frames_per_second(session: &Session, seconds: u64) -> f64 {
    let read =
        || session.execute("return [window.orthoglide.summary().frames, performance.now()];");
    let first = read();
    std::thread::sleep(std::time::Duration::from_secs(seconds));
    let last = read();
    let value = |v: &Value, i: usize| v[i].as_f64().unwrap();
    (value(&last, 0) - value(&first, 0)) / (value(&last, 1) - value(&first, 1)) * 1e3
}

/// The same layout in CSS pixels in two summaries: the view and the chart where they were, to
/// the pixel.
fn assert_same_layout(before: &serde_json::Value, after: &serde_json::Value, what: &str) {
    for key in ["viewport_px", "charts_px"] {
        let (a, b) = (rect(&before[key]), rect(&after[key]));
        assert!(
            (0..4).all(|i| (a[i] - b[i]).abs() <= 1.0),
            "{key}: {a:?} before {what}, {b:?} after"
        );
    }
}

/// Whether the browser's resize observer reports the canvas's box in device pixels (the page
/// removes it while it draws fewer pixels than the screen has).
fn has_device_pixel_box(session: &Session) -> bool {
    session.execute("return 'devicePixelContentBoxSize' in ResizeObserverEntry.prototype;") == true
}

/// Whether a canvas holds `scale` pixels per CSS pixel each way (to the pixel).
fn holds(canvas: [f64; 5], scale: f64) -> bool {
    (canvas[0] - canvas[2] * scale).abs() <= 1.0 && (canvas[1] - canvas[3] * scale).abs() <= 1.0
}

/// Opens the app at `size` CSS pixels on a screen of `scale` device pixels per CSS pixel and
/// checks its canvas and layout; the session and its settled summary.
fn open_checked<'a>(
    driver: &'a Driver,
    server: &Server,
    scale: f64,
    size: (u32, u32),
) -> (Session<'a>, Value) {
    let name = format!("hidpi_{scale}x_{}x{}", size.0, size.1);
    let session = dense_session(driver, scale, &name);
    set_page_size(&session, size);
    session.navigate(&format!("{}?backend=webgl", server.url));
    wait_until_running(&session);
    let before = settled_summary(&session);
    keep_screenshot(&session, &name);

    // The canvas holds a device pixel per device pixel: text and edges as sharp as the
    // screen's own (a canvas at CSS resolution would be stretched and blurred).
    let (width, height) = page_size(&session);
    let canvas = canvas(&session);
    assert_eq!(canvas[4], scale, "{name}: the page's devicePixelRatio");
    assert!(holds(canvas, scale), "{name}: a canvas of {canvas:?}");
    // The layout in CSS pixels: the 3D view on the page, every handle in the view.
    let view = rect(&before["viewport_px"]);
    assert!(
        view[0] >= 0.0
            && view[1] >= 0.0
            && view[0] + view[2] <= width + 0.5
            && view[1] + view[3] <= height + 0.5,
        "{name}: the 3D view {view:?} on a {width}x{height} page"
    );
    for handle in ["origin", "x", "y", "z"] {
        let [x, y] = point(&before["handles"][handle]);
        assert!(
            x >= view[0] && x <= view[0] + view[2] && y >= view[1] && y <= view[1] + view[3],
            "{name}: handle {handle} at [{x}, {y}] outside the view {view:?}"
        );
    }
    assert_no_console_errors(&session, &name);
    (session, before)
}

/// Opens the app as `open_checked` does, drags the x handle and reports the move.
fn drag_on(driver: &Driver, server: &Server, scale: f64, size: (u32, u32)) -> Dragged {
    let (session, before) = open_checked(driver, server, scale, size);

    let (grab, direction) = x_handle_grip(&before);
    let drop = [
        grab[0] + direction[0] * DRAG_CSS_PX,
        grab[1] + direction[1] * DRAG_CSS_PX,
    ];
    session.drag(grab, drop, 20);
    let from_x_m = vec3(&before["to"])[0];
    session.wait_for(
        &format!("return window.orthoglide.summary().to[0] != {from_x_m};"),
        std::time::Duration::from_secs(20),
    );
    // Read once the handles stand still: the first frame with a new target may be one of the
    // drag's last, not its end.
    let after = settled_summary(&session);
    assert_no_console_errors(&session, "the drag");
    Dragged {
        from_m: vec3(&before["to"]),
        to_m: vec3(&after["to"]),
        handles_css_px: ["origin", "x", "y", "z"].map(|handle| point(&after["handles"][handle])),
    }
}

#[test]
fn a_high_density_screen_draws_sharp_and_drags_as_a_plain_one() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let server = Server::start(&dist());
    let driver = Driver::start();
    // A laptop's 2x screen against the same page at 1x: the layout is the same in CSS pixels,
    // so the same gesture must ask for the same target and leave the handles in the same
    // place. (A pointer read in device pixels would move the target twice as far, or the
    // handles would be drawn off their place.)
    let size = (1280, 800);
    let plain = drag_on(&driver, &server, 1.0, size);
    let dense = drag_on(&driver, &server, 2.0, size);
    assert!(
        plain.to_m[0] > plain.from_m[0] + 0.01 && dense.from_m == plain.from_m,
        "the drag along +x moved the target to {:?}",
        plain.to_m
    );
    let moved_m = |d: &Dragged| d.to_m[0] - d.from_m[0];
    assert!(
        (moved_m(&dense) - moved_m(&plain)).abs() <= 0.01 * moved_m(&plain)
            && dense.to_m[1..] == plain.to_m[1..],
        "the same drag took the target to {:?} at 2x, {:?} at 1x",
        dense.to_m,
        plain.to_m
    );
    for (k, handle) in ["origin", "x", "y", "z"].iter().enumerate() {
        let ([xd, yd], [xp, yp]) = (dense.handles_css_px[k], plain.handles_css_px[k]);
        assert!(
            (xd - xp).hypot(yd - yp) <= 1.0,
            "handle {handle} at [{xd}, {yd}] at 2x, [{xp}, {yp}] at 1x"
        );
    }
    // A phone's 3x screen: the canvas and the layout checked (a drag there moved the target as
    // at 1x too, -0.1 -> 0.045 m both ways, when measured; each pair costs the test command
    // about 45 s, so the laptop's stands for both).
    open_checked(&driver, &server, 3.0, (390, 844));
}

/// Opens presentation playback of a 20 s motion on `browser`'s dense screen (2x) and returns
/// its summary once its layout settled, checked to be at the screen's pixels.
fn open_dense_presentation(session: &Session, server: &Server, browser: &str) -> Value {
    session.navigate(&format!(
        "{}?backend=webgl&present=1&duration=20&t=0",
        server.url
    ));
    wait_until_running(session);
    // The layout once settled (the first frames move the panels), still at the screen's pixels.
    let before = settled_summary(session);
    assert_eq!(before["page_pixels_per_css_px"], 2.0, "{browser}: {before}");
    assert!(before["page_pixels_switched_from"].is_null(), "{before}");
    let dense = canvas(session);
    assert!(holds(dense, 2.0), "{browser}: {dense:?}");
    assert!(
        has_device_pixel_box(session),
        "{browser} reports the device-pixel box"
    );
    before
}

/// Waits for the page to switch to a pixel per CSS pixel and checks it: the canvas, the
/// device-pixel box gone, the layout as it was in `before` (`assert_at_fewer`). The summary
/// after the switch.
fn switched_to_fewer(session: &Session, before: &Value) -> Value {
    let switched = session.wait_for(
        "const s = window.orthoglide.summary(); \
         return s.page_pixels_switched_from != null && s.page_pixels_per_css_px == 1 \
           && s.layout_settled ? s : null;",
        std::time::Duration::from_secs(150),
    );
    assert_eq!(switched["page_pixels_switched_from"], 2.0, "{switched}");
    assert_at_fewer(session, before, &switched);
    switched
}

/// After a switch, with the page paused at `paused_at_s` of the motion: back at the screen's
/// pixels once still, the layout as it was in `before`, the restored page's screenshot as
/// `name`. The seconds it took from the call.
fn restored_when_still(session: &Session, before: &Value, paused_at_s: f64, name: &str) -> f64 {
    // Still from there on: back at the screen's pixels ten seconds after the release (the
    // paused picture a lecturer talks over is as sharp as the screen), the layout as it was,
    // with the browser's own device-pixel box for eframe's next resize.
    let released = std::time::Instant::now();
    let sharp = session.wait_for(
        "const s = window.orthoglide.summary(); \
         return s.page_pixels_per_css_px == 2 && s.layout_settled ? s : null;",
        std::time::Duration::from_secs(60),
    );
    let restored_after_s = released.elapsed().as_secs_f64();
    let restored = canvas(session);
    assert!(
        holds(restored, 2.0),
        "the screen's pixels again: {restored:?}"
    );
    assert_eq!(sharp["page_pixels_switched_from"], 2.0, "{sharp}");
    assert!(
        (sharp["time_s"].as_f64().unwrap() - paused_at_s).abs() < 0.1,
        "still at {paused_at_s} s: {sharp}"
    );
    assert_same_layout(before, &sharp, "the restore");
    assert!(
        has_device_pixel_box(session),
        "the device-pixel box is back"
    );
    keep_screenshot(session, name);
    restored_after_s
}

/// A page at a pixel per CSS pixel (`now`, its summary): the canvas, the device-pixel box gone,
/// the layout as it was in `before`.
fn assert_at_fewer(session: &Session, before: &Value, now: &Value) {
    assert_eq!(now["page_pixels_per_css_px"], 1.0, "{now}");
    let fewer = canvas(session);
    assert!(holds(fewer, 1.0), "a pixel per CSS pixel: {fewer:?}");
    assert_same_layout(before, now, "a switch to fewer pixels");
    assert!(
        !has_device_pixel_box(session),
        "the device-pixel box is gone"
    );
}

/// Where the chart's middle line meets `t_s` of the motion, in CSS pixels, by the chart's time
/// axis in `summary`.
fn chart_point(summary: &Value, t_s: f64) -> [f64; 2] {
    let axis = &summary["chart_time_axis"];
    let number = |key: &str| {
        axis[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key}: {axis}"))
    };
    let share = (t_s - number("start_s")) / (number("end_s") - number("start_s"));
    [
        number("left_x") + share * (number("right_x") - number("left_x")),
        number("middle_y"),
    ]
}

#[test]
fn a_dense_screen_too_slow_for_its_pixels_switches_to_fewer_while_moving_and_keeps_its_layout() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let server = Server::start(&dist());
    let driver = Driver::start();
    let name = "hidpi_switch_2x_1280x720";
    let session = dense_session(&driver, 2.0, name);
    set_page_size(&session, (1280, 720));
    // Presentation playback of a 20 s motion: on SwiftShader at 2560x1440 device pixels about
    // a frame a second, however low the 3D view's quality goes.
    let before = open_dense_presentation(&session, &server, "Chromium");
    // The frame rate at the screen's pixels, unless the switch came within the measurement.
    let dense_fps = frames_per_second(&session, 6);
    let still_dense =
        session.execute("return window.orthoglide.summary().page_pixels_per_css_px == 2;");
    let dense_fps = (still_dense == true).then_some(dense_fps);
    let switched = switched_to_fewer(&session, &before);
    // The 3D view stepped down first, as far as a step paid: a step in pixels was tried.
    let trials = switched["quality_trials"].as_array().map_or(0, Vec::len);
    assert!(trials > 0, "no step of the 3D view tried: {switched}");
    keep_screenshot(&session, name);
    let switched_fps = frames_per_second(&session, 6);
    // The pointer still lands where the page says things are: a drag in the chart from 5 s to
    // 15 s of the 20 s motion scrubs to 15 s (a pixel is about 0.03 s of it).
    // Paused first (space): presentation's playback goes on from a scrubbed time.
    session.press_key(" ");
    session.wait_for(
        "return window.orthoglide.summary().playing == false;",
        std::time::Duration::from_secs(30),
    );
    session.drag(
        chart_point(&switched, 5.0),
        chart_point(&switched, 15.0),
        20,
    );
    session.wait_for(
        "const s = window.orthoglide.summary(); return Math.abs(s.time_s - 15) < 0.1 ? s : null;",
        std::time::Duration::from_secs(30),
    );
    let restored_after_s =
        restored_when_still(&session, &before, 15.0, "hidpi_switch_restored_2x_1280x720");
    // Playback again: fewer pixels at once, without four slow frames first.
    session.press_key(" ");
    let played = std::time::Instant::now();
    let fewer_again = session.wait_for(
        "const s = window.orthoglide.summary(); \
         return s.playing && s.page_pixels_per_css_px == 1 ? s : null;",
        std::time::Duration::from_secs(30),
    );
    let fewer_again_after_s = played.elapsed().as_secs_f64();
    assert_at_fewer(&session, &before, &fewer_again);
    assert_no_console_errors(&session, name);
    let figures = serde_json::json!({
        "screen_pixels_per_css_px": 2.0,
        "size_css_px": [1280, 720],
        "presentation_playback_fps_before_the_switch": dense_fps,
        "presentation_playback_fps_after_the_switch": switched_fps,
        "render_scale_at_the_switch": switched["render_scale"],
        "screen_pixels_back_after_release_s": restored_after_s,
        "fewer_pixels_again_after_play_s": fewer_again_after_s,
    });
    std::fs::write(
        artifacts().join("hidpi_figures.json"),
        serde_json::to_string_pretty(&figures).unwrap(),
    )
    .unwrap();
}

#[test]
fn firefox_on_a_dense_screen_switches_to_fewer_and_back_as_chromium_does() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let server = Server::start(&dist());
    let display = VirtualDisplay::start();
    let profile = common::scratch_dir("firefox_hidpi");
    let firefox = Firefox::start_at_scale(&display.name, &profile, 2.0);
    let session = firefox.session();
    let before = open_dense_presentation(&session, &server, "Firefox");
    // Firefox's WebGL on llvmpipe at 2x: a few frames a second, slow enough to switch.
    switched_to_fewer(&session, &before);
    session.press_key(" ");
    let paused = session.wait_for(
        "const s = window.orthoglide.summary(); return s.playing == false ? s : null;",
        std::time::Duration::from_secs(30),
    );
    let paused_at_s = paused["time_s"].as_f64().unwrap();
    restored_when_still(&session, &before, paused_at_s, "firefox_restored_2x");
    // A drag in the chart from there to 5 s: fewer pixels from its first frames of motion on,
    // and the time where the pointer let go, though the canvas changed under it.
    let sharp = session.execute("return window.orthoglide.summary();");
    session.drag(
        chart_point(&sharp, paused_at_s),
        chart_point(&sharp, 5.0),
        80,
    );
    let scrubbed = session.wait_for(
        "const s = window.orthoglide.summary(); \
         return Math.abs(s.time_s - 5) < 0.1 && s.layout_settled ? s : null;",
        std::time::Duration::from_secs(30),
    );
    assert_at_fewer(&session, &before, &scrubbed);
    // Marionette has no console log; the page shows any failure in its status line.
    let status = session
        .execute("const s = document.getElementById('status'); return s ? s.className : '';");
    assert!(
        !status.as_str().unwrap_or_default().contains("error"),
        "{status}"
    );
}
