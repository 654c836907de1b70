//! Scenario pieces shared by the guidance tests (the library's default scenario).

pub use cislunar_rendezvous::scenario::state;

pub fn plant() -> cislunar::plant::Plant {
    cislunar_rendezvous::scenario::default_plant()
}
