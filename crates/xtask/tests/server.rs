//! The development server over real loopback sockets: which paths serve
//! what, the headers, revalidation, and that slow clients cannot pin it.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use xtask::server::{Log, Mount, Resolved, Server, CSP};

/// A fresh folder under the system temp dir with a tiny site in it, removed
/// when dropped.
struct TempSite(PathBuf);

impl Drop for TempSite {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn temp_site() -> TempSite {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "xtask-server-test-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in ["web/pkg", "vendor", "elsewhere"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    let files: [(&str, &[u8]); 8] = [
        ("web/index.html", b"<!doctype html><p>hi</p>"),
        ("web/pkg/app_bg.wasm", b"\0asm\x01\0\0\0"),
        ("web/main.mjs", b"export {}"),
        ("web/.secret", b"no"),
        ("vendor/lib.js", b"export {}"),
        ("vendor/other.js", b"export {}"),
        ("outside.txt", b"outside"),
        ("elsewhere/index.html", b"elsewhere"),
    ];
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    #[cfg(unix)]
    for (link, to) in [
        ("web/out.txt", "../outside.txt"),
        ("web/outdir", "../elsewhere"),
        ("web/same.html", "index.html"),
    ] {
        std::os::unix::fs::symlink(to, dir.join(link)).unwrap();
    }
    TempSite(dir)
}

/// The site as `dev_mounts` lays it out: a root, and a mount of two files.
fn bind(dir: &Path) -> Server {
    let mounts = vec![
        Mount::new("/", &dir.join("web")).unwrap(),
        Mount::new("/vendor/lib/", &dir.join("vendor"))
            .unwrap()
            .only(&["lib.js", "gone.js"]),
    ];
    Server::bind("127.0.0.1:0", mounts, Log::Failures).unwrap()
}

/// A running server over a fresh site; keep the site as long as the server.
fn serve(header_timeout: Duration) -> (TempSite, String) {
    let dir = temp_site();
    let url = bind(&dir.0).header_timeout(header_timeout).spawn().unwrap();
    (dir, url)
}

fn connect(url: &str) -> TcpStream {
    let addr = url.trim_start_matches("http://").trim_end_matches('/');
    let stream = TcpStream::connect(addr).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_secs(10)))
        .unwrap();
    stream
}

/// Sends raw request bytes and returns the whole response as text (the
/// server closes after a `Connection: close` request).
fn exchange(url: &str, raw: &str) -> String {
    let mut stream = connect(url);
    stream.write_all(raw.as_bytes()).unwrap();
    let mut out = String::new();
    stream.read_to_string(&mut out).unwrap();
    out
}

/// `GET target` with extra header lines; the response text.
fn get(url: &str, target: &str, headers: &str) -> String {
    exchange(
        url,
        &format!("GET {target} HTTP/1.1\r\nHost: t\r\n{headers}Connection: close\r\n\r\n"),
    )
}

/// The value of a header in a response text (names are lowercase on the wire).
fn header<'a>(response: &'a str, name: &str) -> Option<&'a str> {
    let head = response.split("\r\n\r\n").next()?;
    head.lines()
        .find_map(|l| l.strip_prefix(name)?.strip_prefix(": "))
}

#[test]
fn resolves_files_mounts_and_folders() {
    let dir = temp_site();
    let server = bind(&dir.0);
    let web = dir.0.join("web").canonicalize().unwrap();
    let file = |p: &str| Resolved::File(web.join(p));
    assert_eq!(server.resolve("/"), file("index.html"));
    assert_eq!(server.resolve("/?q=1"), file("index.html"));
    assert_eq!(
        server.resolve("/pkg/app_bg.wasm?v=1"),
        file("pkg/app_bg.wasm")
    );
    let lib = dir.0.join("vendor/lib.js").canonicalize().unwrap();
    assert_eq!(server.resolve("/vendor/lib/lib.js"), Resolved::File(lib));
    assert_eq!(
        server.resolve("/pkg?x"),
        Resolved::Redirect("/pkg/?x".into())
    );
    for missing in [
        "/vendor/lib/other.js", // in the folder, not in `only`
        "/vendor/lib/gone.js",  // in `only`, not in the folder
        "/vendor/lib/",
        "/pkg/", // a folder without index.html
        "/missing.js",
        "//pkg", // would redirect to the host `pkg`
        "/pkg//",
        "/index.html/", // the page with every relative URL broken
        "/pkg/app_bg.wasm/",
        "/pkg%0d%0a",
        "relative",
    ] {
        assert_eq!(server.resolve(missing), Resolved::NotFound, "{missing}");
    }
}

