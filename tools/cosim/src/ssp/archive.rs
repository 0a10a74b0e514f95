//! `.ssp` archives and bare `.ssd` directories: open (extract, parse, load the bound parameter
//! sets), list and switch parameter sets, and write an `.ssp`.

use std::collections::BTreeSet;
use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use super::SspError;
use super::model::*;
use super::xml;

/// The SSD's file name inside an SSP (the default variant).
pub const SSD_FILE_NAME: &str = "SystemStructure.ssd";
const RESOURCES: &str = "resources";

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> SspError + '_ {
    move |source| SspError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// An opened SSP: an `.ssp` zip extracted into a temporary directory (removed when this value is
/// dropped), or a bare `SystemStructure.ssd` whose sources are relative to its directory.
#[derive(Debug)]
pub struct SspArchive {
    origin: PathBuf,
    root: PathBuf,
    ssd_path: PathBuf,
    system: System,
    _tempdir: Option<tempfile::TempDir>,
}

impl SspArchive {
    /// Open an `.ssp` archive (a zip, recognized by its content), a bare `.ssd` file, or a
    /// directory containing `SystemStructure.ssd`. Parses the SSD and loads every bound `.ssv`
    /// (into `ParameterBinding::values`).
    pub fn open(path: impl AsRef<Path>) -> Result<SspArchive, SspError> {
        let path = path.as_ref();
        let meta = fs::metadata(path).map_err(io_err(path))?;
        let (root, ssd_path, tempdir) = if meta.is_dir() {
            (path.to_path_buf(), path.join(SSD_FILE_NAME), None)
        } else if is_zip(path)? {
            let dir = tempfile::Builder::new()
                .prefix("cosim-ssp-")
                .tempdir()
                .map_err(io_err(path))?;
            let file = fs::File::open(path).map_err(io_err(path))?;
            let zip_err = |e: zip::result::ZipError| SspError::Zip {
                path: path.to_path_buf(),
                message: e.to_string(),
            };
            let mut zip = zip::ZipArchive::new(file).map_err(zip_err)?;
            // `extract` refuses entries that would escape the directory.
            zip.extract(dir.path()).map_err(zip_err)?;
            let root = dir.path().to_path_buf();
            let ssd = root.join(SSD_FILE_NAME);
            if !ssd.is_file() {
                return Err(SspError::NotFound(format!(
                    "{}: no {SSD_FILE_NAME} at the root of the archive",
                    path.display()
                )));
            }
            (root, ssd, Some(dir))
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssp"))
        {
            return Err(SspError::Zip {
                path: path.to_path_buf(),
                message: "not a zip file".into(),
            });
        } else {
            let parent = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            (parent, path.to_path_buf(), None)
        };
        let text = fs::read_to_string(&ssd_path).map_err(io_err(&ssd_path))?;
        let what = if tempdir.is_some() {
            format!("{}!/{SSD_FILE_NAME}", path.display())
        } else {
            ssd_path.display().to_string()
        };
        let system = xml::parse_ssd(&text, &what)?;
        let mut archive = SspArchive {
            origin: path.to_path_buf(),
            root,
            ssd_path,
            system,
            _tempdir: tempdir,
        };
        let mut system = std::mem::take(&mut archive.system);
        archive.load_bindings(&mut system)?;
        archive.system = system;
        Ok(archive)
    }

    fn load_bindings(&self, system: &mut System) -> Result<(), SspError> {
        let bindings = system.parameter_bindings.iter_mut().chain(
            system
                .components
                .iter_mut()
                .flat_map(|c| c.parameter_bindings.iter_mut()),
        );
        for b in bindings {
            if let Some(source) = &b.source {
                b.values = Some(self.read_parameter_set(source)?);
            }
        }
        Ok(())
    }

    /// The system, with the bound parameter sets loaded.
    pub fn system(&self) -> &System {
        &self.system
    }

    /// The path given to [`SspArchive::open`].
    pub fn path(&self) -> &Path {
        &self.origin
    }

    /// The directory sources are resolved against (the extraction directory of a zip, which
    /// lives as long as this value).
    pub fn root_dir(&self) -> &Path {
        &self.root
    }

    /// The SSD file on disk.
    pub fn ssd_path(&self) -> &Path {
        &self.ssd_path
    }

    /// The file on disk for a source URI of the SSD: a relative path (resolved against the
    /// SSD's directory; in an `.ssp` archive, a path that leaves the archive with `..` is
    /// resolved against the directory holding the `.ssp` file), an absolute path, or a `file:`
    /// URI (`file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path`). Other schemes,
    /// fragments and queries are refused.
    pub fn file_path(&self, source: &str) -> Result<PathBuf, SspError> {
        let p = match local_source(source)? {
            Local::Absolute(p) => p,
            Local::Relative(rel) => self.resolve_relative(&rel),
        };
        if p.is_file() {
            Ok(p)
        } else {
            Err(SspError::NotFound(format!(
                "'{source}' (resolved to {}) is not a file; sources are resolved against the SSD's directory (of {})",
                p.display(),
                self.origin.display()
            )))
        }
    }

    /// `rel` (`/`-separated, may start with `..` parts) against the SSD's directory.
    fn resolve_relative(&self, rel: &str) -> PathBuf {
        let ups = rel.split('/').take_while(|p| *p == "..").count();
        let rest: Vec<&str> = rel.split('/').skip(ups).collect();
        let base = if ups > 0 && self._tempdir.is_some() {
            // Out of the archive: from the folder of the .ssp file, one `..` being the archive.
            let mut b = match self.origin.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            for _ in 1..ups {
                b.push("..");
            }
            b
        } else {
            let mut b = self.root.clone();
            for _ in 0..ups {
                b.push("..");
            }
            b
        };
        rest.iter().fold(base, |b, p| b.join(p))
    }

    /// Read and parse an `.ssv` of the archive.
    pub fn read_parameter_set(&self, source: &str) -> Result<ParameterSet, SspError> {
        let p = self.file_path(source)?;
        let text = fs::read_to_string(&p).map_err(io_err(&p))?;
        xml::parse_ssv(&text, source)
    }

    /// The names of the parameter sets: the stems of all `resources/*.ssv`, sorted.
    pub fn parameter_sets(&self) -> Vec<String> {
        let Ok(dir) = fs::read_dir(self.root.join(RESOURCES)) else {
            return Vec::new();
        };
        let mut names: Vec<String> = dir
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "ssv"))
            .filter_map(|p| p.file_stem().and_then(|s| s.to_str()).map(str::to_string))
            .collect();
        names.sort();
        names
    }

    /// The parameter set `resources/<name>.ssv`.
    pub fn parameter_set(&self, name: &str) -> Result<ParameterSet, SspError> {
        if !self.parameter_sets().iter().any(|n| n == name) {
            return Err(SspError::UnknownParameterSet {
                name: name.into(),
                available: self.parameter_sets(),
            });
        }
        self.read_parameter_set(&set_source(name))
    }
}

