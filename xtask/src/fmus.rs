//! The FMUs of the workspace: one table ([`FMUS`]), one build ([`build`]), one packer
//! ([`pack`]) and one symbol check ([`check_symbols`]) for both FMI versions.
//!
//! A model is one crate (`src/` for SyncController, `plant-fmu/`, `trajectory-fmu/`,
//! `hexapod-plant-fmu/`, `hexapod-trajectory-fmu/`) that holds
//! the C functions of every FMU built from it; a cargo feature chooses which set is the
//! binary's symbols (see `fmi2::export_fmu!`) and, through the crate's `build.rs`
//! (`cfg(fmu = ...)`), the only FMU the build compiles. Each feature set is one build, whose
//! `lib<crate>.so` is copied to `target/fmu-bin/<version>/<modelIdentifier>.so` before the
//! next build overwrites it; the packer and the checks read from there.

use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::archive::{Entry, write_zip};
use crate::cmd::{cargo, output, root};
use crate::platforms::Platform;
use crate::portable;

/// The FMI version of an FMU.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// The folder of the packed FMU under target/fmu ("" or "3.0").
    pub fn subdir(self) -> &'static str {
        match self {
            Fmi::V2 => "",
            Fmi::V3 => "3.0",
        }
    }
    /// The folder of the checked-in modelDescription under modelDescription/.
    fn md_dir(self) -> &'static str {
        self.subdir()
    }
    /// The binaries folder of the x86_64 Linux binary in the FMU.
    fn platform(self) -> &'static str {
        match self {
            Fmi::V2 => "linux64",
            Fmi::V3 => "x86_64-linux",
        }
    }
    /// The prefix of every function the binary exports, and how many there are.
    fn symbols(self) -> (&'static str, usize) {
        match self {
            Fmi::V2 => ("fmi2", 34),
            Fmi::V3 => ("fmi3", FMI3_FUNCTIONS),
        }
    }
}

/// The number of fmi3 functions every FMI 3.0 binary exports (fmi3Functions.h).
const FMI3_FUNCTIONS: usize = 75;

/// One FMU: a build of a model crate with one feature, which makes this FMU's C functions
/// the binary's symbols.
pub struct Fmu {
    /// The cargo package of the model.
    pub package: &'static str,
    /// The package's cdylib (`lib<lib>.so`).
    lib: &'static str,
    pub model_identifier: &'static str,
    pub version: Fmi,
    /// The feature of this FMU's symbols.
    feature: &'static str,
    /// The package's binary that prints the modelDescription, and the argument that selects
    /// this FMU (before `xml|html|markdown`).
    description_bin: &'static str,
    variant: Option<&'static str>,
    /// Part of the P-R-R triangle system (which FMUs an SSP holds is what its SSD names,
    /// `pack_system`): its variable table generated into docs/fmus.md (FMI 2.0).
    pub triangle: bool,
}

