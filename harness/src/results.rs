//! Result files: CSV with a header row and full-precision (round-trip) floats.

use std::path::Path;

/// Writes rows of floats under a fixed header.
pub struct CsvWriter {
    inner: csv::Writer<std::fs::File>,
    columns: usize,
    path: String,
}

impl CsvWriter {
    pub fn create(path: &Path, header: &[&str]) -> Result<Self, String> {
        let mut inner = csv::Writer::from_path(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
        inner.write_record(header).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Self { inner, columns: header.len(), path: path.display().to_string() })
    }

    /// One row; floats are written with Rust's shortest round-trip representation.
    pub fn row(&mut self, values: &[f64]) -> Result<(), String> {
        if values.len() != self.columns {
            return Err(format!("{}: row has {} values for {} columns", self.path, values.len(), self.columns));
        }
        self.inner.write_record(values.iter().map(|v| format!("{v:?}"))).map_err(|e| format!("{}: {e}", self.path))
    }

    pub fn finish(mut self) -> Result<(), String> {
        self.inner.flush().map_err(|e| format!("{}: {e}", self.path))
    }
}
