//! The checks of a macOS binary before it is packed, on the final file (after stripping and
//! `lipo`), read with a Mach-O reader of our own: no Debian tool checks an ad-hoc code
//! signature, and the few structures needed here (the fat header, the load commands, the
//! exports trie, the symbol table, the code directory) are small. Each slice must export
//! exactly the functions of its standard (with Mach-O's leading underscore), be stripped,
//! load no library but `/usr/lib/libSystem.B.dylib`, declare its minimum macOS, carry the
//! install name `@rpath/<model identifier>.dylib`, need no symbol that libSystem's stub does
//! not export, and (arm64) carry an ad-hoc signature whose page hashes match the file.

use sha2::{Digest, Sha256};
use std::collections::BTreeSet;

/// One architecture of a macOS binary, as a platform expects it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slice {
    /// as `lipo` names it: `x86_64` or `arm64`
    pub arch: &'static str,
    /// the Rust target it is built for
    pub triple: &'static str,
    /// the minimum macOS it declares (major, minor)
    pub minos: (u32, u32),
}

const CPU_X86_64: u32 = 0x0100_0007;
const CPU_ARM64: u32 = 0x0100_000c;
const MH_MAGIC_64: u32 = 0xfeed_facf;
const FAT_MAGIC: u32 = 0xcafe_babe;
const MH_DYLIB: u32 = 6;

const LC_SYMTAB: u32 = 0x2;
const LC_DYSYMTAB: u32 = 0xb;
const LC_LOAD_DYLIB: u32 = 0xc;
const LC_ID_DYLIB: u32 = 0xd;
const LC_CODE_SIGNATURE: u32 = 0x1d;
const LC_LAZY_LOAD_DYLIB: u32 = 0x20;
const LC_VERSION_MIN_MACOSX: u32 = 0x24;
const LC_BUILD_VERSION: u32 = 0x32;
const LC_LOAD_WEAK_DYLIB: u32 = 0x8000_0018;
const LC_REEXPORT_DYLIB: u32 = 0x8000_001f;
const LC_DYLD_INFO_ONLY: u32 = 0x8000_0022;
const LC_LOAD_UPWARD_DYLIB: u32 = 0x8000_0023;
const LC_DYLD_EXPORTS_TRIE: u32 = 0x8000_0033;

/// The only library a slice may load.
pub const LIBSYSTEM: &str = "/usr/lib/libSystem.B.dylib";

fn arch_of(cpu: u32) -> &'static str {
    match cpu {
        CPU_X86_64 => "x86_64",
        CPU_ARM64 => "arm64",
        _ => "unknown",
    }
}

fn word(d: &[u8], at: usize) -> Option<[u8; 4]> {
    d.get(at..at.checked_add(4)?)?.try_into().ok()
}

fn u32_le(d: &[u8], at: usize) -> Option<u32> {
    word(d, at).map(u32::from_le_bytes)
}

fn u32_be(d: &[u8], at: usize) -> Option<u32> {
    word(d, at).map(u32::from_be_bytes)
}

fn cstr(d: &[u8], at: usize) -> Option<String> {
    let rest = d.get(at..)?;
    let end = rest.iter().position(|&b| b == 0)?;
    Some(String::from_utf8_lossy(rest.get(..end)?).into_owned())
}

fn uleb(d: &[u8], at: &mut usize) -> Option<u64> {
    let mut value = 0u64;
    for shift in (0..64).step_by(7) {
        let b = *d.get(*at)?;
        *at += 1;
        value |= u64::from(b & 0x7f) << shift;
        if b & 0x80 == 0 {
            return Some(value);
        }
    }
    None
}

fn range(d: &[u8], off: u32, size: u32) -> Option<&[u8]> {
    let off = off as usize;
    d.get(off..off.checked_add(size as usize)?)
}

/// The slices of a file: the whole file when thin, each architecture of a universal binary.
pub fn slices(file: &[u8]) -> Result<Vec<(&'static str, &[u8])>, String> {
    match (u32_be(file, 0), u32_le(file, 0)) {
        (Some(FAT_MAGIC), _) => {
            let n = u32_be(file, 4).ok_or("truncated fat header")? as usize;
            let mut out = Vec::new();
            for i in 0..n.min(16) {
                let at = 8 + 20 * i;
                let field = |k: usize| u32_be(file, at + 4 * k).ok_or("truncated fat header");
                let (cpu, off, size) = (field(0)?, field(2)?, field(3)?);
                let data = range(file, off, size)
                    .ok_or_else(|| format!("the {} slice lies outside the file", arch_of(cpu)))?;
                out.push((arch_of(cpu), data));
            }
            Ok(out)
        }
        (_, Some(MH_MAGIC_64)) => {
            let cpu = u32_le(file, 4).ok_or("truncated Mach-O header")?;
            Ok(vec![(arch_of(cpu), file)])
        }
        _ => Err("is not a Mach-O file (neither a 64-bit Mach-O nor a universal binary)".into()),
    }
}

