//! The platforms the FMU ships for, and the checks every built binary must pass before it goes
//! into the archive: it exports exactly the functions of its standard (the 44 `fmi2*` or the
//! 75 `fmi3*` ones), imports only what every
//! system of its platform has (the glibc floor and no compiler runtime on Linux, only system
//! DLLs on Windows), is stripped, and on Linux finds its neighbours through `RUNPATH=$ORIGIN`.
//! Each problem is returned with the binary it concerns. The tables are read with binutils
//! (`readelf`, and MinGW's `objdump` for the DLL), which handle every target from this host.

use crate::macho;
use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// a Linux shared object: machine as `readelf -h` names it, newest glibc symbol version
    Elf {
        machine: &'static str,
        glibc_floor: (u32, u32),
    },
    /// a 64-bit Windows DLL
    Pe,
    /// a macOS dylib of these slices: one, or two merged into a universal binary by `lipo`
    MachO(&'static [macho::Slice]),
}

/// One platform of the FMU.
#[derive(Clone, Copy, Debug)]
pub struct Platform {
    /// the folder under `binaries/` (FMI 2.0.4: the 2.0.3 names where they exist, the FMI 3.0
    /// platform tuple otherwise)
    pub dir: &'static str,
    /// the folder under `binaries/` in an FMI 3.0 FMU (the platform tuple of FMI 3.0), or
    /// `None` where FMI 3.0 ships the platform otherwise (darwin64 as two tuples)
    pub dir3: Option<&'static str>,
    /// whether FMI 2.0 FMUs ship it (not the single darwin tuples, which FMI 2.0's darwin64
    /// holds merged)
    pub fmi2: bool,
    /// the file name ending of the binary in the FMU
    pub ext: &'static str,
    /// the folder under `target/` where the build leaves it: the Rust target, or `darwin64`
    /// for the merged pair
    pub triple: &'static str,
    pub format: Format,
    /// the oldest system it runs on, for the README and the documentation
    pub minimum: &'static str,
}

pub const PLATFORMS: [Platform; 6] = [
    Platform {
        dir: "linux64",
        dir3: Some("x86_64-linux"),
        fmi2: true,
        ext: "so",
        triple: "x86_64-unknown-linux-gnu",
        format: Format::Elf {
            machine: "Advanced Micro Devices X86-64",
            glibc_floor: (2, 17),
        },
        minimum: "x86-64 Linux with glibc 2.17 or newer (RHEL/CentOS 7, Ubuntu 14.04 and later)",
    },
    Platform {
        dir: "win64",
        dir3: Some("x86_64-windows"),
        fmi2: true,
        ext: "dll",
        triple: "x86_64-pc-windows-gnu",
        format: Format::Pe,
        minimum: "64-bit Windows 10 or newer",
    },
    Platform {
        dir: "aarch64-linux",
        dir3: Some("aarch64-linux"),
        fmi2: true,
        ext: "so",
        triple: "aarch64-unknown-linux-gnu",
        format: Format::Elf {
            machine: "AArch64",
            glibc_floor: (2, 17),
        },
        minimum: "64-bit ARM Linux with glibc 2.17 or newer",
    },
    Platform {
        dir: "darwin64",
        dir3: None,
        fmi2: true,
        ext: "dylib",
        triple: "darwin64",
        format: Format::MachO(&[DARWIN_X86_64, DARWIN_ARM64]),
        minimum: "macOS 10.12 or newer on Intel, macOS 11 or newer on Apple silicon (one universal binary)",
    },
    Platform {
        dir: "x86_64-darwin",
        dir3: Some("x86_64-darwin"),
        fmi2: false,
        ext: "dylib",
        triple: "x86_64-apple-darwin",
        format: Format::MachO(&[DARWIN_X86_64]),
        minimum: "macOS 10.12 or newer on Intel",
    },
    Platform {
        dir: "aarch64-darwin",
        dir3: Some("aarch64-darwin"),
        fmi2: false,
        ext: "dylib",
        triple: "aarch64-apple-darwin",
        format: Format::MachO(&[DARWIN_ARM64]),
        minimum: "macOS 11 or newer on Apple silicon",
    },
];

/// The Intel slice: macOS 10.12, the oldest the Rust target supports.
const DARWIN_X86_64: macho::Slice = macho::Slice {
    arch: "x86_64",
    triple: "x86_64-apple-darwin",
    minos: (10, 12),
};

