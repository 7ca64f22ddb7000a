//! The parameters of the built-in laws and the written form of a law with its parameters.
//!
//! A law is written `name` or `name:key=value[,key=value…]`, e.g. `power-law:n=2.5`,
//! `holmes-mow:kappa=1,m=4`, `neo-hookean:lambda_over_g=0.515`. The name and the keys are read
//! in any case, blanks around each part are ignored, a parameter not given keeps its default
//! and each may be given once. [`LawSpec`] is that choice without the relaxed porosity; the
//! laws themselves are built from it by `ElasticityLaw::from_spec` and
//! `PermeabilityLaw::from_spec` (the table of `builtin.rs`). Its written form
//! ([`Display`](std::fmt::Display), serde) is the name alone when every parameter has its
//! default (so the names of earlier versions read and write as before), and otherwise the name
//! followed by every parameter.

use crate::error::PoroError;
use std::fmt;

/// Most parameters of one built-in law.
pub const MAX_LAW_PARAMETERS: usize = 2;

/// The interval a parameter must lie in; its ends are finite or ±∞ (never included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParameterRange {
    /// Lower end.
    pub min: f64,
    /// Whether `min` itself is allowed.
    pub min_included: bool,
    /// Upper end (`f64::INFINITY` for none).
    pub max: f64,
    /// Whether `max` itself is allowed.
    pub max_included: bool,
}

impl ParameterRange {
    /// (min, ∞).
    pub const fn above(min: f64) -> Self {
        Self {
            min,
            min_included: false,
            max: f64::INFINITY,
            max_included: false,
        }
    }

    /// [min, ∞).
    pub const fn at_least(min: f64) -> Self {
        Self {
            min,
            min_included: true,
            max: f64::INFINITY,
            max_included: false,
        }
    }

    /// [min, max].
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            min_included: true,
            max,
            max_included: true,
        }
    }

    /// Whether `x` lies in the range (NaN and ±∞ never do).
    pub fn contains(&self, x: f64) -> bool {
        x.is_finite()
            && (x > self.min || (self.min_included && x == self.min))
            && (x < self.max || (self.max_included && x == self.max))
    }
}

impl fmt::Display for ParameterRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_included { '[' } else { '(' };
        let close = if self.max_included { ']' } else { ')' };
        let end = |x: f64| {
            if x == f64::INFINITY {
                "∞".to_string()
            } else if x == f64::NEG_INFINITY {
                "−∞".to_string()
            } else {
                x.to_string()
            }
        };
        write!(f, "{open}{}, {}{close}", end(self.min), end(self.max))
    }
}

/// One parameter of a built-in law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawParameter {
    /// The key in the written form, lower case, e.g. `n`.
    pub key: &'static str,
    /// What it is, e.g. `exponent of φ/φ0`.
    pub meaning: &'static str,
    /// Its value when not given.
    pub default: f64,
    /// The values allowed.
    pub range: ParameterRange,
}

/// A built-in law type with parameters: the list of its parameters and how to build it from
/// their values.
pub trait BuiltinLaw: Sized {
    /// The parameters, in the order of the values.
    const PARAMETERS: &'static [LawParameter];

    /// The law for relaxed porosity φ0 with parameter values in the order of
    /// [`PARAMETERS`](Self::PARAMETERS) (already within their ranges).
    fn with_parameters(phi0: f64, values: &[f64]) -> Result<Self, PoroError>;

    /// The values of its parameters, in the order of [`PARAMETERS`](Self::PARAMETERS) (unused
    /// places are 0).
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS];
}

/// The choice among the built-in laws of one family (implemented by `ElasticityKind` and
/// `PermeabilityKind`).
pub trait LawKind: Copy + PartialEq + fmt::Debug + 'static {
    /// `elasticity` or `permeability`.
    const FAMILY: &'static str;
    /// Every law of the family, in the documented order.
    fn all() -> &'static [Self];
    /// Every name, in the order of [`all`](Self::all).
    fn names() -> &'static [&'static str];
    /// The kebab-case name.
    fn name(self) -> &'static str;
    /// The law's parameters (none for most).
    fn parameters(self) -> &'static [LawParameter];
}

/// A built-in law of family `K` with the values of its parameters: what `name:key=value,…`
/// says, before a relaxed porosity makes it a law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawSpec<K> {
    kind: K,
    values: [f64; MAX_LAW_PARAMETERS],
}

impl<K: LawKind> LawSpec<K> {
    /// The law `kind` with its default parameters.
    pub fn new(kind: K) -> Self {
        let mut values = [0.0; MAX_LAW_PARAMETERS];
        for (v, p) in values.iter_mut().zip(kind.parameters()) {
            *v = p.default;
        }
        Self { kind, values }
    }

