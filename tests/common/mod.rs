pub mod coupled;
pub mod master;