fn set_source(name: &str) -> String {
    format!("{RESOURCES}/{name}.ssv")
}

/// The set name if `source` is `resources/<name>.ssv`.
fn set_name_of(source: &str) -> Option<String> {
    let rel = relative_source(source).ok()?;
    let mut parts = rel.split('/');
    let (dir, file, rest) = (parts.next()?, parts.next()?, parts.next());
    if dir != RESOURCES || rest.is_some() {
        return None;
    }
    file.strip_suffix(".ssv")
        .filter(|s| !s.is_empty())
        .map(str::to_string)
}

impl System {
    /// This system with parameter set `name` (`resources/<name>.ssv` of `archive`) bound
    /// instead of the default one; see the module documentation for which bindings are
    /// swapped. The new set's values are loaded into the binding.
    pub fn with_parameter_set(&self, archive: &SspArchive, name: &str) -> Result<System, SspError> {
        let available = archive.parameter_sets();
        if !available.iter().any(|n| n == name) {
            return Err(SspError::UnknownParameterSet {
                name: name.into(),
                available,
            });
        }
        let new_source = set_source(name);
        let new_set = archive.read_parameter_set(&new_source)?;
        let new_names: BTreeSet<&str> =
            new_set.parameters.iter().map(|(n, _)| n.as_str()).collect();

        // (binding index in all_bindings order, shares a name with the new set)
        let mut candidates: Vec<(usize, bool)> = Vec::new();
        for (i, (_, b)) in self.all_bindings().enumerate() {
            let Some(current) = b.source.as_deref().and_then(set_name_of) else {
                continue;
            };
            if !available.contains(&current) {
                continue;
            }
            let current_set = match &b.values {
                Some(v) => v.clone(),
                None => archive.read_parameter_set(b.source.as_deref().unwrap_or_default())?,
            };
            let shares = current_set
                .parameters
                .iter()
                .any(|(n, _)| new_names.contains(n.as_str()));
            candidates.push((i, shares));
        }
        let mut chosen: Vec<usize> = candidates
            .iter()
            .filter(|(_, s)| *s)
            .map(|(i, _)| *i)
            .collect();
        if chosen.is_empty() && candidates.len() == 1 {
            chosen.push(candidates[0].0);
        }
        if chosen.is_empty() {
            return Err(SspError::NotFound(format!(
                "system '{}' has no parameter binding to a set in {RESOURCES}/*.ssv that parameter set '{name}' could replace",
                self.name
            )));
        }
        let mut out = self.clone();
        let bindings = out.parameter_bindings.iter_mut().chain(
            out.components
                .iter_mut()
                .flat_map(|c| c.parameter_bindings.iter_mut()),
        );
        for (i, b) in bindings.enumerate() {
            if chosen.contains(&i) {
                b.source = Some(new_source.clone());
                b.values = Some(new_set.clone());
            }
        }
        Ok(out)
    }
}

