//! `package-circuit`: writes `target/fmu/BrakeCircuit.fmu`, the brake circuit behind the valve's
//! output chamber, for Linux x86-64, Windows x86-64 and Linux aarch64 (usage in `packaging::package`).

use brake_circuit::Circuit;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>What lies behind the protection valve's output chamber: a circuit reservoir joined to the valve's output port by a pipe orifice, a brake chamber filled from the reservoir through the brake valve as far as <code>brakeDemand</code> opens it (or a brake schedule: <code>brakePeriod</code>, <code>brakeDuration</code>, <code>brakeFirst</code>) and vented to the environment as far as it closes, and an adjustable leak. Every flow is compressible orifice flow driven by pressures, with a laminar blend near equal pressures, so no volume can be emptied by a prescribed flow. The volumes are held at the circuit temperature. <code>pReservoir</code> is where a pressure limiter's sensor sits. It is stiff and integrates with the project's Rosenbrock solver (exact Jacobians by dual numbers), starting it afresh at each communication point; <code>mTaken</code> and <code>mVented</code> are its quadratures, so the circuit's air changes by <code>mTaken - mVented</code> to round-off.</p>\n<h2>Coupling it to the valve</h2>\n<p>Connect the valve's <code>p2</code> and <code>T2</code> to the inputs and <code>sigmaSStep</code> (not <code>sigmaS</code>) and <code>TS</code> back to the valve. The pipe couples the reservoir stiffly to the valve's small output chamber: with the port pressure held over a 10 ms step and the flow handed back a step later, the two ring against each other from point to point. So the circuit resolves that coupling itself. Over each step it draws the pipe's flow from a chamber of volume <code>VPort</code> (the valve's output chamber, 1 L by default) that starts at the pressure the valve's chamber would have had it already given all the air the circuit took, and that gains the valve's own inflow as estimated from the last two steps. It hands the valve in <code>sigmaSStep</code>, for the next step, what it expects to take over it plus the air taken and not yet given. An importer that reads every output before setting any input (Jacobi-type, as libcosim's fixed-step algorithm) hands it over for exactly the step during which the circuit takes it; the air in transit between the two FMUs stays one step's error of that expectation. <code>VPort = 0</code> makes the port a pressure source held over the step, and <code>sigmaSStep</code> the mean flow over the step just taken.</p>\n";

fn main() {
    packaging::package::main::<Circuit>(
        "brake_circuit",
        &packaging::binaries::EVERY_PLATFORM,
        "fmus/circuit/modelDescription.xml",
        ABOUT,
        None,
    );
}
