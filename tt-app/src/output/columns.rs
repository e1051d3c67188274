//! The samples of a run as columns in memory: the CSV's columns, for callers
//! that take the numbers rather than a file (the Python package's arrays).

use tt_model::simulate::Sample;

use crate::output::{Column, Layout, columns};

/// The columns of [`crate::output::columns()`], filled a sample at a time.
/// A value that does not exist at a sample (an empty CSV field, a JSON
/// `null`) is `NaN` here, the missing-value marker of NumPy and pandas.
///
/// ```
/// use tt_app::output::{columns::ColumnStore, Layout};
/// let store = ColumnStore::new(&Layout::default());
/// let named = store.into_named();
/// assert_eq!(named[0].0, "t");
/// assert!(named.iter().all(|(_, values)| values.is_empty()));
/// ```
#[derive(Debug, Clone)]
pub struct ColumnStore {
    columns: Vec<Column>,
    values: Vec<Vec<f64>>,
}

impl ColumnStore {
    /// An empty store with the columns of `layout`.
    pub fn new(layout: &Layout) -> Self {
        let columns = columns(layout);
        let values = vec![Vec::new(); columns.len()];
        ColumnStore { columns, values }
    }

    /// Appends `sample` to every column.
    pub fn row(&mut self, sample: &Sample) {
        for (column, values) in self.columns.iter().zip(&mut self.values) {
            values.push(column.value(sample).unwrap_or(f64::NAN));
        }
    }

    /// The columns' names and values, in the CSV's order.
    pub fn into_named(self) -> Vec<(String, Vec<f64>)> {
        self.columns
            .into_iter()
            .map(|c| c.name)
            .zip(self.values)
            .collect()
    }
}
