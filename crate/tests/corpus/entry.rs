//! One entry of the CLI corpus (`crate/tests/corpus/`): the command's
//! arguments and its input file, run through the binary, and what it
//! gave: the bytes it printed, or for a refusal its exit status and the
//! field path its message names. Shared by the corpus test, which compares,
//! and `cargo xtask corpus`, which writes the expected outcomes.
// Each of its two users takes a part of it.
#![allow(dead_code)]

use std::path::Path;
use std::process::Command;

/// An entry of `corpus.json`.
pub struct Entry {
    pub name: String,
    pub args: Vec<String>,
    /// The input file, relative to the corpus; none for commands that read none.
    pub input: Option<String>,
}

/// What an entry gave.
#[derive(Debug, PartialEq)]
pub enum Outcome {
    Printed(Vec<u8>),
    Refused { status: i32, path: String },
}

/// The entries of `dir/corpus.json`.
pub fn entries(dir: &Path) -> Vec<Entry> {
    let text = std::fs::read_to_string(dir.join("corpus.json")).expect("the corpus's list");
    let list: serde_json::Value = serde_json::from_str(&text).expect("corpus.json is JSON");
    let field = |e: &serde_json::Value, k: &str| e[k].as_str().map(str::to_string);
    list.as_array()
        .expect("a list of entries")
        .iter()
        .map(|e| Entry {
            name: field(e, "name").expect("an entry's name"),
            args: e["args"]
                .as_array()
                .expect("an entry's args")
                .iter()
                .map(|a| a.as_str().expect("text").to_string())
                .collect(),
            input: field(e, "input"),
        })
        .collect()
}

/// Runs `e` through `binary`: the field path is what the one-line message
/// names before its first ": " (`rotmod: bias[1]: …`).
pub fn run(binary: &Path, dir: &Path, e: &Entry) -> Outcome {
    let mut c = Command::new(binary);
    c.args(&e.args);
    if let Some(input) = &e.input {
        c.arg(dir.join(input));
    }
    let out = c.output().expect("the binary runs");
    if out.status.success() {
        return Outcome::Printed(out.stdout);
    }
    let err = String::from_utf8_lossy(&out.stderr);
    let message = err.strip_prefix("rotmod: ").unwrap_or(&err);
    Outcome::Refused {
        status: out.status.code().unwrap_or(-1),
        path: message.split(": ").next().unwrap_or("").trim().to_string(),
    }
}

/// The expected outcome's file name and bytes.
pub fn file_of(name: &str, o: &Outcome) -> (String, Vec<u8>) {
    match o {
        Outcome::Printed(bytes) => (format!("{name}.out"), bytes.clone()),
        Outcome::Refused { status, path } => (
            format!("{name}.refusal"),
            format!("status {status}\npath {path}\n").into_bytes(),
        ),
    }
}

/// The expected outcome of `name`, from `dir/expected/`.
pub fn expected(dir: &Path, name: &str) -> Option<Outcome> {
    let at = dir.join("expected");
    if let Ok(bytes) = std::fs::read(at.join(format!("{name}.out"))) {
        return Some(Outcome::Printed(bytes));
    }
    let text = std::fs::read_to_string(at.join(format!("{name}.refusal"))).ok()?;
    let mut lines = text.lines();
    let status = lines.next()?.strip_prefix("status ")?.parse().ok()?;
    let path = lines.next()?.strip_prefix("path ")?.to_string();
    Some(Outcome::Refused { status, path })
}

/// Runs every entry over the machine's cores, in the entries' order.
pub fn run_all(binary: &Path, dir: &Path, entries: &[Entry]) -> Vec<Outcome> {
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<Outcome>>> = entries
        .iter()
        .map(|_| std::sync::Mutex::new(None))
        .collect();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(e) = entries.get(k) else { break };
                *slots[k].lock().expect("a slot") = Some(run(binary, dir, e));
            });
        }
    });
    slots
        .into_iter()
        .map(|m| m.into_inner().expect("a slot").expect("every entry ran"))
        .collect()
}