/// What one slice holds of what is checked.
#[derive(Debug, Default)]
pub struct Parsed {
    pub filetype: u32,
    pub install_name: Option<String>,
    pub libraries: Vec<String>,
    /// (major, minor) from LC_BUILD_VERSION or LC_VERSION_MIN_MACOSX
    pub minos: Option<(u32, u32)>,
    pub exports: BTreeSet<String>,
    pub undefined: BTreeSet<String>,
    /// local symbols and debugging (stab) entries in the symbol table
    pub unstripped: usize,
    pub signature: Option<(u32, u32)>,
}

/// The load commands and tables of one 64-bit Mach-O slice.
pub fn parse(d: &[u8]) -> Result<Parsed, String> {
    if u32_le(d, 0) != Some(MH_MAGIC_64) {
        return Err("is not a 64-bit Mach-O slice".into());
    }
    let field = |at: usize| u32_le(d, at).ok_or_else(|| "truncated Mach-O header".to_string());
    let mut p = Parsed {
        filetype: field(12)?,
        ..Parsed::default()
    };
    let ncmds = field(16)? as usize;
    let mut at = 32usize;
    let mut trie = None;
    let mut symtab = None;
    let mut locals = 0u32;
    for _ in 0..ncmds.min(4096) {
        let cmd = field(at)?;
        let size = field(at + 4)? as usize;
        if size < 8 {
            return Err(format!("load command {cmd:#x} of size {size}"));
        }
        let word = |k: usize| field(at + 4 * k);
        let name = |k: usize| -> Result<String, String> {
            let off = word(k)? as usize;
            cstr(d, at + off).ok_or_else(|| format!("load command {cmd:#x}: no name"))
        };
        match cmd {
            LC_ID_DYLIB => p.install_name = Some(name(2)?),
            LC_LOAD_DYLIB | LC_LOAD_WEAK_DYLIB | LC_REEXPORT_DYLIB | LC_LAZY_LOAD_DYLIB
            | LC_LOAD_UPWARD_DYLIB => p.libraries.push(name(2)?),
            LC_BUILD_VERSION => p.minos = Some(version(word(3)?)),
            LC_VERSION_MIN_MACOSX => p.minos = Some(version(word(2)?)),
            LC_CODE_SIGNATURE => p.signature = Some((word(2)?, word(3)?)),
            LC_DYLD_INFO_ONLY => trie = Some((word(10)?, word(11)?)),
            LC_DYLD_EXPORTS_TRIE => trie = Some((word(2)?, word(3)?)),
            LC_SYMTAB => symtab = Some((word(2)?, word(3)?, word(4)?, word(5)?)),
            LC_DYSYMTAB => locals = word(3)?,
            _ => {}
        }
        at += size;
    }
    if let Some((off, size)) = trie.filter(|t| t.1 > 0) {
        let t = range(d, off, size).ok_or("the exports trie lies outside the file")?;
        walk_trie(t, 0, String::new(), &mut p.exports, 0)?;
    }
    if let Some((symoff, nsyms, stroff, strsize)) = symtab {
        let strings = range(d, stroff, strsize).ok_or("the string table lies outside the file")?;
        for i in 0..nsyms.min(1 << 20) as usize {
            let e = symoff as usize + 16 * i;
            let (strx, kind) = (
                u32_le(d, e).ok_or("the symbol table lies outside the file")?,
                *d.get(e + 4)
                    .ok_or("the symbol table lies outside the file")?,
            );
            let stab = kind & 0xe0 != 0;
            let external = kind & 0x01 != 0;
            if stab || !external {
                p.unstripped += 1;
            } else if kind & 0x0e == 0 {
                if let Some(n) = cstr(strings, strx as usize) {
                    p.undefined.insert(n);
                }
            }
        }
    }
    p.unstripped = p.unstripped.max(locals as usize);
    Ok(p)
}

/// Mach-O's packed version `xxxx.yy.zz` as (major, minor).
fn version(v: u32) -> (u32, u32) {
    (v >> 16, (v >> 8) & 0xff)
}

