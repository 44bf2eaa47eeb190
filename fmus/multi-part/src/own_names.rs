//! The names of the rows the part adds to each element beside the model of record's, one
//! list that the table and the build script (which makes every element's name of them) share.

/// The masses through an element's ports since the start, in quadrature order.
pub const PORTS: [&str; 3] = ["mCircuit", "mExhaust", "mLeak"];
/// The circuit port's step outputs.
pub const CIRCUIT_STEP: &str = "sigmaCircuitStep";
pub const CIRCUIT_NEXT: &str = "sigmaCircuitNext";
/// The start parameters of the chamber pressures an element owns.
pub const STARTS: [&str; 2] = ["p2Start", "p3Start"];
/// The most elements a part is built with.
pub const MAX_ELEMENTS: usize = 5;
