pub mod callgrind;
pub mod coupled;
pub mod euler;
pub mod master;
pub mod sample;
pub mod soak;
