//! Writing one FMU: its `modelDescription.xml` (checked against the committed copy), its
//! binaries (each checked before it is packed), its documentation page and extra files.
//!
//! Usage of the `package-*` programs: `[--fmi3] [--binary PLATFORM=PATH]... [--out PATH]
//! [--write-model-description] [--extra DIR]`; a platform without `--binary` is taken from
//! where `./run build` leaves it (the FMI 3.0 binary, with `--fmi3`, from the crate of the
//! same name with `_fmi3` appended). With `--write-model-description` alone it only rewrites
//! the committed model descriptions. Both standards' descriptions are checked against the
//! committed copies whichever FMU is written: the FMI 3.0 one lies in the `fmi3/` folder
//! beside the FMI 2.0 one.

use crate::{archive, binaries, docs, model_description, validation};
use fmi_shell::{Info, Variable};
use std::path::{Path, PathBuf};

/// What one FMU is made of.
pub struct Product<'a, B> {
    pub info: &'a Info,
    pub vars: Vec<Variable<B>>,
    /// the crate whose library is the FMU's binary
    pub lib: &'a str,
    /// the platforms it ships for
    pub platforms: Vec<&'static binaries::Platform>,
    /// the committed model description, relative to the workspace root
    pub model_description: &'a str,
    /// the model's own part of the documentation page (HTML)
    pub about: &'a str,
    /// a longer description in Markdown, relative to the workspace root
    pub model_text: Option<&'a str>,
    /// directional and output derivatives, model exchange
    pub offers: model_description::Offers,
}

/// What the command line asks.
#[derive(Default)]
struct Args {
    /// binaries given by `--binary PLATFORM=PATH`, in order (a later one wins)
    given: Vec<(String, PathBuf)>,
    out: Option<PathBuf>,
    extra: Option<PathBuf>,
    write_md: bool,
    fmi3: bool,
}

impl Args {
    fn parse() -> Result<Args, String> {
        let mut a = Args::default();
        let mut args = std::env::args().skip(1);
        while let Some(arg) = args.next() {
            match arg.as_str() {
                "--binary" => {
                    let v = args.next().ok_or("--binary needs PLATFORM=PATH")?;
                    let (p, path) = v
                        .split_once('=')
                        .ok_or_else(|| format!("--binary {v:?}: expected PLATFORM=PATH"))?;
                    if binaries::platform(p).is_none() {
                        return Err(format!(
                            "--binary {v:?}: unknown platform {p:?}; the FMU ships {:?}",
                            binaries::PLATFORMS.map(|p| p.dir)
                        ));
                    }
                    a.given.push((p.to_string(), path.into()));
                }
                "--out" => a.out = Some(args.next().ok_or("--out needs a path")?.into()),
                "--fmi3" => a.fmi3 = true,
                "--extra" => a.extra = Some(args.next().ok_or("--extra needs a folder")?.into()),
                "--write-model-description" => a.write_md = true,
                other => return Err(format!("unknown argument {other:?}")),
            }
        }
        Ok(a)
    }
}

