//! The spacecraft parameter block of an FMU (`<name>.mass`, `.inertia.*`, `.srp.area`, `.srp.cr`, `.srp.cp`) with
//! the defaults of [`cislunar::spacecraft`]: the plant FMU's spacecraft and the guidance's internal model take the
//! same data under the same names.

use cislunar::plant::Spacecraft;
use cislunar::spacecraft::{box_inertia, DEFAULT_CRAFT, DEFAULT_SRP_CR};
use fmi2::{FmuError, Real, TableBuilder, Values};
use nalgebra::{Matrix3, Vector3};

/// Names of the six inertia components, in the order of [`box_inertia`].
const INERTIA_COMPONENTS: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

/// Declares `<name>.inertia.xx`, … (kg m², body axes) with the values `inertia` (order of [`box_inertia`]);
/// `description` gives each component's description from its name.
pub fn declare_inertia(
    t: &mut TableBuilder,
    name: &str,
    inertia: [f64; 6],
    description: impl Fn(&str) -> String,
) -> [Real; 6] {
    INERTIA_COMPONENTS
        .iter()
        .zip(inertia)
        .map(|(&c, j)| t.param_real(&format!("{name}.inertia.{c}"), j, Some("kg.m2"), &description(c)))
        .collect::<Vec<_>>()
        .try_into()
        .expect("six components")
}

/// Value references of one spacecraft's mass-property and SRP parameters.
#[derive(Debug, Clone, Copy)]
pub struct CraftParams {
    mass: Real,
    inertia: [Real; 6],
    srp_area: Real,
    srp_cr: Real,
    srp_cp: [Real; 3],
}

impl CraftParams {
    /// Declares the parameters of spacecraft `k` of [`DEFAULT_CRAFT`] with its defaults.
    pub fn declare(t: &mut TableBuilder, k: usize) -> Self {
        let (name, mass, [a, b, c], area, cp_z) = DEFAULT_CRAFT[k];
        let mass_vr = t.param_real(&format!("{name}.mass"), mass, Some("kg"), "mass");
        let inertia_vr = declare_inertia(t, name, box_inertia(mass, a, b, c), |j| {
            format!("inertia tensor component J_{j}, body axes")
        });
        let area_vr = t.param_real(&format!("{name}.srp.area"), area, Some("m2"), "cannonball SRP area");
        let cr_vr = t.param_real(&format!("{name}.srp.cr"), DEFAULT_SRP_CR, None, "SRP reflectivity coefficient C_R");
        let cp_vr = t.param_reals(
            &format!("{name}.srp.cp"),
            [0.0, 0.0, cp_z],
            Some("m"),
            "centre of pressure relative to the centre of mass, body axes",
        );
        Self { mass: mass_vr, inertia: inertia_vr, srp_area: area_vr, srp_cr: cr_vr, srp_cp: cp_vr }
    }

    /// The spacecraft from the parameter values, validated (the error names the parameter).
    pub fn read(&self, v: &Values, name: &str) -> Result<Spacecraft, FmuError> {
        let [xx, yy, zz, xy, xz, yz] = v.reals(&self.inertia);
        let sc = Spacecraft {
            mass: v.real(self.mass),
            inertia: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
            srp_area: v.real(self.srp_area),
            srp_cr: v.real(self.srp_cr),
            cp: Vector3::from(v.reals(&self.srp_cp)),
        };
        sc.validate(name).map_err(FmuError::Error)?;
        Ok(sc)
    }
}
