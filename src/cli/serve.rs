//! `orthoglide serve`: a static file server for the built web app, on loopback by default.
//!
//! One thread per connection and one response per connection (`Connection: close`). A server
//! that keeps connections alive must keep reading each of them; tiny_http did that with a small
//! pool, and under load a browser's request on a fresh connection then waited some 30 s for a
//! thread, which left the service worker's install hanging. A static site of eight files gains
//! nothing from keep-alive on loopback.

use std::io::{Read, Write};
use std::net::{IpAddr, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::time::Duration;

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

/// The head of a request: at most this many bytes. A shared link's query can be long (the app
/// reads and refuses a 20 000-character value), so the limit is far above a usual GET.
const MAX_HEAD_BYTES: usize = 256 * 1024;

/// A client that sends nothing for this long is dropped, so it cannot hold a thread forever.
const READ_TIMEOUT: Duration = Duration::from_secs(20);

/// What a request asked for, as far as a static server cares.
#[derive(Debug, PartialEq)]
struct Asked {
    head_only: bool,
    path: String,
    /// The compressed twins the client takes, in the order the server prefers them.
    codings: Vec<Coding>,
}

/// A compression a precompressed twin can have: `NAME.br` or `NAME.gz` beside `NAME`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Coding {
    Brotli,
    Gzip,
}

impl Coding {
    /// Brotli first: the WebGL2 wasm travels as 1.4 MB instead of 1.7 MB of gzip.
    const PREFERRED: [Coding; 2] = [Coding::Brotli, Coding::Gzip];

    /// The token in Accept-Encoding and Content-Encoding.
    fn token(self) -> &'static str {
        match self {
            Coding::Brotli => "br",
            Coding::Gzip => "gzip",
        }
    }

    fn extension(self) -> &'static str {
        match self {
            Coding::Brotli => ".br",
            Coding::Gzip => ".gz",
        }
    }
}

/// Why a request gets no file.
#[derive(Debug, PartialEq)]
enum Refusal {
    /// 400: not a request line and headers we can parse.
    Malformed,
    /// 405: a method other than GET or HEAD.
    Method,
}

/// Parses a complete request head with httparse.
fn parse_head(head: &[u8]) -> Result<Asked, Refusal> {
    let mut headers = [httparse::EMPTY_HEADER; 64];
    let mut request = httparse::Request::new(&mut headers);
    match request.parse(head) {
        Ok(httparse::Status::Complete(_)) => {}
        _ => return Err(Refusal::Malformed),
    }
    let head_only = match request.method {
        Some("GET") => false,
        Some("HEAD") => true,
        _ => return Err(Refusal::Method),
    };
    let path = request.path.ok_or(Refusal::Malformed)?.to_string();
    // Every entry of every Accept-Encoding header, borrowed from the request (codings are ASCII:
    // a header that is not UTF-8 accepts none).
    let accepted = || {
        request
            .headers
            .iter()
            .filter(|header| header.name.eq_ignore_ascii_case("accept-encoding"))
            .filter_map(|header| std::str::from_utf8(header.value).ok())
            .flat_map(|value| value.split(','))
    };
    let codings = Coding::PREFERRED
        .into_iter()
        .filter(|coding| accepted().any(|entry| accepts(entry, coding.token())))
        .collect();
    Ok(Asked {
        head_only,
        path,
        codings,
    })
}

/// Whether one entry of Accept-Encoding (e.g. `gzip;q=0.5`) accepts `coding`; `q=0` refuses it.
fn accepts(entry: &str, coding: &str) -> bool {
    let mut parts = entry.split(';').map(str::trim);
    if parts.next() != Some(coding) {
        return false;
    }
    parts
        .filter_map(|p| p.strip_prefix("q="))
        .all(|q| q.parse::<f64>().is_ok_and(|q| q > 0.0))
}

/// The response to a request: the file, its brotli or gzip twin built beside it where the client
/// takes that coding, or an error page.
fn response_for(root: &Path, asked: &Result<Asked, Refusal>) -> (Vec<u8>, Vec<u8>) {
    let asked = match asked {
        Ok(asked) => asked,
        Err(Refusal::Malformed) => return plain(400, "Bad Request", "bad request"),
        Err(Refusal::Method) => return plain(405, "Method Not Allowed", "GET or HEAD only"),
    };
    let Some(file) = resolve(root, &asked.path) else {
        return plain(404, "Not Found", "not found");
    };
    let twin = asked.codings.iter().find_map(|&coding| {
        let mut name = file.clone().into_os_string();
        name.push(coding.extension());
        let twin = PathBuf::from(name);
        is_current_twin(&file, &twin).then_some((coding, twin))
    });
    let sent = twin.as_ref().map_or(&file, |(_, twin)| twin);
    let body = match std::fs::read(sent) {
        Ok(body) => body,
        Err(_) => return plain(404, "Not Found", "not found"),
    };
    let mut head = format!(
        "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\n\
         Vary: Accept-Encoding\r\nConnection: close\r\n",
        content_type(&file),
        body.len()
    );
    if let Some((coding, _)) = twin {
        head.push_str(&format!("Content-Encoding: {}\r\n", coding.token()));
    }
    head.push_str("\r\n");
    let body = if asked.head_only { Vec::new() } else { body };
    (head.into_bytes(), body)
}

