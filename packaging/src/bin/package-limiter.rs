//! `package-limiter`: writes `target/fmu/PressureLimiter.fmu`, the electronic pressure limiter,
//! for Linux x86-64, Windows x86-64 and Linux aarch64 (usage in `packaging::package`).

use pressure_limiter::Limiter;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>The electronic pressure limiter of a truck air-brake circuit: a discrete on/off controller of the protection valve's magnet valve. At each sample instant <code>t0 + k*samplePeriod</code> (k &gt;= 0) it reads <code>pMeasured</code>, the circuit pressure where a sensor sits (the brake circuit's reservoir), and decides <code>UOn</code> above <code>target + band</code> (the protection valve shuts), 0 below <code>target - band</code> (the valve lets air through), and its last decision in between. It applies each decision at the next sample instant, one period later: the logical execution time of a periodic task in a brake ECU. <code>U</code> is 0 until the first such instant.</p>\n<h2>Why one period later</h2>\n<p>So that the controller's timing does not depend on the importer's communication step. An importer that steps to the sample instants hands it the pressure of the instant (the input set at the start of the step that begins there) and reads each decision exactly one period later (the output at the end of the step that ends there), at any communication step that divides the period. A controller that applied its decision at once would act on a pressure one communication step old: 1 ms old at a 1 ms step, 10 ms old at a 10 ms step, and so behave differently at each. A sample instant inside a step reads the input held since the step began. Defaults: 10 ms, 8.5 bar, +-0.1 bar, 24 V.</p>\n";

fn main() {
    packaging::package::main::<Limiter>(
        "pressure_limiter",
        &packaging::binaries::EVERY_PLATFORM,
        "fmus/limiter/modelDescription.xml",
        ABOUT,
        None,
    );
}
