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
//! at most [`MAX_CONNECTIONS`] are served at once; a new one arriving at the
//! cap takes the place of the one that has waited longest for a request head
//! (see [`Connections`]), so idle or trickling sockets cannot lock others out.

use std::collections::HashMap;
use std::convert::Infallible;
use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::path::{Path, PathBuf};
use std::pin::Pin;
use std::sync::{Arc, Mutex, PoisonError};
use std::task::{Context as TaskContext, Poll};
use std::time::{Duration, Instant, UNIX_EPOCH};

use http_body_util::{Either, Full};
use hyper::body::{Bytes, Frame, Incoming, SizeHint};
use hyper::header::{self, HeaderMap, HeaderName, HeaderValue};
use hyper::{Method, Request, Response, StatusCode};
use hyper_util::rt::{TokioIo, TokioTimer};
use percent_encoding::percent_decode_str;
use tokio::sync::Semaphore;
use tokio::task::AbortHandle;
use tower_http::services::fs::{ServeFile, ServeFileSystemResponseBody};

use crate::say;
use crate::util::{Context, Result};

/// The Content-Security-Policy sent with every response.
pub const CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; \
style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; \
base-uri 'none'; frame-ancestors *";

/// How long a connection may take to send a request head, counted from when
/// the server starts waiting for one (so it also ends idle keep-alives).
pub const HEADER_READ_TIMEOUT: Duration = Duration::from_secs(10);

/// The most connections served at once. One more arriving closes the
/// connection that has waited longest for a request head; only when every
/// connection is answering a request does it wait for one to finish.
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

    /// Accepts connections, each served by its own task in one of the
    /// [`MAX_CONNECTIONS`] slots: a connection arriving when all are taken
    /// closes the one that has waited longest for a request head, and waits
    /// only if none is waiting (every slot is answering a request).
    async fn accept_loop(self) -> Result<()> {
        let listener = tokio::net::TcpListener::from_std(self.listener)?;
        let slots = Arc::new(Semaphore::new(MAX_CONNECTIONS));
        let open = Arc::new(Mutex::new(Connections::default()));
        let mut http = hyper::server::conn::http1::Builder::new();
        http.timer(TokioTimer::new())
            .header_read_timeout(self.header_timeout);
        loop {
            let stream = match listener.accept().await {
                Ok((stream, _)) => stream,
                Err(e) => {
                    eprintln!("server: accept failed: {e}");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            };
            let slot = match Arc::clone(&slots).try_acquire_owned() {
                Ok(slot) => slot,
                Err(_) => {
                    // The evicted task frees its slot as it is dropped.
                    lock(&open).evict_longest_waiting();
                    Arc::clone(&slots).acquire_owned().await?
                }
            };
            let tracker = Tracker::register(&open);
            let (mounts, log, conn) = (Arc::clone(&self.mounts), self.log, Arc::clone(&tracker));
            let service = hyper::service::service_fn(move |request| {
                let (mounts, conn) = (Arc::clone(&mounts), Arc::clone(&conn));
                async move {
                    conn.waiting(None);
                    let response = respond(&mounts, log, request).await;
                    Ok::<_, Infallible>(response.map(|body| Sending::new(body, conn)))
                }
            });
            let connection = http.serve_connection(TokioIo::new(stream), service);
            let task = tokio::spawn(async move {
                // A dropped or timed-out connection is not worth reporting.
                let _ = connection.await;
                drop(slot);
            });
            tracker.abort_with(task.abort_handle());
        }
    }
}

/// The connections being served, each with the time it began waiting for a
/// request head (`None` while it answers one), so that a connection arriving
/// at the cap can take the place of the one that has waited longest.
///
/// Why this one: a connection that has not finished a request head has
/// given the server nothing to do yet, and the longest such wait is the
/// likeliest slow or idle client (a slowloris, or a keep-alive the browser
/// no longer needs: it retries an idempotent request on a new connection).
/// A newcomer gets the longest time of all before its turn comes, so a
/// normal request is answered however many sockets sit idle or trickle a
/// byte at a time, and a connection that is sending a response is never cut.
#[derive(Default)]
struct Connections {
    next_id: u64,
    open: HashMap<u64, Open>,
}

/// One served connection in [`Connections`].
struct Open {
    /// When it began waiting for a request head; `None` while answering one.
    waiting_since: Option<Instant>,
    /// Ends its task (closing the socket); set right after the spawn.
    abort: Option<AbortHandle>,
}

impl Connections {
    /// Closes the connection that has waited longest for a request head, if
    /// any is waiting, and forgets it.
    fn evict_longest_waiting(&mut self) {
        let oldest = self
            .open
            .iter()
            .filter(|(_, c)| c.abort.is_some())
            .filter_map(|(id, c)| Some((*id, c.waiting_since?)))
            .min_by_key(|&(_, since)| since);
        let conn = oldest.and_then(|(id, _)| self.open.remove(&id));
        if let Some(abort) = conn.and_then(|c| c.abort) {
            abort.abort();
        }
    }
}

/// Locks the registry; a panic elsewhere leaves it usable.
fn lock(open: &Mutex<Connections>) -> std::sync::MutexGuard<'_, Connections> {
    open.lock().unwrap_or_else(PoisonError::into_inner)
}

/// One connection's entry in [`Connections`], shared by its service and the
/// bodies it sends; the last one dropped (the connection ended) removes it.
struct Tracker {
    id: u64,
    open: Arc<Mutex<Connections>>,
}

impl Tracker {
    /// Registers a connection that starts out waiting for its first head.
    fn register(open: &Arc<Mutex<Connections>>) -> Arc<Tracker> {
        let mut all = lock(open);
        let id = all.next_id;
        all.next_id += 1;
        let conn = Open {
            waiting_since: Some(Instant::now()),
            abort: None,
        };
        all.open.insert(id, conn);
        let open = Arc::clone(open);
        Arc::new(Tracker { id, open })
    }

    /// Gives the registry the way to end this connection's task.
    fn abort_with(&self, abort: AbortHandle) {
        if let Some(conn) = lock(&self.open).open.get_mut(&self.id) {
            conn.abort = Some(abort);
        }
    }

    /// Marks the connection waiting for a head since `since`, or busy.
    fn waiting(&self, since: Option<Instant>) {
        if let Some(conn) = lock(&self.open).open.get_mut(&self.id) {
            conn.waiting_since = since;
        }
    }
}

impl Drop for Tracker {
    fn drop(&mut self) {
        lock(&self.open).open.remove(&self.id);
    }
}

/// A response body that marks its connection waiting for the next request
/// head once it is dropped, which hyper does after sending its last frame.
struct Sending {
    body: Pin<Box<Body>>,
    conn: Arc<Tracker>,
}

impl Sending {
    fn new(body: Body, conn: Arc<Tracker>) -> Sending {
        Sending {
            body: Box::pin(body),
            conn,
        }
    }
}

impl Drop for Sending {
    fn drop(&mut self) {
        self.conn.waiting(Some(Instant::now()));
    }
}

impl hyper::body::Body for Sending {
    type Data = Bytes;
    type Error = <Body as hyper::body::Body>::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut TaskContext<'_>,
    ) -> Poll<Option<std::result::Result<Frame<Bytes>, Self::Error>>> {
        self.body.as_mut().poll_frame(cx)
    }

    fn is_end_stream(&self) -> bool {
        self.body.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.body.size_hint()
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
        say!("http: {method} {path} -> {}", response.status().as_u16());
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
