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
//! ```
//!
//! - Entries are `key = value`, separated by commas or by line breaks (an
//!   entry may span several lines inside parentheses); the keys and values
//!   are those of `#[body(...)]` (docs/description.md).
//! - `parameters = (...)` lists the body's parameters, the fields of a
//!   derived struct: each a name, optionally `= number` (its default) and
//!   `[unit]` (shown by `tt describe`, never converted: values are SI),
//!   separated by commas or line breaks.
//! - Comments run from `#` or `//` to the end of the line; `/* ... */` too.
//!
//! Every mistake is reported as rustc reports one in `#[body(...)]`: the
//! message, `path:line:column`, the line and a caret under the token
//! ([`Diagnostic`]). Besides the macro's checks (one code path:
//! [`crate::derive`]), the defaults are checked against the rules on the
//! parameter values (`m > 0`, `I3 <= 2*I1`, the description's `requires`), as
//! `validate` checks a compiled body's values.

use crate::entry::AttrEntry;
use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use quote::ToTokens;
use std::fmt;
use std::path::Path;
use std::str::FromStr;
use syn::parse::{ParseStream, Parser};
use syn::{Ident, Token};
use tt_symbolic::dag::Program;
use tt_symbolic::expr::CmpOp;
use tt_symbolic::tape::Tape;
use tt_symbolic::{DerivedBody, Poly};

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

/// A body read from a file and derived.
#[derive(Debug, Clone)]
pub struct BodyFile {
    /// The body's name (the file's stem).
    pub name: String,
    /// The parameters, in the file's order.
    pub parameters: Vec<Parameter>,
    /// The derived body.
    pub body: DerivedBody,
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
            writeln!(f, "{number} | {text}")?;
            // tabs stay tabs under the line, so that the caret lines up
            let lead: String = text
                .chars()
                .take(e.column - 1)
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            writeln!(f, "{pad} | {lead}{}", "^".repeat(e.width))?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}

/// Reads and derives the body file at `path` (its name: the file's stem).
pub fn read(path: &Path) -> Result<BodyFile, Diagnostic> {
    let shown = path.display().to_string();
    let source = std::fs::read_to_string(path)
        .map_err(|e| Diagnostic::whole(&shown, format!("cannot read the body file: {e}")))?;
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
        let minus: Option<Token![-]> = input.parse()?;
        let not_a_number = |span: Span| {
            syn::Error::new(
                span,
                format!("the default of `{name}` is a number, such as 0.02 or 1.1e-5"),
            )
        };
        let lit: syn::Lit = input.parse().map_err(|e| not_a_number(e.span()))?;
        let mut tokens = minus.to_token_stream();
        lit.to_tokens(&mut tokens);
        let number = literal(&lit)
            .map(|x| if minus.is_some() { -x } else { x })
            .ok_or_else(|| not_a_number(lit.span()))?;
        if !number.is_finite() {
            return Err(syn::Error::new_spanned(
                &tokens,
                format!("the default of `{name}` is not a finite number"),
            ));
        }
        last = end_line(tokens.clone());
        default = Some((number, tokens));
    }
    let mut unit = None;
    if input.peek(syn::token::Bracket) {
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
        unit = Some(text);
        last = bracket.span.close().end().line;
    }
    Ok(RawParameter {
        name,
        default,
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
    entries: Vec<AttrEntry>,
}

fn file(input: ParseStream<'_>) -> syn::Result<Raw> {
    let mut raw = Raw {
        parameters: None,
        entries: Vec::new(),
    };
    while !input.is_empty() {
        let last;
        if input.peek(Ident) && input.fork().parse::<Ident>()? == "parameters" {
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
    let fail = |e: syn::Error| Diagnostic::new(path, source, e);
    let tokens = TokenStream::from_str(&strip_comments(source)).map_err(|e| {
        fail(syn::Error::new(
            e.span(),
            format!("this is not a token of the description language: {e}"),
        ))
    })?;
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
    if let Some(e) = crate::combine(errors) {
        return Err(fail(e));
    }
    let names: Vec<&Ident> = parameters.iter().map(|p| &p.name).collect();
    let body = crate::derive(name, &names, &raw.entries, &tokens).map_err(fail)?;
    check_defaults(&body, parameters).map_err(fail)?;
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
        body,
    })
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
}
