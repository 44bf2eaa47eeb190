//! `check-binary PLATFORM PATH IDENTIFIER fmi2|fmi3`: the checks `package-*` makes of a binary
//! before it packs it (`packaging::binaries::check`), on any file: every problem printed, exit
//! status 1 when there is one. The tests run it on the binaries inside the packed FMUs and on
//! binaries broken on purpose.

use packaging::binaries;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [platform, path, identifier, standard] = args.as_slice() else {
        eprintln!("usage: check-binary PLATFORM PATH IDENTIFIER fmi2|fmi3");
        std::process::exit(2);
    };
    let Some(p) = binaries::platform(platform) else {
        eprintln!(
            "unknown platform {platform:?}; known: {:?}",
            binaries::PLATFORMS.map(|p| p.dir)
        );
        std::process::exit(2);
    };
    let exports = match standard.as_str() {
        "fmi2" => fmi_shell::fmi2::exports::EXPORTS.to_vec(),
        "fmi3" => fmi_shell::fmi3::exports::EXPORTS.to_vec(),
        other => {
            eprintln!("unknown standard {other:?}: fmi2 or fmi3");
            std::process::exit(2);
        }
    };
    let problems = binaries::check(p, std::path::Path::new(path), &exports, identifier);
    for problem in &problems {
        println!("{problem}");
    }
    std::process::exit(i32::from(!problems.is_empty()));
}
