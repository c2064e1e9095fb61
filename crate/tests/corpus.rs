//! The CLI's outputs on a committed corpus (`crate/tests/corpus/`): some
//! two hundred inputs over every command, both models, every scheme kind
//! and both output formats, with the bytes each printed when the corpus
//! was written (`cargo xtask corpus`, which lists the entries a change
//! alters). A success must print the same bytes; a refusal must keep its
//! exit status and the field it names (its words may improve).
#![cfg(not(target_arch = "wasm32"))]

#[path = "corpus/entry.rs"]
mod entry;

use std::path::Path;

#[test]
fn the_cli_prints_what_the_corpus_holds() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let entries = entry::entries(&dir);
    assert!(entries.len() >= 200, "{} entries", entries.len());
    let got = entry::run_all(Path::new(env!("CARGO_BIN_EXE_rotmod")), &dir, &entries);
    let mut differ = Vec::new();
    for (e, o) in entries.iter().zip(&got) {
        match entry::expected(&dir, &e.name) {
            Some(want) if want == *o => {}
            Some(_) => differ.push(format!("{} (differs)", e.name)),
            None => differ.push(format!("{} (no expected outcome)", e.name)),
        }
    }
    assert!(
        differ.is_empty(),
        "{} of {} entries changed; `cargo xtask corpus` writes them again: {}",
        differ.len(),
        entries.len(),
        differ.join(", ")
    );
}