fn is_zip(path: &Path) -> Result<bool, SspError> {
    let mut f = fs::File::open(path).map_err(io_err(path))?;
    let mut magic = [0u8; 4];
    match f.read_exact(&mut magic) {
        Ok(()) => Ok(&magic == b"PK\x03\x04" || &magic == b"PK\x05\x06"),
        Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => Ok(false),
        Err(e) => Err(SspError::Io {
            path: path.to_path_buf(),
            source: e,
        }),
    }
}

/// A source URI as a safe relative path with `/` separators (percent-decoded).
fn relative_source(source: &str) -> Result<String, SspError> {
    let unsupported = |why: &str| SspError::Unsupported(format!("source URI '{source}': {why}"));
    if source.contains('#') || source.contains('?') {
        return Err(unsupported("fragments and queries are not supported"));
    }
    if source.starts_with('/') || source.contains('\\') {
        return Err(unsupported(
            "only relative URIs inside the SSP are supported",
        ));
    }
    if let Some(colon) = source.find(':') {
        if !source[..colon].contains('/') {
            return Err(unsupported(
                "URI schemes are not supported, use a path relative to the SSD",
            ));
        }
    }
    let decoded = percent_decode(source).ok_or_else(|| unsupported("bad percent-encoding"))?;
    let mut parts = Vec::new();
    for part in decoded.split('/') {
        match part {
            "" | "." => {}
            ".." => return Err(unsupported("'..' is not supported")),
            p => parts.push(p),
        }
    }
    if parts.is_empty() {
        return Err(unsupported("empty path"));
    }
    Ok(parts.join("/"))
}

/// A source URI for reading: an absolute path, or a relative `/`-separated path that may
/// start with `..` parts.
enum Local {
    Absolute(PathBuf),
    Relative(String),
}

