//! `package-controller`: writes `target/fmu/PressureController.fmu`, the pressure controller
//! designed from the valve model, for every platform (usage in `packaging::package`).

use pressure_controller::Controller;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>A pressure controller of a truck air-brake circuit without a reservoir, designed from the protection valve model. At each sample instant <code>t0 + k*samplePeriod</code> it reads the circuit pressure <code>pMeasured</code> and the supply pressure <code>pSupply</code> (the protection valve's input chamber) and decides the magnet valve voltage <code>U</code>, 0 or <code>UOn</code>, applied one period later, as <code>PressureLimiter</code> does. Far below the target, with a supply that cannot overshoot it, it holds the valve open. Near the target it releases the magnet valve in pulses on its sample grid, each the longest whose pressure rise by a table made from the valve model (what one release admits, by circuit pressure, supply and release length) lands at most <code>ceiling</code> above the target; once a pulse has settled it learns from the rise it brought how much longer or shorter this valve's dead time is than the model's (<code>deadTimeShift</code>) and shifts the table by it.</p>\n<h2>What it assumes</h2>\n<p>The circuit volume (<code>circuitVolume</code>, 1.5 L by default; the table is scaled by it), a supply pressure sensor, and a consumer whose draw between pulses shows in the pressure it reads (taken off each pulse's rise). docs/control.md of the project gives the design and its figures.</p>\n";

fn main() {
    packaging::package::main::<Controller>(
        "pressure_controller",
        &packaging::binaries::EVERY_PLATFORM,
        "fmus/controller/modelDescription.xml",
        ABOUT,
        None,
    );
}
