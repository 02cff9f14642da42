//! Copies, word for word, the private functions the study needs that no `#[path]` module can
//! reach (they are private to their modules) into OUT_DIR, so the study runs our own text:
//! - from crates/outputs/src/export/offset/mod.rs the raw offset ring and the crossing test
//!   (`normal`, `raw_offset_from`, `cross`, `sub`, `splits`), to time the crossing search on the raw
//!   rings;
//! - from src/bench/coverage.rs the coverage bench's field generator `field`.
use std::{env, fs, path::Path};

fn read(rel: &str) -> String {
    let p = format!("{}/../../{rel}", env!("CARGO_MANIFEST_DIR"));
    println!("cargo:rerun-if-changed={p}");
    fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// The item starting at the line `fn name(` up to its closing `}` line.
fn item(text: &str, name: &str) -> String {
    let start = text
        .find(&format!("\nfn {name}("))
        .unwrap_or_else(|| panic!("fn {name}"))
        + 1;
    let end = start + text[start..].find("\n}\n").expect("closing brace") + 3;
    text[start..end].to_string()
}

fn main() {
    let out = env::var("OUT_DIR").unwrap();
    let write = |f: &str, s: String| fs::write(Path::new(&out).join(f), s).unwrap();

    let o = read("crates/outputs/src/export/offset/mod.rs");
    let items: Vec<String> = ["normal", "raw_offset_from", "cross", "sub", "splits"]
        .iter()
        .map(|n| item(&o, n))
        .collect();
    write("offset_private.rs", items.join("\n"));

    let c = read("src/bench/coverage.rs");
    write("coverage_field.rs", item(&c, "field"));
}
