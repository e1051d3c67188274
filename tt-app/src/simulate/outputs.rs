//! The output files of a run: `--output` (CSV or JSON, or columns kept in
//! memory) and `--plot`, created before the run ([`Outputs::create`]) and
//! completed and committed after it ([`finish_outputs`]), whatever stopped it.

use std::io::{self, Write};
use std::path::Path;

use crate::Error;
use crate::atomic_file::AtomicFile;
use crate::figures::plot;
use crate::figures::plot::backend::{ImageFormat, image_format};
use crate::figures::plot::panels::{Offer, Panel};
use crate::output::columns::ColumnStore;
use crate::output::csv::CsvWriter;
use crate::output::json::JsonWriter;
use crate::output::{Format, Layout};
use crate::paths::check_outputs;
use crate::requests::{BodyRef, SimulateRequest};
use crate::simulate::signals;
use crate::simulate::sink::DataWriter;
use crate::simulation::Simulation;

/// The output format of `--output`, checked before the run.
fn output_format(path: &Path) -> Result<Format, Error> {
    Format::from_path(path).ok_or_else(|| {
        Error::Usage(format!(
            "--output {}: unknown extension; use .csv or .json",
            path.display()
        ))
    })
}

/// The output files, created before the run.
pub(crate) struct Outputs {
    pub(crate) data: Option<(Format, AtomicFile)>,
    /// The samples go to columns in memory (instead of a file).
    pub(crate) columns: bool,
    pub(crate) plot: Option<PlotOutput>,
}

/// The plot file and what it shows.
pub(crate) struct PlotOutput {
    pub(crate) format: ImageFormat,
    pub(crate) file: AtomicFile,
    /// `--panels`, if given.
    pub(crate) requested: Option<Vec<String>>,
    /// The panels chosen for the body (before the run).
    pub(crate) panels: Vec<Panel>,
    pub(crate) degrees: bool,
}

impl Outputs {
    /// Checks the paths of `--output` and `--plot` (known formats, not the
    /// body file, not a link, not one file twice) and creates their files.
    pub(crate) fn create(args: &SimulateRequest) -> Result<Outputs, Error> {
        let outputs: Vec<(&str, &Path)> = [("--output", &args.output), ("--plot", &args.plot)]
            .into_iter()
            .filter_map(|(flag, path)| Some((flag, path.as_deref()?)))
            .collect();
        let inputs: Vec<(&str, &Path)> = match &args.body {
            BodyRef::File(path) => vec![("--body-file", path.as_path())],
            _ => Vec::new(),
        };
        check_outputs(&outputs, &inputs)?;
        let format = args.output.as_deref().map(output_format).transpose()?;
        let plot_format = args
            .plot
            .as_deref()
            .map(|path| image_format("--plot", path))
            .transpose()
            .map_err(Error::Usage)?;
        let create = |flag: &str, path: &Path| {
            AtomicFile::create(path).map_err(|e| {
                Error::Io(format!("{flag} {}: cannot be written: {e}", path.display()))
            })
        };
        let data = match (&args.output, format) {
            (Some(path), Some(format)) => Some((format, create("--output", path)?)),
            _ => None,
        };
        let plot = match (&args.plot, plot_format) {
            (Some(path), Some(format)) => Some(PlotOutput {
                format,
                file: create("--plot", path)?,
                requested: args.panels.clone(),
                panels: Vec::new(),
                degrees: args.degrees,
            }),
            _ => None,
        };
        Ok(Outputs {
            data,
            columns: false,
            plot,
        })
    }

    /// Chooses the plot's panels for a body offering `offer`: a usage error
    /// for a panel it does not have.
    pub(crate) fn choose_panels(&mut self, offer: &Offer) -> Result<(), Error> {
        if let Some(plot) = &mut self.plot {
            plot.panels = offer
                .choose(plot.requested.as_deref())
                .map_err(Error::Usage)?;
        }
        Ok(())
    }

    /// The writer of the data file for a run with columns `layout`.
    pub(crate) fn data_writer(&mut self, layout: &Layout) -> Result<Option<DataWriter>, Error> {
        if std::mem::take(&mut self.columns) {
            return Ok(Some(DataWriter::Columns(ColumnStore::new(layout))));
        }
        let Some((format, file)) = self.data.take() else {
            return Ok(None);
        };
        let path = file.path().to_path_buf();
        let failed = |e: io::Error| {
            Error::Io(format!(
                "--output {}: cannot be written: {e}",
                path.display()
            ))
        };
        Ok(Some(match format {
            Format::Csv => DataWriter::Csv(CsvWriter::new(file, layout).map_err(failed)?),
            Format::Json => {
                let folder = match path.parent() {
                    Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                    _ => ".".into(),
                };
                DataWriter::Json(JsonWriter::new(layout, &folder).map_err(failed)?, file)
            }
        }))
    }
}

/// Completes the data file and the plot, and commits them; what fails goes
/// to [`Simulation::output_errors`]. Gives the columns kept in memory, if any.
pub(crate) fn finish_outputs(
    simulation: &mut Simulation,
    data: Option<(DataWriter, Option<io::Error>)>,
    plot: Option<PlotOutput>,
) -> Option<ColumnStore> {
    let mut columns = None;
    if let Some((writer, error)) = data {
        let (path, result) = match writer {
            DataWriter::Columns(store) => {
                columns = Some(store);
                (std::path::PathBuf::new(), Ok(()))
            }
            DataWriter::Csv(csv) => {
                let path = csv.get_ref().path().to_path_buf();
                let result = match error {
                    Some(e) => Err(e),
                    None => csv.into_inner().and_then(|file| file.commit()),
                };
                (path, result)
            }
            DataWriter::Json(json, mut file) => {
                let path = file.path().to_path_buf();
                let result = match error {
                    Some(e) => Err(e),
                    None => {
                        signals::test_hook();
                        json.finish(simulation, &mut file)
                            .and_then(|()| file.commit())
                    }
                };
                (path, result)
            }
        };
        if let Err(e) = result {
            simulation.output_errors.push(format!(
                "--output {}: cannot be written: {e}",
                path.display()
            ));
        }
    }
    if let Some(PlotOutput {
        format,
        mut file,
        panels,
        degrees,
        ..
    }) = plot
    {
        let path = file.path().to_path_buf();
        let result = plot::render(simulation, &panels, degrees, format).and_then(|bytes| {
            file.write_all(&bytes)
                .and_then(|()| file.commit())
                .map_err(|e| e.to_string())
        });
        if let Err(e) = result {
            simulation
                .output_errors
                .push(format!("--plot {}: cannot be written: {e}", path.display()));
        }
    }
    columns
}
