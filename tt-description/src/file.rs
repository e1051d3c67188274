//! Body files: a body described at run time, in the description language of
//! `#[body(...)]` plus its parameters (docs/body-files.md).
//!
//! ```text
//! # a uniform prolate spheroid, 2 by 3 cm
//! parameters = (
//!     m = 0.05 [kg], g = 9.81 [m/s^2],
//!     a = 0.02 [m], b = 0.03 [m],
//!     I1 = 1.3e-5 [kg m^2], I3 = 8e-6 [kg m^2],
//!     mu = 0.3 [s/m],
//! )
//! shape = spheroid(a, b)
//! inertia = axisymmetric(I1, I3)
//! friction = viscous(mu)
//! init = (theta = 1.4, phi_dot = 80, omega3 = 13.6)
//! ```
//!
//! - Entries are `key = value`, separated by commas or by line breaks (an
//!   entry may span several lines inside parentheses); the keys and values
//!   are those of `#[body(...)]` (docs/description.md).
//! - `parameters = (...)` lists the body's parameters, the fields of a
//!   derived struct: each a name, optionally `= number` (its default) and
//!   `[unit]` (shown by `tt describe`, never converted: values are SI),
//!   separated by commas or line breaks.
//! - `init = (...)`, optional, the default initial state: coordinates of the
//!   body's state (`theta`, `theta_dot`, `phi_dot`, `omega3`, `nu_x`, `nu_y`,
//!   those the body has), each `= number` (SI: rad, rad/s, m/s) and
//!   optionally `[unit]`, kept as text and never converted; separated by
//!   commas or line breaks ([`BodyFile::initial`]).
//! - Comments run from `#` or `//` to the end of the line; `/* ... */` too.
//!
//! Every mistake is reported as rustc reports one in `#[body(...)]`: the
//! message, `path:line:column`, the line and a caret under the token
//! ([`Diagnostic`]). Besides the macro's checks (one code path:
//! [`crate::derive`]), the defaults are checked against the rules on the
//! parameter values (`m > 0`, `I3 <= 2*I1`, the description's `requires`), as
//! `validate` checks a compiled body's values, and the names of `init` against
//! the derived body's state. `#[body(...)]` refuses `init` and `parameters`:
//! they belong to body files.

use crate::entry::AttrEntry;
use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use quote::ToTokens;
use std::fmt;
use std::path::Path;
use std::str::FromStr;
use syn::parse::{ParseStream, Parser};
use syn::{Ident, Token};
use tt_symbolic::Coord;
use tt_symbolic::dag::Program;
use tt_symbolic::did_you_mean;
use tt_symbolic::expr::CmpOp;
use tt_symbolic::tape::Tape;
use tt_symbolic::{DerivedBody, Poly};

pub use crate::limits::MAX_FILE_BYTES;

/// A parameter of a body file.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Its name.
    pub name: String,
    /// Its default value, if the file gives one.
    pub default: Option<f64>,
    /// Its unit as written between the brackets (`kg m^2`), if given.
    pub unit: Option<String>,
}

/// The initial value of one coordinate of the state, from a body file's
/// `init = (...)`.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialValue {
    /// The coordinate, one of the body's state names
    /// (`body.derivation.state_names()`: `theta`, `theta_dot`, `phi_dot`,
    /// `omega3`, `nu_x`, `nu_y`, those the body has).
    pub name: String,
    /// Its value, SI (rad, rad/s, m/s), finite.
    pub value: f64,
    /// Its unit as written between the brackets (`rad/s`), if given: shown,
    /// never converted.
    pub unit: Option<String>,
}

/// A body read from a file and derived.
#[derive(Debug, Clone)]
pub struct BodyFile {
    /// The body's name (the file's stem).
    pub name: String,
    /// The parameters, in the file's order.
    pub parameters: Vec<Parameter>,
    /// The default initial state, `init = (...)`: the coordinates the file
    /// lists, in its order, each once and each a coordinate of the body's
    /// state. A coordinate not listed starts at 0; `--init` overrides any.
    /// Empty exactly when the file has no `init` (an empty `init = ()` is
    /// refused), and the command then starts from the state of a body
    /// without defaults (docs/body-files.md).
    pub initial: Vec<InitialValue>,
    /// The derived body.
    pub body: DerivedBody,
    /// The units of the derivation's budget its derivation used
    /// ([`tt_symbolic::budget`]; docs/engine.md).
    pub work: u64,
}

/// One mistake in a body file, located.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Located {
    /// What is wrong.
    pub message: String,
    /// The line of the offending token, from 1.
    pub line: usize,
    /// Its column, in characters from 1.
    pub column: usize,
    /// How many characters the caret underlines (at least 1).
    pub width: usize,
}

/// Why a body file cannot be used: its mistakes, rendered like rustc's
/// diagnostics by `Display`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// The path as the messages show it.
    pub path: String,
    /// The file's text (for the quoted lines).
    source: String,
    /// The mistakes, in the order found.
    pub errors: Vec<Located>,
}

impl Diagnostic {
    fn new(path: &str, source: &str, error: syn::Error) -> Diagnostic {
        let errors = error.into_iter().map(|e| locate(&e, source)).collect();
        Diagnostic {
            path: path.to_string(),
            source: source.to_string(),
            errors,
        }
    }

