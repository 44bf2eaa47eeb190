//! `package-limiter`: writes `target/fmu/PressureLimiter.fmu`, the electronic pressure limiter,
//! for the build machine's platform (usage in `packaging::package`).

use pressure_limiter::Limiter;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>The electronic pressure limiter of a truck air-brake circuit: a discrete on/off controller of the protection valve's magnet valve. At each sample instant <code>t0 + k*samplePeriod</code> (k &gt;= 1) it reads <code>pMeasured</code>, the circuit pressure where a sensor sits (the brake circuit's reservoir), and sets <code>U = UOn</code> above <code>target + band</code> (the protection valve shuts), <code>U = 0</code> below <code>target - band</code> (the valve lets air through), and keeps <code>U</code> in between. <code>U</code> changes at sample instants only, whatever the communication step; a master whose points fall on the sample instants sees it change there. Defaults: 10 ms, 8.5 bar, +-0.1 bar, 24 V.</p>\n";

fn main() {
    packaging::package::main::<Limiter>(
        "pressure_limiter",
        &["linux64"],
        "fmus/limiter/modelDescription.xml",
        ABOUT,
        None,
    );
}
