//! `package-lag`: writes `target/fmu/FirstOrderLag.fmu`, the shell's small test FMU, for the
//! build machine's platform (usage in `packaging::package`).

use first_order_lag::Lag;
use fmi2_shell::Model;
use packaging::binaries::PLATFORMS;
use packaging::package::{run, Product};

const ABOUT: &str = "<h2>What the model is</h2>\n<p>A first-order lag <code>T dy/dt = K u - y</code>, stepped exactly over each communication step with the input held. It is the FMI shell's second model: it exercises the shell's API, state machine, FMU states and logging with a model of a few lines.</p>\n";

fn main() {
    let product = Product {
        info: &Lag::INFO,
        vars: Lag::variables(),
        lib: "first_order_lag",
        platforms: PLATFORMS.iter().filter(|p| p.dir == "linux64").collect(),
        model_description: "fmus/lag/modelDescription.xml",
        about: ABOUT,
        model_text: None,
    };
    if let Err(e) = run(&product) {
        eprintln!("package-lag: {e}");
        std::process::exit(1);
    }
}
