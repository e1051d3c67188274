//! `--body-file PATH`: a body described in a file (docs/body-files.md),
//! derived by the engine when the command starts and evaluated by its
//! interpreter ([`tt_model::interpreted`]). The file is read by
//! `tt-description`, the reader the derive uses, so a file is refused where
//! `#[body(...)]` would be, with the message rendered as rustc renders it
//! (`path:line:column`, the line, a caret under the token) and exit status 2.

use std::cell::{Cell, RefCell};

use std::path::Path;

use tt_description::file::{self, BodyFile, Diagnostic};
use tt_model::interpreted::InterpretedBody;
use tt_symbolic::print::Equations;

use crate::eval::{self, BodySet, Request};
use crate::output::number::shortest;
use crate::requests::{EquationFormat, FormName};

/// Reads and derives the body file at `path`.
pub fn load(path: &Path) -> Result<BodyFile, Diagnostic> {
    file::read(path)
}

/// The default value of each parameter, from the file.
pub fn default_of<'a>(file: &'a BodyFile) -> impl Fn(&str) -> Option<f64> + 'a {
    move |name| {
        file.parameters
            .iter()
            .find(|p| p.name == name)
            .and_then(|p| p.default)
    }
}

/// `tt describe --body-file PATH`.
pub fn describe(file: &BodyFile, path: &Path) -> Result<String, String> {
    let default = default_of(file);
    let values: Vec<f64> = file
        .parameters
        .iter()
        .map(|p| p.default.unwrap_or(f64::NAN))
        .collect();
    let d = &file.body.derivation;
    let mut lines = vec![format!("{}: described in {}", file.name, path.display())];
    lines.push(String::new());
    lines.push("parameters (--param KEY=VALUE; the default, the unit):".into());
    let width = file
        .parameters
        .iter()
        .map(|p| p.name.len())
        .max()
        .unwrap_or(1);
    for p in &file.parameters {
        let shown = default(&p.name)
            .and_then(shortest)
            .unwrap_or_else(|| "-".into());
        let unit = p.unit.as_deref().unwrap_or("");
        lines.push(format!("  {:width$}  {shown:12}  {unit}", p.name));
    }
    lines.push(String::new());
    let state = d.state_names();
    let initial: Vec<String> = state
        .iter()
        .map(|name| {
            let value = crate::defaults::file_initial(&file.initial, name);
            format!("{name} = {}", shortest(value).unwrap_or_default())
        })
        .collect();
    lines.push(format!(
        "state (--init KEY=VALUE; rad, rad/s, m/s), default{}: {}",
        if file.initial.is_empty() {
            " (the file has no init: the tippe top's)"
        } else {
            " (the file's init)"
        },
        initial.join(", ")
    ));
    // the outputs' names do not depend on the values: build with the defaults if complete
    if let Ok(body) = InterpretedBody::new(&file.body, &values) {
        lines.push(format!(
            "outputs (tt eval, the CSV/JSON of tt simulate): {}",
            body.output_names().join(", ")
        ));
    }
    let mut conserved: Vec<String> = Vec::new();
    if d.jellett.is_some() {
        conserved.push("jellett".into());
    }
    for q in file.body.quantities.iter().filter(|q| q.conserved) {
        if !conserved.contains(&q.name) {
            conserved.push(q.name.clone());
        }
    }
    lines.push(if conserved.is_empty() {
        "proven conserved: none".into()
    } else {
        format!(
            "proven conserved (by the engine, exactly): {}",
            conserved.join(", ")
        )
    });
    lines.push(format!(
        "derivation: {} units of work (of its budget: docs/engine.md)",
        file.work
    ));
    lines.push(format!(
        "vector form: {}",
        if file.body.vector.is_some() {
            "yes"
        } else {
            "no (a planar body)"
        }
    ));
    lines.push(String::new());
    lines.push("description (as the engine read it):".into());
    for entry in file.body.description.to_string().split("; ") {
        lines.push(format!("  {entry}"));
    }
    let mut text = lines.join("\n");
    text.push('\n');
    Ok(text)
}

/// `tt equations --body-file PATH`: the equations of `file` in `form`, as `format`.
pub fn equations(
    file: &BodyFile,
    form: FormName,
    format: EquationFormat,
) -> Result<String, String> {
    let d = &file.body.derivation;
    let equations = match form {
        FormName::Euler => Equations::new(d, &file.body.quantities),
        FormName::Vector => {
            let v = file.body.vector.as_ref().ok_or_else(|| {
                format!(
                    "the body {} has no vector form (a planar body); use --form euler",
                    file.name
                )
            })?;
            Equations::vector(d, v)
        }
    };
    Ok(match format {
        EquationFormat::Text => equations.text(),
        EquationFormat::Latex => equations.latex(),
    })
}

/// The body file of `tt eval --body-file`, for the lines.
struct EvalBody {
    file: BodyFile,
    /// The body built for the last line's parameters (lines often share them).
    last: RefCell<Option<(Vec<f64>, InterpretedBody)>>,
}

/// The one body of `tt eval --body-file`, by the file's stem.
#[derive(Clone, Copy)]
pub struct FileBody(&'static EvalBody);

thread_local! {
    /// The body file of this thread's `tt eval`, and its name as a list.
    static CURRENT: Cell<Option<(FileBody, &'static [&'static str])>> = const { Cell::new(None) };
}

impl FileBody {
    /// The body of `file`, for the rest of the process (on this thread).
    pub fn new(file: BodyFile) -> FileBody {
        let name: &'static str = Box::leak(file.name.clone().into_boxed_str());
        let names: &'static [&'static str] = Box::leak(Box::new([name]));
        let body = FileBody(Box::leak(Box::new(EvalBody {
            file,
            last: RefCell::new(None),
        })));
        CURRENT.with(|c| c.set(Some((body, names))));
        body
    }
}

impl BodySet for FileBody {
    fn names() -> &'static [&'static str] {
        CURRENT.with(|c| c.get().map_or(&[][..], |(_, names)| names))
    }

    fn from_name(name: &str) -> Option<Self> {
        CURRENT
            .with(|c| c.get())
            .filter(|(body, _)| body.0.file.name == name)
            .map(|(body, _)| body)
    }

    fn answer(self, request: &Request) -> Result<String, String> {
        let file = &self.0.file;
        let names: Vec<&str> = file.parameters.iter().map(|p| p.name.as_str()).collect();
        let state = file.body.derivation.state_names();
        let (params, y) = eval::parse_values(request, &names, &state)?;
        let mut last = self.0.last.borrow_mut();
        if last.as_ref().is_none_or(|(p, _)| *p != params) {
            let body = InterpretedBody::new(&file.body, &params)
                .map_err(|e| format!("bad parameters: {e}"))?;
            *last = Some((params, body));
        }
        let (_, body) = last.as_ref().expect("built above");
        let conditions = body.domain_conditions();
        if !conditions.is_empty() {
            use tt_model::simulate::Dynamics;
            let mut values = vec![0.0; conditions.len()];
            body.euler().domain(&y, &mut values);
            if let Some(c) = tt_model::DomainCondition::first_violated(conditions, &values) {
                return Err(c.outside());
            }
        }
        let outputs = body.outputs_of(&y);
        if let Some((name, _)) = body
            .output_names()
            .iter()
            .zip(&outputs)
            .find(|(_, value)| !value.is_finite())
        {
            return Err(format!(
                "the model is not defined at this state: {name} is not finite"
            ));
        }
        Ok(eval::output_object(body.output_names(), &outputs))
    }
}
