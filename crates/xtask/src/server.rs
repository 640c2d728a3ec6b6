//! The development web server: hyper's HTTP/1.1 on a one-thread tokio
//! runtime, with each file answered by tower-http's `ServeFile`
//! (Content-Type, Last-Modified and 304s, ranges, HEAD).
//!
//! What this module adds is the site. [`Mount`]s decide which file a path
//! names; traversal, hidden names, symlinks leading out of a root and a file
//! asked for as a folder (`/index.html/`) are all a plain 404, so nothing
//! outside the roots is served or even hinted at. Every response carries the
//! page's strict Content-Security-Policy (so tests see what a deployment
//! sees), `nosniff` and `Cache-Control: no-cache`; files also get an ETag, so
//! the browser always revalidates and a rebuilt file is never stale. A
//! connection must send its request head within [`HEADER_READ_TIMEOUT`], and
//! at most [`MAX_CONNECTIONS`] are served at once.

use std::convert::Infallible;
use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, UNIX_EPOCH};

use http_body_util::{Either, Full};
use hyper::body::{Bytes, Incoming};
use hyper::header::{self, HeaderMap, HeaderName, HeaderValue};
use hyper::{Method, Request, Response, StatusCode};
use hyper_util::rt::{TokioIo, TokioTimer};
use percent_encoding::percent_decode_str;
use tokio::sync::Semaphore;
use tower_http::services::fs::{ServeFile, ServeFileSystemResponseBody};

use crate::util::{Context, Result};

/// The Content-Security-Policy sent with every response.
pub const CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; \
style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; \
base-uri 'none'; frame-ancestors *";

/// How long a connection may take to send a request head, counted from when
/// the server starts waiting for one (so it also ends idle keep-alives).
pub const HEADER_READ_TIMEOUT: Duration = Duration::from_secs(10);

/// The most connections served at once; more wait in the listen backlog.
pub const MAX_CONNECTIONS: usize = 256;

/// A response body: a file from `ServeFile`, or a short text of our own.
type Body = Either<ServeFileSystemResponseBody, Full<Bytes>>;

/// A folder served under a URL prefix, e.g. `node_modules/uplot/dist` at
/// `/vendor/uplot/`. The longest matching prefix wins.
#[derive(Debug, Clone)]
pub struct Mount {
    /// The URL path segments the folder is served under (empty for `/`).
    segments: Vec<String>,
    /// The folder, canonicalized.
    dir: PathBuf,
    /// When set, only these file names (directly in `dir`) are served.
    only: Option<Vec<String>>,
}

impl Mount {
    /// Serves `dir` under the URL `prefix` (such as `/` or `/vendor/uplot/`).
    pub fn new(prefix: &str, dir: &Path) -> Result<Mount> {
        let dir = dir
            .canonicalize()
            .context(|| format!("cannot serve {}", dir.display()))?;
        if !dir.is_dir() {
            return Err(format!("cannot serve {}: not a folder", dir.display()).into());
        }
        let segments = prefix.split('/').filter(|s| !s.is_empty());
        Ok(Mount {
            segments: segments.map(str::to_string).collect(),
            dir,
            only: None,
        })
    }

    /// Restricts the mount to the named files directly inside its folder.
    pub fn only(mut self, names: &[&str]) -> Mount {
        self.only = Some(names.iter().map(|n| n.to_string()).collect());
        self
    }

    /// The path below the mount if `segments` lie under it and may be served.
    fn below<'a>(&self, segments: &'a [&'a str]) -> Option<&'a [&'a str]> {
        let n = self.segments.len();
        let under = segments.len() >= n && self.segments.iter().zip(segments).all(|(a, b)| a == b);
        let rest = segments.get(n..).filter(|_| under)?;
        match &self.only {
            Some(names) => {
                matches!(rest, [name] if names.iter().any(|n| n == name)).then_some(rest)
            }
            None => Some(rest),
        }
    }
}

/// Which requests the server prints, one line each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Log {
    /// Every request (for `serve`).
    All,
    /// Only those answered with an error status (for tests: a 404 is a clue).
    Failures,
}

/// Where a request target leads.
#[derive(Debug, PartialEq)]
pub enum Resolved {
    /// This file, inside a mount.
    File(PathBuf),
    /// A folder asked for without its trailing slash: go here.
    Redirect(String),
    /// Nothing to serve.
    NotFound,
}

/// A bound, not yet running server.
pub struct Server {
    listener: TcpListener,
    mounts: Arc<Vec<Mount>>,
    log: Log,
    header_timeout: Duration,
}

impl Server {
    /// Binds `addr` (port 0 picks a free port) to serve `mounts`, printing
    /// the requests `log` selects.
    pub fn bind(addr: impl ToSocketAddrs, mut mounts: Vec<Mount>, log: Log) -> Result<Server> {
        let listener = TcpListener::bind(addr).context(|| "binding the HTTP server")?;
        mounts.sort_by_key(|m| std::cmp::Reverse(m.segments.len()));
        Ok(Server {
            listener,
            mounts: Arc::new(mounts),
            log,
            header_timeout: HEADER_READ_TIMEOUT,
        })
    }

