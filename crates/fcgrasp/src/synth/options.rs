//! The settings of a synthesis run: the objective, the approach check, the GA and their validation and defaults.

use super::ga::GaConfig;
use crate::error::{check_mu, Error, Result};
use crate::geometry::Polygon;
use crate::quality::{QualitySettings, MAX_FINGERS};
use crate::record::{field, Column, Field, Kind, Value};

/// What the GA minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Objective {
    /// The paper's fitness: static penalties for failing equilibrium or force closure,
    /// plus the dynamic penalty on the mean grasping margin.
    Paper,
    /// Minus the signed Ferrari–Canny epsilon: maximises epsilon, and for grasps that
    /// are not force closure rewards getting the wrench hull closer to the origin.
    Epsilon,
    /// Maximises the independent-contact-region radius (ties broken by epsilon).
    Robust,
}

impl Objective {
    /// Parses `"paper"` or `"epsilon"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `objective` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::Objective;
    /// assert_eq!(Objective::parse("epsilon").unwrap(), Objective::Epsilon);
    /// assert!(Objective::parse("fast").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<Objective> {
        match name {
            "paper" => Ok(Objective::Paper),
            "epsilon" => Ok(Objective::Epsilon),
            "robust" => Ok(Objective::Robust),
            other => Err(Error::argument(
                "objective",
                format!(
                    "unknown objective {other:?}; expected \"paper\", \"epsilon\" or \"robust\""
                ),
            )),
        }
    }

    /// The default share of random immigrants per generation: 0.1 for the paper's
    /// fitness, 0.3 for epsilon, whose landscape has strong local optima (e.g. all
    /// fingers at edge midpoints) away from the best grasp.
    ///
    /// # Example
    /// ```
    /// assert_eq!(fcgrasp::Objective::Epsilon.default_immigrant_rate(), 0.3);
    /// ```
    pub fn default_immigrant_rate(self) -> f64 {
        match self {
            Objective::Paper => 0.1,
            Objective::Epsilon | Objective::Robust => 0.3,
        }
    }

    /// The objective's name.
    pub fn name(self) -> &'static str {
        match self {
            Objective::Paper => "paper",
            Objective::Epsilon => "epsilon",
            Objective::Robust => "robust",
        }
    }
}

/// Whether the GA requires every finger to reach its contact along the outward normal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Approach {
    /// `Normal` on non-convex polygons, `Off` on convex ones (where every contact is
    /// approachable anyway).
    Auto,
    /// Penalise each contact that the finger of [`QualitySettings::finger`] cannot
    /// reach (see [`crate::approach`]), so that returned grasps are approachable
    /// whenever the GA finds such a grasp.
    Normal,
    /// No approach check.
    Off,
    /// Penalise each contact that a finger lowered from above cannot reach (see
    /// [`crate::approach::is_reachable_from_above`]): a hole's boundary is reachable
    /// where the finger fits in the hole.
    Top,
}

impl Approach {
    /// Parses `"auto"`, `"normal"`, `"top"` or `"none"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `approach` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::Approach;
    /// assert_eq!(Approach::parse("none").unwrap(), Approach::Off);
    /// assert!(Approach::parse("side").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<Approach> {
        match name {
            "auto" => Ok(Approach::Auto),
            "normal" => Ok(Approach::Normal),
            "none" => Ok(Approach::Off),
            "top" => Ok(Approach::Top),
            other => Err(Error::argument(
                "approach",
                format!("unknown approach {other:?}; expected \"normal\", \"top\", \"none\", or \"auto\" or None (normal on non-convex polygons)"),
            )),
        }
    }

    /// `Auto` made concrete for `polygon`.
    pub fn resolve(self, polygon: &Polygon) -> Approach {
        match self {
            Approach::Auto if polygon.is_convex() => Approach::Off,
            Approach::Auto => Approach::Normal,
            other => other,
        }
    }

    /// The approach's name (`"auto"`, `"normal"`, `"top"`, `"none"`).
    pub fn name(self) -> &'static str {
        match self {
            Approach::Auto => "auto",
            Approach::Normal => "normal",
            Approach::Off => "none",
            Approach::Top => "top",
        }
    }
}

/// Most alternatives a run reports.
pub const MAX_ALTERNATIVES: usize = 1000;

