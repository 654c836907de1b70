//! Scenario pieces shared by the guidance tests (the library's default scenario).

pub use cislunar_guidance::scenario::state;

pub fn plant() -> cislunar::plant::Plant {
    cislunar_guidance::scenario::default_plant()
}
