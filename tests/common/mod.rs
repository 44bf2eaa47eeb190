pub mod callgrind;
pub mod coupled;
pub mod master;
pub mod sample;
pub mod soak;
