//! `package-lag`: writes `target/fmu/FirstOrderLag.fmu`, the shell's small test FMU, for the
//! build machine's platform (usage in `packaging::package`).

use first_order_lag::Lag;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>A first-order lag <code>T dy/dt = K u - y</code>, stepped exactly over each communication step with the input held. It is the FMI shell's second model: it exercises the shell's API, state machine, FMU states and logging with a model of a few lines.</p>\n";

fn main() {
    packaging::package::main::<Lag>(
        "first_order_lag",
        &["linux64"],
        "fmus/lag/modelDescription.xml",
        ABOUT,
        None,
    );
}