/// A model crate: its package, its cdylib and its description binary.
struct Model(&'static str, &'static str, &'static str);

const CONTROLLER: Model = Model(
    "sync-controller",
    "SyncController",
    "sync-controller-description",
);
const PLANT: Model = Model("prr-plant-fmu", "PrrPlant", "prr-plant-description");
const TRAJECTORY: Model = Model(
    "prr-trajectory-fmu",
    "PrrTrajectory",
    "prr-trajectory-description",
);
const HEXAPOD_PLANT: Model = Model(
    "hexapod-plant-fmu",
    "HexapodPlant",
    "hexapod-plant-description",
);
const HEXAPOD_TRAJECTORY: Model = Model(
    "hexapod-trajectory-fmu",
    "HexapodTrajectory",
    "hexapod-trajectory-description",
);

/// The FMU `model_identifier` built from `model` with `feature` (and the description
/// binary's selector `variant`).
const fn fmu(
    model: Model,
    model_identifier: &'static str,
    version: Fmi,
    feature: &'static str,
    variant: Option<&'static str>,
    triangle: bool,
) -> Fmu {
    Fmu {
        package: model.0,
        lib: model.1,
        model_identifier,
        version,
        feature,
        description_bin: model.2,
        variant,
        triangle,
    }
}

/// Every FMU the xtask packs, FMI 2.0 first (in this order: the triangle's three, the
/// hexapod's two, then the controller for other numbers of joints), then FMI 3.0. The rows of
/// one feature stay together: each run of a feature is one build.
#[rustfmt::skip]
pub const FMUS: &[Fmu] = &[
    fmu(CONTROLLER, "SyncController", Fmi::V2, "fmi2", None, true),
    fmu(PLANT, "PrrPlant", Fmi::V2, "fmi2", None, true),
    fmu(TRAJECTORY, "PrrTrajectory", Fmi::V2, "fmi2", None, true),
    fmu(HEXAPOD_PLANT, "HexapodPlant", Fmi::V2, "fmi2", None, false),
    fmu(HEXAPOD_TRAJECTORY, "HexapodTrajectory", Fmi::V2, "fmi2", None, false),
    fmu(CONTROLLER, "SyncController2", Fmi::V2, "n2", Some("n2"), false),
    fmu(CONTROLLER, "SyncController4", Fmi::V2, "n4", Some("n4"), false),
    fmu(CONTROLLER, "SyncController6", Fmi::V2, "n6", Some("n6"), false),
    fmu(CONTROLLER, "SyncController", Fmi::V3, "fmi3", Some("fmi3"), true),
    fmu(PLANT, "PrrPlant", Fmi::V3, "fmi3", Some("fmi3"), true),
    fmu(TRAJECTORY, "PrrTrajectory", Fmi::V3, "fmi3", Some("fmi3"), true),
    fmu(HEXAPOD_PLANT, "HexapodPlant", Fmi::V3, "fmi3", Some("fmi3"), false),
    fmu(HEXAPOD_TRAJECTORY, "HexapodTrajectory", Fmi::V3, "fmi3", Some("fmi3"), false),
];

impl Fmu {
    /// The fmi2 Model Exchange functions an FMI 2.0 binary exports besides the 34 of
    /// Co-Simulation (`fmi2::export_fmu_me!`): 10 for the plant and the trajectory, which
    /// have Model Exchange; none for the controller. FMI 3.0 binaries export all 75 always.
    fn fmi2_model_exchange_functions(&self) -> usize {
        match self.version {
            Fmi::V2 if self.package != CONTROLLER.0 => 10,
            _ => 0,
        }
    }

    /// `fmi2` or `fmi3` and the model identifier, for messages.
    pub fn label(&self) -> String {
        match self.version {
            Fmi::V2 => self.model_identifier.to_string(),
            Fmi::V3 => format!("3.0/{}", self.model_identifier),
        }
    }

    /// What the description binary prints: `xml`, `html` or `markdown` (each asked once per
    /// run of the xtask: the description binaries are built once, by [`description_bins`],
    /// and their answers kept).
    pub fn description(&self, what: &str) -> Result<String> {
        type Cache = std::sync::Mutex<std::collections::HashMap<(String, String), String>>;
        static CACHE: std::sync::OnceLock<Cache> = std::sync::OnceLock::new();
        let key = (self.label(), what.to_string());
        let cache = CACHE.get_or_init(Default::default);
        if let Some(s) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(s);
        }
        let dir = description_bins()?;
        let mut c = Command::new(dir.join(self.description_bin));
        c.args(self.variant).arg(what);
        let s = output(&mut c)?;
        if let Ok(mut c) = cache.lock() {
            c.insert(key, s.clone());
        }
        Ok(s)
    }

    /// The checked-in modelDescription/[3.0/]<id>.xml.
    pub fn checked_in(&self) -> PathBuf {
        root()
            .join("modelDescription")
            .join(self.version.md_dir())
            .join(format!("{}.xml", self.model_identifier))
    }

    /// The binary of this FMU, copied out of the build (see the module docs).
    pub fn so(&self) -> PathBuf {
        root()
            .join("target/fmu-bin")
            .join(self.version.bin_dir())
            .join(format!("{}.so", self.model_identifier))
    }

    /// The packed FMU: target/fmu/[3.0/]<id>.fmu.
    pub fn packed(&self) -> PathBuf {
        root()
            .join("target/fmu")
            .join(self.version.subdir())
            .join(format!("{}.fmu", self.model_identifier))
    }
}

