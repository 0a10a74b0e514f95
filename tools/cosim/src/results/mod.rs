//! Recorded time series: where the master puts each row ([`Recorder`]): a table in memory
//! ([`Results`]), a CSV written as the rows come ([`CsvWriter`]) or nothing ([`RowCount`]), both in fmpy's layout (a
//! header of quoted names, `time` first); reading CSVs back, and the regression comparison
//! ([`compare`]).

mod compare;
mod csv;
mod record;
mod table;

pub use compare::{Comparison, Deviation, Tolerance, compare};
pub use csv::{CsvWriter, FLUSH_INTERVAL};
pub use record::{ColumnType, Recorder, ResultsError, RowCount};
pub use table::Results;
