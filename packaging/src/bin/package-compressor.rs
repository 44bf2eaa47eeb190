//! `package-compressor`: writes `target/fmu/Compressor.fmu`, the lumped reciprocating compressor
//! with governor, for Linux x86-64, Windows x86-64 and Linux aarch64 (usage in `packaging::package`).

use air_compressor::Compressor;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>A lumped single-cylinder reciprocating compressor of a truck air-brake system with its governor: delivery from swept volume, speed and a volumetric efficiency that falls with the pressure ratio (clearance re-expansion), the delivery temperature from polytropic compression partly removed by the delivery line, and a governor that unloads at the cut-out pressure and loads again at the cut-in pressure. Connect <code>sigmaC</code> and <code>TC</code> to the protection valve's inputs and its <code>p1</code> to <code>pDelivery</code>. The equations and where the parameter values come from follow.</p>\n";

fn main() {
    packaging::package::main::<Compressor>(
        "air_compressor",
        &packaging::binaries::EVERY_PLATFORM,
        "fmus/compressor/modelDescription.xml",
        ABOUT,
        Some("docs/compressor.md"),
    );
}
