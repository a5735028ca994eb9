//! Panel configuration files: a panel in SI units as TOML (material, geometry, flow, thermal load,
//! model), read strictly — unknown keys and wrong types are errors naming the key and its line —
//! and checked value by value before any computation ([`PanelConfig::resolve`]).

use serde::Deserialize;

use crate::atmosphere::standard_atmosphere;
use crate::bounds::{beyond_r_t_limit, TWO_MODE_R_T_REASON};
use crate::error::{Error, Result};
use crate::model::MAX_MODES;
use crate::physical::{Panel, PistonTheory};

/// The whole file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PanelConfig {
    /// `[material]`.
    pub material: MaterialConfig,
    /// `[geometry]`.
    pub geometry: GeometryConfig,
    /// `[flow]`.
    pub flow: FlowConfig,
    /// `[thermal]`.
    pub thermal: ThermalConfig,
    /// `[model]` (optional: 2 modes, hypersonic piston theory).
    #[serde(default)]
    pub model: ModelConfig,
}

/// `[material]`, SI units.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MaterialConfig {
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density, kg/m^3.
    pub density: f64,
    /// Coefficient of thermal expansion, 1/K (needed with `thermal.delta_t`).
    pub thermal_expansion: Option<f64>,
}

/// `[geometry]`, m.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GeometryConfig {
    /// Panel length (chord), m.
    pub length: f64,
    /// Thickness, m.
    pub thickness: f64,
}

/// `[flow]`: Mach number, and either an altitude or the air's density and speed of sound.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FlowConfig {
    /// Mach number (needed by the unmatched analysis; the matched one solves for it).
    pub mach: Option<f64>,
    /// Geopotential altitude, m (ISA 1976, 0 to 47 km).
    pub altitude: Option<f64>,
    /// Air density, kg/m^3.
    pub density: Option<f64>,
    /// Speed of sound, m/s.
    pub speed_of_sound: Option<f64>,
}

/// `[thermal]`: a uniform temperature rise or `R_T` itself.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThermalConfig {
    /// Uniform temperature rise, K.
    pub delta_t: Option<f64>,
    /// The dimensionless thermal load `R_T`.
    pub r_t: Option<f64>,
}

/// `[model]`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ModelConfig {
    /// Galerkin modes, 1 to [`MAX_MODES`].
    pub modes: u32,
    /// `"hypersonic"` (the paper's Eq. 26 approximation) or `"full"` (Eq. 5's beta factors).
    pub piston_theory: PistonTheory,
}

impl Default for ModelConfig {
    fn default() -> ModelConfig {
        ModelConfig {
            modes: 2,
            piston_theory: PistonTheory::Hypersonic,
        }
    }
}

impl ModelConfig {
    /// `modes`, checked to be from 1 to [`MAX_MODES`].
    pub fn checked_modes(&self) -> Result<usize> {
        if (1..=MAX_MODES as u32).contains(&self.modes) {
            Ok(self.modes as usize)
        } else {
            Err(Error::OutOfRange {
                name: "model.modes".into(),
                value: f64::from(self.modes),
                allowed: format!("a whole number from 1 to {MAX_MODES}"),
            })
        }
    }
}

/// Which speed the analysis varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Analysis {
    /// The paper's: Mach fixed, the flow speed U varied (p1 and p2 both depend on U).
    Unmatched,
    /// `U = M a_inf`: the Mach number varied at the given air state.
    Matched,
}

/// The air the panel flies in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// Density, kg/m^3.
    pub density: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound: f64,
}

/// A checked configuration: everything the flutter analysis needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResolvedPanel {
    /// Material and geometry.
    pub panel: Panel,
    /// The free stream's air.
    pub air: Air,
    /// Mach number (`None` for the matched analysis, which solves for it).
    pub mach: Option<f64>,
    /// `R_T`.
    pub r_t: f64,
    /// Piston theory.
    pub theory: PistonTheory,
    /// Galerkin modes.
    pub modes: usize,
}

/// One value's check: `value` must be finite and satisfy `ok`, else `allowed` says what is.
fn check(name: &str, value: f64, ok: bool, allowed: &str) -> Result<f64> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(Error::OutOfRange {
            name: name.into(),
            value,
            allowed: allowed.into(),
        })
    }
}

fn positive(name: &str, value: f64, unit: &str) -> Result<f64> {
    check(
        name,
        value,
        value > 0.0,
        &format!("a positive number of {unit}"),
    )
}

impl PanelConfig {
    /// Reads a configuration from TOML text (no values checked yet).
    pub fn from_toml(text: &str) -> Result<PanelConfig> {
        toml::from_str(text).map_err(|e| config_error(text, &e))
    }

