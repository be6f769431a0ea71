//! `orthoglide serve`: a static file server for the built web app, on loopback by default.

use std::io::Write;
use std::net::IpAddr;
use std::path::{Component, Path, PathBuf};

use clap::Args;

use super::CliError;

#[derive(Args)]
pub(super) struct ServeArgs {
    /// The folder to serve (web/build.sh writes dist/).
    #[arg(default_value = "dist")]
    dir: PathBuf,
    /// Port; 0 picks a free one (the URL printed says which).
    #[arg(long, default_value_t = 8080)]
    port: u16,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    host: IpAddr,
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "md" => "text/markdown; charset=utf-8",
        "webmanifest" => "application/manifest+json",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        "ico" => "image/x-icon",
        _ => "application/octet-stream",
    }
}

/// The file a URL path names inside `root`, refusing anything that climbs out of it.
fn resolve(root: &Path, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("/");
    let relative = Path::new(path.trim_start_matches('/'));
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_)))
    {
        return None;
    }
    let mut file = root.join(relative);
    if file.is_dir() {
        file = file.join("index.html");
    }
    file.is_file().then_some(file)
}

/// Requests answered at once.
const WORKERS: usize = 4;

/// Answers one request with the file it names, or 404.
fn respond(root: &Path, request: tiny_http::Request) {
    let response = match resolve(root, request.url())
        .and_then(|file| std::fs::read(&file).ok().map(|b| (file, b)))
    {
        Some((file, bytes)) => {
            let mut response = tiny_http::Response::from_data(bytes);
            for (name, value) in [
                ("Content-Type", content_type(&file)),
                ("Cache-Control", "no-cache"),
            ] {
                if let Ok(header) = tiny_http::Header::from_bytes(name, value) {
                    response.add_header(header);
                }
            }
            request.respond(response)
        }
        None => {
            request.respond(tiny_http::Response::from_string("not found").with_status_code(404))
        }
    };
    // A client that hung up mid-response is no reason to stop serving.
    let _ = response;
}

pub(super) fn run(args: &ServeArgs) -> Result<(), CliError> {
    if !args.dir.join("index.html").is_file() {
        return Err(CliError(format!(
            "{}: no index.html; build the site first with web/build.sh",
            args.dir.display()
        )));
    }
    let server = tiny_http::Server::http((args.host, args.port))
        .map_err(|err| CliError(format!("--port {}: cannot listen: {err}", args.port)))?;
    let address = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| CliError("the server has no IP address".into()))?;
    println!("serving {} at http://{address}/", args.dir.display());
    let _ = std::io::stdout().flush();
    // A few workers, so that one slow client (a page compiling the wasm as it streams in)
    // does not hold up the others (the service worker filling its cache at the same time).
    let server = std::sync::Arc::new(server);
    let workers: Vec<_> = (0..WORKERS)
        .map(|_| {
            let server = server.clone();
            let root = args.dir.clone();
            std::thread::spawn(move || {
                for request in server.incoming_requests() {
                    respond(&root, request);
                }
            })
        })
        .collect();
    for worker in workers {
        let _ = worker.join();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_stay_inside_the_root() {
        let root = std::env::temp_dir().join(format!("orthoglide-serve-{}", std::process::id()));
        std::fs::create_dir_all(root.join("sub")).unwrap();
        std::fs::write(root.join("index.html"), "x").unwrap();
        std::fs::write(root.join("sub/a.js"), "x").unwrap();
        assert_eq!(resolve(&root, "/"), Some(root.join("index.html")));
        assert_eq!(resolve(&root, "/?to=1,2,3"), Some(root.join("index.html")));
        assert_eq!(resolve(&root, "/sub/a.js"), Some(root.join("sub/a.js")));
        assert_eq!(resolve(&root, "/../etc/passwd"), None);
        assert_eq!(resolve(&root, "/sub/../../x"), None);
        assert_eq!(resolve(&root, "/missing"), None);
    }
}