/// The Apple silicon slice: macOS 11, the first on arm64.
const DARWIN_ARM64: macho::Slice = macho::Slice {
    arch: "arm64",
    triple: "aarch64-apple-darwin",
    minos: (11, 0),
};

/// The PLATFORMS that every FMU shipping Windows binaries ships (the test FMU ships linux64
/// alone).
pub const EVERY_PLATFORM: [&str; 6] = [
    "linux64",
    "win64",
    "aarch64-linux",
    "darwin64",
    "x86_64-darwin",
    "aarch64-darwin",
];

impl Platform {
    /// Where the build (`./run build`) leaves the binary of crate library `lib`, relative to
    /// the workspace root.
    pub fn built(&self, lib: &str) -> String {
        let file = match self.format {
            Format::Pe => format!("{lib}.dll"),
            Format::Elf { .. } => format!("lib{lib}.so"),
            Format::MachO(_) => format!("lib{lib}.dylib"),
        };
        format!("target/{}/release/{file}", self.triple)
    }

    /// Its folder under `binaries/` in an FMU of the standard, `None` where that standard
    /// does not ship it.
    pub fn folder(&self, fmi3: bool) -> Option<&'static str> {
        match fmi3 {
            true => self.dir3,
            false => self.fmi2.then_some(self.dir),
        }
    }
}

pub fn platform(dir: &str) -> Option<&'static Platform> {
    PLATFORMS.iter().find(|p| p.dir == dir)
}

/// Shared objects every Linux system has (glibc's own libraries and its loader).
const LINUX_LIBRARIES: [&str; 7] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
];

/// DLLs every Windows 10 has; `api-ms-win-core-*` API sets are resolved by its loader.
const WINDOWS_DLLS: [&str; 7] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
];