#[test]
fn nothing_outside_the_roots_and_nothing_hidden_all_404() {
    let dir = temp_site();
    let server = bind(&dir.0);
    for target in [
        "/../outside.txt",
        "/%2e%2e/outside.txt",
        "/%2E%2E/outside.txt",
        "/pkg/..%2F..%2Foutside.txt",
        "/vendor/lib/../../outside.txt",
        "/a\\..\\b",
        "/%5c..%5coutside.txt",
        "/.secret",
        "/%2esecret",
        "/./index.html",
        "/%zz",
        "/out.txt", // a symlink to a file outside
        "/outdir",  // a symlink to a folder outside: no redirect either
        "/outdir/",
        "/outdir/index.html",
    ] {
        assert_eq!(server.resolve(target), Resolved::NotFound, "{target}");
    }
    #[cfg(unix)]
    assert!(matches!(server.resolve("/same.html"), Resolved::File(_)));

    let (_dir, url) = serve(Duration::from_secs(10));
    for target in [
        "/../Cargo.toml",
        "/%2e%2e/Cargo.toml",
        "/../outside.txt",
        "/out.txt",
    ] {
        let response = get(&url, target, "");
        assert!(
            response.starts_with("HTTP/1.1 404 "),
            "{target}: {response}"
        );
        assert!(!response.contains("outside\n") && !response.contains("[package]"));
    }
}

#[test]
fn every_response_has_the_security_headers() {
    let (_dir, url) = serve(Duration::from_secs(10));
    let wasm = get(&url, "/pkg/app_bg.wasm", "");
    assert!(wasm.starts_with("HTTP/1.1 200 OK\r\n"), "{wasm}");
    assert_eq!(header(&wasm, "content-type"), Some("application/wasm"));
    assert_eq!(header(&wasm, "content-length"), Some("8"));
    assert!(wasm.ends_with("\0asm\x01\0\0\0"));
    let js = get(&url, "/main.mjs", "");
    assert_eq!(
        header(&js, "content-type"),
        Some("text/javascript; charset=utf-8")
    );
    let html = get(&url, "/", "");
    assert_eq!(
        header(&html, "content-type"),
        Some("text/html; charset=utf-8")
    );

    let post = exchange(
        &url,
        "POST / HTTP/1.1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
    );
    assert!(post.starts_with("HTTP/1.1 405 "), "{post}");
    assert_eq!(header(&post, "allow"), Some("GET, HEAD"));
    let redirect = get(&url, "/pkg?x=1", "");
    assert!(redirect.starts_with("HTTP/1.1 301 "), "{redirect}");
    assert_eq!(header(&redirect, "location"), Some("/pkg/?x=1"));

    for response in [wasm, js, html, post, redirect, get(&url, "/missing", "")] {
        assert_eq!(
            header(&response, "content-security-policy"),
            Some(CSP),
            "{response}"
        );
        assert_eq!(header(&response, "x-content-type-options"), Some("nosniff"));
        assert_eq!(header(&response, "cache-control"), Some("no-cache"));
        // Static public files: a course page on another origin may import them.
        assert_eq!(header(&response, "access-control-allow-origin"), Some("*"));
    }
    assert!(CSP
        .starts_with("default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'"));

    let head = exchange(&url, "HEAD / HTTP/1.0\r\n\r\n");
    assert!(head.starts_with("HTTP/1.0 200 OK\r\n"), "{head}");
    assert!(head.ends_with("\r\n\r\n"), "HEAD has no body: {head}");
    let bad = exchange(&url, "nonsense\r\n\r\n");
    assert!(bad.starts_with("HTTP/1.1 400 "), "{bad}");
}

