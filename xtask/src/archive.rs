//! The zip archives the xtask writes (FMUs and SSPs).

use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// One file of a zip archive the xtask writes (an FMU or an SSP).
pub struct Entry {
    name: String,
    bytes: Vec<u8>,
    executable: bool,
}

impl Entry {
    pub fn file(name: impl Into<String>, bytes: Vec<u8>) -> Entry {
        Entry {
            name: name.into(),
            bytes,
            executable: false,
        }
    }
    pub fn executable(name: impl Into<String>, bytes: Vec<u8>) -> Entry {
        Entry {
            executable: true,
            ..Entry::file(name, bytes)
        }
    }
}

/// Write the archive `out` (deflated, fixed timestamps, so that equal inputs give equal bytes).
/// An FMU inside an SSP is stored, not deflated again: it is a deflated zip already, a second
/// deflate gained 0.01 % (HexapodCircle.ssp: 8 410 364 bytes for 8 411 552 bytes of FMUs) and
/// took 1.5-3.3 s per SSP, 27 s of the twelve SSPs of `cargo xtask ssp`.
pub fn write_zip(out: &Path, entries: Vec<Entry>) -> Result<()> {
    std::fs::create_dir_all(out.parent().unwrap())?;
    let file =
        std::fs::File::create(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    for e in entries {
        let opts = if e.executable {
            opts.unix_permissions(0o755)
        } else if e.name.ends_with(".fmu") {
            opts.compression_method(zip::CompressionMethod::Stored)
        } else {
            opts
        };
        zip.start_file(e.name, opts)?;
        zip.write_all(&e.bytes)?;
    }
    zip.finish()?;
    eprintln!("xtask: wrote {}", out.display());
    Ok(())
}
