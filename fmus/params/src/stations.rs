//! The ground-station and tracking-noise parameters that GroundStations and RadiometricNavigation both declare
//! (same names, defaults and checks), so the sensor and the filter use one station list (`docs/tracking.md`,
//! `docs/constants.md §Ground stations`).
//!
//! Stations come from `stations.file` when it is set, else from the slot parameters `station[k].id`, `.lon`,
//! `.lat`, `.height` (defaults: the three DSN complexes of [`dsn`]). The file is CSV, one station per line,
//! `id,name,lon_deg,lat_deg,height_m` (east longitude and geodetic latitude in degrees, WGS84 height in metres);
//! blank lines and lines starting with `#` are ignored; at most [`STATION_SLOTS`] stations.

use cislunar::tracking::{dsn, Geodetic, Station};
use fmi2::{FmuError, Int, Real, Str, TableBuilder, Values};

/// Number of station slots (outputs `s.meas[k].*`, k = 1..=3).
pub const STATION_SLOTS: usize = 3;

/// 1σ measurement noise (m, m/s): two-way range and range-rate, cross-link range and range-rate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NoiseSigmas {
    pub range: f64,
    pub rate: f64,
    pub xlink_range: f64,
    pub xlink_rate: f64,
}

/// Value references of one station slot's parameters.
#[derive(Debug, Clone, Copy)]
struct SlotVars {
    id: Int,
    lon: Real,
    lat: Real,
    height: Real,
}

/// Value references of the station and noise parameters.
#[derive(Debug, Clone)]
pub struct StationVars {
    file: Str,
    slots: [SlotVars; STATION_SLOTS],
    sigma: [Real; 4],
}

/// Names of the four noise parameters, in the order of [`NoiseSigmas`].
const SIGMA_NAMES: [&str; 4] = ["sigma.range", "sigma.rate", "sigma.xlink_range", "sigma.xlink_rate"];

fn err(msg: String) -> FmuError {
    FmuError::Error(msg)
}

impl StationVars {
    /// Declares `stations.file`, `station[k].{id,lon,lat,height}` and the `sigma.*` noise parameters (defaults
    /// and their sources: fmus/groundstations/readme.md §Noise).
    pub fn declare(t: &mut TableBuilder) -> Self {
        let file = t.param_string(
            "stations.file",
            "",
            "station CSV file (id,name,lon_deg,lat_deg,height_m per line); empty = the station[k] parameters",
        );
        let defaults = dsn();
        let slots = std::array::from_fn(|k| {
            let s = &defaults[k];
            let n = k + 1;
            SlotVars {
                id: t.param_integer(&format!("station[{n}].id"), s.id, &format!("station id ({})", s.name)),
                lon: t.param_real(&format!("station[{n}].lon"), s.site.lon, Some("rad"), "east longitude, WGS84"),
                lat: t.param_real(&format!("station[{n}].lat"), s.site.lat, Some("rad"), "geodetic latitude, WGS84"),
                height: t.param_real(
                    &format!("station[{n}].height"),
                    s.site.height,
                    Some("m"),
                    "height above the WGS84 ellipsoid",
                ),
            }
        });
        let sigma = [
            t.param_real(SIGMA_NAMES[0], 1.0, Some("m"), "1-sigma two-way range noise (X band)"),
            t.param_real(SIGMA_NAMES[1], 1e-4, Some("m/s"), "1-sigma two-way range-rate noise (X band)"),
            t.param_real(SIGMA_NAMES[2], 0.5, Some("m"), "1-sigma cross-link range noise"),
            t.param_real(SIGMA_NAMES[3], 1e-3, Some("m/s"), "1-sigma cross-link range-rate noise"),
        ];
        StationVars { file, slots, sigma }
    }

