//! Helpers shared by the `import_*` tests: where the FMUs are, and re-zipping an FMU with edits.
#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// `SyncController.fmu` from `$FMU_DIR` or `<repo>/target/fmu` (built by `cargo xtask fmu`).
pub fn sync_controller_fmu() -> PathBuf {
    let dir = std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"));
    let p = dir.join("SyncController.fmu");
    assert!(
        p.is_file(),
        "{} not found: run `cargo xtask fmu` first (or set FMU_DIR)",
        p.display()
    );
    p
}

/// The C test FMU built by tools/cosim/build.rs.
pub fn passthrough_fmu() -> PathBuf {
    PathBuf::from(env!("PASSTHROUGH_FMU"))
}

/// The C test FMU without fmi2DoStep.
pub fn passthrough_broken_fmu() -> PathBuf {
    PathBuf::from(env!("PASSTHROUGH_BROKEN_FMU"))
}

/// Write a zip archive with these entries.
pub fn write_zip(dst: &Path, entries: &[(String, Vec<u8>)]) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), opts).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

/// All file entries of a zip archive.
pub fn read_zip(src: &Path) -> Vec<(String, Vec<u8>)> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut out = Vec::new();
    for i in 0..archive.len() {
        let mut f = archive.by_index(i).unwrap();
        if f.is_dir() {
            continue;
        }
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        out.push((f.name().to_string(), bytes));
    }
    out
}

/// Copy `src` to `dst`, passing each entry through `edit` (return None to leave it out).
pub fn rezip(src: &Path, dst: &Path, edit: impl Fn(&str, Vec<u8>) -> Option<Vec<u8>>) {
    let entries: Vec<(String, Vec<u8>)> = read_zip(src)
        .into_iter()
        .filter_map(|(name, bytes)| edit(&name, bytes).map(|b| (name, b)))
        .collect();
    write_zip(dst, &entries);
}

/// Copy `src` to `dst` with a text replacement in modelDescription.xml.
pub fn rezip_with_xml_edit(src: &Path, dst: &Path, from: &str, to: &str) {
    rezip(src, dst, |name, bytes| {
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).unwrap();
            assert!(xml.contains(from), "modelDescription.xml has no {from:?}");
            Some(xml.replacen(from, to, 1).into_bytes())
        } else {
            Some(bytes)
        }
    });
}
