//! `package-circuit`: writes `target/fmu/BrakeCircuit.fmu`, the brake circuit behind the valve's
//! output chamber, for the build machine's platform (usage in `packaging::package`).

use brake_circuit::Circuit;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>What lies behind the protection valve's output chamber: a circuit reservoir joined to the valve's output port by a pipe orifice, a brake chamber filled from the reservoir through the brake valve as far as <code>brakeDemand</code> opens it and vented to the environment as far as it closes, and an adjustable leak. Every flow is compressible orifice flow driven by pressures, with a laminar blend near equal pressures, so no volume can be emptied by a prescribed flow. The volumes are held at the circuit temperature. Connect the valve's <code>p2</code> and <code>T2</code> to the inputs and <code>sigmaS</code>, <code>TS</code> back to the valve; <code>pReservoir</code> is where a pressure limiter's sensor sits. It is stiff and integrates with the project's Rosenbrock solver (exact Jacobians by dual numbers), starting it afresh at each communication point; <code>mTaken</code> and <code>mVented</code> are its quadratures, so the circuit's air changes by <code>mTaken - mVented</code> to round-off.</p>\n";

fn main() {
    packaging::package::main::<Circuit>(
        "brake_circuit",
        &["linux64"],
        "fmus/circuit/modelDescription.xml",
        ABOUT,
        None,
    );
}
