//! Where a bicycle's parameters come from (a preset, a file, or values
//! given directly), validated and converted once.

use std::path::Path;
use std::sync::OnceLock;
use whipple_model::certify::Certified;
use whipple_model::hurwitz;
use whipple_model::hurwitz::Interval;
use whipple_model::params::{Conversion, ParameterError, ParameterSet};
use whipple_model::plausibility::{self, Warning};
use whipple_model::presets::{preset, NAMES};

/// Why a bicycle could not be loaded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SourceError {
    /// No preset has the name.
    #[error("--preset: unknown preset {name:?}; presets: {}", NAMES.join(", "))]
    UnknownPreset {
        /// The name asked for.
        name: String,
    },
    /// Neither a preset nor a file was named.
    #[error("give --preset NAME or --params FILE")]
    Nothing,
    /// A preset's parameters failed validation (a preset is data: a bug).
    #[error("preset {name}: {error}")]
    Preset {
        /// The preset.
        name: String,
        /// What failed.
        error: ParameterError,
    },
    /// A file or the given values failed reading or validation; a file's
    /// errors name it (with line and column) once.
    #[error("{0}")]
    Parameters(#[from] ParameterError),
}

/// Where the parameters come from, validated and converted.
#[derive(Clone, Debug)]
pub struct Source {
    /// Display name.
    pub name: String,
    /// Description.
    pub description: String,
    /// The set as read.
    pub set: ParameterSet,
    /// The set converted: the design, its finite model, notes, warnings.
    pub conversion: Conversion,
    /// [`Source::certified`], computed once: every report of this source
    /// (and each call of a Python `Bicycle`'s `stability()`) shares it.
    certified: OnceLock<Certified>,
}

impl SourceError {
    /// Whether the command line named no bicycle, or one that does not
    /// exist (a malformed command line rather than a failure).
    pub fn is_usage(&self) -> bool {
        matches!(self, SourceError::UnknownPreset { .. } | SourceError::Nothing)
    }
}

impl Source {
    /// A preset or a file (exactly one is given).
    pub fn load(preset_name: Option<&str>, file: Option<&Path>) -> Result<Source, SourceError> {
        match (preset_name, file) {
            (Some(n), _) => Source::preset(n),
            (None, Some(f)) => Source::file(f),
            (None, None) => Err(SourceError::Nothing),
        }
    }

    /// A built-in parameter set by name.
    pub fn preset(name: &str) -> Result<Source, SourceError> {
        let p = preset(name).ok_or_else(|| SourceError::UnknownPreset { name: name.into() })?;
        let conversion = p.set.convert().map_err(|error| SourceError::Preset {
            name: p.name.to_owned(),
            error,
        })?;
        Ok(Source {
            name: p.name.to_owned(),
            description: p.source.to_owned(),
            set: p.set,
            conversion,
            certified: OnceLock::new(),
        })
    }

    /// A parameter file: TOML, JSON or BicycleParameters text.
    pub fn file(path: &Path) -> Result<Source, SourceError> {
        let set = ParameterSet::from_file(path)?;
        Source::from_set(
            path.display().to_string(),
            format!("parameters from {}", path.display()),
            set,
        )
    }

    /// A set given directly (values from a program), validated.
    pub fn from_set(name: String, description: String, set: ParameterSet) -> Result<Source, SourceError> {
        let conversion = set.convert()?;
        Ok(Source {
            name,
            description,
            set,
            conversion,
            certified: OnceLock::new(),
        })
    }

    /// The stable speeds and crossings certified for the values as written
    /// ([`whipple_model::certify`]): the one answer every report gives.
    pub fn certified(&self) -> Certified {
        let model = &self.conversion.model;
        self.certified
            .get_or_init(|| {
                // The set converted once already, so it converts again.
                self.set
                    .certify(model)
                    .unwrap_or_else(|_| Certified::uncertified(hurwitz::analyse(model)))
            })
            .clone()
    }

    /// The parameters' warnings and one for stable speeds faster than sound.
    pub fn warnings(&self, intervals: &[Interval]) -> Vec<Warning> {
        let mut out = self.conversion.warnings.clone();
        let lowest = intervals.iter().map(|iv| iv.low).reduce(f64::min);
        out.extend(lowest.and_then(|v| plausibility::lowest_stable_speed(v, self.set.units)));
        out
    }

    /// The conversion's notes, without the one that the file's
    /// uncertainties are ignored when a report `propagated` them.
    pub fn notes(&self, propagated: bool) -> impl Iterator<Item = &String> {
        self.conversion
            .notes
            .iter()
            .filter(move |n| !(propagated && n.starts_with(whipple_model::params::UNCERTAINTIES_IGNORED)))
    }

    /// The notes, then `warnings`, as diagnostic lines (`note: ...`,
    /// `warning: ...`), each with the file position of what it is about;
    /// without the note that the file's uncertainties are ignored when a
    /// report `propagated` them.
    pub fn diagnostics(&self, warnings: &[Warning], propagated: bool) -> Vec<String> {
        let at = |field: Option<&str>| {
            self.set
                .location(field)
                .map(|l| format!("{l}: "))
                .unwrap_or_default()
        };
        let notes = self.notes(propagated).map(|n| format!("note: {}{n}", at(None)));
        let warnings = warnings
            .iter()
            .map(|w| format!("warning: {}{w}", at(Some(&w.subject))));
        notes.chain(warnings).collect()
    }
}