    /// A mistake that is not at a token (the file cannot be read).
    pub fn whole(path: &str, message: String) -> Diagnostic {
        Diagnostic {
            path: path.to_string(),
            source: String::new(),
            errors: vec![Located {
                message,
                line: 0,
                column: 0,
                width: 0,
            }],
        }
    }
}

fn locate(e: &syn::Error, source: &str) -> Located {
    let span = e.span();
    let (start, end) = (span.start(), span.end());
    let line_text = source
        .lines()
        .nth(start.line.saturating_sub(1))
        .unwrap_or("");
    let width = if end.line == start.line && end.column > start.column {
        end.column - start.column
    } else {
        line_text
            .chars()
            .count()
            .saturating_sub(start.column)
            .max(1)
    };
    Located {
        message: e.to_string(),
        line: start.line,
        column: start.column + 1,
        width: width.max(1),
    }
}

/// The most characters of a source line a message shows.
const WINDOW: usize = 120;

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.errors.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            writeln!(f, "error: {}", e.message)?;
            if e.line == 0 {
                writeln!(f, " --> {}", self.path)?;
                continue;
            }
            let number = e.line.to_string();
            let pad = " ".repeat(number.len());
            let text = self.source.lines().nth(e.line - 1).unwrap_or("");
            writeln!(f, "{pad}--> {}:{}:{}", self.path, e.line, e.column)?;
            writeln!(f, "{pad} |")?;
            // a long line is shown around the caret, cut with `...`
            let chars: Vec<char> = text.chars().collect();
            let at = (e.column - 1).min(chars.len());
            let start = if chars.len() > WINDOW {
                at.saturating_sub(WINDOW / 3)
            } else {
                0
            };
            let end = (start + WINDOW).min(chars.len()).max(at);
            let (before, after) = (
                if start > 0 { "..." } else { "" },
                if end < chars.len() { "..." } else { "" },
            );
            let shown: String = chars[start..end].iter().collect();
            writeln!(f, "{number} | {before}{shown}{after}")?;
            // tabs stay tabs under the line, so that the caret lines up
            let lead: String = " ".repeat(before.len())
                + &chars[start..at]
                    .iter()
                    .map(|c| if *c == '\t' { '\t' } else { ' ' })
                    .collect::<String>();
            let width = e.width.min(end.saturating_sub(at)).max(1);
            writeln!(f, "{pad} | {lead}{}", "^".repeat(width))?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}

impl BodyFile {
    /// The initial value the file gives the coordinate `name`, if it lists it.
    pub fn initial_value(&self, name: &str) -> Option<f64> {
        self.initial
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value)
    }
}

/// The bytes of the body file at `path`: a regular file (a symbolic link
/// to one is followed) of at most [`MAX_FILE_BYTES`]; a FIFO, a device, a
/// folder or a larger file is refused with a sentence, before it is read
/// (so `/dev/zero` or a pipe neither fills the memory nor blocks).
///
/// ```
/// let e = tt_description::file::read_bytes(std::path::Path::new("/dev/zero")).unwrap_err();
/// assert!(e.contains("not a regular file"), "{e}");
/// ```
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let cannot = |e: std::io::Error| format!("cannot read the body file: {e}");
    let kind = |meta: &std::fs::Metadata| -> Result<(), String> {
        if meta.is_file() {
            if meta.len() > MAX_FILE_BYTES {
                return Err(too_large(meta.len()));
            }
            return Ok(());
        }
        let what = if meta.is_dir() {
            "a folder"
        } else {
            "a device, a FIFO or a socket"
        };
        Err(format!(
            "cannot read the body file: it is not a regular file but {what}; a body file is a \
             text file of at most 1 MiB"
        ))
    };
    // the kind first: opening a FIFO would block, reading a device never end
    kind(&std::fs::metadata(path).map_err(cannot)?)?;
    let file = std::fs::File::open(path).map_err(cannot)?;
    kind(&file.metadata().map_err(cannot)?)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        // it grew while read
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

fn too_large(bytes: u64) -> String {
    format!(
        "cannot read the body file: it is {bytes} bytes, more than the limit of {MAX_FILE_BYTES} \
         (1 MiB); a body file is a description of a few KB"
    )
}

/// Reads and derives the body file at `path` (its name: the file's stem);
/// the file is read as [`read_bytes`] reads it.
pub fn read(path: &Path) -> Result<BodyFile, Diagnostic> {
    let shown = path.display().to_string();
    let bytes = read_bytes(path).map_err(|message| Diagnostic::whole(&shown, message))?;
    let source = String::from_utf8(bytes).map_err(|_| {
        Diagnostic::whole(
            &shown,
            "cannot read the body file: stream did not contain valid UTF-8".to_string(),
        )
    })?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "body".to_string());
    parse(&source, &shown, &name)
}

/// The source with its `#` and `//` comments blanked (columns kept). The
/// description language has no strings, so both start a comment anywhere.
fn strip_comments(source: &str) -> String {
    source
        .split_inclusive('\n')
        .map(|line| {
            let cut = [line.find('#'), line.find("//")]
                .into_iter()
                .flatten()
                .min();
            match cut {
                Some(at) => {
                    let (keep, rest) = line.split_at(at);
                    let blank: String = rest
                        .chars()
                        .map(|c| if c == '\n' || c == '\r' { c } else { ' ' })
                        .collect();
                    format!("{keep}{blank}")
                }
                None => line.to_string(),
            }
        })
        .collect()
}