    /// Replaces [`HEADER_READ_TIMEOUT`] (tests use a short one).
    pub fn header_timeout(mut self, timeout: Duration) -> Server {
        self.header_timeout = timeout;
        self
    }

    /// The address actually bound.
    pub fn local_addr(&self) -> Result<SocketAddr> {
        self.listener
            .local_addr()
            .context(|| "reading the server's address")
    }

    /// The base URL of the site, e.g. `http://127.0.0.1:8080/`.
    pub fn url(&self) -> Result<String> {
        Ok(format!("http://{}/", self.local_addr()?))
    }

    /// Where `target` (a path with an optional `?query`) leads.
    pub fn resolve(&self, target: &str) -> Resolved {
        resolve(&self.mounts, target)
    }

    /// Serves until the process ends.
    pub fn run(self) -> Result<()> {
        self.listener
            .set_nonblocking(true)
            .context(|| "configuring the listener")?;
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .context(|| "starting the tokio runtime")?
            .block_on(self.accept_loop())
    }

    /// Runs the server on a background thread and returns its base URL.
    pub fn spawn(self) -> Result<String> {
        let url = self.url()?;
        std::thread::Builder::new()
            .name("http-server".into())
            .spawn(move || {
                if let Err(e) = self.run() {
                    eprintln!("server: {e}");
                }
            })
            .context(|| "starting the server thread")?;
        Ok(url)
    }