#[test]
fn revalidation_answers_304_until_the_file_changes() {
    let (dir, url) = serve(Duration::from_secs(10));
    let first = get(&url, "/index.html", "");
    let etag = header(&first, "etag").expect("an ETag").to_string();
    let modified = header(&first, "last-modified")
        .expect("a Last-Modified")
        .to_string();

    let by_tag = get(&url, "/index.html", &format!("If-None-Match: {etag}\r\n"));
    assert!(by_tag.starts_with("HTTP/1.1 304 "), "{by_tag}");
    assert_eq!(header(&by_tag, "etag"), Some(etag.as_str()));
    assert_eq!(header(&by_tag, "content-security-policy"), Some(CSP));
    let by_date = get(
        &url,
        "/index.html",
        &format!("If-Modified-Since: {modified}\r\n"),
    );
    assert!(by_date.starts_with("HTTP/1.1 304 "), "{by_date}");

    // Rewritten within the same second: the date alone would say "not
    // modified", the tag says otherwise, and the tag wins.
    std::thread::sleep(Duration::from_millis(20));
    std::fs::write(dir.0.join("web/index.html"), "<!doctype html><p>new</p>").unwrap();
    let both = format!("If-None-Match: {etag}\r\nIf-Modified-Since: {modified}\r\n");
    let changed = get(&url, "/index.html", &both);
    assert!(changed.starts_with("HTTP/1.1 200 "), "{changed}");
    assert!(changed.ends_with("<p>new</p>"));
    assert_ne!(header(&changed, "etag"), Some(etag.as_str()));
}

#[test]
fn a_long_query_is_accepted() {
    let (_dir, url) = serve(Duration::from_secs(10));
    let response = get(&url, &format!("/?q={}", "a".repeat(30 * 1024)), "");
    assert!(
        response.starts_with("HTTP/1.1 200 OK\r\n"),
        "{}",
        &response[..80]
    );
    assert!(response.ends_with("<p>hi</p>"));
}

#[test]
fn keeps_connections_alive_between_requests() {
    let (_dir, url) = serve(Duration::from_secs(10));
    let two = exchange(
        &url,
        "GET /missing HTTP/1.1\r\nHost: t\r\n\r\nGET / HTTP/1.1\r\nHost: t\r\nConnection: close\r\n\r\n",
    );
    assert!(two.starts_with("HTTP/1.1 404 "), "{two}");
    assert!(two.contains("HTTP/1.1 200 OK\r\n"), "{two}");
    assert!(two.ends_with("<p>hi</p>"));
}

#[test]
fn slow_senders_neither_block_others_nor_stay_forever() {
    let timeout = Duration::from_millis(800);
    let (_dir, url) = serve(timeout);
    // Half a request head, then silence; and a connection that says nothing.
    let mut slow: Vec<TcpStream> = (0..20).map(|_| connect(&url)).collect();
    for stream in &mut slow[..10] {
        stream
            .write_all(b"GET / HTTP/1.1\r\nHost: t\r\nX-Slow: ")
            .unwrap();
    }
    let start = Instant::now();
    let response = get(&url, "/", "");
    assert!(response.starts_with("HTTP/1.1 200 OK\r\n"), "{response}");
    assert!(start.elapsed() < timeout, "waited {:?}", start.elapsed());
    // Each is closed once its head is overdue (a 408 or just the close).
    for mut stream in slow {
        let mut rest = String::new();
        let _ = stream.read_to_string(&mut rest);
        assert!(
            rest.is_empty() || rest.starts_with("HTTP/1.1 408 "),
            "{rest}"
        );
    }
    let closed_after = start.elapsed();
    assert!(
        closed_after >= timeout / 2 && closed_after < timeout * 4,
        "{closed_after:?}"
    );
}

