//! Reading a [`RobotDescription`] from its TOML file (feature `toml`).

use super::RobotDescription;
use std::path::{Path, PathBuf};

/// Why a description file could not be read: the file, the line and column, and what is wrong
/// (toml's message names the field, e.g. "missing field `max_lift_height`").
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DescriptionFileError {
    /// The file could not be read.
    #[error("{file}: {reason}")]
    Io {
        /// The file.
        file: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The text is not a description (bad TOML, a missing or unknown field, a wrong type).
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// Line, from 1.
        line: usize,
        /// Column, from 1.
        column: usize,
        /// toml's message, naming the field.
        message: String,
    },
}

impl RobotDescription {
    /// Parses a description from TOML text; `origin` names it in errors (a file name).
    ///
    /// # Errors
    /// [`DescriptionFileError::Parse`] with the line, column and field.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, DescriptionFileError> {
        toml::from_str(text).map_err(|e: toml::de::Error| {
            let offset = e.span().map_or(0, |s| s.start).min(text.len());
            let before = &text[..offset];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            DescriptionFileError::Parse {
                file: origin.to_owned(),
                line,
                column,
                message: e.message().trim().to_owned(),
            }
        })
    }

    /// Reads a description file.
    ///
    /// # Errors
    /// [`DescriptionFileError`] naming the file (and the line and field of a parse error).
    pub fn from_file(path: &Path) -> Result<Self, DescriptionFileError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| DescriptionFileError::Io {
            file: file.clone(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&text, &file)
    }

    /// The URDF file this description names, relative to the description file `description_path`
    /// (an absolute `urdf` stays as it is).
    pub fn urdf_path(&self, description_path: &Path) -> PathBuf {
        let dir = description_path.parent().unwrap_or_else(|| Path::new(""));
        dir.join(&self.urdf)
    }

    /// Pholus's description, `robot/urdf/pholus.toml` (embedded in `hylo-robot`).
    ///
    /// # Panics
    /// Never for the shipped file (a test parses it); the file is part of the build.
    pub fn pholus() -> Self {
        Self::from_toml_str(hylo_robot::PHOLUS_DESCRIPTION, "robot/urdf/pholus.toml")
            .unwrap_or_else(|e| panic!("the shipped Pholus description is valid: {e}"))
    }
}
