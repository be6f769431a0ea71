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

/// Whether an `Accept-Encoding` value admits gzip (and does not refuse it with `q=0`).
fn accepts_gzip(accept_encoding: &str) -> bool {
    accept_encoding.split(',').any(|entry| {
        let mut parts = entry.split(';').map(str::trim);
        parts.next() == Some("gzip") && !parts.any(|p| p == "q=0" || p == "q=0.0")
    })
}

/// The file to send for `file`: its precompressed `.gz` sibling (web/build.sh writes them) where
/// the browser takes gzip, with the encoding to declare; otherwise the file itself.
fn encoded(file: &Path, accept_encoding: Option<&str>) -> (PathBuf, Option<&'static str>) {
    let mut gz = file.as_os_str().to_owned();
    gz.push(".gz");
    let gz = PathBuf::from(gz);
    if accept_encoding.is_some_and(accepts_gzip) && gz.is_file() {
        (gz, Some("gzip"))
    } else {
        (file.to_path_buf(), None)
    }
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
    for request in server.incoming_requests() {
        let accept_encoding = request
            .headers()
            .iter()
            .find(|h| h.field.equiv("Accept-Encoding"))
            .map(|h| h.value.as_str().to_string());
        let found = resolve(&args.dir, request.url()).and_then(|file| {
            let (sent, encoding) = encoded(&file, accept_encoding.as_deref());
            std::fs::read(&sent).ok().map(|bytes| (file, encoding, bytes))
        });
        let response = match found {
            Some((file, encoding, bytes)) => {
                let mut response = tiny_http::Response::from_data(bytes);
                // The type is the original file's: a browser compiles wasm as it streams in
                // only when it is declared application/wasm.
                let mut headers = vec![
                    ("Content-Type", content_type(&file)),
                    ("Cache-Control", "no-cache"),
                    ("Vary", "Accept-Encoding"),
                ];
                headers.extend(encoding.map(|e| ("Content-Encoding", e)));
                for (name, value) in headers {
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
        // A precompressed sibling goes to browsers that take gzip, and only to them.
        std::fs::write(root.join("sub/a.js.gz"), "z").unwrap();
        let plain = root.join("sub/a.js");
        assert_eq!(
            encoded(&plain, Some("gzip, deflate, br")),
            (root.join("sub/a.js.gz"), Some("gzip"))
        );
        assert_eq!(encoded(&plain, Some("br")), (plain.clone(), None));
        assert_eq!(encoded(&plain, Some("gzip;q=0")), (plain.clone(), None));
        assert_eq!(encoded(&plain, None), (plain.clone(), None));
        assert_eq!(
            encoded(&root.join("index.html"), Some("gzip")),
            (root.join("index.html"), None)
        );
    }
}
