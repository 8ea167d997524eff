//! The physics: a 5-DOF half vehicle on a random road. Plain Rust, SI units, no FMI types.
pub mod road;
pub mod spectrum;