#[test]
fn a_slowloris_does_not_keep_a_normal_request_waiting() {
    let (_dir, url) = serve(Duration::from_secs(10));
    // More idle sockets than the server has slots, then some that trickle a
    // request head a byte a second (so it never completes during the test).
    let idle: Vec<TcpStream> = (0..300).map(|_| connect(&url)).collect();
    let mut trickling: Vec<TcpStream> = (0..20).map(|_| connect(&url)).collect();
    let (stop, stopped) = std::sync::mpsc::channel::<()>();
    let trickler = std::thread::spawn(move || {
        let head = b"GET / HTTP/1.1\r\nHost: t\r\nX-Slow: aaaaaaaaaaaaaaaaaaaaaaaa";
        for byte in head.iter().cycle() {
            for stream in &mut trickling {
                let _ = stream.write_all(&[*byte]);
            }
            // The attacker's pace, a byte a second; ends as soon as told.
            if stopped.recv_timeout(Duration::from_secs(1)).is_ok() {
                break;
            }
        }
    });
    let mut waits = Vec::new();
    for _ in 0..5 {
        let start = Instant::now();
        let response = get(&url, "/", "");
        waits.push(start.elapsed());
        assert!(response.starts_with("HTTP/1.1 200 OK\r\n"), "{response}");
    }
    let _ = stop.send(());
    trickler.join().unwrap();
    drop(idle);
    let worst = waits.iter().max().unwrap();
    println!("GET under 300 idle and 20 trickling sockets: {waits:?}");
    assert!(*worst < Duration::from_secs(2), "waited {waits:?}");
}

/// `cargo xtask serve --port 0 --dir <site>/web` as a child process with its
/// stdout a pipe, read up to the `serving … at <url>` line; the child, the
/// pipe (still open) and the URL.
fn spawn_serve(
    dir: &TempSite,
) -> (
    std::process::Child,
    std::io::BufReader<std::process::ChildStdout>,
    String,
) {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["serve", "--port", "0", "--dir"])
        .arg(dir.0.join("web"))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = std::io::BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    while !line.contains("serving") {
        line.clear();
        let n = std::io::BufRead::read_line(&mut stdout, &mut line).unwrap();
        assert!(n > 0, "serve exited without printing its URL");
    }
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://"))
        .unwrap()
        .to_string();
    (child, stdout, url)
}

#[test]
fn serve_prints_its_url_and_listens_on_loopback_by_default() {
    let dir = temp_site();
    let (mut child, _stdout, url) = spawn_serve(&dir);
    let response = get(&url, "/", "");
    let _ = child.kill();
    let _ = child.wait();
    assert!(url.starts_with("http://127.0.0.1:"), "{url}");
    assert!(response.starts_with("HTTP/1.1 200 OK\r\n"), "{response}");
    assert_eq!(header(&response, "content-security-policy"), Some(CSP));
}

/// `cargo xtask serve | head -c 60`: once the reader is gone, every request
/// is still answered (the log line is lost, not the response).
#[test]
fn serve_keeps_answering_after_its_stdout_is_closed() {
    let dir = temp_site();
    let (mut child, stdout, url) = spawn_serve(&dir);
    drop(stdout);
    let responses: Vec<String> = (0..5).map(|_| get(&url, "/", "")).collect();
    let missing = get(&url, "/missing", "");
    let alive = child.try_wait().unwrap().is_none();
    let _ = child.kill();
    let _ = child.wait();
    for response in responses {
        assert!(response.starts_with("HTTP/1.1 200 OK\r\n"), "{response:?}");
    }
    assert!(missing.starts_with("HTTP/1.1 404 "), "{missing:?}");
    assert!(alive, "serve exited once its stdout was closed");
}