    /// Checks every value and derives what the analysis needs. Physical values out of range
    /// give [`Error::OutOfRange`]; with two modes, an `R_T` at or above `17 pi^2 / 5` gives
    /// [`Error::CriterionDoesNotApply`] (for other numbers of modes the solver decides).
    pub fn resolve(&self, analysis: Analysis) -> Result<ResolvedPanel> {
        let theory = self.model.piston_theory;
        let panel = self.panel()?;
        let air = self.air()?;
        let mach = match analysis {
            Analysis::Unmatched => Some(self.mach(theory)?),
            Analysis::Matched => None,
        };
        let modes = self.model.checked_modes()?;
        let r_t = self.r_t(&panel, modes)?;
        Ok(ResolvedPanel {
            panel,
            air,
            mach,
            r_t,
            theory,
            modes,
        })
    }

    fn panel(&self) -> Result<Panel> {
        let panel = self.panel_values()?;
        // The derived scales must be usable numbers; an extreme thickness is what breaks them.
        let d = panel.bending_stiffness();
        if !(d.is_finite() && d > 0.0) {
            return Err(Error::OutOfRange {
                name: "geometry.thickness".into(),
                value: panel.thickness,
                allowed: format!(
                    "large enough that the bending stiffness E h^3 / (12 (1 - nu^2)) is a positive \
                     number (here D = {d:e} N m)"
                ),
            });
        }
        let scale = panel.time_scale();
        if !(scale.is_finite() && scale > 0.0) {
            let (name, value) = if panel.length.powi(4).is_finite() {
                ("material.density", panel.density)
            } else {
                ("geometry.length", panel.length)
            };
            return Err(Error::OutOfRange {
                name: name.into(),
                value,
                allowed: format!(
                    "such that the time scale sqrt(rho h L^4 / D) is a positive number (here {scale:e} s)"
                ),
            });
        }
        Ok(panel)
    }

    fn panel_values(&self) -> Result<Panel> {
        let m = &self.material;
        let g = &self.geometry;
        let length = positive("geometry.length", g.length, "metres")?;
        let thickness = positive("geometry.thickness", g.thickness, "metres")?;
        check(
            "geometry.thickness",
            thickness,
            thickness <= length / 10.0,
            &format!("at most a tenth of geometry.length = {length} m (thin-plate theory)"),
        )?;
        Ok(Panel {
            youngs_modulus: positive("material.youngs_modulus", m.youngs_modulus, "pascals")?,
            poisson_ratio: check(
                "material.poisson_ratio",
                m.poisson_ratio,
                m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5,
                "between -1 and 0.5 (both excluded)",
            )?,
            density: positive("material.density", m.density, "kg/m^3")?,
            thermal_expansion: match m.thermal_expansion {
                Some(a) => positive("material.thermal_expansion", a, "1/K")?,
                None => f64::NAN, // only used with thermal.delta_t, which requires it
            },
            length,
            thickness,
        })
    }

    fn air(&self) -> Result<Air> {
        let f = &self.flow;
        match (f.altitude, f.density, f.speed_of_sound) {
            (Some(h), None, None) => {
                let atmosphere = standard_atmosphere(h)?;
                Ok(Air {
                    density: atmosphere.density,
                    speed_of_sound: atmosphere.speed_of_sound,
                })
            }
            (None, Some(rho), Some(a)) => Ok(Air {
                density: positive("flow.density", rho, "kg/m^3")?,
                speed_of_sound: positive("flow.speed_of_sound", a, "m/s")?,
            }),
            (Some(_), _, _) => Err(Error::Config {
                line: None,
                message: "[flow] gives flow.altitude and also flow.density or flow.speed_of_sound: give either the altitude or both of the others".into(),
            }),
            _ => Err(Error::Config {
                line: None,
                message: "[flow] needs flow.altitude, or both flow.density and flow.speed_of_sound".into(),
            }),
        }
    }

    fn mach(&self, theory: PistonTheory) -> Result<f64> {
        let Some(m) = self.flow.mach else {
            return Err(Error::Config {
                line: None,
                message: "[flow] needs flow.mach for the unmatched analysis (or use the matched one, which solves for it)".into(),
            });
        };
        check(
            "flow.mach",
            m,
            m > theory.minimum_mach(),
            theory.mach_rule(),
        )
    }

    fn r_t(&self, panel: &Panel, modes: usize) -> Result<f64> {
        let t = &self.thermal;
        let (r_t, source) = match (t.delta_t, t.r_t) {
            (Some(dt), None) => {
                let dt = check("thermal.delta_t", dt, true, "a finite number of kelvin")?;
                if self.material.thermal_expansion.is_none() {
                    return Err(Error::Config {
                        line: None,
                        message: "thermal.delta_t needs material.thermal_expansion (1/K)".into(),
                    });
                }
                (
                    panel.r_t(dt),
                    format!("thermal.delta_t = {dt} K gives R_T = "),
                )
            }
            (None, Some(r)) => (
                check("thermal.r_t", r, true, "a finite number")?,
                "thermal.r_t = ".into(),
            ),
            (Some(_), Some(_)) => {
                return Err(Error::Config {
                    line: None,
                    message: "[thermal] gives both thermal.delta_t and thermal.r_t: give one"
                        .into(),
                })
            }
            (None, None) => {
                return Err(Error::Config {
                    line: None,
                    message: "[thermal] needs thermal.delta_t (K) or thermal.r_t".into(),
                })
            }
        };
        if let Some(bound) = beyond_r_t_limit(modes, r_t) {
            return Err(Error::CriterionDoesNotApply(format!(
                "{source}{r_t:.6}, which is not below 17 pi^2/5 = {bound:.4}: there {TWO_MODE_R_T_REASON}"
            )));
        }
        Ok(r_t)
    }
}