crate::record! {
    /// Settings of a synthesis run: every option of `solve`, under the name the
    /// Python keyword and the CLI flag use.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct SolveSettings {
        /// Number of fingers, 2 to 16 (at least 4 without friction).
        pub fingers: usize,
        /// Friction coefficient mu (>= 0).
        pub mu: f64,
        /// What the GA minimises: "paper" (the paper's three stability measures) or "epsilon" (maximise epsilon).
        pub objective: Objective,
        /// Penalties and empirical-measure settings.
        pub quality: QualitySettings => flatten,
        /// GA settings, including the seed.
        pub ga: GaConfig => flatten,
        /// The approach check: "normal" (fingers must reach their contacts along the outward normal), "top" (fingers lowered from above, a disc of finger_width that must fit outside the material: holes reachable), "none", or None ("normal" on non-convex polygons).
        pub approach: Approach,
        /// Least arc length along the boundary between any two contacts, in the polygon's units (None: finger_width when it is set, else 1 % of the perimeter; 0: no limit).
        pub min_spacing: Option<f64>,
        /// Least arc length between a contact and either end of its edge, in the polygon's units (None: finger_width / 2 when it is set, else 5 % of the median edge length; 0: no limit).
        pub edge_margin: Option<f64>,
        /// How many further distinct grasps of the run to report besides the best (result.alternatives), best first.
        pub alternatives: usize,
    }
}

/// An objective shows as its name.
impl Column for Objective {
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.push(field(name, Kind::Text, doc, null_means));
    }
    fn push(&self, out: &mut Vec<Value>) {
        out.push(Value::Text(self.name().to_string()));
    }
}

/// An approach shows as its name; [`Approach::Auto`] (decided per polygon) as missing.
impl Column for Approach {
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.push(Field {
            optional: true,
            ..field(name, Kind::Text, doc, null_means)
        });
    }
    fn push(&self, out: &mut Vec<Value>) {
        out.push(match self {
            Approach::Auto => Value::Missing,
            other => Value::Text(other.name().to_string()),
        });
    }
}

#[cfg(feature = "serde")]
mod names {
    //! Objectives and approaches (de)serialise as their names, parsed with the
    //! messages of `parse` (an approach left to the polygon as none).
    use super::{Approach, Objective};
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    impl Serialize for Objective {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_str(self.name())
        }
    }

    impl<'de> Deserialize<'de> for Objective {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            let name = String::deserialize(d)?;
            Objective::parse(&name).map_err(serde::de::Error::custom)
        }
    }

    impl Serialize for Approach {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            match self {
                Approach::Auto => s.serialize_none(),
                other => s.serialize_some(other.name()),
            }
        }
    }

    impl<'de> Deserialize<'de> for Approach {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            match Option::<String>::deserialize(d)? {
                None => Ok(Approach::Auto),
                Some(name) => Approach::parse(&name).map_err(serde::de::Error::custom),
            }
        }
    }
}

impl Default for SolveSettings {
    fn default() -> Self {
        SolveSettings {
            fingers: 3,
            mu: 0.3,
            objective: Objective::Paper,
            quality: QualitySettings::default(),
            ga: GaConfig::default(),
            approach: Approach::Auto,
            min_spacing: None,
            edge_margin: None,
            alternatives: 0,
        }
    }
}

impl SolveSettings {
    /// Checks every setting.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the setting at fault; frictionless synthesis
    /// with fewer than 4 fingers is rejected, since planar force closure without
    /// friction needs at least 4 contacts. `min_spacing` and `edge_margin` are checked
    /// here for sign and finiteness, and against the polygon (room for the fingers,
    /// an admissible point on some edge) when a run starts
    /// ([`Limits::resolve`](super::Limits::resolve)).
    pub fn validate(&self) -> Result<()> {
        if !(2..=MAX_FINGERS).contains(&self.fingers) {
            return Err(Error::argument(
                "fingers",
                format!("must lie in 2..={MAX_FINGERS}, got {}", self.fingers),
            ));
        }
        check_mu(self.mu)?;
        if self.mu == 0.0 && self.fingers < 4 {
            return Err(Error::argument(
                "fingers",
                format!(
                    "frictionless (mu = 0) planar force closure needs at least 4 fingers, got {}",
                    self.fingers
                ),
            ));
        }
        for (name, limit) in [
            ("min_spacing", self.min_spacing),
            ("edge_margin", self.edge_margin),
        ] {
            if let Some(value) = limit {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(Error::argument(
                        name,
                        format!(
                            "must be a finite number >= 0 (or None for the default), got {value}"
                        ),
                    ));
                }
            }
        }
        if self.alternatives > MAX_ALTERNATIVES {
            return Err(Error::argument(
                "alternatives",
                format!(
                    "must lie in 0..={MAX_ALTERNATIVES}, got {}",
                    self.alternatives
                ),
            ));
        }
        self.quality.validate()?;
        self.ga.validate()
    }
}
