//! Scenario pieces shared by the guidance tests (the library's default scenario).

pub use cislunar_rendezvous::scenario::state;

pub fn plant() -> cislunar::plant::Plant {
    cislunar_rendezvous::scenario::default_plant()
}

#[allow(dead_code)] // not every test binary flies the sequencer
pub mod fly;
