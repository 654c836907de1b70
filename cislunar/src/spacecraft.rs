//! The default target and chaser of the project (mass properties and SRP data; the paper gives none: values
//! in docs/constants.md §Spacecraft). The plant FMU takes them as parameter defaults and the guidance's internal model
//! as its spacecraft; [`crate::plant::Spacecraft`] is the data type the dynamics (paper §2) use.

use crate::plant::Spacecraft;
use nalgebra::{Matrix3, Vector3};

/// Box inertia `m (b² + c², a² + c², a² + b²)/12` as (xx, yy, zz, xy, xz, yz).
pub fn box_inertia(m: f64, a: f64, b: f64, c: f64) -> [f64; 6] {
    [m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0, m * (a * a + b * b) / 12.0, 0.0, 0.0, 0.0]
}

/// Default spacecraft (docs/constants.md §Spacecraft): (name, mass kg, box a × b × c m, SRP area m², centre of
/// pressure z m).
pub const DEFAULT_CRAFT: [(&str, f64, [f64; 3], f64, f64); 2] =
    [("target", 40_000.0, [4.0, 4.0, 20.0], 400.0, 0.1), ("chaser", 10_000.0, [3.0, 3.0, 6.0], 50.0, 0.05)];

/// SRP reflectivity coefficient C_R of both default spacecraft (the SRP acceleration of eq. 2, paper §2.1).
pub const DEFAULT_SRP_CR: f64 = 1.3;

/// Default spacecraft `k` of [`DEFAULT_CRAFT`] (0 target, 1 chaser): box inertia, centre of pressure on z_B.
pub fn default_spacecraft(k: usize) -> Spacecraft {
    let (_, m, [a, b, c], area, cp_z) = DEFAULT_CRAFT[k];
    let [xx, yy, zz, ..] = box_inertia(m, a, b, c);
    Spacecraft {
        mass: m,
        inertia: Matrix3::from_diagonal(&Vector3::new(xx, yy, zz)),
        srp_area: area,
        srp_cr: DEFAULT_SRP_CR,
        cp: Vector3::new(0.0, 0.0, cp_z),
    }
}
