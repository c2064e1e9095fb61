//! The static site: copying it, bundling it into one self-contained HTML
//! file, and serving it on 127.0.0.1.

use std::io::{BufRead, BufReader, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};

use base64::Engine as _;

use crate::Result;

pub fn copy_dir(from: &Path, to: &Path) -> Result {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    for entry in
        std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?
    {
        let entry = entry.map_err(|e| e.to_string())?;
        let path = entry.path();
        let target = to.join(entry.file_name());
        if path.is_dir() {
            copy_dir(&path, &target)?;
        } else {
            std::fs::copy(&path, &target)
                .map_err(|e| format!("cannot copy {}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// The page's modules in dependency order; engine.js is replaced by one
/// that instantiates the inlined WASM.
const MODULES: [&str; 9] = [
    "units", "simulate", "size", "state", "form", "results", "charts", "export", "main",
];

/// The single file's engine: the inlined WASM compiled once, instantiated
/// here and handed to each worker, which runs the inlined worker script
/// (from a blob: URL, as a file:// page may start no other).
const STANDALONE_ENGINE: &str = "let compiled = null;
let workerUrl = null;

export async function loadEngine() {
  const text = atob(ROTMOD_WASM_BASE64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  compiled = await WebAssembly.compile(bytes);
  await wasm_bindgen({ module_or_path: compiled });
  return wasm_bindgen;
}

export function newWorker() {
  if (!workerUrl) {
    const source = document.getElementById('rotmod-worker').textContent;
    workerUrl = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
  }
  const worker = new Worker(workerUrl);
  worker.postMessage({ wasm: compiled });
  return worker;
}
";

/// The single file's worker, after the wasm-bindgen glue and jobs.js: the
/// first message brings the compiled WASM, every later one is a job.
const STANDALONE_WORKER: &str = "let ready = null;
self.onmessage = async (event) => {
  if (event.data && event.data.wasm) {
    ready = wasm_bindgen({ module_or_path: event.data.wasm });
    return;
  }
  await ready;
  __jobs.handle(wasm_bindgen, event.data, (message, transfer) => self.postMessage(message, transfer));
};
";

const STANDALONE_CSP: &str =
    "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; \
script-src 'unsafe-inline' 'wasm-unsafe-eval'; worker-src blob:; style-src 'unsafe-inline'; \
img-src blob: data:; object-src 'none'; base-uri 'none'\">";

/// One module as a function scope: `import {a, b} from './x.js'` becomes
/// `const {a, b} = __x;` and its `export`ed names are returned. The page's
/// modules keep to that form (named imports, `export function|const|class`).
fn wrap_module(name: &str, source: &str) -> Result<String> {
    let mut body = String::new();
    let mut exports = Vec::new();
    for line in source.lines() {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix("import ") {
            let (names, from) = rest
                .split_once(" from ")
                .ok_or_else(|| format!("{name}.js: cannot bundle the import `{line}`"))?;
            let module = from.trim().trim_end_matches(';').trim_matches('\'');
            let module = module
                .strip_prefix("./")
                .and_then(|m| m.strip_suffix(".js"));
            let module = module.ok_or_else(|| {
                format!("{name}.js: only ./x.js imports can be bundled: `{line}`")
            })?;
            body.push_str(&format!("const {names} = __{module};\n"));
        } else if let Some(rest) = trimmed.strip_prefix("export ") {
            let decl = rest.trim_start_matches("async ");
            let ident = decl
                .split_whitespace()
                .nth(1)
                .map(|w| {
                    w.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '$'))
                        .next()
                        .unwrap_or("")
                })
                .filter(|w| !w.is_empty())
                .ok_or_else(|| format!("{name}.js: cannot bundle the export `{line}`"))?;
            exports.push(ident.to_string());
            body.push_str(rest);
            body.push('\n');
        } else {
            body.push_str(line);
            body.push('\n');
        }
    }
    Ok(format!(
        "const __{name} = (() => {{\n{body}return {{ {} }};\n}})();\n",
        exports.join(", ")
    ))
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Keeps `</script` out of inlined code.
fn script_safe(js: &str) -> String {
    js.replace("</script", "<\\/script")
}

pub fn standalone(web: &Path, nomod_js: &Path, wasm: &Path) -> Result<String> {
    let html = read(&web.join("index.html"))?;
    let css = read(&web.join("style.css"))?;
    let bytes = std::fs::read(wasm).map_err(|e| format!("cannot read {}: {e}", wasm.display()))?;
    let mut bundle = String::from("'use strict';\n");
    bundle.push_str(&wrap_module("engine", STANDALONE_ENGINE)?);
    for m in MODULES {
        bundle.push_str(&wrap_module(m, &read(&web.join(format!("js/{m}.js")))?)?);
    }
    let glue = read(nomod_js)?;
    // Not run by the page: the text its workers start from.
    let worker = format!(
        "{glue}\n{}{STANDALONE_WORKER}",
        wrap_module("jobs", &read(&web.join("js/jobs.js"))?)?
    );
    let scripts = format!(
        "<script>{}</script>\n<script type=\"text/plain\" id=\"rotmod-worker\">{}</script>\n<script>const ROTMOD_WASM_BASE64 = \"{}\";\n{}</script>",
        script_safe(&glue),
        script_safe(&worker),
        base64::engine::general_purpose::STANDARD.encode(bytes),
        script_safe(&bundle)
    );
    let mut out = String::with_capacity(html.len() + scripts.len() + css.len());
    for line in html.lines() {
        let t = line.trim();
        if t.starts_with("<meta http-equiv=\"Content-Security-Policy\"") {
            out.push_str(STANDALONE_CSP);
        } else if t == "<link rel=\"stylesheet\" href=\"style.css\">" {
            out.push_str(&format!("<style>\n{css}</style>"));
        } else if t == "<script type=\"module\" src=\"js/main.js\"></script>" {
            out.push_str(&scripts);
        } else {
            out.push_str(line);
        }
        out.push('\n');
    }
    for needle in ["<style>", "ROTMOD_WASM_BASE64 =", "'unsafe-inline'"] {
        if !out.contains(needle) {
            return Err(format!(
                "standalone build: index.html no longer has the line that `{needle}` replaces"
            ));
        }
    }
    Ok(out)
}

/// A static file server for dist/, on 127.0.0.1 only.
pub struct Server {
    listener: TcpListener,
    root: PathBuf,
}

impl Server {
    /// Binds `port`, or the next free one of the 20 after it (0: any free port).
    pub fn bind(root: &Path, port: u16) -> Result<Server> {
        let tries = if port == 0 { 1 } else { 20 };
        for p in 0..tries {
            if let Ok(listener) = TcpListener::bind(("127.0.0.1", port.saturating_add(p))) {
                return Ok(Server {
                    listener,
                    root: root.to_path_buf(),
                });
            }
        }
        Err(format!("no free port on 127.0.0.1 from {port}"))
    }

    pub fn addr(&self) -> SocketAddr {
        self.listener
            .local_addr()
            .expect("a bound socket has an address")
    }

    pub fn run_forever(self) {
        for stream in self.listener.incoming().flatten() {
            let root = self.root.clone();
            std::thread::spawn(move || {
                let _ = respond(&root, stream);
            });
        }
    }
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    }
}

/// The file a request path names under `root`, or None for anything that
/// would leave it.
fn resolve(root: &Path, target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next()?;
    let mut out = root.to_path_buf();
    for c in Path::new(path.trim_start_matches('/')).components() {
        match c {
            Component::Normal(p) => out.push(p),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if out.is_dir() {
        out.push("index.html");
    }
    out.is_file().then_some(out)
}

fn respond(root: &Path, mut stream: TcpStream) -> std::io::Result<()> {
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut request = String::new();
    reader.read_line(&mut request)?;
    loop {
        let mut header = String::new();
        if reader.read_line(&mut header)? == 0 || header == "\r\n" || header == "\n" {
            break;
        }
    }
    let mut parts = request.split_whitespace();
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or("/"));
    let (status, kind, body) = match (method, resolve(root, target)) {
        ("GET" | "HEAD", Some(path)) => ("200 OK", content_type(&path), std::fs::read(&path)?),
        ("GET" | "HEAD", None) => (
            "404 Not Found",
            "text/plain; charset=utf-8",
            b"not found\n".to_vec(),
        ),
        _ => (
            "405 Method Not Allowed",
            "text/plain; charset=utf-8",
            b"method not allowed\n".to_vec(),
        ),
    };
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes())?;
    if method != "HEAD" {
        stream.write_all(&body)?;
    }
    stream.flush()
}