/// Build the description binaries of every model crate, once per run of the xtask; returns
/// their folder. One cargo invocation with the features of `cargo test --workspace --release`
/// (the workspace's, dev-dependencies included: `--workspace` and a test target), so that the
/// model crates and their dependencies it compiles are the ones the tests link, which
/// `cargo xtask test` then reuses instead of compiling them a second time (all 75 units of this
/// build are units of that one, by cargo's unit graph).
fn description_bins() -> Result<PathBuf> {
    static BUILT: std::sync::OnceLock<std::result::Result<PathBuf, String>> =
        std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let mut c = cargo();
            c.args(["build", "--quiet", "--release", "--workspace"]);
            for m in [
                CONTROLLER,
                PLANT,
                TRAJECTORY,
                HEXAPOD_PLANT,
                HEXAPOD_TRAJECTORY,
            ] {
                c.args(["--bin", m.2]);
            }
            // A test target makes cargo resolve the dev-dependencies' features too; fmi-schema's
            // `committed` is a light one (its own dependencies are the FMU crates' and zip).
            c.args(["--test", "committed"]);
            crate::cmd::run(&mut c)
                .map(|()| root().join("target/release"))
                .map_err(|e| format!("{e:#}"))
        })
        .clone()
        .map_err(|e| anyhow::anyhow!("the description binaries: {e}"))
}

/// Build every FMU's binary (portably where zig can be had, see `portable`), one build per
/// feature, each copied to [`Fmu::so`]. Returns whether the builds were portable.
pub fn build(venv: Result<&Path, String>) -> Result<bool> {
    let mut features: Vec<&str> = FMUS.iter().map(|f| f.feature).collect();
    features.dedup();
    let mut portable = None;
    for feature in features {
        let fmus: Vec<&Fmu> = FMUS.iter().filter(|f| f.feature == feature).collect();
        let mut packages: Vec<&str> = fmus.iter().map(|f| f.package).collect();
        packages.dedup();
        // The cdylibs only: the description binaries are built once, by [`description_bins`].
        let mut args = vec![
            "--lib".to_string(),
            "--no-default-features".to_string(),
            "--features".into(),
        ];
        args.push(
            packages
                .iter()
                .map(|p| format!("{p}/{feature}"))
                .collect::<Vec<_>>()
                .join(","),
        );
        // A build of another feature may have left these: make cargo link them anew.
        for f in &fmus {
            for d in portable::OUTPUT_DIRS {
                for d in [root().join(d), root().join(d).join("deps")] {
                    let _ = std::fs::remove_file(d.join(format!("lib{}.so", f.lib)));
                }
            }
        }
        let bins = portable::build(&root(), venv.clone(), &packages, &args)?;
        if portable.is_some_and(|p| p != bins.portable) {
            bail!("the FMU binaries were built differently (zig for some only)");
        }
        portable = Some(bins.portable);
        for f in fmus {
            let from = bins.dir.join(format!("lib{}.so", f.lib));
            let to = f.so();
            std::fs::create_dir_all(to.parent().unwrap())?;
            std::fs::copy(&from, &to).with_context(|| {
                format!(
                    "{} not found: the release build of {} (feature {feature}) did not produce it",
                    from.display(),
                    f.package
                )
            })?;
        }
    }
    Ok(portable.unwrap_or(false))
}

impl Fmi {
    /// The folder of this version's binaries under target/fmu-bin ("2.0" or "3.0").
    pub fn bin_dir(self) -> &'static str {
        match self {
            Fmi::V2 => "2.0",
            Fmi::V3 => "3.0",
        }
    }
}

/// The feature sets of [`FMUS`], in order, each with its FMUs.
fn feature_sets() -> Vec<(&'static str, Vec<&'static Fmu>)> {
    let mut features: Vec<&str> = FMUS.iter().map(|f| f.feature).collect();
    features.dedup();
    features
        .into_iter()
        .map(|feature| {
            (
                feature,
                FMUS.iter().filter(|f| f.feature == feature).collect(),
            )
        })
        .collect()
}

