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

/// The page's entry module, and the one the single file replaces by one
/// that instantiates the inlined WASM.
const ENTRY: &str = "main";
const ENGINE: &str = "engine";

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

/// A module's id from its path under web/js without `.js` (`calculator/panel`),
/// and the variable its exports are bound to in the bundle.
fn var(id: &str) -> String {
    format!("__{}", id.replace(['/', '-'], "_"))
}

/// The id an import's specifier names, resolved against the importing
/// module's folder: only relative `./` or `../` paths to `.js` files.
fn resolve_import(from: &str, spec: &str) -> Option<String> {
    let path = spec.strip_suffix(".js")?;
    if !(path.starts_with("./") || path.starts_with("../")) {
        return None;
    }
    let mut parts: Vec<&str> = from.split('/').collect();
    parts.pop();
    for piece in path.split('/') {
        match piece {
            "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

/// The `import { … } from '…';` lines of a module: the names (as written)
/// and the id of the module they come from. Any other form of import is
/// refused, so the bundle cannot silently miss one.
fn imports(id: &str, source: &str) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for line in source.lines() {
        let t = line.trim_start();
        if !(t.starts_with("import ") || t.starts_with("import{") || t.starts_with("export {")) {
            // A JSDoc type may name a module (`typeof import('…')`): a
            // comment, not code to bundle.
            let comment = t.starts_with("//") || t.starts_with("/*") || t.starts_with('*');
            if t.contains("import(") && !comment {
                return Err(format!(
                    "{id}.js: dynamic import cannot be bundled: `{line}`"
                ));
            }
            continue;
        }
        let bad = || {
            format!("{id}.js: only `import {{ a, b }} from './x.js';` on one line can be bundled: `{line}`")
        };
        let rest = t.strip_prefix("import").ok_or_else(bad)?.trim_start();
        let (names, from) = rest.split_once(" from ").ok_or_else(bad)?;
        let names = names.trim();
        if !(names.starts_with('{') && names.ends_with('}')) {
            return Err(bad());
        }
        let spec = from.trim().trim_end_matches(';').trim_matches('\'');
        let dep = resolve_import(id, spec).ok_or_else(bad)?;
        out.push((names.to_string(), dep));
    }
    Ok(out)
}

/// One module as a function scope: `import { a, b as c } from './x.js'`
/// becomes `const { a, b: c } = __x;` and its `export`ed names are
/// returned. The page's modules keep to that form (named imports, `export
/// function|const|class`).
fn wrap_module(id: &str, source: &str) -> Result<String> {
    let mut body = String::new();
    let mut exports = Vec::new();
    let deps = imports(id, source)?;
    let mut deps = deps.iter();
    for line in source.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("import ") {
            let (names, dep) = deps.next().expect("imports() read this line");
            body.push_str(&format!(
                "const {} = {};\n",
                names.replace(" as ", ": "),
                var(dep)
            ));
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
                .ok_or_else(|| format!("{id}.js: cannot bundle the export `{line}`"))?;
            exports.push(ident.to_string());
            body.push_str(rest);
            body.push('\n');
        } else {
            body.push_str(line);
            body.push('\n');
        }
    }
    Ok(format!(
        "const {} = (() => {{\n{body}return {{ {} }};\n}})();\n",
        var(id),
        exports.join(", ")
    ))
}

/// Every module `ENTRY` reaches through its imports, each after the ones it
/// imports (depth first); `source(id)` reads one. A cycle is refused: the
/// bundle's scopes need their imports defined before them.
fn module_order(source: &dyn Fn(&str) -> Result<String>) -> Result<Vec<(String, String)>> {
    fn visit(
        id: &str,
        source: &dyn Fn(&str) -> Result<String>,
        path: &mut Vec<String>,
        done: &mut Vec<(String, String)>,
    ) -> Result {
        if done.iter().any(|(d, _)| d == id) {
            return Ok(());
        }
        if path.iter().any(|p| p == id) {
            return Err(format!(
                "the page's modules import each other in a cycle: {} → {id}",
                path.join(" → ")
            ));
        }
        let text = source(id)?;
        path.push(id.to_string());
        for (_, dep) in imports(id, &text)? {
            visit(&dep, source, path, done)?;
        }
        path.pop();
        done.push((id.to_string(), text));
        Ok(())
    }
    let mut done = Vec::new();
    visit(ENTRY, source, &mut Vec::new(), &mut done)?;
    Ok(done)
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Keeps `</script` out of inlined code.
fn script_safe(js: &str) -> String {
    js.replace("</script", "<\\/script")
}

/// The documents the page links to, by the path its links name: the
/// single file carries them, so its links work when it is shared alone.
pub fn linked_docs(root: &Path, html: &str) -> Result<Vec<(String, String)>> {
    let mut out: Vec<(String, String)> = Vec::new();
    for part in html.split("href=\"").skip(1) {
        let path = part.split('"').next().unwrap_or_default();
        if path.ends_with(".md") && !path.contains(':') && !out.iter().any(|(p, _)| p == path) {
            out.push((path.to_string(), read(&root.join(path))?));
        }
    }
    Ok(out)
}

pub fn standalone(web: &Path, nomod_js: &Path, wasm: &Path) -> Result<String> {
    let html = read(&web.join("index.html"))?;
    let root = web.parent().ok_or("web/ has a parent")?;
    let docs: String = linked_docs(root, &html)?
        .iter()
        .map(|(path, text)| {
            format!(
                "<script type=\"text/plain\" data-doc=\"{path}\">{}</script>\n",
                script_safe(text)
            )
        })
        .collect();
    let css = read(&web.join("style.css"))?;
    let bytes = std::fs::read(wasm).map_err(|e| format!("cannot read {}: {e}", wasm.display()))?;
    let mut bundle = String::from("'use strict';\n");
    let source = |id: &str| {
        if id == ENGINE {
            Ok(STANDALONE_ENGINE.to_string())
        } else {
            read(&web.join(format!("js/{id}.js")))
        }
    };
    for (id, text) in module_order(&source)? {
        bundle.push_str(&wrap_module(&id, &text)?);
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
            out.push_str(&docs);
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

/// The headers a host of the page should send, as `cargo xtask serve`
/// sends them (README, hosting): who may frame the page (a meta tag
/// cannot say it), no type sniffing, no referrer to other sites.
pub const SECURITY_HEADERS: &str = "Content-Security-Policy: frame-ancestors 'self'\r\n\
     X-Content-Type-Options: nosniff\r\n\
     Referrer-Policy: no-referrer\r\n";

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        // The model documentation the page links to, shown as text.
        Some("md") => "text/plain; charset=utf-8",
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
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\n{SECURITY_HEADERS}Connection: close\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes())?;
    if method != "HEAD" {
        stream.write_all(&body)?;
    }
    stream.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_server_sends_the_types_and_the_security_headers() {
        let dir = std::env::temp_dir().join(format!("rotmod-site-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("index.html"), "<p>hi</p>").unwrap();
        std::fs::write(dir.join("m.wasm"), b"\0asm").unwrap();
        let server = Server::bind(&dir, 0).unwrap();
        let addr = server.addr();
        std::thread::spawn(move || server.run_forever());
        for (path, kind) in [
            ("/", "text/html; charset=utf-8"),
            ("/m.wasm", "application/wasm"),
        ] {
            let mut c = TcpStream::connect(addr).unwrap();
            write!(c, "GET {path} HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
            let mut text = String::new();
            std::io::Read::read_to_string(&mut c, &mut text).unwrap();
            let head = text.split("\r\n\r\n").next().unwrap();
            assert!(
                head.contains(&format!("Content-Type: {kind}\r\n")),
                "{head}"
            );
            for line in SECURITY_HEADERS.split("\r\n").filter(|l| !l.is_empty()) {
                assert!(head.contains(line), "{path}: {line} missing from {head}");
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    fn modules<'a>(files: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Result<String> + 'a {
        move |id| {
            files
                .iter()
                .find(|(f, _)| *f == id)
                .map(|(_, t)| t.to_string())
                .ok_or_else(|| format!("no module {id}"))
        }
    }

    #[test]
    fn modules_come_after_what_they_import() {
        let files = [
            (
                "main",
                "import { a } from './panel/x.js';\nimport { b } from './y.js';\n",
            ),
            (
                "panel/x",
                "import { b as c } from '../y.js';\nexport const a = c;\n",
            ),
            ("y", "export function b() {}\n"),
        ];
        let order: Vec<String> = module_order(&modules(&files))
            .unwrap()
            .into_iter()
            .map(|(id, _)| id)
            .collect();
        assert_eq!(order, ["y", "panel/x", "main"]);
        let x = wrap_module("panel/x", files[1].1).unwrap();
        assert!(x.contains("const { b: c } = __y;"), "{x}");
        assert!(x.starts_with("const __panel_x = "), "{x}");
        assert!(x.contains("return { a };"), "{x}");
    }

    #[test]
    fn cycles_and_other_import_forms_are_refused() {
        let cycle = [
            ("main", "import { a } from './a.js';\n"),
            ("a", "import { b } from './b.js';\nexport const a = 1;\n"),
            ("b", "import { a } from './a.js';\nexport const b = 1;\n"),
        ];
        let e = module_order(&modules(&cycle)).unwrap_err();
        assert!(e.contains("main → a → b → a"), "{e}");
        for bad in [
            "import * as m from './a.js';",
            "import a from './a.js';",
            "import { a } from 'a';",
            "import {\n  a } from './a.js';",
            "const m = await import('./a.js');",
        ] {
            let files = [("main", bad), ("a", "export const a = 1;\n")];
            assert!(module_order(&modules(&files)).is_err(), "{bad}");
        }
    }
}