/// The line on which `tokens` end.
fn end_line(tokens: TokenStream) -> usize {
    match tokens.into_iter().last() {
        Some(TokenTree::Group(g)) => g.span_close().end().line,
        Some(t) => t.span().end().line,
        None => 0,
    }
}

/// After an item that ended on line `last`: a comma, a line break, or the end.
fn separator(input: ParseStream<'_>, last: usize, what: &str) -> syn::Result<()> {
    if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
    } else if !input.is_empty() && input.span().start().line <= last {
        return Err(input.error(format!("expected `,` or a line break between {what}")));
    }
    Ok(())
}

/// A parameter as written, with the tokens of its default.
struct RawParameter {
    name: Ident,
    default: Option<(f64, TokenStream)>,
    unit: Option<String>,
    /// The line it ends on.
    end_line: usize,
}

fn parameter(input: ParseStream<'_>) -> syn::Result<RawParameter> {
    let name: Ident = input.parse().map_err(|e| {
        syn::Error::new(
            e.span(),
            "expected a parameter name, e.g. parameters = (m = 0.05 [kg], R = 0.02 [m], ...)",
        )
    })?;
    let mut default = None;
    let mut last = name.span().end().line;
    if input.peek(Token![=]) {
        input.parse::<Token![=]>()?;
        let (number, tokens) = number(
            input,
            &format!("the default of `{name}` is a number, such as 0.02 or 1.1e-5"),
            &format!("the default of `{name}` is not a finite number"),
        )?;
        last = end_line(tokens.clone());
        default = Some((number, tokens));
    }
    let unit = unit(input)?.map(|(text, end)| {
        last = end;
        text
    });
    Ok(RawParameter {
        name,
        default,
        unit,
        end_line: last,
    })
}

/// A number as a default or an initial value is written: an optional `-` and
/// a literal (`0.02`, `-1`, `1.1e-5`), finite; with its tokens.
fn number(
    input: ParseStream<'_>,
    not_a_number: &str,
    not_finite: &str,
) -> syn::Result<(f64, TokenStream)> {
    let minus: Option<Token![-]> = input.parse()?;
    let lit: syn::Lit = input
        .parse()
        .map_err(|e| syn::Error::new(e.span(), not_a_number))?;
    let mut tokens = minus.to_token_stream();
    lit.to_tokens(&mut tokens);
    let number = literal(&lit)
        .map(|x| if minus.is_some() { -x } else { x })
        .ok_or_else(|| syn::Error::new(lit.span(), not_a_number))?;
    if !number.is_finite() {
        return Err(syn::Error::new_spanned(&tokens, not_finite));
    }
    Ok((number, tokens))
}

/// An optional `[unit]`: its text as written, and the line it ends on.
fn unit(input: ParseStream<'_>) -> syn::Result<Option<(String, usize)>> {
    if !input.peek(syn::token::Bracket) {
        return Ok(None);
    }
    let content;
    let bracket = syn::bracketed!(content in input);
    let inner: TokenStream = content.parse()?;
    let text = bracket
        .span
        .join()
        .source_text()
        .map(|t| {
            t.trim_start_matches('[')
                .trim_end_matches(']')
                .trim()
                .to_string()
        })
        .unwrap_or_else(|| inner.to_string());
    Ok(Some((text, bracket.span.close().end().line)))
}

/// A coordinate's initial value as written.
struct RawInitial {
    name: Ident,
    value: f64,
    unit: Option<String>,
    /// The line it ends on.
    end_line: usize,
}

const INIT_EXAMPLE: &str = "init = (theta = 1.4, phi_dot = 80, omega3 = 13.6)";

