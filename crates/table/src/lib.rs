//! # sail-table: Parquet files of the sail toolkit
//!
//! The one crate that depends on Polars (slow to compile), so the physics crates build
//! in seconds. A [`Table`] is a list of named, typed columns; [`write_parquet`] writes one
//! to a temporary name beside the target and renames it into place, so a killed writer
//! never leaves half a file; [`read_parquet`] reads one back.
//!
//! ```no_run
//! use sail_table::{read_parquet, write_parquet, ColumnData, Table};
//! let mut t = Table::default();
//! t.push("run_index", ColumnData::U64(vec![Some(0), Some(1)]));
//! t.push("t_saturation_h", ColumnData::F64(vec![Some(47.4), None]));
//! write_parquet(std::path::Path::new("runs.parquet"), &t).unwrap();
//! assert_eq!(read_parquet(std::path::Path::new("runs.parquet")).unwrap(), t);
//! ```

use polars::prelude::*;
use std::io::Write;
use std::path::Path;

/// Why a table could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The file system refused.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// Polars refused.
    #[error("{path}: {source}")]
    Polars {
        /// The file.
        path: String,
        /// The error.
        source: PolarsError,
    },
    /// A column of a type this crate does not read.
    #[error("{path}: column {column} has type {dtype}, which sail tables do not use")]
    UnsupportedType {
        /// The file.
        path: String,
        /// The column.
        column: String,
        /// Its type.
        dtype: String,
    },
}

/// The values of one column.
#[derive(Clone, Debug, PartialEq)]
pub enum ColumnData {
    /// Unsigned integers (indices, seeds, counts), `None` where a value does not exist.
    U64(Vec<Option<u64>>),
    /// Numbers, `None` where a value does not exist.
    F64(Vec<Option<f64>>),
    /// Text.
    Str(Vec<Option<String>>),
    /// Flags.
    Bool(Vec<Option<bool>>),
}

impl ColumnData {
    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            ColumnData::U64(v) => v.len(),
            ColumnData::F64(v) => v.len(),
            ColumnData::Str(v) => v.len(),
            ColumnData::Bool(v) => v.len(),
        }
    }

    /// Whether the column is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Named columns of equal length.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// (name, values), in order.
    pub columns: Vec<(String, ColumnData)>,
}

impl Table {
    /// Adds a column.
    pub fn push(&mut self, name: &str, data: ColumnData) {
        self.columns.push((name.to_string(), data));
    }

    /// A column by name.
    pub fn column(&self, name: &str) -> Option<&ColumnData> {
        self.columns.iter().find(|(n, _)| n == name).map(|(_, c)| c)
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, |(_, c)| c.len())
    }

    /// Appends the rows of `other`, which must have the same columns in the same order.
    pub fn append(&mut self, other: Table) -> Result<(), String> {
        if self.columns.is_empty() {
            *self = other;
            return Ok(());
        }
        if self.columns.len() != other.columns.len() {
            return Err("the tables have different columns".into());
        }
        for ((name, mine), (other_name, theirs)) in self.columns.iter_mut().zip(other.columns) {
            if *name != other_name {
                return Err(format!("column {name} against {other_name}"));
            }
            match (mine, theirs) {
                (ColumnData::U64(a), ColumnData::U64(b)) => a.extend(b),
                (ColumnData::F64(a), ColumnData::F64(b)) => a.extend(b),
                (ColumnData::Str(a), ColumnData::Str(b)) => a.extend(b),
                (ColumnData::Bool(a), ColumnData::Bool(b)) => a.extend(b),
                _ => return Err(format!("column {name} changes type")),
            }
        }
        Ok(())
    }

    /// The rows reordered by `order` (row indices).
    pub fn take(&self, order: &[usize]) -> Table {
        fn pick<T: Clone>(v: &[T], order: &[usize]) -> Vec<T> {
            order.iter().map(|&i| v[i].clone()).collect()
        }
        let columns = self
            .columns
            .iter()
            .map(|(n, c)| {
                let c = match c {
                    ColumnData::U64(v) => ColumnData::U64(pick(v, order)),
                    ColumnData::F64(v) => ColumnData::F64(pick(v, order)),
                    ColumnData::Str(v) => ColumnData::Str(pick(v, order)),
                    ColumnData::Bool(v) => ColumnData::Bool(pick(v, order)),
                };
                (n.clone(), c)
            })
            .collect();
        Table { columns }
    }
}

/// Writes `table` to `path` as Parquet: to `path` + `.partial` first, then renamed.
pub fn write_parquet(path: &Path, table: &Table) -> Result<(), TableError> {
    let shown = path.display().to_string();
    let polars_error = |source| TableError::Polars {
        path: shown.clone(),
        source,
    };
    let columns: Vec<Column> = table
        .columns
        .iter()
        .map(|(name, data)| {
            let name: PlSmallStr = name.as_str().into();
            match data {
                ColumnData::U64(v) => Column::new(name, v.as_slice()),
                ColumnData::F64(v) => Column::new(name, v.as_slice()),
                ColumnData::Str(v) => Column::new(name, v.as_slice()),
                ColumnData::Bool(v) => Column::new(name, v.as_slice()),
            }
        })
        .collect();
    let mut frame = DataFrame::new(table.rows(), columns).map_err(polars_error)?;
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = std::path::PathBuf::from(temporary);
    let io_error = |source| TableError::Io {
        path: shown.clone(),
        source,
    };
    let file = std::fs::File::create(&temporary).map_err(io_error)?;
    // Buffered: Polars writes the footer a few bytes at a time (a system call each,
    // about 4 % of a study's time unbuffered).
    let mut buffered = std::io::BufWriter::new(file);
    let written = ParquetWriter::new(&mut buffered)
        .finish(&mut frame)
        .map_err(polars_error)
        .and_then(|_| buffered.flush().map_err(io_error));
    // No fsync: the rename is what keeps a killed writer from leaving half a file, and a
    // sync per part would cost more than the part (about a millisecond each).
    if let Err(e) = written {
        let _ = std::fs::remove_file(&temporary);
        return Err(e);
    }
    std::fs::rename(&temporary, path).map_err(io_error)
}

/// Reads a Parquet file written by [`write_parquet`] (or any with the same column types).
pub fn read_parquet(path: &Path) -> Result<Table, TableError> {
    let shown = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|source| TableError::Io {
        path: shown.clone(),
        source,
    })?;
    let polars_error = |source| TableError::Polars {
        path: shown.clone(),
        source,
    };
    let frame = ParquetReader::new(file).finish().map_err(polars_error)?;
    let mut table = Table::default();
    for column in frame.columns() {
        let name = column.name().to_string();
        let data = match column.dtype() {
            DataType::UInt64 => {
                ColumnData::U64(column.u64().map_err(polars_error)?.iter().collect())
            }
            DataType::Float64 => {
                ColumnData::F64(column.f64().map_err(polars_error)?.iter().collect())
            }
            DataType::String => ColumnData::Str(
                column
                    .str()
                    .map_err(polars_error)?
                    .iter()
                    .map(|v| v.map(str::to_string))
                    .collect(),
            ),
            DataType::Boolean => {
                ColumnData::Bool(column.bool().map_err(polars_error)?.iter().collect())
            }
            other => {
                return Err(TableError::UnsupportedType {
                    path: shown,
                    column: name,
                    dtype: other.to_string(),
                });
            }
        };
        table.columns.push((name, data));
    }
    Ok(table)
}