/// Build every FMU's binary for each of `platforms` (once per feature set and platform), each
/// copied to [`Platform::binary`].
pub fn build_cross(venv: Result<&Path, &str>, platforms: &[&Platform]) -> Result<()> {
    for p in platforms {
        for (feature, fmus) in feature_sets() {
            let fmus: Vec<&Fmu> = fmus
                .into_iter()
                .filter(|f| folder(f, p).is_some())
                .collect();
            if fmus.is_empty() {
                continue;
            }
            let mut packages: Vec<&str> = fmus.iter().map(|f| f.package).collect();
            packages.dedup();
            let libs: Vec<&str> = fmus.iter().map(|f| f.lib).collect();
            let ids: Vec<&str> = fmus.iter().map(|f| f.model_identifier).collect();
            // The cdylibs only: not the packages' description binaries (x86_64 Linux runs them).
            let args = vec![
                "--lib".to_string(),
                "--no-default-features".to_string(),
                "--features".into(),
                packages
                    .iter()
                    .map(|p| format!("{p}/{feature}"))
                    .collect::<Vec<_>>()
                    .join(","),
            ];
            crate::platforms::build(p, venv, &packages, &libs, &args, &ids)?;
            for f in fmus {
                let from = p.out_dir().join(p.lib_file(f.lib));
                let to = p.binary(f.version.bin_dir(), f.model_identifier);
                std::fs::create_dir_all(to.parent().unwrap())?;
                std::fs::copy(&from, &to).with_context(|| {
                    format!(
                        "{} not found: the {} release build of {} (feature {feature}) did not produce it",
                        from.display(),
                        p.label,
                        f.package
                    )
                })?;
                crate::platforms::strip(p, &to)?;
            }
        }
    }
    Ok(())
}

/// The folder of `f`'s binary for `p` in the FMU (None: no binary of this version for `p`).
pub fn folder(f: &Fmu, p: &Platform) -> Option<&'static str> {
    match f.version {
        Fmi::V2 => p.fmi2,
        Fmi::V3 => Some(p.fmi3),
    }
}

/// Pack target/fmu/[3.0/]<id>.fmu: modelDescription.xml, the x86_64 Linux binary and that of
/// each of `platforms`, and (FMI 2.0) the documentation.
pub fn pack(f: &Fmu, platforms: &[&Platform]) -> Result<PathBuf> {
    let so = f.so();
    let xml = f.description("xml")?;
    let mut entries = vec![
        Entry::file("modelDescription.xml", xml.into_bytes()),
        Entry::executable(
            format!(
                "binaries/{}/{}.so",
                f.version.platform(),
                f.model_identifier
            ),
            std::fs::read(&so)
                .with_context(|| format!("{} (run cargo xtask fmu)", so.display()))?,
        ),
    ];
    for p in platforms {
        let Some(dir) = folder(f, p) else { continue };
        let bin = p.binary(f.version.bin_dir(), f.model_identifier);
        entries.push(Entry::executable(
            format!("binaries/{dir}/{}{}", f.model_identifier, p.suffix),
            std::fs::read(&bin)
                .with_context(|| format!("{} (run cargo xtask fmu)", bin.display()))?,
        ));
    }
    if f.version == Fmi::V2 {
        entries.push(Entry::file(
            "documentation/index.html",
            f.description("html")?.into_bytes(),
        ));
    }
    let fmu = f.packed();
    write_zip(&fmu, entries)?;
    Ok(fmu)
}

/// The checks of `f`'s binary for `p` against its x86_64 Linux binary (see
/// [`crate::platforms::check_binary`]).
pub fn check_cross(f: &Fmu, p: &Platform) -> Result<()> {
    if folder(f, p).is_none() {
        return Ok(());
    }
    let bin = p.binary(f.version.bin_dir(), f.model_identifier);
    crate::platforms::check_binary(p, &f.label(), &bin, &f.so(), f.version.symbols().0)
}

/// `nm -D` of the binary must show exactly the FMU's fmi2 (34, and 10 more with Model
/// Exchange) or fmi3 (75) functions and nothing else of ours.
pub fn check_symbols(f: &Fmu) -> Result<()> {
    let so = f.so();
    let Ok(out) = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
    else {
        eprintln!(
            "xtask: nm not found, symbol check of {} skipped (install binutils)",
            f.label()
        );
        return Ok(());
    };
    let out = String::from_utf8(out.stdout)?;
    let syms: Vec<&str> = out
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let (prefix, cs_count) = f.version.symbols();
    let count = cs_count + f.fmi2_model_exchange_functions();
    let foreign: Vec<&&str> = syms.iter().filter(|s| !s.starts_with(prefix)).collect();
    if !foreign.is_empty() || syms.len() != count {
        bail!(
            "{}: exported symbols must be exactly the {count} {prefix} functions; found {} ({} others: {:?})",
            f.label(),
            syms.len(),
            foreign.len(),
            foreign
        );
    }
    eprintln!(
        "xtask: {}.so exports exactly the {count} {prefix} functions",
        f.label()
    );
    Ok(())
}