fn initial(input: ParseStream<'_>) -> syn::Result<RawInitial> {
    let name: Ident = input.parse().map_err(|e| {
        syn::Error::new(
            e.span(),
            format!("expected a coordinate of the state, e.g. {INIT_EXAMPLE}"),
        )
    })?;
    let missing = |at: &dyn ToTokens| {
        syn::Error::new_spanned(
            at,
            format!(
                "`{name}` has no initial value: write `{name} = number` (SI: rad, rad/s, m/s), e.g. {INIT_EXAMPLE}"
            ),
        )
    };
    if !input.peek(Token![=]) {
        return Err(missing(&name));
    }
    let eq: Token![=] = input.parse()?;
    // nothing after `=` on its line: the value is missing, not malformed
    if input.is_empty() || input.peek(Token![,]) || input.span().start().line > eq.span.end().line {
        return Err(missing(&quote::quote!(#name #eq)));
    }
    let (value, tokens) = number(
        input,
        &format!("the initial value of `{name}` is a number, such as 1.4, -80 or 1.5e2"),
        &format!("the initial value of `{name}` is not a finite number"),
    )?;
    let mut last = end_line(tokens);
    let unit = unit(input)?.map(|(text, end)| {
        last = end;
        text
    });
    Ok(RawInitial {
        name,
        value,
        unit,
        end_line: last,
    })
}

fn literal(lit: &syn::Lit) -> Option<f64> {
    match lit {
        syn::Lit::Float(f) => f.base10_digits().parse().ok(),
        syn::Lit::Int(i) => i.base10_digits().parse().ok(),
        _ => None,
    }
}

/// What a file holds, before it is derived.
struct Raw {
    parameters: Option<(Ident, Vec<RawParameter>)>,
    init: Option<(Ident, Vec<RawInitial>)>,
    entries: Vec<AttrEntry>,
}

/// Whether the next token is the key `key` of an entry.
fn at_key(input: ParseStream<'_>, key: &str) -> syn::Result<bool> {
    Ok(input.peek(Ident) && input.fork().parse::<Ident>()? == key)
}

fn file(input: ParseStream<'_>) -> syn::Result<Raw> {
    let mut raw = Raw {
        parameters: None,
        init: None,
        entries: Vec::new(),
    };
    while !input.is_empty() {
        let last;
        if at_key(input, "parameters")? {
            let key: Ident = input.parse()?;
            input.parse::<Token![=]>().map_err(|e| {
                syn::Error::new(
                    e.span(),
                    "expected `=` after `parameters`: parameters = (m = 0.05 [kg], ...)",
                )
            })?;
            let group = input.step(|cursor| match cursor.group(Delimiter::Parenthesis) {
                Some((inside, span, rest)) => Ok(((inside.token_stream(), span), rest)),
                None => Err(syn::Error::new(
                    cursor.span(),
                    "the parameters are a list in parentheses: parameters = (m = 0.05 [kg], g = 9.81 [m/s^2], ...)",
                )),
            })?;
            let (inside, span) = group;
            last = span.close().end().line;
            let list = (|input: ParseStream<'_>| {
                let mut list = Vec::new();
                while !input.is_empty() {
                    let p = parameter(input)?;
                    let end = p.end_line;
                    list.push(p);
                    separator(input, end, "parameters")?;
                }
                Ok(list)
            })
            .parse2(inside)?;
            if let Some((first, _)) = &raw.parameters {
                let mut e = syn::Error::new_spanned(&key, "`parameters` is given twice");
                e.combine(syn::Error::new_spanned(first, "first given here"));
                return Err(e);
            }
            raw.parameters = Some((key, list));
        } else if at_key(input, "init")? {
            let key: Ident = input.parse()?;
            input.parse::<Token![=]>().map_err(|e| {
                syn::Error::new(
                    e.span(),
                    format!("expected `=` after `init`: {INIT_EXAMPLE}"),
                )
            })?;
            if !input.peek(syn::token::Paren) {
                return Err(input.error(format!(
                    "the initial state is a list in parentheses: {INIT_EXAMPLE}"
                )));
            }
            let content;
            let parens = syn::parenthesized!(content in input);
            last = parens.span.close().end().line;
            let mut list = Vec::new();
            while !content.is_empty() {
                let v = initial(&content)?;
                let end = v.end_line;
                list.push(v);
                separator(&content, end, "initial values")?;
            }
            if list.is_empty() {
                return Err(syn::Error::new(
                    parens.span.join(),
                    format!(
                        "`init` lists no coordinate: give some, e.g. {INIT_EXAMPLE}, or leave `init` out"
                    ),
                ));
            }
            if let Some((first, _)) = &raw.init {
                let mut e = syn::Error::new_spanned(&key, "`init` is given twice");
                e.combine(syn::Error::new_spanned(first, "first given here"));
                return Err(e);
            }
            raw.init = Some((key, list));
        } else {
            let entry: AttrEntry = input.parse()?;
            last = end_line(entry.value.to_token_stream());
            raw.entries.push(entry);
        }
        separator(input, last, "entries")?;
    }
    Ok(raw)
}

/// Reads and derives a body file's text; `path` is how messages name the
/// file, `name` is the body's name.
pub fn parse(source: &str, path: &str, name: &str) -> Result<BodyFile, Diagnostic> {
    // the parser and the engine recurse through an expression's levels,
    // which the limits bound (crate::limits); a stack of its own makes the
    // bound hold whatever thread the caller runs on (a test's has 2 MiB)
    std::thread::scope(|scope| {
        match std::thread::Builder::new()
            .name("tt-description".into())
            .stack_size(PARSER_STACK)
            .spawn_scoped(scope, || parse_here(source, path, name))
        {
            Ok(thread) => thread
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
            // no thread to be had: on this one
            Err(_) => parse_here(source, path, name),
        }
    })
}

/// The stack [`parse`] reads a file on: 64 MiB (reserved, not used).
const PARSER_STACK: usize = 64 << 20;

fn parse_here(source: &str, path: &str, name: &str) -> Result<BodyFile, Diagnostic> {
    let fail = |e: syn::Error| Diagnostic::new(path, source, e);
    if source.len() as u64 > MAX_FILE_BYTES {
        return Err(Diagnostic::whole(path, too_large(source.len() as u64)));
    }
    let tokens = TokenStream::from_str(&strip_comments(source)).map_err(|e| {
        fail(syn::Error::new(
            e.span(),
            format!("this is not a token of the description language: {e}"),
        ))
    })?;
    crate::limits::check_tokens(tokens.clone()).map_err(fail)?;
    let raw = file.parse2(tokens.clone()).map_err(fail)?;
    let Some((_, parameters)) = &raw.parameters else {
        let message = "the body file has no `parameters = (...)`: list the body's parameters, \
                       e.g. parameters = (m = 0.05 [kg], g = 9.81 [m/s^2], R = 0.02 [m], ...)";
        return Err(match tokens.clone().into_iter().next() {
            Some(first) => fail(syn::Error::new(first.span(), message)),
            None => Diagnostic::whole(path, message.to_string()),
        });
    };
    let mut errors = Vec::new();
    for (i, p) in parameters.iter().enumerate() {
        if parameters[..i].iter().any(|q| q.name == p.name) {
            errors.push(syn::Error::new_spanned(
                &p.name,
                format!("the parameter `{}` is listed twice", p.name),
            ));
        }
    }
    let init: &[RawInitial] = raw.init.as_ref().map_or(&[], |(_, list)| list);
    for (i, v) in init.iter().enumerate() {
        if let Some(first) = init[..i].iter().find(|w| w.name == v.name) {
            let mut e = syn::Error::new_spanned(
                &v.name,
                format!("the initial value of `{}` is given twice", v.name),
            );
            e.combine(syn::Error::new_spanned(&first.name, "first given here"));
            errors.push(e);
        }
    }
    if let Some(e) = crate::combine(errors) {
        return Err(fail(e));
    }
    let names: Vec<&Ident> = parameters.iter().map(|p| &p.name).collect();
    let (body, work) = crate::derive_counted(name, &names, &raw.entries, &tokens).map_err(fail)?;
    let checks = [
        check_defaults(&body, parameters),
        check_initial(&body, init),
    ];
    if let Some(e) = crate::combine(checks.into_iter().filter_map(Result::err)) {
        return Err(fail(e));
    }
    Ok(BodyFile {
        name: name.to_string(),
        parameters: parameters
            .iter()
            .map(|p| Parameter {
                name: p.name.to_string(),
                default: p.default.as_ref().map(|(v, _)| *v),
                unit: p.unit.clone(),
            })
            .collect(),
        initial: init
            .iter()
            .map(|v| InitialValue {
                name: v.name.to_string(),
                value: v.value,
                unit: v.unit.clone(),
            })
            .collect(),
        body,
        work,
    })
}

/// Each initial value is of a coordinate of the body's state.
fn check_initial(body: &DerivedBody, init: &[RawInitial]) -> syn::Result<()> {
    let state = body.derivation.state_names();
    let every = std::iter::once("theta").chain(Coord::ALL.iter().map(|c| c.name()));
    let errors = init
        .iter()
        .filter(|v| !state.iter().any(|s| v.name == s))
        .map(|v| {
            let name = v.name.to_string();
            let hint = if every.clone().any(|c| c == name) {
                format!(" ({name} is always 0 for this body)")
            } else {
                did_you_mean(&name, state.iter().copied())
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default()
            };
            syn::Error::new_spanned(
                &v.name,
                format!(
                    "`{name}` is not a coordinate of this body's state: {}{hint}",
                    state.join(", ")
                ),
            )
        });
    match crate::combine(errors) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// The rules on the parameter values (the model's, as a compiled body's
/// `validate` checks them, through the same programs) at the defaults, for
/// each rule whose parameters all have one.
fn check_defaults(body: &DerivedBody, parameters: &[RawParameter]) -> syn::Result<()> {
    let d = &body.derivation;
    let default = |name: &str| {
        parameters
            .iter()
            .find(|p| p.name == name)
            .and_then(|p| p.default.as_ref().map(|(v, _)| *v))
    };
    let mut errors = Vec::new();
    for rule in &d.model.rules {
        let sides: [(&str, &Poly); 2] = [("l", &rule.lhs), ("r", &rule.rhs)];
        let program = Program::functions(d, &sides);
        let Ok(tape) = Tape::compile(&program, &["l", "r"], &[], &default) else {
            continue; // a parameter without a default: checked when the body is built
        };
        let mut v = [0.0; 2];
        tape.eval(&[], &mut v);
        let holds = match rule.op {
            CmpOp::Lt => v[0] < v[1],
            CmpOp::Le => v[0] <= v[1],
            CmpOp::Gt => v[0] > v[1],
            CmpOp::Ge => v[0] >= v[1],
        };
        if holds {
            continue;
        }
        let subject = parameters.iter().find(|p| p.name == rule.subject.as_str());
        let message = match subject.and_then(|p| p.default.as_ref().map(|(v, _)| (p, *v))) {
            Some((p, value)) => format!(
                "the default {} = {value} breaks the rule {}",
                p.name, rule.text
            ),
            None => format!("the defaults break the rule {}", rule.text),
        };
        let at = subject.map(|p| match &p.default {
            Some((_, tokens)) => tokens.clone(),
            None => p.name.to_token_stream(),
        });
        errors.push(match at {
            Some(tokens) => syn::Error::new_spanned(tokens, message),
            None => syn::Error::new(Span::call_site(), message),
        });
    }
    match crate::combine(errors) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EGG: &str = "parameters = (m = 0.05 [kg], g = 9.81 [m/s^2], a = 0.02 [m], b = 0.03 [m], \
                       I1 = 1.3e-5 [kg m^2], I3 = 8e-6 [kg m^2], mu = 0.3 [s/m])\n\
                       shape = spheroid(a, b)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n";

    fn error(source: &str) -> Located {
        parse(source, "t.body", "t").unwrap_err().errors.remove(0)
    }

    #[test]
    fn egg_reads_with_units_and_defaults() {
        let egg = parse(EGG, "egg.body", "egg").unwrap();
        assert_eq!(egg.parameters.len(), 7);
        assert_eq!(egg.parameters[4].unit.as_deref(), Some("kg m^2"));
        assert_eq!(egg.parameters[1].default, Some(9.81));
    }

    #[test]
    fn comments_and_commas() {
        let text = "# the egg\nparameters = (m, g, // mass, gravity\n a, b, I1, I3, mu)\n\
                    shape = spheroid(a, b), inertia = axisymmetric(I1, I3) # two on a line\n\
                    friction = viscous(mu)";
        let egg = parse(text, "egg.body", "egg").unwrap();
        assert!(egg.parameters.iter().all(|p| p.default.is_none()));
    }

    #[test]
    fn two_entries_on_a_line_need_a_comma() {
        let e = error(
            "parameters = (m, g, R, I1, I3, mu)\nshape = sphere(R) inertia = axisymmetric(I1, I3)",
        );
        assert_eq!((e.line, e.column), (2, 19));
        assert!(
            e.message.contains("expected `,` or a line break"),
            "{}",
            e.message
        );
    }

    #[test]
    fn negative_mass_is_at_its_default() {
        let e = error(&EGG.replace("m = 0.05", "m = -0.05"));
        assert_eq!((e.line, e.column, e.width), (1, 19, 5));
        assert!(e.message.contains("m > 0"), "{}", e.message);
    }

    #[test]
    fn rendered_like_rustc() {
        let d = parse(
            "parameters = (m, g, R, I1, I3, mu)\nshape = sphere(r)\ninertia = axisymmetric(I1, I3), friction = viscous(mu)",
            "t.body",
            "t",
        )
        .unwrap_err();
        let text = d.to_string();
        assert!(
            text.contains(" --> t.body:2:16\n  |\n2 | shape = sphere(r)\n  |                ^\n"),
            "{text}"
        );
    }

    /// The egg (four lines) with `init` from line 5.
    fn egg_with(init: &str) -> String {
        format!("{EGG}{init}")
    }

    /// The first mistake's line, column, width and message.
    fn at(source: &str) -> (usize, usize, usize, String) {
        let e = error(source);
        (e.line, e.column, e.width, e.message)
    }

    const CYLINDER: &str = "parameters = (m = 0.1, g = 9.81, R = 0.02, alpha = 0.3, I = 1e-5, mu = 0.3)\n\
                            contact = R * (alpha * e3 - ez)\ninertia = planar(I)\nfriction = viscous(mu)\n\
                            motion = planar\nrequires = (alpha >= 0, alpha < 1)\n";

    #[test]
    fn egg_init_in_order_with_values_and_units() {
        let source = egg_with(
            "init = (\n    theta = 1.4 [rad], phi_dot = 80 [rad/s]\n    omega3 = 13.6 // spin\n)\n",
        );
        let egg = parse(&source, "egg.body", "egg").unwrap();
        let read: Vec<(&str, f64, Option<&str>)> = egg
            .initial
            .iter()
            .map(|v| (v.name.as_str(), v.value, v.unit.as_deref()))
            .collect();
        assert_eq!(
            read,
            [
                ("theta", 1.4, Some("rad")),
                ("phi_dot", 80.0, Some("rad/s")),
                ("omega3", 13.6, None)
            ]
        );
        assert_eq!(egg.initial_value("phi_dot"), Some(80.0));
        assert_eq!(egg.initial_value("nu_x"), None);
        assert_eq!(egg.parameters.len(), 7);
    }

    #[test]
    fn init_may_come_first_and_signs_and_exponents_read() {
        let source = format!("init = (theta = 1.5e-1, phi_dot = -8E1, nu_y = -0)\n{EGG}");
        let egg = parse(&source, "egg.body", "egg").unwrap();
        let values: Vec<f64> = egg.initial.iter().map(|v| v.value).collect();
        assert_eq!(values, [0.15, -80.0, 0.0]);
    }

    #[test]
    fn no_init_gives_an_empty_list() {
        assert!(parse(EGG, "egg.body", "egg").unwrap().initial.is_empty());
        assert!(parse(CYLINDER, "c.body", "c").unwrap().initial.is_empty());
    }

    /// Seeded: random subsets of the egg's coordinates in random orders, with
    /// random values written as `{:?}` or `{:e}`, each read back to the bit.
    #[test]
    fn seeded_values_read_back_exactly() {
        let mut seed: u64 = 0x5eed_1417;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            seed >> 33
        };
        let coords = ["theta", "theta_dot", "phi_dot", "omega3", "nu_x", "nu_y"];
        for _ in 0..200 {
            let mut names: Vec<&str> = coords.to_vec();
            for i in (1..names.len()).rev() {
                names.swap(i, next() as usize % (i + 1));
            }
            names.truncate(1 + next() as usize % coords.len());
            let mut text = String::from("init = (");
            let mut expected = Vec::new();
            for (k, name) in names.iter().enumerate() {
                let mantissa = (next() as f64 / (1u64 << 31) as f64) * 10.0;
                let exponent = next() as i32 % 13 - 6;
                let mut value = mantissa * 10f64.powi(exponent);
                if next() % 2 == 0 {
                    value = -value;
                }
                let written = if next() % 2 == 0 {
                    format!("{value:?}")
                } else {
                    format!("{value:e}")
                };
                let value: f64 = written.parse().unwrap();
                if k > 0 {
                    text.push_str(if next() % 2 == 0 { ", " } else { "\n  " });
                }
                text.push_str(&format!("{name} = {written}"));
                if next() % 3 == 0 {
                    text.push_str(" [rad/s]");
                }
                expected.push((name.to_string(), value.to_bits()));
            }
            text.push_str(")\n");
            let egg = parse(&egg_with(&text), "egg.body", "egg")
                .unwrap_or_else(|d| panic!("{text}\n{d}"));
            let read: Vec<(String, u64)> = egg
                .initial
                .iter()
                .map(|v| (v.name.clone(), v.value.to_bits()))
                .collect();
            assert_eq!(read, expected, "{text}");
        }
    }

    #[test]
    fn a_name_not_of_the_state_is_at_its_token() {
        let (line, column, width, message) = at(&egg_with("init = (theta = 1.4, psi = 2)"));
        assert_eq!((line, column, width), (5, 22, 3));
        assert_eq!(
            message,
            "`psi` is not a coordinate of this body's state: theta, theta_dot, phi_dot, omega3, nu_x, nu_y"
        );
        let (_, column, _, message) = at(&egg_with("init = (omega_3 = 2)"));
        assert_eq!(column, 9);
        assert!(message.ends_with("; did you mean `omega3`?"), "{message}");
    }

    #[test]
    fn every_name_not_of_the_state_is_reported() {
        let d = parse(&egg_with("init = (psi = 1,\n  chi = 2)"), "t.body", "t").unwrap_err();
        let at: Vec<(usize, usize)> = d.errors.iter().map(|e| (e.line, e.column)).collect();
        assert_eq!(at, [(5, 9), (6, 3)]);
    }

    #[test]
    fn a_planar_body_refuses_phi_dot() {
        let (line, column, width, message) =
            at(&format!("{CYLINDER}init = (theta = 0.5, phi_dot = 3)\n"));
        assert_eq!((line, column, width), (7, 22, 7));
        assert_eq!(
            message,
            "`phi_dot` is not a coordinate of this body's state: theta, theta_dot, nu_x (phi_dot is always 0 for this body)"
        );
        let cylinder = parse(
            &format!("{CYLINDER}init = (theta = 0.5, nu_x = -0.1)\n"),
            "c.body",
            "c",
        )
        .unwrap();
        assert_eq!(cylinder.initial_value("nu_x"), Some(-0.1));
        // as docs/body-files.md shows it
        let text = parse(
            &format!("{CYLINDER}init = (theta = 0.5, phi_dot = 3)\n"),
            "cylinder.body",
            "cylinder",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            text,
            "error: `phi_dot` is not a coordinate of this body's state: theta, theta_dot, nu_x (phi_dot is always 0 for this body)\n \
             --> cylinder.body:7:22\n  |\n7 | init = (theta = 0.5, phi_dot = 3)\n  |                      ^^^^^^^\n"
        );
    }

    #[test]
    fn a_name_given_twice() {
        let d = parse(
            &egg_with("init = (theta = 1.4, omega3 = 13.6, theta = 1.2)"),
            "t.body",
            "t",
        )
        .unwrap_err();
        let e = &d.errors[0];
        assert_eq!((e.line, e.column, e.width), (5, 37, 5));
        assert_eq!(e.message, "the initial value of `theta` is given twice");
        assert_eq!((d.errors[1].line, d.errors[1].column), (5, 9));
        assert_eq!(d.errors[1].message, "first given here");
    }

    #[test]
    fn a_value_not_finite() {
        let (line, column, width, message) = at(&egg_with("init = (omega3 = 1e999)"));
        assert_eq!((line, column, width), (5, 18, 5));
        assert_eq!(
            message,
            "the initial value of `omega3` is not a finite number"
        );
        let (_, column, width, _) = at(&egg_with("init = (omega3 = -1e999)"));
        assert_eq!((column, width), (18, 6));
    }

    #[test]
    fn a_value_missing() {
        for (init, line, column, width) in [
            ("init = (theta = , omega3 = 13.6)", 5, 9, 7),
            ("init = (theta, omega3 = 13.6)", 5, 9, 5),
            ("init = (omega3 = 13.6, theta)", 5, 24, 5),
            ("init = (theta =\n  omega3 = 13.6)", 5, 9, 7),
            ("init = (theta = )", 5, 9, 7),
        ] {
            let (l, c, w, message) = at(&egg_with(init));
            assert_eq!((l, c, w), (line, column, width), "{init}: {message}");
            assert!(
                message.starts_with("`theta` has no initial value: write `theta = number`"),
                "{init}: {message}"
            );
        }
    }

    #[test]
    fn a_value_not_a_number() {
        let (line, column, width, message) = at(&egg_with("init = (theta = pi)"));
        assert_eq!((line, column, width), (5, 17, 2));
        assert_eq!(
            message,
            "the initial value of `theta` is a number, such as 1.4, -80 or 1.5e2"
        );
        // a number as a default is written: no expressions
        let (_, column, _, message) = at(&egg_with("init = (theta = 1.4 * 2)"));
        assert_eq!(column, 21);
        assert!(
            message.contains("expected `,` or a line break"),
            "{message}"
        );
    }

    #[test]
    fn init_given_twice() {
        let d = parse(
            &egg_with("init = (theta = 1.4)\ninit = (omega3 = 2)\n"),
            "t.body",
            "t",
        )
        .unwrap_err();
        let e = &d.errors[0];
        assert_eq!((e.line, e.column, e.width), (6, 1, 4));
        assert_eq!(e.message, "`init` is given twice");
        assert_eq!((d.errors[1].line, d.errors[1].column), (5, 1));
    }

    #[test]
    fn init_empty_or_not_a_list() {
        let (line, column, width, message) = at(&egg_with("init = ()"));
        assert_eq!((line, column, width), (5, 8, 2));
        assert!(
            message.starts_with("`init` lists no coordinate"),
            "{message}"
        );
        let (line, column, _, message) = at(&egg_with("init = theta"));
        assert_eq!((line, column), (5, 8));
        assert!(
            message.starts_with("the initial state is a list in parentheses"),
            "{message}"
        );
    }

    #[test]
    fn init_rendered_like_rustc() {
        let text = parse(&egg_with("init = (psi = 1)"), "egg.body", "egg")
            .unwrap_err()
            .to_string();
        assert!(
            text.contains(" --> egg.body:5:9\n  |\n5 | init = (psi = 1)\n  |         ^^^\n"),
            "{text}"
        );
    }

    /// Descriptions at the limits derive on this thread (a test's: 2 MiB of
    /// stack), the attribute's way (no thread of its own): every pass over
    /// an expression at the limits fits in it.
    #[test]
    fn an_attribute_at_the_limits_derives_on_a_small_stack() {
        let fields: Vec<Ident> = ["m", "g", "a", "b", "I1", "I3", "mu"]
            .iter()
            .map(|f| Ident::new(f, Span::call_site()))
            .collect();
        let fields: Vec<&Ident> = fields.iter().collect();
        let derive = |text: &str| {
            let attrs = syn::Attribute::parse_outer
                .parse_str(text)
                .map_err(|e| e.to_string())?;
            let entries = crate::attr_entries(&attrs[0]).map_err(|e| e.to_string())?;
            crate::derive("Egg", &fields, &entries, &attrs[0]).map_err(|e| e.to_string())
        };
        let with_mass = |mass: &str| {
            format!(
                "#[body(shape = spheroid(a, b), inertia = axisymmetric(I1, I3), friction = viscous(mu), mass = {mass})]"
            )
        };
        let max = tt_symbolic::expr::MAX_DEPTH;
        // a sum as deep as allowed, inside parentheses as deep as allowed
        let parens = crate::limits::MAX_NESTING - 2;
        let sum = format!("m{}", " + 0*m".repeat(max / 2 - 1));
        let deep = format!("{}{sum}{}", "(".repeat(parens), ")".repeat(parens));
        assert!(derive(&with_mass(&deep)).is_ok());
        // a chain of products as deep as allowed
        let product = format!("m{}", " * 1".repeat(max));
        assert!(derive(&with_mass(&product)).is_ok());
        // one level more: refused with the sentence
        let e = derive(&with_mass(&format!("m{}", " * 1".repeat(max + 1)))).unwrap_err();
        assert!(e.contains("nested too deeply"), "{e}");
    }

    /// `init` and `parameters` reach the derivation only from `#[body(...)]`,
    /// which refuses them at their key.
    #[test]
    fn the_attribute_refuses_init_and_parameters() {
        let fields: Vec<Ident> = ["m", "g", "a", "b", "I1", "I3", "mu"]
            .iter()
            .map(|f| Ident::new(f, Span::call_site()))
            .collect();
        let fields: Vec<&Ident> = fields.iter().collect();
        let derive = |text: &str| {
            let attrs = syn::Attribute::parse_outer.parse_str(text).unwrap();
            let entries = crate::attr_entries(&attrs[0]).unwrap();
            crate::derive("Egg", &fields, &entries, &attrs[0])
        };
        let entries =
            "shape = spheroid(a, b), inertia = axisymmetric(I1, I3), friction = viscous(mu)";
        assert!(derive(&format!("#[body({entries})]")).is_ok());
        // proc-macro2's columns count from 0: `#[body(` is 7 characters
        let e = derive(&format!("#[body({entries}, init = (theta = 1.4,))]")).unwrap_err();
        assert_eq!(e.span().start().column, 7 + entries.len() + 2);
        assert_eq!(e.span().end().column, 7 + entries.len() + 6);
        assert!(
            e.to_string().starts_with(
                "`init` belongs to body files (docs/body-files.md), not to #[body(...)]"
            ),
            "{e}"
        );
        let e = derive(&format!("#[body(parameters = (m,), {entries})]")).unwrap_err();
        assert_eq!(e.span().start().column, 7);
        assert!(
            e.to_string()
                .starts_with("`parameters` belongs to body files"),
            "{e}"
        );
    }

    /// The example files of the repository read, with their initial states.
    #[test]
    fn the_example_files_declare_their_initial_states() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/bodies");
        let initial = |file: &str| -> Vec<(String, f64)> {
            read(&dir.join(file))
                .unwrap_or_else(|d| panic!("{d}"))
                .initial
                .into_iter()
                .map(|v| (v.name, v.value))
                .collect()
        };
        let named = |list: &[(&str, f64)]| -> Vec<(String, f64)> {
            list.iter().map(|(n, v)| (n.to_string(), *v)).collect()
        };
        assert_eq!(
            initial("egg.body"),
            named(&[("theta", 1.4), ("phi_dot", 80.0), ("omega3", 13.6)])
        );
        // no initial state of its own: its comments give none
        assert_eq!(initial("coulomb-top.body"), named(&[]));
    }
}