fn walk_trie(
    t: &[u8],
    node: usize,
    prefix: String,
    out: &mut BTreeSet<String>,
    depth: usize,
) -> Result<(), String> {
    if depth > 512 || out.len() > 100_000 {
        return Err("the exports trie does not end".into());
    }
    let bad = || "a malformed exports trie".to_string();
    let mut at = node;
    let terminal = uleb(t, &mut at).ok_or_else(bad)? as usize;
    if terminal > 0 {
        out.insert(prefix.clone());
    }
    at = at.checked_add(terminal).ok_or_else(bad)?;
    let children = *t.get(at).ok_or_else(bad)?;
    at += 1;
    for _ in 0..children {
        let label = cstr(t, at).ok_or_else(bad)?;
        at += label.len() + 1;
        let child = uleb(t, &mut at).ok_or_else(bad)? as usize;
        if child == 0 || child >= t.len() {
            return Err(bad());
        }
        walk_trie(t, child, format!("{prefix}{label}"), out, depth + 1)?;
    }
    Ok(())
}

const CSMAGIC_EMBEDDED_SIGNATURE: u32 = 0xfade_0cc0;
const CSMAGIC_CODEDIRECTORY: u32 = 0xfade_0c02;
const CS_HASHTYPE_SHA256: u8 = 2;
const CS_ADHOC: u32 = 0x2;

/// Why the slice's embedded code signature is not a valid ad-hoc signature of its bytes: the
/// code directory's page hashes recomputed (SHA-256 over each page up to its code limit).
pub fn signature_problem(d: &[u8], (off, size): (u32, u32)) -> Option<String> {
    let blob = range(d, off, size)?;
    let be = |at: usize| u32_be(blob, at);
    if be(0) != Some(CSMAGIC_EMBEDDED_SIGNATURE) {
        return Some("the code signature is not an embedded signature".into());
    }
    let count = be(8)? as usize;
    let cd = (0..count.min(64))
        .filter_map(|i| Some((be(12 + 8 * i)?, be(16 + 8 * i)? as usize)))
        .map(|(_, o)| o)
        .find(|&o| be(o) == Some(CSMAGIC_CODEDIRECTORY));
    let Some(cd) = cd else {
        return Some("the code signature has no code directory".into());
    };
    let flags = be(cd + 12)?;
    let hash_offset = be(cd + 16)? as usize;
    let n_code = be(cd + 28)? as usize;
    let code_limit = be(cd + 32)? as usize;
    let (hash_size, hash_type, page_log2) = (
        *blob.get(cd + 36)?,
        *blob.get(cd + 37)?,
        *blob.get(cd + 39)?,
    );
    if flags & CS_ADHOC == 0 {
        return Some(format!(
            "the code signature is not ad hoc (flags {flags:#x})"
        ));
    }
    if hash_type != CS_HASHTYPE_SHA256 || hash_size != 32 || !(9..=16).contains(&page_log2) {
        return Some(format!(
            "the code directory hashes with type {hash_type}, size {hash_size}, pages of 2^{page_log2}: not SHA-256 pages"
        ));
    }
    let page = 1usize << page_log2;
    if code_limit != off as usize || n_code != code_limit.div_ceil(page) {
        return Some(format!(
            "the code directory covers {code_limit} bytes in {n_code} pages, the signature starts at {off}"
        ));
    }
    for i in 0..n_code {
        let start = i * page;
        let bytes = d.get(start..(start + page).min(code_limit))?;
        let want = blob.get(cd + hash_offset + 32 * i..cd + hash_offset + 32 * (i + 1))?;
        if Sha256::digest(bytes).as_slice() != want {
            return Some(format!(
                "page {i} of {n_code} does not match its hash in the code signature"
            ));
        }
    }
    None
}

/// The symbols a text stub (`.tbd`) exports, over all its documents and targets.
pub fn tbd_symbols(tbd: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut in_list = false;
    for line in tbd.lines() {
        let t = line.trim();
        let body = if let Some((key, rest)) = t.split_once(':') {
            let key = key.trim_start_matches("- ").trim();
            let listed = matches!(
                key,
                "symbols" | "weak-symbols" | "thread-local-symbols" | "weak-def-symbols"
            );
            if !listed {
                in_list = false;
                continue;
            }
            in_list = true;
            rest
        } else if in_list {
            t
        } else {
            continue;
        };
        for s in body.split([',', '[', ']']) {
            let s = s.trim().trim_matches('\'').trim_matches('"');
            if !s.is_empty() {
                out.insert(s.to_string());
            }
        }
        if body.contains(']') {
            in_list = false;
        }
    }
    out
}

