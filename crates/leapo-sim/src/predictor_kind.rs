//! Choosing a simulated obstacle's predictor by name: core's catalogue, and the oracle.
//!
//! The names, their order and the parsing come from [`leapo_core::predictor::PredictorKind`],
//! so that a predictor added to core's catalogue reaches the command line, the reports and the
//! Python bindings with no edit here.

use std::{fmt, sync::LazyLock};

use leapo_core::predictor;
use serde::{
    Deserialize, Deserializer, Serialize, Serializer,
    de::{self, EnumAccess, VariantAccess, Visitor},
};

/// The predictors the simulator can run: core's catalogue
/// ([`leapo_core::predictor::PredictorKind`]) and the oracle. Serialised, parsed and listed by
/// name (`lds`, ..., `oracle`), as a plain enum of names would be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PredictorKind {
    /// A predictor of core's catalogue.
    Model(predictor::PredictorKind),
    /// Knows the noise-free motion (simulation only).
    Oracle,
}

/// How many predictors core's catalogue has.
const MODELS: usize = predictor::PredictorKind::ALL.len();

/// The oracle's name.
const ORACLE: &str = "oracle";

/// Every name, in report order.
static NAMES: LazyLock<Vec<&'static str>> =
    LazyLock::new(|| PredictorKind::ALL.iter().map(PredictorKind::name).collect());

impl PredictorKind {
    /// Every kind, in report order: core's catalogue, then the oracle.
    pub const ALL: [Self; MODELS + 1] = {
        let mut all = [Self::Oracle; MODELS + 1];
        let mut i = 0;
        while i < MODELS {
            all[i] = Self::Model(predictor::PredictorKind::ALL[i]);
            i += 1;
        }
        all
    };

    /// Its name on the command line and in reports (core's name for a catalogue predictor).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Model(kind) => crate::settings_loader::variant_name(kind),
            Self::Oracle => ORACLE,
        }
    }

    /// The catalogue's predictor (`None` for the oracle).
    pub fn model(self) -> Option<predictor::PredictorKind> {
        match self {
            Self::Model(kind) => Some(kind),
            Self::Oracle => None,
        }
    }
}

impl Default for PredictorKind {
    /// Core's default predictor.
    fn default() -> Self {
        Self::Model(predictor::PredictorKind::default())
    }
}

impl From<predictor::PredictorKind> for PredictorKind {
    fn from(kind: predictor::PredictorKind) -> Self {
        Self::Model(kind)
    }
}

impl Serialize for PredictorKind {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let index = Self::ALL.iter().position(|k| k == self).unwrap_or_default();
        serializer.serialize_unit_variant(
            "PredictorKind",
            u32::try_from(index).unwrap_or_default(),
            self.name(),
        )
    }
}

impl<'de> Deserialize<'de> for PredictorKind {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        // As an enum, so that the loader's probe lists the names for help texts.
        deserializer.deserialize_enum("PredictorKind", NAMES.as_slice(), KindVisitor)
    }
}

/// Reads a kind from its name.
struct KindVisitor;

impl KindVisitor {
    fn of_name<E: de::Error>(name: &str) -> Result<PredictorKind, E> {
        PredictorKind::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| E::unknown_variant(name, NAMES.as_slice()))
    }
}

impl<'de> Visitor<'de> for KindVisitor {
    type Value = PredictorKind;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a predictor's name")
    }

    fn visit_str<E: de::Error>(self, name: &str) -> Result<PredictorKind, E> {
        Self::of_name(name)
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<PredictorKind, A::Error> {
        let (name, variant): (String, _) = data.variant()?;
        let kind = Self::of_name(&name)?;
        variant.unit_variant()?;
        Ok(kind)
    }
}