/// A twin is served for its original only when it is at least as new, so a file edited
/// after the build is never answered with its stale compressed copy.
fn is_current_twin(file: &Path, twin: &Path) -> bool {
    let modified = |path: &Path| std::fs::metadata(path).and_then(|m| m.modified()).ok();
    matches!((modified(file), modified(twin)), (Some(f), Some(t)) if t >= f)
}

fn plain(status: u16, reason: &str, text: &str) -> (Vec<u8>, Vec<u8>) {
    let head = format!(
        "HTTP/1.1 {status} {reason}\r\nContent-Type: text/plain; charset=utf-8\r\n\
         Content-Length: {}\r\nConnection: close\r\n\r\n",
        text.len()
    );
    (head.into_bytes(), text.as_bytes().to_vec())
}

/// Reads the request head, answers it and closes the connection.
fn serve_connection(root: &Path, mut stream: TcpStream) {
    let _ = stream.set_read_timeout(Some(READ_TIMEOUT));
    let mut head = Vec::with_capacity(1024);
    let mut chunk = [0_u8; 2048];
    let asked = loop {
        // Only the new bytes (and the three before them) can complete the blank line.
        let searched_from = head.len().saturating_sub(3);
        match stream.read(&mut chunk) {
            Ok(0) | Err(_) => return,
            Ok(n) => head.extend_from_slice(&chunk[..n]),
        }
        if head[searched_from..].windows(4).any(|w| w == b"\r\n\r\n") {
            break parse_head(&head);
        }
        if head.len() > MAX_HEAD_BYTES {
            break Err(Refusal::Malformed);
        }
    };
    let (response_head, body) = response_for(root, &asked);
    // A client that hung up mid-response is no reason to stop serving.
    let _ = stream
        .write_all(&response_head)
        .and_then(|()| stream.write_all(&body))
        .and_then(|()| stream.flush());
    let _ = stream.shutdown(std::net::Shutdown::Write);
}

pub(super) fn run(args: &ServeArgs) -> Result<(), CliError> {
    if !args.dir.join("index.html").is_file() {
        return Err(CliError(format!(
            "{}: no index.html; build the site first with web/build.sh",
            args.dir.display()
        )));
    }
    let listener = TcpListener::bind((args.host, args.port))
        .map_err(|err| CliError(format!("--port {}: cannot listen: {err}", args.port)))?;
    let address = listener
        .local_addr()
        .map_err(|err| CliError(format!("the server has no address: {err}")))?;
    println!("serving {} at http://{address}/", args.dir.display());
    let _ = std::io::stdout().flush();
    for stream in listener.incoming() {
        // A connection reset before it was accepted concerns that client alone.
        let Ok(stream) = stream else { continue };
        let root = args.dir.clone();
        std::thread::spawn(move || serve_connection(&root, stream));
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

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]

        /// Whatever path a client sends, the file served lies inside the root.
        #[test]
        fn no_path_climbs_out_of_the_root(
            segments in proptest::collection::vec(proptest::sample::select(&[
                "..", ".", "", "sub", "a.js", "index.html", "%2e%2e", "..\\..", "...", "~",
                "secret.txt", "sub/..", "?x=../..", "#..",
            ][..]), 0..8)
        ) {
            // A file beside the root, which "/../secret.txt" would reach.
            let outside = std::env::temp_dir()
                .join(format!("orthoglide-serve-fuzz-{}", std::process::id()));
            let root = outside.join("site");
            std::fs::create_dir_all(root.join("sub")).unwrap();
            std::fs::write(outside.join("secret.txt"), "x").unwrap();
            std::fs::write(root.join("index.html"), "x").unwrap();
            std::fs::write(root.join("sub/a.js"), "x").unwrap();
            let url = format!("/{}", segments.join("/"));
            if let Some(file) = resolve(&root, &url) {
                let (file, root) = (file.canonicalize().unwrap(), root.canonicalize().unwrap());
                proptest::prop_assert!(file.starts_with(&root), "{url} served {}", file.display());
            }
        }
    }

    #[test]
    fn accept_encoding_is_read_with_its_weights() {
        assert!(accepts("gzip", "gzip"));
        assert!(accepts(" gzip;q=0.5", "gzip"));
        assert!(!accepts("gzip;q=0", "gzip"));
        assert!(!accepts("x-gzip", "gzip"));
        let asked = |encodings: &str| {
            let head = format!("GET /a.js HTTP/1.1\r\nHost: x\r\n{encodings}\r\n");
            parse_head(head.as_bytes()).map(|asked| asked.codings)
        };
        let both = vec![Coding::Brotli, Coding::Gzip];
        // Whatever order the client lists them in, brotli is tried first.
        assert_eq!(
            asked("Accept-Encoding: gzip;q=0.8, br\r\n"),
            Ok(both.clone())
        );
        assert_eq!(
            asked("Accept-Encoding: gzip, deflate, br, zstd\r\n"),
            Ok(both)
        );
        assert_eq!(
            asked("Accept-Encoding: br;q=0, gzip\r\n"),
            Ok(vec![Coding::Gzip])
        );
        // Two headers count together.
        assert_eq!(
            asked("Accept-Encoding: gzip\r\nAccept-Encoding: br\r\n"),
            Ok(vec![Coding::Brotli, Coding::Gzip])
        );
        assert_eq!(asked(""), Ok(vec![]));
        let post = b"POST / HTTP/1.1\r\nHost: x\r\n\r\n";
        assert_eq!(parse_head(post), Err(Refusal::Method));
        assert_eq!(
            parse_head(b"\x00\x01garbage\r\n\r\n"),
            Err(Refusal::Malformed)
        );
    }
}
