//! `orthoglide serve` over raw TCP: files and their brotli and gzip twins, refusals, and a connection left
//! idle that holds up no other.

mod common;
mod support;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::time::{Duration, SystemTime};

use support::browser::Server;

/// Sends `request` raw and reads the whole response (the server closes each connection).
fn exchange(server: &Server, request: &str) -> (String, Vec<u8>) {
    let address = server
        .url
        .trim_start_matches("http://")
        .trim_end_matches('/');
    let mut stream = TcpStream::connect(address).expect("the server accepts");
    stream
        .set_read_timeout(Some(Duration::from_secs(20)))
        .unwrap();
    stream.write_all(request.as_bytes()).unwrap();
    let mut response = Vec::new();
    stream
        .read_to_end(&mut response)
        .expect("a response before the timeout");
    let split = response
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a response head");
    let head = String::from_utf8_lossy(&response[..split]).to_string();
    (head, response[split + 4..].to_vec())
}

fn get(path: &str, extra_headers: &str) -> String {
    format!("GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n{extra_headers}\r\n")
}

fn site(name: &str) -> std::path::PathBuf {
    let dir = common::scratch_dir(name);
    std::fs::write(dir.join("index.html"), "<p>index</p>").unwrap();
    std::fs::write(dir.join("app.js"), "console.log('plain');").unwrap();
    // The server does not look inside a twin; distinct bytes show which file was sent.
    std::fs::write(dir.join("app.js.gz"), b"\x1f\x8b twin bytes").unwrap();
    dir
}

fn set_modified(path: &Path, time: SystemTime) {
    std::fs::File::options()
        .write(true)
        .open(path)
        .unwrap()
        .set_modified(time)
        .unwrap();
}

#[test]
fn a_browser_gets_the_twin_it_takes_and_others_the_file() {
    let dir = site("serve-gzip");
    let now = SystemTime::now();
    set_modified(&dir.join("app.js"), now - Duration::from_secs(60));
    set_modified(&dir.join("app.js.gz"), now - Duration::from_secs(60));
    let server = Server::start(&dir);

    let (head, body) = exchange(&server, &get("/app.js", "Accept-Encoding: gzip, br\r\n"));
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(head.contains("Content-Encoding: gzip"), "{head}");
    assert!(head.contains("Content-Type: text/javascript"), "{head}");
    assert_eq!(body, b"\x1f\x8b twin bytes");

    for refusing in [
        "",
        "Accept-Encoding: br\r\n",
        "Accept-Encoding: gzip;q=0\r\n",
    ] {
        let (head, body) = exchange(&server, &get("/app.js", refusing));
        assert!(!head.contains("Content-Encoding"), "{refusing}: {head}");
        assert_eq!(body, b"console.log('plain');", "{refusing}");
    }

    // With a brotli twin as well, a client that takes both gets brotli, one that takes gzip
    // alone still gets gzip.
    std::fs::write(dir.join("app.js.br"), b"brotli twin bytes").unwrap();
    set_modified(&dir.join("app.js.br"), now - Duration::from_secs(60));
    let (head, body) = exchange(&server, &get("/app.js", "Accept-Encoding: gzip, br\r\n"));
    assert!(
        head.lines().any(|line| line == "Content-Encoding: br"),
        "{head}"
    );
    assert!(head.contains("Content-Length: 17"), "{head}");
    assert_eq!(body, b"brotli twin bytes");
    let (head, body) = exchange(&server, &get("/app.js", "Accept-Encoding: gzip\r\n"));
    assert!(head.contains("Content-Encoding: gzip"), "{head}");
    assert_eq!(body, b"\x1f\x8b twin bytes");

    // Edited after its twins were made: they are stale and are not sent.
    std::fs::write(dir.join("app.js"), "console.log('edited');").unwrap();
    set_modified(&dir.join("app.js"), now);
    let (head, body) = exchange(&server, &get("/app.js", "Accept-Encoding: gzip, br\r\n"));
    assert!(!head.contains("Content-Encoding"), "{head}");
    assert_eq!(body, b"console.log('edited');");
}

#[test]
fn refusals_and_head_requests() {
    let dir = site("serve-refusals");
    let server = Server::start(&dir);
    let (head, body) = exchange(&server, &get("/", ""));
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(head.contains("Content-Type: text/html"), "{head}");
    assert_eq!(body, b"<p>index</p>");

    let (head, body) = exchange(&server, "HEAD /app.js HTTP/1.1\r\nHost: x\r\n\r\n");
    assert!(head.contains("Content-Length: 21"), "{head}");
    assert!(body.is_empty());

    // A shared link's long query is read whole.
    let long = format!("/?case1={}", "9".repeat(20_000));
    let (head, body) = exchange(&server, &get(&long, ""));
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert_eq!(body, b"<p>index</p>");

    for (request, status) in [
        (get("/missing.js", ""), "404"),
        (get("/../index.html", ""), "404"),
        ("POST / HTTP/1.1\r\nHost: x\r\n\r\n".to_string(), "405"),
        ("\x01\x02 nonsense\r\n\r\n".to_string(), "400"),
    ] {
        let (head, _) = exchange(&server, &request);
        assert!(
            head.starts_with(&format!("HTTP/1.1 {status}")),
            "{request:?}: {head}"
        );
    }
}

#[test]
fn idle_connections_hold_up_no_other_request() {
    // A browser keeps several connections open; a server with a small pool of connection
    // readers then made a fresh request wait for one of them (the service-worker stall).
    let dir = site("serve-idle");
    let server = Server::start(&dir);
    let address = server
        .url
        .trim_start_matches("http://")
        .trim_end_matches('/');
    let idle: Vec<TcpStream> = (0..16)
        .map(|_| TcpStream::connect(address).unwrap())
        .collect();
    for _ in 0..3 {
        let (head, body) = exchange(&server, &get("/app.js", ""));
        assert!(head.starts_with("HTTP/1.1 200"), "{head}");
        assert_eq!(body, b"console.log('plain');");
    }
    drop(idle);
}
