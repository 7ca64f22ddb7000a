//! Typed errors of the framework-independent half of the model.
//!
//! Every error names what was wrong (the parameter or law), the offending value and the
//! allowed range or names, so that a command-line user can correct the input without reading
//! the source.

use thiserror::Error;

/// Errors of the constitutive laws, loadings, parameters and analytical solutions.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PoroError {
    /// A porosity outside the open interval (0, 1) passed to a constitutive law.
    #[error("porosity φ = {phi} is outside the domain (0, 1) of the {law} law")]
    PorosityOutOfDomain {
        /// Name of the law that refused the value.
        law: String,
        /// The offending porosity.
        phi: f64,
    },
    /// A volume ratio J outside (1 − φ0, ∞), i.e. a porosity outside (0, 1).
    #[error(
        "volume ratio J = {j} is outside the domain ({min}, ∞) of the {law} law (φ in (0, 1))"
    )]
    VolumeRatioOutOfDomain {
        /// Name of the law that refused the value.
        law: String,
        /// The offending volume ratio.
        j: f64,
        /// The lower end 1 − φ0 of the domain.
        min: f64,
    },
    /// The poroelastic diffusivity is not positive: the flow equation would be backward
    /// diffusion (ill-posed). Happens for Hencky elasticity beyond J = e (see docs/theory.md).
    #[error(
        "poroelastic diffusivity D({phi}) = {value} is not positive for {elasticity} elasticity \
         with {permeability} permeability: the flow equation is ill-posed there"
    )]
    NonPositiveDiffusivity {
        /// Porosity at which D was evaluated.
        phi: f64,
        /// The value of D.
        value: f64,
        /// Name of the elasticity law.
        elasticity: String,
        /// Name of the permeability law.
        permeability: String,
    },
    /// An unknown law name.
    #[error("unknown {kind} law `{value}`; allowed: {}", .allowed.join(", "))]
    UnknownLaw {
        /// "elasticity" or "permeability".
        kind: &'static str,
        /// The name that was given.
        value: String,
        /// The names that are accepted.
        allowed: &'static [&'static str],
    },
    /// A parameter that a built-in law does not have (`power-law:x=1`).
    #[error("the {family} law `{law}` has no parameter `{parameter}`; {allowed}")]
    UnknownLawParameter {
        /// `elasticity` or `permeability`.
        family: &'static str,
        /// The law's name.
        law: &'static str,
        /// The key given.
        parameter: String,
        /// The law's parameters with their defaults and ranges, in words.
        allowed: String,
    },
    /// A law's parameter list that does not read as `key=value,…`.
    #[error("the {family} law `{law}`: `{text}` is {reason}; write e.g. `{example}`")]
    MalformedLawParameter {
        /// `elasticity` or `permeability`.
        family: &'static str,
        /// The law's name.
        law: &'static str,
        /// The offending part.
        text: Box<str>,
        /// What is wrong with it.
        reason: &'static str,
        /// The law with every parameter at its default, written out.
        example: Box<str>,
    },
    /// A law's parameter outside its range (`power-law:n=-1`).
    #[error(
        "the {family} law `{law}`: parameter `{parameter}` = {value} is out of range: allowed \
         {allowed}"
    )]
    LawParameterOutOfRange {
        /// `elasticity` or `permeability`.
        family: &'static str,
        /// The law's name.
        law: &'static str,
        /// The parameter's key.
        parameter: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        allowed: String,
    },
    /// A volume ratio beyond which an exponential law's factor exceeds e^100 (its values and
    /// their products in the diffusivity would approach the overflow of double precision).
    #[error(
        "volume ratio J = {j} is beyond J = {max}, where the exponential factor of the {law} \
         law reaches e^100 (φ < {phi_max} is representable)"
    )]
    BeyondExponentialRange {
        /// Name of the law that refused the value.
        law: String,
        /// The offending volume ratio.
        j: f64,
        /// The largest volume ratio the law evaluates.
        max: f64,
        /// The porosity of `max`.
        phi_max: f64,
    },
    /// A parameter outside its allowed range.
    #[error("parameter {name} = {value} is outside its allowed range {allowed}")]
    InvalidParameter {
        /// Parameter name, e.g. `"A (loading amplitude)"`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, e.g. `"(0, φ0 = 0.75)"`.
        allowed: String,
    },
    /// The elasticity and permeability laws were built with different relaxed porosities.
    #[error(
        "elasticity law has φ0 = {elasticity} but permeability law has φ0 = {permeability}; \
         both must use the same relaxed porosity"
    )]
    MismatchedPorosity {
        /// φ0 of the elasticity law.
        elasticity: f64,
        /// φ0 of the permeability law.
        permeability: f64,
    },
    /// A law that breaks the normalisation of the dimensionless model, k(φ0) = 1, σ'(1) = 0
    /// and σ'_J(1) = 1 (stress scaled by the oedometric modulus, permeability by k(φ0)).
    #[error(
        "the {law} law is not normalised: {quantity} = {value}, expected {expected} (within \
         {tolerance:e}); scale the stress by the oedometric modulus and the permeability by \
         k(φ0)"
    )]
    NotNormalised {
        /// Name of the law.
        law: String,
        /// What was evaluated: `k(φ0)`, `σ'(J = 1)` or `σ'_J(J = 1)`.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The value the normalisation requires.
        expected: f64,
        /// The accepted absolute deviation.
        tolerance: f64,
    },
    /// The mass identity of a system that conserves mass only to its truncation error missed
    /// its accuracy target (the run is under-resolved).
    #[error(
        "the mass identity holds only to {defect:.2e} relative to the fluid content (target \
         {target:e}) with the Eulerian creep system on Chebyshev points of degree {n}, which \
         conserves mass to its truncation error: use the Lagrangian formulation (exact mass) \
         or a higher degree (n ≥ {})", 2 * n
    )]
    TruncatedMass {
        /// The largest mass defect over the samples, relative to min (φ0 − a).
        defect: f64,
        /// The target.
        target: f64,
        /// The Chebyshev degree.
        n: usize,
    },
    /// A series or quadrature did not reach its tolerance within its work limit.
    #[error("{what} did not converge to {tolerance:e} within {limit} {unit}")]
    NotConverged {
        /// What was being computed.
        what: &'static str,
        /// The requested tolerance.
        tolerance: f64,
        /// The work limit that was hit.
        limit: usize,
        /// Unit of the limit ("terms", "subintervals").
        unit: &'static str,
    },
    /// The spatial layer rejected a discretisation or an initial state.
    #[error("discretisation: {0}")]
    Discretisation(#[from] mol_space::SpaceError),
    /// The time integration failed (a typed error with the time and the reason).
    #[error("time integration: {0}")]
    Integration(#[from] mol_time::SolverError),
    /// A run to the periodic regime needs a periodic loading.
    #[error("the loading is not periodic: a cycle-by-cycle run needs a period")]
    NotPeriodic,
    /// Newton–Krylov shooting was asked for with a fixed number of cycles: shooting solves
    /// for the periodic state and needs the periodic tolerance of a run until periodic.
    #[error(
        "run setting periodic = shooting needs a run until periodic, not a fixed number of \
         cycles ({cycles}): use periodic = transient or auto with a fixed number of cycles"
    )]
    ShootingWithFixedCycles {
        /// The fixed number of cycles asked for.
        cycles: usize,
    },
    /// A load table (`t,value` rows) with a bad row: names the file, the line and the value.
    #[error("table {path}: line {line}: `{value}`: {reason}")]
    Table {
        /// The table's file name (as given).
        path: String,
        /// The line, from 1.
        line: usize,
        /// The offending text.
        value: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A jump of the piston position (a displacement `step`, or a displacement table whose
    /// value at t = 0 is not 0) would need an infinite fluid flux through the piston.
    #[error(
        "parameter waveform = {waveform} is not allowed under displacement control: a jump of \
         the piston position by {jump} at t = 0 needs an infinite fluid flux through the piston \
         (use a ramp-hold with a short ramp time, or stress control for a load step)"
    )]
    DisplacementJump {
        /// The waveform's name.
        waveform: &'static str,
        /// The size of the jump.
        jump: f64,
    },
    /// Stress control asked of the linearised formulation, whose domain is fixed.
    #[error(
        "parameter control = stress is not available in the {formulation} formulation (its \
         domain is fixed, the piston position is not an unknown); use formulation = \
         lagrangian or eulerian"
    )]
    StressControlFormulation {
        /// The formulation asked for.
        formulation: &'static str,
    },
    /// A load outside what the elasticity law can carry at equilibrium.
    #[error(
        "parameter {name} = {value}: the load S = {load} on the piston is outside what the \
         {law} law allows, ({min}, {max}) ({reason})"
    )]
    LoadOutOfRange {
        /// The parameter that set the load (`amplitude`, `offset` or `table`).
        name: &'static str,
        /// Its value.
        value: f64,
        /// The load S (compression positive) it implies.
        load: f64,
        /// The elasticity law.
        law: Box<str>,
        /// The smallest admissible load (the largest tension, negative).
        min: f64,
        /// The largest admissible load (the compression that closes the pores).
        max: f64,
        /// Which limit is passed.
        reason: &'static str,
    },
    /// A run until equilibrium did not reach it within its time budget.
    #[error(
        "no equilibrium by t = {t}: the state still departs from the exact static one by \
         {departure:.3e} times the tolerance rtol |u_∞| + atol; give t_end"
    )]
    NoEquilibrium {
        /// The time reached.
        t: f64,
        /// max_k |u_k − u_∞| / (rtol |u_∞| + atol) at t.
        departure: f64,
    },
    /// Layer thicknesses that do not sum to the whole (or no layer at all).
    #[error(
        "parameter layer.thickness = {thicknesses:?}: the layers' thicknesses sum to {sum}, \
         must sum to the layer's (1 as fractions, within a relative 1e-9)"
    )]
    LayerThicknesses {
        /// The thicknesses given (fractions).
        thicknesses: Vec<f64>,
        /// Their sum.
        sum: f64,
    },
    /// A setting a layered material cannot be run with.
    #[error("parameter {name} = {value}: a layered material needs {allowed}")]
    LayeredSetting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: String,
        /// What layers need.
        allowed: &'static str,
    },
    /// A run setting outside its allowed range.
    #[error("run setting {name} = {value} is outside its allowed range {allowed}")]
    InvalidSetting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
}

impl PoroError {
    /// Shorthand for [`PoroError::InvalidParameter`].
    pub(crate) fn invalid(name: &'static str, value: f64, allowed: impl Into<String>) -> Self {
        Self::InvalidParameter {
            name,
            value,
            allowed: allowed.into(),
        }
    }
}

/// Checks `lo < value < hi` (NaN fails), naming the parameter on failure.
pub(crate) fn check_open(
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
) -> Result<f64, PoroError> {
    if value > lo && value < hi {
        Ok(value)
    } else {
        Err(PoroError::invalid(name, value, format!("({lo}, {hi})")))
    }
}

/// Checks that `value` is finite and positive.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<f64, PoroError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(PoroError::invalid(name, value, "(0, ∞)"))
    }
}