fn local_source(source: &str) -> Result<Local, SspError> {
    let unsupported = |why: &str| SspError::Unsupported(format!("source URI '{source}': {why}"));
    if source.contains('#') || source.contains('?') {
        return Err(unsupported("fragments and queries are not supported"));
    }
    let decoded = percent_decode(source).ok_or_else(|| unsupported("bad percent-encoding"))?;
    if let Some(rest) = decoded.strip_prefix("file:") {
        let path = rest
            .strip_prefix("//localhost")
            .or_else(|| rest.strip_prefix("//").filter(|r| r.starts_with('/')))
            .unwrap_or(rest);
        if !path.starts_with('/') {
            return Err(unsupported(
                "a file: URI must name an absolute path (file:///dir/x.fmu)",
            ));
        }
        return Ok(Local::Absolute(PathBuf::from(path)));
    }
    if let Some(colon) = decoded.find(':') {
        if !decoded[..colon].contains('/') {
            return Err(unsupported(
                "only file: URIs and paths are supported (relative to the SSD, or absolute)",
            ));
        }
    }
    if decoded.starts_with('/') {
        return Ok(Local::Absolute(PathBuf::from(decoded)));
    }
    if decoded.contains('\\') {
        return Err(unsupported("use '/' as the path separator"));
    }
    let mut parts: Vec<&str> = Vec::new();
    for part in decoded.split('/') {
        match part {
            "" | "." => {}
            ".." if parts.last().is_some_and(|p| *p != "..") => {
                parts.pop();
            }
            p => parts.push(p),
        }
    }
    if parts.is_empty() {
        return Err(unsupported("empty path"));
    }
    Ok(Local::Relative(parts.join("/")))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Write an `.ssp` archive: `SystemStructure.ssd` (from `system`), each `(inner_path,
/// local_path)` of `files` (the FMUs, e.g. `("resources/PrrPlant.fmu", path)`), and each
/// parameter set as `resources/<set.name>.ssv`.
///
/// Checks first (all problems reported at once): inner paths are relative and unique, every
/// component source and every binding source is among the written files. Entries get a fixed
/// timestamp so the archive is reproducible; the file is written atomically.
pub fn write_ssp<S, P>(
    path: impl AsRef<Path>,
    system: &System,
    files: &[(S, P)],
    parameter_sets: &[ParameterSet],
) -> Result<(), SspError>
where
    S: AsRef<str>,
    P: AsRef<Path>,
{
    let path = path.as_ref();
    let mut problems = Vec::new();
    let mut entries: BTreeSet<String> = BTreeSet::new();
    let mut add_entry = |inner: &str, problems: &mut Vec<String>| -> Option<String> {
        match relative_source(inner) {
            Ok(rel) if rel == SSD_FILE_NAME => {
                problems.push(format!(
                    "'{inner}': {SSD_FILE_NAME} is written from the system"
                ));
                None
            }
            Ok(rel) => {
                if !entries.insert(rel.clone()) {
                    problems.push(format!("'{inner}' is given twice"));
                    None
                } else {
                    Some(rel)
                }
            }
            Err(e) => {
                problems.push(e.to_string());
                None
            }
        }
    };
    let mut file_entries = Vec::new();
    for (inner, local) in files {
        if let Some(rel) = add_entry(inner.as_ref(), &mut problems) {
            if !local.as_ref().is_file() {
                problems.push(format!(
                    "'{inner}': local file {} does not exist",
                    local.as_ref().display(),
                    inner = inner.as_ref()
                ));
            }
            file_entries.push((rel, local.as_ref().to_path_buf()));
        }
    }
    let mut set_entries = Vec::new();
    for set in parameter_sets {
        if set.name.is_empty()
            || set.name.contains(['/', '\\', ':', '#', '?', '%'])
            || set.name.starts_with('.')
        {
            problems.push(format!(
                "parameter set name '{}' cannot be a file name",
                set.name
            ));
            continue;
        }
        if let Some(rel) = add_entry(&set_source(&set.name), &mut problems) {
            set_entries.push((rel, set));
        }
    }
    for c in &system.components {
        match relative_source(&c.source) {
            Ok(rel) if entries.contains(&rel) => {}
            Ok(_) => problems.push(format!(
                "component '{}': source '{}' is not among the files",
                c.name, c.source
            )),
            Err(e) => problems.push(format!("component '{}': {e}", c.name)),
        }
    }
    for (owner, b) in system.all_bindings() {
        let owner = owner.unwrap_or(&system.name);
        if let Some(source) = &b.source {
            match relative_source(source) {
                Ok(rel) if entries.contains(&rel) => {}
                Ok(_) => problems.push(format!(
                    "{owner}: parameter binding source '{source}' is not among the files and parameter sets"
                )),
                Err(e) => problems.push(format!("{owner}: {e}")),
            }
        }
    }
    if !problems.is_empty() {
        return Err(SspError::Invalid {
            system: system.name.clone(),
            problems,
        });
    }

    let ssd = system.to_ssd_xml()?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&dir).map_err(io_err(&dir))?;
    let tmp = tempfile::NamedTempFile::new_in(&dir).map_err(io_err(&dir))?;
    let zip_err = |e: zip::result::ZipError| SspError::Zip {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let mut zip = zip::ZipWriter::new(tmp.reopen().map_err(io_err(path))?);
    zip.start_file(SSD_FILE_NAME, options).map_err(zip_err)?;
    zip.write_all(ssd.as_bytes()).map_err(io_err(path))?;
    for (rel, local) in &file_entries {
        zip.start_file(rel.as_str(), options).map_err(zip_err)?;
        let mut f = fs::File::open(local).map_err(io_err(local))?;
        std::io::copy(&mut f, &mut zip).map_err(io_err(local))?;
    }
    for (rel, set) in &set_entries {
        zip.start_file(rel.as_str(), options).map_err(zip_err)?;
        zip.write_all(set.to_ssv_xml()?.as_bytes())
            .map_err(io_err(path))?;
    }
    zip.finish()
        .map_err(zip_err)?
        .sync_all()
        .map_err(io_err(path))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // tempfile creates 0600; an archive is meant to be shared.
        fs::set_permissions(tmp.path(), fs::Permissions::from_mode(0o644)).map_err(io_err(path))?;
    }
    tmp.persist(path).map_err(|e| SspError::Io {
        path: path.to_path_buf(),
        source: e.error,
    })?;
    Ok(())
}