/// A TOML or schema error as one sentence with its line and, where it can be told, the key.
fn config_error(text: &str, e: &toml::de::Error) -> Error {
    let message = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else {
        return Error::Config {
            line: None,
            message,
        };
    };
    let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
    let message = match key_at(text, span.start) {
        Some(key) => format!("{key}: {message}"),
        None => message,
    };
    Error::Config {
        line: Some(line),
        message,
    }
}

/// The dotted key (`section.name`) of the assignment on the line holding byte `offset`.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let before = &text[..offset.min(text.len())];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?;
    let (name, _) = line.split_once('=')?;
    let section = before[..line_start].lines().rev().find_map(|l| {
        let l = l.trim();
        l.strip_prefix('[')
            .and_then(|l| l.split(']').next())
            .map(str::trim)
    });
    let name = name.trim();
    Some(match section {
        Some(s) => format!("{s}.{name}"),
        None => name.to_string(),
    })
}

/// The line (1-based) of `key` (`section.name`) in `text`, if it is assigned there.
pub fn line_of_key(text: &str, key: &str) -> Option<usize> {
    let (section, name) = key.split_once('.')?;
    let mut current = None;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if let Some(header) = l.strip_prefix('[') {
            current = header.split(']').next().map(str::trim);
        } else if current == Some(section) {
            if let Some((k, _)) = l.split_once('=') {
                if k.trim() == name {
                    return Some(i + 1);
                }
            }
        }
    }
    None
}

/// Every key that holds a real number, with its unit (for sweeps and plot axes).
pub const NUMERIC_KEYS: [(&str, &str); 12] = [
    ("material.youngs_modulus", "Pa"),
    ("material.poisson_ratio", ""),
    ("material.density", "kg/m^3"),
    ("material.thermal_expansion", "1/K"),
    ("geometry.length", "m"),
    ("geometry.thickness", "m"),
    ("flow.mach", ""),
    ("flow.altitude", "m"),
    ("flow.density", "kg/m^3"),
    ("flow.speed_of_sound", "m/s"),
    ("thermal.delta_t", "K"),
    ("thermal.r_t", ""),
];

/// The unit of a numeric key (`""` when dimensionless), or an error listing the keys.
pub fn numeric_key_unit(key: &str) -> Result<&'static str> {
    NUMERIC_KEYS
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, unit)| *unit)
        .ok_or_else(|| {
            let keys: Vec<&str> = NUMERIC_KEYS.iter().map(|(k, _)| *k).collect();
            Error::Config {
                line: None,
                message: format!(
                    "`{key}` is not a numeric configuration key; the keys are {}",
                    keys.join(", ")
                ),
            }
        })
}

/// A configuration's TOML table, for setting one numeric key at a time (sweeps).
#[derive(Clone, Debug)]
pub struct ConfigTable {
    text: String,
    table: toml::Table,
}

impl ConfigTable {
    /// Parses TOML text, checking the syntax and the schema.
    pub fn parse(text: &str) -> Result<ConfigTable> {
        PanelConfig::from_toml(text)?;
        let table = text
            .parse::<toml::Table>()
            .map_err(|e| config_error(text, &e))?;
        Ok(ConfigTable {
            text: text.to_string(),
            table,
        })
    }

    /// The configuration as written.
    pub fn config(&self) -> Result<PanelConfig> {
        PanelConfig::from_toml(&self.text)
    }

    /// The configuration with `key` (one of [`NUMERIC_KEYS`]) set to `value`.
    pub fn with_value(&self, key: &str, value: f64) -> Result<PanelConfig> {
        numeric_key_unit(key)?;
        let (section, name) = key.split_once('.').expect("numeric keys are dotted");
        let mut table = self.table.clone();
        let entry = table
            .entry(section)
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let Some(section_table) = entry.as_table_mut() else {
            return Err(Error::Config {
                line: line_of_key(&self.text, key),
                message: format!("`{section}` is not a table"),
            });
        };
        section_table.insert(name.to_string(), toml::Value::Float(value));
        toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| Error::Config {
                line: None,
                message: e.message().trim().replace('\n', " "),
            })
    }
}