    /// Accepts connections, each served by its own task once a slot is free.
    async fn accept_loop(self) -> Result<()> {
        let listener = tokio::net::TcpListener::from_std(self.listener)?;
        let slots = Arc::new(Semaphore::new(MAX_CONNECTIONS));
        let mut http = hyper::server::conn::http1::Builder::new();
        http.timer(TokioTimer::new())
            .header_read_timeout(self.header_timeout);
        loop {
            let slot = Arc::clone(&slots).acquire_owned().await?;
            let stream = match listener.accept().await {
                Ok((stream, _)) => stream,
                Err(e) => {
                    eprintln!("server: accept failed: {e}");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            };
            let (mounts, log) = (Arc::clone(&self.mounts), self.log);
            let service = hyper::service::service_fn(move |request| {
                let mounts = Arc::clone(&mounts);
                async move { Ok::<_, Infallible>(respond(&mounts, log, request).await) }
            });
            let connection = http.serve_connection(TokioIo::new(stream), service);
            tokio::spawn(async move {
                // A dropped or timed-out connection is not worth reporting.
                let _ = connection.await;
                drop(slot);
            });
        }
    }
}

/// Answers one request and adds the site's headers.
async fn respond(mounts: &[Mount], log: Log, request: Request<Incoming>) -> Response<Body> {
    let (method, path) = (request.method().clone(), request.uri().path().to_string());
    let target = request.uri().path_and_query().map_or("/", |t| t.as_str());
    let mut response = if method != Method::GET && method != Method::HEAD {
        let allow = [(header::ALLOW, "GET, HEAD")];
        text(StatusCode::METHOD_NOT_ALLOWED, "only GET and HEAD", &allow)
    } else {
        match resolve(mounts, target) {
            Resolved::File(file) => serve_file(&file, request).await,
            Resolved::Redirect(to) => {
                let location = [(header::LOCATION, to.as_str())];
                text(
                    StatusCode::MOVED_PERMANENTLY,
                    &format!("see {to}"),
                    &location,
                )
            }
            Resolved::NotFound => text(StatusCode::NOT_FOUND, "not found", &[]),
        }
    };
    add_site_headers(response.headers_mut());
    if log == Log::All || response.status().as_u16() >= 400 {
        println!("http: {method} {path} -> {}", response.status().as_u16());
    }
    response
}

/// Maps a request target to a file under one of the mounts, longest first.
fn resolve(mounts: &[Mount], target: &str) -> Resolved {
    let (path, query) = target.split_at(target.find('?').unwrap_or(target.len()));
    let Ok(decoded) = percent_decode_str(path).decode_utf8() else {
        return Resolved::NotFound;
    };
    let Some(decoded) = decoded.strip_prefix('/') else {
        return Resolved::NotFound;
    };
    let folder = decoded.is_empty() || decoded.ends_with('/');
    let segments: Vec<&str> = decoded.trim_end_matches('/').split('/').collect();
    let segments = if decoded.is_empty() {
        &[][..]
    } else {
        &segments[..]
    };
    // Empty segments (`//`, which would redirect off-site), `.`, `..`, hidden
    // names and backslashes are refused before any file is looked at.
    let refused = |s: &&str| s.is_empty() || s.starts_with('.') || s.contains(['\\', '\0']);
    if decoded.ends_with("//") || segments.iter().any(refused) {
        return Resolved::NotFound;
    }
    let Some((mount, rest)) = mounts.iter().find_map(|m| Some((m, m.below(segments)?))) else {
        return Resolved::NotFound;
    };
    // Symlinks are followed, but must end inside the mount.
    let inside = |p: &Path| p.canonicalize().ok().filter(|r| r.starts_with(&mount.dir));
    let Some(mut file) = inside(&mount.dir.join(rest.iter().collect::<PathBuf>())) else {
        return Resolved::NotFound;
    };
    if file.is_dir() {
        if !folder {
            // Only checked segments reach here, so this stays on this site.
            return Resolved::Redirect(format!("{path}/{query}"));
        }
        match inside(&file.join("index.html")) {
            Some(index) => file = index,
            None => return Resolved::NotFound,
        }
    } else if folder {
        // `/index.html/` would load the page with every relative URL broken.
        return Resolved::NotFound;
    }
    if file.is_file() {
        Resolved::File(file)
    } else {
        Resolved::NotFound
    }
}

/// Serves `file` with tower-http, plus an ETag and the 304 it allows.
async fn serve_file(file: &Path, mut request: Request<Incoming>) -> Response<Body> {
    let etag = etag(file);
    if let (Some(tag), Some(wanted)) = (&etag, request.headers().get(header::IF_NONE_MATCH)) {
        let wanted = wanted.to_str().unwrap_or("");
        if wanted.split(',').any(|t| [tag, "*"].contains(&t.trim())) {
            let mut response = text(StatusCode::NOT_MODIFIED, "", &[(header::ETAG, tag)]);
            *response.body_mut() = Either::Right(Full::default());
            response.headers_mut().remove(header::CONTENT_TYPE);
            return response;
        }
        // RFC 9110 13.1.3: with If-None-Match, If-Modified-Since is ignored
        // (it has one-second resolution, so it could call a new file old).
        request.headers_mut().remove(header::IF_MODIFIED_SINCE);
    }
    let mut response = match ServeFile::new(file).try_call(request).await {
        Ok(response) => response.map(Either::Left),
        Err(e) => return text(StatusCode::INTERNAL_SERVER_ERROR, &e.to_string(), &[]),
    };
    let tag = etag.and_then(|tag| HeaderValue::from_str(&tag).ok());
    if let (Some(tag), true) = (tag, response.status().is_success()) {
        response.headers_mut().insert(header::ETAG, tag);
    }
    response
}

/// A strong validator: the file's size and modification time in nanoseconds.
fn etag(file: &Path) -> Option<String> {
    let meta = std::fs::metadata(file).ok()?;
    let modified = meta.modified().ok()?.duration_since(UNIX_EPOCH).ok()?;
    Some(format!("\"{:x}-{:x}\"", meta.len(), modified.as_nanos()))
}

/// A plain-text response of our own, with `headers` added.
fn text(status: StatusCode, message: &str, headers: &[(HeaderName, &str)]) -> Response<Body> {
    let mut response = Response::new(Either::Right(Full::from(format!("{message}\n"))));
    *response.status_mut() = status;
    let plain = (header::CONTENT_TYPE, "text/plain; charset=utf-8");
    for (name, value) in std::iter::once(&plain).chain(headers) {
        if let Ok(value) = HeaderValue::from_str(value) {
            response.headers_mut().insert(name, value);
        }
    }
    response
}

/// The headers every response carries. Text types also get `charset=utf-8`
/// (every file of the page is UTF-8), and `.mjs`, which mime_guess calls
/// `application/javascript`, is sent as `text/javascript` like `.js`.
/// `Access-Control-Allow-Origin: *`: every file is static and public, and a
/// course page on another site imports `embed.js` (or `pkg/puma560.js`, which
/// fetches its `.wasm`) from here, which a browser allows only with it; no
/// cookies or credentials are involved.
fn add_site_headers(headers: &mut HeaderMap) {
    for (name, value) in [
        (header::CONTENT_SECURITY_POLICY, CSP),
        (header::X_CONTENT_TYPE_OPTIONS, "nosniff"),
        (header::CACHE_CONTROL, "no-cache"),
        (header::ACCESS_CONTROL_ALLOW_ORIGIN, "*"),
    ] {
        headers.insert(name, HeaderValue::from_static(value));
    }
    let kind = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok());
    let kind = match kind {
        Some("application/javascript") => "text/javascript",
        Some(kind) if kind.starts_with("text/") && !kind.contains(';') => kind,
        _ => return,
    };
    if let Ok(value) = HeaderValue::from_str(&format!("{kind}; charset=utf-8")) {
        headers.insert(header::CONTENT_TYPE, value);
    }
}
