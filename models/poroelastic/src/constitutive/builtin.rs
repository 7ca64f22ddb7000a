//! The table of the built-in laws of one kind, written once: [`builtin_laws!`] turns a list of
//! `Variant(Type) = "name"` into
//!
//! - the choice of law (`ElasticityKind`, `PermeabilityKind`): `ALL`, `NAMES`, `name`,
//!   `parameters` (each law type's [`BuiltinLaw::PARAMETERS`]), `Display`, a case-insensitive
//!   `FromStr` of the name alone whose error lists the names, serde through the same names,
//!   and [`LawKind`], which makes `LawSpec<Kind>` (a law with its parameter values,
//!   `name:key=value,…`) read and write the same words from a scenario file and the command
//!   line;
//! - the law with its parameters (`ElasticityLaw`, `PermeabilityLaw`): `from_spec(spec, φ0)`,
//!   `new(kind, φ0)` with each law's default parameters, `parse` of the written form, `spec`
//!   (the parameters actually used), `kind`, and the law trait, forwarded to the variant.
//!
//! Each law's own `name()` returns its kind's name, so every name is written in this table only,
//! and each law's parameters are written once, in its type's [`BuiltinLaw`] implementation.

/// Generates a kind enum and a law enum from one table (module documentation).
macro_rules! builtin_laws {
    (
        family: $family:literal,
        trait: $Trait:ident,
        evaluate: $eval:ident -> $Out:ty,
        $(#[$kind_meta:meta])*
        kind: $Kind:ident,
        $(#[$law_meta:meta])*
        law: $Law:ident,
        laws: { $( $(#[$variant_meta:meta])* $Variant:ident($Type:ty) = $name:literal ),+ $(,)? }
    ) => {
        $(#[$kind_meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $Kind {
            $( $(#[$variant_meta])* $Variant ),+
        }

        impl $Kind {
            /// Every accepted name, in declaration order.
            pub const NAMES: &'static [&'static str] = &[$($name),+];

            /// Every kind, in the order of [`NAMES`](Self::NAMES).
            pub const ALL: [$Kind; [$($name),+].len()] = [$($Kind::$Variant),+];

            /// The kebab-case name.
            pub const fn name(self) -> &'static str {
                match self {
                    $( $Kind::$Variant => $name ),+
                }
            }

            /// The law's parameters, with their defaults and ranges (none for most laws).
            pub fn parameters(self) -> &'static [$crate::constitutive::LawParameter] {
                match self {
                    $( $Kind::$Variant => <$Type as $crate::constitutive::BuiltinLaw>::PARAMETERS ),+
                }
            }
        }

        impl $crate::constitutive::LawKind for $Kind {
            const FAMILY: &'static str = $family;
            fn all() -> &'static [Self] {
                &Self::ALL
            }
            fn names() -> &'static [&'static str] {
                Self::NAMES
            }
            fn name(self) -> &'static str {
                $Kind::name(self)
            }
            fn parameters(self) -> &'static [$crate::constitutive::LawParameter] {
                $Kind::parameters(self)
            }
        }

        impl std::fmt::Display for $Kind {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $Kind {
            type Err = $crate::PoroError;
            /// A name of [`NAMES`](Self::NAMES), in any case (`Hencky` is `hencky`).
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                Self::ALL
                    .into_iter()
                    .find(|k| k.name().eq_ignore_ascii_case(s.trim()))
                    .ok_or_else(|| $crate::PoroError::UnknownLaw {
                        kind: $family,
                        value: s.to_owned(),
                        allowed: Self::NAMES,
                    })
            }
        }

        impl serde::Serialize for $Kind {
            fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.serialize_str(self.name())
            }
        }

        impl<'de> serde::Deserialize<'de> for $Kind {
            fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                let name = <std::borrow::Cow<'de, str>>::deserialize(deserializer)?;
                name.parse().map_err(serde::de::Error::custom)
            }
        }

        $(#[$law_meta])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub enum $Law {
            $(
                #[doc = concat!("`", $name, "`.")]
                $Variant($Type)
            ),+
        }

        impl $Law {
            /// The law of `spec` for relaxed porosity φ0.
            pub fn from_spec(
                spec: &$crate::constitutive::LawSpec<$Kind>,
                phi0: f64,
            ) -> Result<Self, $crate::PoroError> {
                use $crate::constitutive::BuiltinLaw;
                Ok(match spec.kind() {
                    $( $Kind::$Variant => Self::$Variant(<$Type>::with_parameters(phi0, spec.values())?) ),+
                })
            }

            /// The law `kind` for relaxed porosity φ0, with its default parameters.
            pub fn new(kind: $Kind, phi0: f64) -> Result<Self, $crate::PoroError> {
                Self::from_spec(&$crate::constitutive::LawSpec::new(kind), phi0)
            }

            /// Reads `name` or `name:key=value,…` (any case) and builds the law.
            pub fn parse(text: &str, phi0: f64) -> Result<Self, $crate::PoroError> {
                Self::from_spec(&$crate::constitutive::LawSpec::parse(text)?, phi0)
            }

            /// Which law this is.
            pub fn kind(&self) -> $Kind {
                match self {
                    $( Self::$Variant(_) => $Kind::$Variant ),+
                }
            }

            /// The law and the values of its parameters.
            pub fn spec(&self) -> $crate::constitutive::LawSpec<$Kind> {
                use $crate::constitutive::BuiltinLaw;
                let values = match self {
                    $( Self::$Variant(l) => l.parameter_values() ),+
                };
                // The values were validated when the law was built.
                $crate::constitutive::LawSpec::from_validated(self.kind(), values)
            }
        }

        impl $Trait for $Law {
            fn name(&self) -> &str {
                self.kind().name()
            }
            fn relaxed_porosity(&self) -> f64 {
                match self {
                    $( Self::$Variant(l) => l.relaxed_porosity() ),+
                }
            }
            fn $eval(&self, x: f64) -> $Out {
                match self {
                    $( Self::$Variant(l) => l.$eval(x) ),+
                }
            }
            fn max_volume_ratio(&self) -> f64 {
                match self {
                    $( Self::$Variant(l) => l.max_volume_ratio() ),+
                }
            }
        }
    };
}

pub(crate) use builtin_laws;