fn tool(program: &str, args: &[&str], path: &Path) -> Result<String, String> {
    let out = Command::new(program)
        .args(args)
        .arg(path)
        .output()
        .map_err(|e| {
            format!(
                "cannot run {program} ({e}); it comes with binutils (gcc-mingw-w64-x86-64 for the Windows one), which ./run build installs"
            )
        })?;
    if !out.status.success() {
        return Err(format!(
            "{program} {} failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Every problem of the binary at `path` for `platform`, which must export exactly
/// `exports` (and on macOS carry the install name of model `identifier`); empty when it may
/// ship.
pub fn check(platform: &Platform, path: &Path, exports: &[&str], identifier: &str) -> Vec<String> {
    let found = match platform.format {
        Format::Elf {
            machine,
            glibc_floor,
        } => check_elf(path, machine, glibc_floor, exports),
        Format::Pe => check_pe(path, exports),
        Format::MachO(slices) => check_macho(path, slices, exports, identifier),
    };
    let at = format!("binaries/{} ({})", platform.dir, path.display());
    match found {
        Ok(problems) => problems.into_iter().map(|p| format!("{at}: {p}")).collect(),
        Err(e) => vec![format!("{at}: {e}")],
    }
}

fn exports_problems(exported: &BTreeSet<String>, exports: &[&str]) -> Vec<String> {
    let wanted: BTreeSet<String> = exports.iter().map(|s| s.to_string()).collect();
    let mut problems = Vec::new();
    let extra: Vec<&String> = exported.difference(&wanted).collect();
    let missing: Vec<&String> = wanted.difference(exported).collect();
    if !extra.is_empty() {
        problems.push(format!(
            "exports {} symbols beyond the {} functions of its standard, for example {:?}",
            extra.len(),
            exports.len(),
            extra.iter().take(5).collect::<Vec<_>>()
        ));
    }
    if !missing.is_empty() {
        problems.push(format!("does not export {missing:?}"));
    }
    problems
}

fn check_elf(
    path: &Path,
    machine: &str,
    floor: (u32, u32),
    exports: &[&str],
) -> Result<Vec<String>, String> {
    let mut problems = Vec::new();
    let header = tool("readelf", &["-h", "-W"], path)?;
    if !header
        .lines()
        .any(|l| l.trim_start().starts_with("Machine:") && l.contains(machine))
    {
        problems.push(format!("is not an {machine} ELF file"));
    }
    // Symbol table rows: Num: Value Size Type Bind Vis Ndx Name[@version]
    let syms = tool("readelf", &["--dyn-syms", "-W"], path)?;
    let mut exported = BTreeSet::new();
    let mut newest: Option<((u32, u32), String)> = None;
    for line in syms.lines() {
        let cols: Vec<&str> = line.split_whitespace().collect();
        let [_, _, _, kind, bind, _, ndx, name, ..] = cols.as_slice() else {
            continue;
        };
        let base = name.split('@').next().unwrap_or(name);
        if *ndx != "UND" && *kind == "FUNC" && (*bind == "GLOBAL" || *bind == "WEAK") {
            exported.insert(base.to_string());
        }
        if let Some(v) = name.split("@GLIBC_").nth(1) {
            let v = v.split_whitespace().next().unwrap_or(v);
            let mut parts = v.split('.').map(|x| x.parse::<u32>().unwrap_or(0));
            let key = (parts.next().unwrap_or(0), parts.next().unwrap_or(0));
            if newest.as_ref().is_none_or(|(k, _)| key > *k) {
                newest = Some((key, base.to_string()));
            }
        }
    }
    problems.extend(exports_problems(&exported, exports));
    if let Some((v, sym)) = newest {
        if v > floor {
            problems.push(format!(
                "needs GLIBC_{}.{} (for {sym}), newer than the floor {}.{}",
                v.0, v.1, floor.0, floor.1
            ));
        }
    }
    let dynamic = tool("readelf", &["-d", "-W"], path)?;
    let mut origin = false;
    for line in dynamic.lines() {
        let value = line
            .split_once('[')
            .and_then(|(_, r)| r.split_once(']'))
            .map(|(v, _)| v);
        if line.contains("(NEEDED)") {
            if let Some(lib) = value {
                if !LINUX_LIBRARIES.contains(&lib) {
                    problems.push(format!(
                        "needs {lib}, which not every Linux system has (allowed: glibc's {LINUX_LIBRARIES:?})"
                    ));
                }
            }
        }
        if line.contains("(RUNPATH)") || line.contains("(RPATH)") {
            origin |= value == Some("$ORIGIN");
        }
    }
    if !origin {
        problems.push("has no RUNPATH $ORIGIN".into());
    }
    let sections = tool("readelf", &["-S", "-W"], path)?;
    if sections.contains(" .symtab") || sections.contains(" .debug_") {
        problems.push("is not stripped (.symtab or .debug_* sections)".into());
    }
    Ok(problems)
}

fn check_pe(path: &Path, exports: &[&str]) -> Result<Vec<String>, String> {
    let objdump = "x86_64-w64-mingw32-objdump";
    let mut problems = Vec::new();
    let header = tool(objdump, &["-f"], path)?;
    if !header.contains("pei-x86-64") {
        problems.push("is not a 64-bit Windows DLL (pei-x86-64)".into());
    }
    if header.contains("HAS_SYMS") {
        problems.push("is not stripped (it has a symbol table)".into());
    }
    let table = tool(objdump, &["-p"], path)?;
    let mut exported = BTreeSet::new();
    let mut in_names = false;
    for line in table.lines() {
        let t = line.trim();
        if t.starts_with("[Ordinal/Name Pointer] Table") {
            in_names = true;
            continue;
        }
        if in_names {
            match t.strip_prefix('[').and_then(|r| r.split_once(']')) {
                Some((_, name)) => {
                    exported.insert(name.trim().to_string());
                }
                None => in_names = false,
            }
        }
        if let Some(dll) = t.strip_prefix("DLL Name:") {
            let dll = dll.trim().to_ascii_lowercase();
            if !(WINDOWS_DLLS.contains(&dll.as_str()) || dll.starts_with("api-ms-win-core-")) {
                problems.push(format!(
                    "imports {dll}, which is not a system DLL of Windows 10 (allowed: {WINDOWS_DLLS:?} and api-ms-win-core-*)"
                ));
            }
        }
    }
    problems.extend(exports_problems(&exported, exports));
    Ok(problems)
}

/// Where `./run build` leaves the text stub of libSystem that the darwin binaries link against
/// (`packaging/platforms.sh`, `darwin_sdk`).
pub fn libsystem_tbd() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/darwin-sdk/usr/lib/libSystem.tbd")
}

fn check_macho(
    path: &Path,
    slices: &[macho::Slice],
    exports: &[&str],
    identifier: &str,
) -> Result<Vec<String>, String> {
    let file = std::fs::read(path).map_err(|e| format!("cannot read it: {e}"))?;
    let tbd = libsystem_tbd();
    let stub = std::fs::read_to_string(&tbd).map_err(|e| {
        format!(
            "cannot read libSystem's stub {} ({e}); ./run build makes it",
            tbd.display()
        )
    })?;
    Ok(macho::check(
        &file,
        slices,
        exports,
        identifier,
        &macho::tbd_symbols(&stub),
    ))
}