    /// The stations in use (1 to [`STATION_SLOTS`]), validated: from `stations.file` if set, else the slots.
    pub fn read(&self, v: &Values) -> Result<Vec<Station>, FmuError> {
        let file = v.string(self.file);
        let stations = if file.is_empty() {
            self.slots
                .iter()
                .enumerate()
                .map(|(k, s)| {
                    let name = format!("station[{}]", k + 1);
                    let site = Geodetic { lon: v.real(s.lon), lat: v.real(s.lat), height: v.real(s.height) };
                    check_site(&site).map_err(|m| err(format!("{name}.{m}")))?;
                    Ok(Station { id: v.integer(s.id), name, site })
                })
                .collect::<Result<Vec<_>, FmuError>>()?
        } else {
            let text = cislunar::regular_file::read_to_string(std::path::Path::new(file))
                .map_err(|e| err(format!("stations.file '{file}': cannot be read: {e}")))?;
            parse_stations(&text).map_err(|m| err(format!("stations.file '{file}': {m}")))?
        };
        for (i, s) in stations.iter().enumerate() {
            if s.id <= 0 {
                return Err(err(format!("station id {} ({}): must be > 0", s.id, s.name)));
            }
            if let Some(o) = stations[..i].iter().find(|o| o.id == s.id) {
                return Err(err(format!("station id {} is used twice ({} and {})", s.id, o.name, s.name)));
            }
        }
        Ok(stations)
    }

    /// The noise standard deviations, each finite and ≥ 0.
    pub fn sigmas(&self, v: &Values) -> Result<NoiseSigmas, FmuError> {
        let s = v.reals(&self.sigma);
        if let Some(k) = (0..4).find(|&k| !(s[k] >= 0.0 && s[k].is_finite())) {
            return Err(err(format!("{} = {}: must be finite and >= 0", SIGMA_NAMES[k], s[k])));
        }
        Ok(NoiseSigmas { range: s[0], rate: s[1], xlink_range: s[2], xlink_rate: s[3] })
    }
}

/// Checks a site; the message starts with the offending field's name (`lon = …: …`).
fn check_site(s: &Geodetic) -> Result<(), String> {
    use std::f64::consts::{FRAC_PI_2, PI};
    if !(s.lon.is_finite() && s.lon.abs() <= 2.0 * PI) {
        return Err(format!("lon = {} rad: must be finite and within [-2 pi, 2 pi]", s.lon));
    }
    if !(s.lat.abs() <= FRAC_PI_2) {
        return Err(format!("lat = {} rad: must be within [-pi/2, pi/2]", s.lat));
    }
    if !(s.height.abs() <= 1e4) {
        return Err(format!("height = {} m: must be within [-10 km, 10 km] of the ellipsoid", s.height));
    }
    Ok(())
}

/// Parses the station CSV (module documentation); errors name the line and the reason.
pub fn parse_stations(text: &str) -> Result<Vec<Station>, String> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let at = |m: String| format!("line {}: {m} (expected id,name,lon_deg,lat_deg,height_m)", i + 1);
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 5 {
            return Err(at(format!("{} fields in '{line}'", f.len())));
        }
        let id: i32 = f[0].parse().map_err(|_| at(format!("id '{}' is not an integer", f[0])))?;
        let num = |k: usize, what: &str| -> Result<f64, String> {
            f[k].parse::<f64>().map_err(|_| at(format!("{what} '{}' is not a number", f[k])))
        };
        let site = Geodetic {
            lon: num(2, "lon_deg")?.to_radians(),
            lat: num(3, "lat_deg")?.to_radians(),
            height: num(4, "height_m")?,
        };
        check_site(&site).map_err(at)?;
        if out.len() == STATION_SLOTS {
            return Err(at(format!("more than {STATION_SLOTS} stations (the number of station slots)")));
        }
        out.push(Station { id, name: f[1].to_string(), site });
    }
    if out.is_empty() {
        return Err("no station in the file".to_string());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_comments_and_reports_the_bad_line() {
        let ok = parse_stations("# id,name,lon,lat,h\n\n14, Goldstone, -116.89, 35.43, 1001\n").unwrap();
        assert_eq!(ok.len(), 1);
        assert_eq!((ok[0].id, ok[0].name.as_str()), (14, "Goldstone"));
        assert!((ok[0].site.lat - 35.43f64.to_radians()).abs() < 1e-15);
        let e = parse_stations("14,a,1,2,3\n63,b,1,x,3\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("lat_deg 'x'"), "{e}");
        let e = parse_stations("14,a,1,95,3\n").unwrap_err();
        assert!(e.contains("line 1") && e.contains("lat ="), "{e}");
        let e = parse_stations("14,a,1,2\n").unwrap_err();
        assert!(e.contains("4 fields"), "{e}");
        assert!(parse_stations("1,a,0,0,0\n2,b,0,0,0\n3,c,0,0,0\n4,d,0,0,0\n").unwrap_err().contains("line 4"));
        assert!(parse_stations("# nothing\n").unwrap_err().contains("no station"));
    }
}