/// Package `product` as the command line asks; the error says what is wrong.
pub fn run<B>(product: &Product<'_, B>) -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("no workspace root")?
        .to_path_buf();
    let args = Args::parse()?;
    let vars = &product.vars;
    let problems = validation::validate(vars);
    if !problems.is_empty() {
        return Err(format!(
            "the variable table breaks the rules:\n{}",
            problems.join("\n")
        ));
    }
    // The GUID is FMI 3.0's instantiation token too: one table, one identity.
    let guid = fmi_shell::variable::guid(vars);
    let md2 = model_description::generate(product.info, vars, &guid, product.offers)?;
    let md3 = model_description::generate3(product.info, vars, &guid, product.offers)?;
    committed_descriptions(
        &root.join(product.model_description),
        [&md2, &md3],
        args.write_md,
    )?;
    if args.write_md && args.given.is_empty() {
        return Ok(());
    }
    let (md, lib, exports, default_out) = if args.fmi3 {
        (
            md3,
            format!("{}_fmi3", product.lib),
            &fmi_shell::fmi3::exports::EXPORTS[..],
            format!("target/fmu/fmi3/{}.fmu", product.info.identifier),
        )
    } else {
        (
            md2,
            product.lib.to_string(),
            &fmi_shell::fmi2::exports::EXPORTS[..],
            format!("target/fmu/{}.fmu", product.info.identifier),
        )
    };
    let out = args.out.clone().unwrap_or_else(|| root.join(default_out));
    let mut entries = vec![("modelDescription.xml".to_string(), md.into_bytes())];
    entries.extend(binary_entries(product, &root, &args, &lib, exports)?);
    let model_text = product
        .model_text
        .and_then(|p| std::fs::read_to_string(root.join(p)).ok());
    let page = docs::index_html(
        product.info,
        vars,
        &guid,
        product.about,
        model_text.as_deref(),
        &product
            .platforms
            .iter()
            .filter_map(|p| Some((p.folder(args.fmi3)?, p.minimum)))
            .collect::<Vec<_>>(),
    );
    entries.push(("documentation/index.html".to_string(), page.into_bytes()));
    if let Some(dir) = &args.extra {
        collect(dir, dir, "extra", &mut entries)?;
    }
    let bytes = archive::build(&entries)?;
    if let Some(parent) = out.parent() {
        std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    std::fs::write(&out, bytes).map_err(|e| format!("{}: {e}", out.display()))?;
    println!(
        "wrote {} ({} variables, GUID {guid})",
        out.display(),
        vars.len()
    );
    Ok(())
}

/// Both standards' descriptions against the committed copies (the FMI 3.0 one in the `fmi3/`
/// folder beside the FMI 2.0 one), or written there with `--write-model-description`.
fn committed_descriptions(
    fmi2: &Path,
    [md2, md3]: [&String; 2],
    write: bool,
) -> Result<(), String> {
    let fmi3 = fmi3_description(fmi2)?;
    for (committed, md) in [(fmi2, md2), (fmi3.as_path(), md3)] {
        if write {
            if let Some(dir) = committed.parent() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
            std::fs::write(committed, md).map_err(|e| format!("{}: {e}", committed.display()))?;
            println!("wrote {}", committed.display());
        } else {
            let old = std::fs::read_to_string(committed).unwrap_or_default();
            if old != *md {
                return Err(format!(
                    "{} differs from what the variable table generates; review and run with --write-model-description",
                    committed.display()
                ));
            }
        }
    }
    Ok(())
}

/// The binary of every platform the product ships, each checked before it is packed: none is
/// packed unless all pass.
fn binary_entries<B>(
    product: &Product<'_, B>,
    root: &Path,
    args: &Args,
    lib: &str,
    exports: &[&str],
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut entries = Vec::new();
    let mut problems = Vec::new();
    for platform in &product.platforms {
        let Some(dir) = platform.folder(args.fmi3) else {
            continue;
        };
        let path = args
            .given
            .iter()
            .rev()
            .find(|(p, _)| p == platform.dir)
            .map_or_else(|| root.join(platform.built(lib)), |(_, path)| path.clone());
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) => {
                problems.push(format!(
                    "binaries/{}: {}: {e} (./run build builds every platform)",
                    platform.dir,
                    path.display()
                ));
                continue;
            }
        };
        problems.extend(binaries::check(
            platform,
            &path,
            exports,
            product.info.identifier,
        ));
        entries.push((
            format!(
                "binaries/{dir}/{}.{}",
                product.info.identifier, platform.ext
            ),
            bytes,
        ));
    }
    if !problems.is_empty() {
        return Err(format!(
            "no FMU written; the binaries are not fit to ship:\n{}",
            problems.join("\n")
        ));
    }
    Ok(entries)
}

/// Where the FMI 3.0 model description is committed: in `fmi3/` beside the FMI 2.0 one.
pub fn fmi3_description(fmi2: &Path) -> Result<PathBuf, String> {
    let dir = fmi2
        .parent()
        .ok_or_else(|| format!("{}: no folder", fmi2.display()))?;
    Ok(dir.join("fmi3").join("modelDescription.xml"))
}

/// Files below `dir`, as archive entries under `prefix`; links are refused.
fn collect(
    base: &Path,
    dir: &Path,
    prefix: &str,
    out: &mut Vec<(String, Vec<u8>)>,
) -> Result<(), String> {
    let mut items: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(Result::ok)
        .collect();
    items.sort_by_key(|e| e.file_name());
    for e in items {
        let path = e.path();
        let meta = std::fs::symlink_metadata(&path).map_err(|e| e.to_string())?;
        if meta.file_type().is_symlink() {
            return Err(format!(
                "{} is a link; FMUs may not contain links",
                path.display()
            ));
        }
        if meta.is_dir() {
            collect(base, &path, prefix, out)?;
        } else {
            let rel = path.strip_prefix(base).map_err(|e| e.to_string())?;
            let name = format!(
                "{prefix}/{}",
                rel.components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect::<Vec<_>>()
                    .join("/")
            );
            out.push((name, std::fs::read(&path).map_err(|e| e.to_string())?));
        }
    }
    Ok(())
}

/// The `main` of a `package-*` program: package model `M` from crate library `lib` for the
/// platforms named (`binaries::PLATFORMS`' folder names), with its committed model
/// description, its part of the documentation page, and a longer text in Markdown.
pub fn main<M: fmi_shell::Model>(
    lib: &str,
    platforms: &[&str],
    model_description: &str,
    about: &str,
    model_text: Option<&str>,
) {
    let product = Product {
        info: &M::INFO,
        vars: M::variables(),
        lib,
        platforms: binaries::PLATFORMS
            .iter()
            .filter(|p| platforms.contains(&p.dir))
            .collect(),
        model_description,
        about,
        model_text,
        offers: model_description::Offers::of::<M>(),
    };
    if let Err(e) = run(&product) {
        eprintln!("packaging {}: {e}", M::INFO.identifier);
        std::process::exit(1);
    }
}