    /// The law `kind` with the parameters `(key, value)` set (keys exactly as in
    /// [`LawParameter::key`], any case); the others keep their defaults.
    pub fn with(kind: K, given: &[(&str, f64)]) -> Result<Self, PoroError> {
        let mut spec = Self::new(kind);
        let mut seen = [false; MAX_LAW_PARAMETERS];
        for &(key, value) in given {
            let index = spec.index_of(key)?;
            if seen[index] {
                return Err(spec.malformed(key, "given twice"));
            }
            seen[index] = true;
            let parameter = &kind.parameters()[index];
            if !parameter.range.contains(value) {
                return Err(PoroError::LawParameterOutOfRange {
                    family: K::FAMILY,
                    law: kind.name(),
                    parameter: parameter.key,
                    value,
                    allowed: parameter.range.to_string(),
                });
            }
            spec.values[index] = value;
        }
        Ok(spec)
    }

    /// The law `kind` with `values` that a law was built with (already within their ranges).
    pub(crate) fn from_validated(kind: K, values: [f64; MAX_LAW_PARAMETERS]) -> Self {
        Self { kind, values }
    }

    /// Reads `name` or `name:key=value,…` (module documentation).
    pub fn parse(text: &str) -> Result<Self, PoroError> {
        let (name, list) = match text.split_once(':') {
            Some((name, list)) => (name, Some(list)),
            None => (text, None),
        };
        let kind = K::all()
            .iter()
            .copied()
            .find(|k| k.name().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| PoroError::UnknownLaw {
                kind: K::FAMILY,
                value: text.to_owned(),
                allowed: K::names(),
            })?;
        let Some(list) = list else {
            return Ok(Self::new(kind));
        };
        let blank = Self::new(kind);
        let mut given = Vec::new();
        for pair in list.split(',') {
            let Some((key, value)) = pair.split_once('=') else {
                return Err(blank.malformed(pair.trim(), "not key=value"));
            };
            let key = key.trim();
            blank.index_of(key)?;
            let value = value
                .trim()
                .parse::<f64>()
                .map_err(|_| blank.malformed(pair.trim(), "not key=number"))?;
            given.push((key, value));
        }
        Self::with(kind, &given)
    }

    /// Which law.
    pub fn kind(&self) -> K {
        self.kind
    }

    /// The parameter values, in the order of the law's parameters.
    pub fn values(&self) -> &[f64] {
        &self.values[..self.kind.parameters().len()]
    }

    /// Each parameter with its value, in order.
    pub fn parameters(&self) -> impl Iterator<Item = (&'static LawParameter, f64)> + '_ {
        self.kind
            .parameters()
            .iter()
            .zip(self.values().iter().copied())
    }

    /// Whether every parameter has its default value.
    pub fn is_default(&self) -> bool {
        self.parameters().all(|(p, v)| v == p.default)
    }

    fn index_of(&self, key: &str) -> Result<usize, PoroError> {
        let parameters = self.kind.parameters();
        parameters
            .iter()
            .position(|p| p.key.eq_ignore_ascii_case(key))
            .ok_or_else(|| PoroError::UnknownLawParameter {
                family: K::FAMILY,
                law: self.kind.name(),
                parameter: key.to_owned(),
                allowed: describe_parameters(parameters),
            })
    }

    fn malformed(&self, text: &str, reason: &'static str) -> PoroError {
        PoroError::MalformedLawParameter {
            family: K::FAMILY,
            law: self.kind.name(),
            text: text.into(),
            reason,
            example: Self::new(self.kind).full_form().into(),
        }
    }

    /// The name followed by every parameter, e.g. `power-law:n=3` (the name alone for a law
    /// without parameters).
    pub fn full_form(&self) -> String {
        let mut text = self.kind.name().to_string();
        for (i, (p, v)) in self.parameters().enumerate() {
            text.push(if i == 0 { ':' } else { ',' });
            text.push_str(&format!("{}={v}", p.key));
        }
        text
    }
}

/// `n (exponent of φ/φ0, default 3, in (0, ∞))`-style list of a law's parameters, or `none`.
pub fn describe_parameters(parameters: &[LawParameter]) -> String {
    if parameters.is_empty() {
        return "it has no parameters".to_string();
    }
    let items: Vec<String> = parameters
        .iter()
        .map(|p| {
            format!(
                "{} ({}, default {}, in {})",
                p.key, p.meaning, p.default, p.range
            )
        })
        .collect();
    format!("its parameters: {}", items.join("; "))
}

impl<K: LawKind> fmt::Display for LawSpec<K> {
    /// The name alone when every parameter has its default, else [`LawSpec::full_form`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_default() {
            f.write_str(self.kind.name())
        } else {
            f.write_str(&self.full_form())
        }
    }
}

impl<K: LawKind> std::str::FromStr for LawSpec<K> {
    type Err = PoroError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::parse(s)
    }
}

impl<K: LawKind> serde::Serialize for LawSpec<K> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de, K: LawKind> serde::Deserialize<'de> for LawSpec<K> {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = <std::borrow::Cow<'de, str>>::deserialize(deserializer)?;
        Self::parse(&text).map_err(serde::de::Error::custom)
    }
}
