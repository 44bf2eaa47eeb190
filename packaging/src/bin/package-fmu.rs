//! `package-fmu`: writes `target/fmu/ProtectionValve.fmu`, the valve FMU, with the binary of
//! every platform of `binaries::PLATFORMS`, each checked before it is packed (usage in
//! `packaging::package`).

use protection_valve::fmi::valve::Valve;

/// The valve's part of the documentation page.
const ABOUT: &str = r#"<h2>What the model is</h2>
<p>A lumped hybrid model of a single protection valve of a truck air-brake system with its electronically actuated 3/2-way magnet valve: three gas chambers (input, output, control) with mass and energy balances, compressible orifice flows with choking and flow reversal, the protection valve piston and the magnet valve body with stiff stroke limiters, and the solenoid's magnetic circuit. State <code>q = [m1, p1, m2, p2, m3, p3, xPV, vPV, xMV, vMV, I]</code>; inputs are the disturbances <code>sigmaC, TC, sigmaS, TS, Tenv, penv</code> and the voltage <code>U</code>. All 34 hybrid states of the paper are modelled. With nothing set, the FMU runs the paper's fill-up experiment (Fig. 6).</p>
<h2>Solver and its limits</h2>
<p>Inside <code>fmi2DoStep</code> an L-stable, stiffly accurate Rosenbrock method (Rodas5P of Steinebach, order 5 with an embedded order-4 estimate and an order-4 dense output; RODAS4 of Hairer and Wanner is built in as an alternative) integrates with the exact Jacobian. The FMI tolerance (default 1e-6) sets the accuracy of every state: each absolute tolerance is the tolerance times a physical scale (pressures 1 bar, strokes 20 um, speeds the stroke tolerance times the limiter frequency, current 1 A), strokes never resolved worse than 1 nm; at the default every valve contact of a tight run is located and the pressures stay within 5e-6 of their range. Stroke-limiter contacts, valve opening and closing and the magnet valve's port-area breakpoints are located as events on the dense output; flow reversal and choking are smooth enough to be stepped over. The solver may step past a communication point and answers it from the dense output; when an input changes there it restarts from that point. Inputs are held constant over each communication step (<code>canInterpolateInputs="false"</code>). A step the solver cannot complete (a chamber emptied by a prescribed outflow, chattering, a step-size underflow) returns <code>fmi2Discard</code> with the FMU left at the start of the step; <code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code> and <code>fmi2GetBooleanStatus(fmi2Terminated)</code> answer. First derivatives of every output are provided (<code>fmi2GetRealOutputDerivatives</code>, <code>maxOutputDerivativeOrder="1"</code>: at the end of a step, with the inputs held); input derivatives are not.</p>
<h2>Model Exchange and directional derivatives</h2>
<p>The FMU also offers Model Exchange (<code>&lt;ModelExchange&gt;</code>): fifteen continuous states, the eleven of <code>q</code> in that order and then the masses through the ports (<code>mSupply</code>, <code>mCircuit</code>, <code>mExhaust</code>, <code>mLeak</code>), with their <code>der(...)</code> variables; six event indicators, one per located switching surface (<code>xPV = 0</code>, <code>xPV = xPVmax</code>, the magnet valve's four breakpoints). The hybrid mode is held between events and switched in <code>fmi2NewDiscreteStates</code>; <code>fmi2CompletedIntegratorStep</code> asks for an event if the state has passed a surface unnoticed. A general-purpose BDF integrator needs 10 to 300 times the steps of the internal Rosenbrock solver on this model (the stroke limiters ring at 11 and 19 kHz with damping 0.035 and 0.011): Co-Simulation is the fast path. <strong>Model Exchange needs an importer setting that allows many steps per output interval</strong>: fmpy's <code>simulate_fmu(fmu, fmi_type="ModelExchange")</code> allows 500 CVode steps per interval and stops at its step limit within the first 2.2 ms of every paper case; <code>simulate_fmu(fmu, fmi_type="ModelExchange", output_interval=1e-4, relative_tolerance=1e-8, ...)</code> completes each (the fill-up in 1.2 million steps; the model's section below has the figures). With the optional contact damping (<code>zetaPVlim</code>, <code>zetaMVlim</code>, default 0: the paper's limiters) an importer's defaults complete every case. In both interfaces <code>fmi2GetDirectionalDerivative</code> gives exact products of the Jacobians of <code>der(...)</code> and the outputs with respect to the states and the inputs, at the current point and hybrid mode; <code>ModelStructure</code> lists the dependencies.</p>
"#;

fn main() {
    packaging::package::main::<Valve>(
        "protection_valve",
        &packaging::binaries::EVERY_PLATFORM,
        "modelDescription/modelDescription.xml",
        ABOUT,
        Some("docs/model.md"),
    );
}