/// Every problem of the macOS binary `file` that must hold exactly `want` (one [`Slice`] per
/// architecture; two make a universal binary), export `exports` (without the underscore),
/// carry the install name of `identifier` and need nothing outside `libsystem`'s symbols.
pub fn check(
    file: &[u8],
    want: &[Slice],
    exports: &[&str],
    identifier: &str,
    libsystem: &BTreeSet<String>,
) -> Vec<String> {
    let found = match slices(file) {
        Ok(s) => s,
        Err(e) => return vec![e],
    };
    let mut problems = Vec::new();
    let archs: Vec<&str> = found.iter().map(|(a, _)| *a).collect();
    let wanted: Vec<&str> = want.iter().map(|s| s.arch).collect();
    if archs != wanted {
        problems.push(format!("holds the slices {archs:?}, expected {wanted:?}"));
    }
    let fat = u32_be(file, 0) == Some(FAT_MAGIC);
    if fat != (want.len() > 1) {
        problems.push(format!(
            "is {}, expected {}",
            if fat {
                "a universal binary"
            } else {
                "a thin binary"
            },
            if want.len() > 1 {
                "a universal binary"
            } else {
                "one architecture"
            }
        ));
    }
    let exported: BTreeSet<String> = exports.iter().map(|e| format!("_{e}")).collect();
    let install = format!("@rpath/{identifier}.dylib");
    for (arch, data) in found {
        let floor = want.iter().find(|s| s.arch == arch).map(|s| s.minos);
        let expected = Expected {
            exports: &exported,
            install: &install,
            floor,
            libsystem,
        };
        problems.extend(
            slice_problems(data, &expected)
                .into_iter()
                .map(|p| format!("{arch} slice: {p}")),
        );
    }
    problems
}

/// What a slice must hold.
struct Expected<'a> {
    /// the standard's functions, with the underscore
    exports: &'a BTreeSet<String>,
    install: &'a str,
    floor: Option<(u32, u32)>,
    libsystem: &'a BTreeSet<String>,
}

/// Every problem of one slice.
fn slice_problems(data: &[u8], want: &Expected<'_>) -> Vec<String> {
    let p = match parse(data) {
        Ok(p) => p,
        Err(e) => return vec![e],
    };
    let mut problems = Vec::new();
    if p.filetype != MH_DYLIB {
        problems.push(format!("is of file type {}, not a dylib", p.filetype));
    }
    let extra: Vec<&String> = p.exports.difference(want.exports).collect();
    let missing: Vec<&String> = want.exports.difference(&p.exports).collect();
    if !extra.is_empty() {
        problems.push(format!(
            "exports {} symbols beyond the {} functions of its standard, for example {:?}",
            extra.len(),
            want.exports.len(),
            extra.iter().take(5).collect::<Vec<_>>()
        ));
    }
    if !missing.is_empty() {
        problems.push(format!(
            "does not export {} functions of its standard, for example {:?}",
            missing.len(),
            missing.iter().take(5).collect::<Vec<_>>()
        ));
    }
    if p.unstripped > 0 {
        problems.push(format!(
            "is not stripped ({} local or debugging symbols)",
            p.unstripped
        ));
    }
    for lib in p.libraries.iter().filter(|l| *l != LIBSYSTEM) {
        problems.push(format!("loads {lib}; only {LIBSYSTEM} is allowed"));
    }
    if p.install_name.as_deref() != Some(want.install) {
        problems.push(format!(
            "has the install name {:?}, expected {:?} (no build folder)",
            p.install_name, want.install
        ));
    }
    if p.minos != want.floor {
        problems.push(format!(
            "declares the minimum macOS {:?}, expected {:?}",
            p.minos, want.floor
        ));
    }
    let unknown: Vec<&String> = p.undefined.difference(want.libsystem).collect();
    if !unknown.is_empty() {
        problems.push(format!(
            "needs {} symbols that libSystem does not export, for example {:?}",
            unknown.len(),
            unknown.iter().take(5).collect::<Vec<_>>()
        ));
    }
    let arm64 = u32_le(data, 4) == Some(CPU_ARM64);
    match p.signature {
        None if arm64 => problems.push("has no code signature (arm64 needs one)".into()),
        Some(sig) => problems.extend(signature_problem(data, sig)),
        None => {}
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tbd_lists_its_symbols_across_lines_and_documents() {
        let tbd = "--- !tapi-tbd\nexports:\n  - targets: [ x86_64-macos ]\n    symbols: [ _a, '_b',\n               _c ]\n    weak-symbols: [ _w ]\n    objc-classes: [ X ]\n--- !tapi-tbd\nexports:\n  - targets: [ x86_64-macos ]\n    symbols: [ _d ]\n";
        let s = tbd_symbols(tbd);
        assert_eq!(
            s.into_iter().collect::<Vec<_>>(),
            ["_a", "_b", "_c", "_d", "_w"]
        );
    }

    #[test]
    fn a_packed_version_reads_as_major_and_minor() {
        assert_eq!(version(0x000a_0c00), (10, 12));
        assert_eq!(version(0x000b_0000), (11, 0));
    }

    #[test]
    fn what_is_no_mach_o_file_is_refused() {
        assert!(slices(b"\x7fELF....").is_err());
        assert!(slices(&[]).is_err());
    }
}
