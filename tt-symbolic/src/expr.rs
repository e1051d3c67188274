//! The expression syntax of descriptions: an AST with locations, a text
//! parser and a printer whose output the parser reads back.

use crate::error::{Error, Loc};
use crate::poly::{Coeff, int};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::fmt;

/// How deep an expression may be: operations inside one another, each term
/// of a sum and each factor of a product counting one level (`a + b + c` is
/// two deep, `((a))` one). Every pass over an expression recurses through
/// its levels, so a deeper one is refused where it is read, with a sentence,
/// rather than overflow the stack; descriptions are a few levels deep.
pub const MAX_DEPTH: usize = 256;

/// The depth of `e`, counted as [`MAX_DEPTH`] counts it (a lone number or
/// symbol is depth 0); computed without recursion.
///
/// ```
/// use tt_symbolic::Expr;
/// use tt_symbolic::expr::depth;
/// assert_eq!(depth(&Expr::parse("a").unwrap()), 0);
/// assert_eq!(depth(&Expr::parse("a + b + c").unwrap()), 2);
/// assert_eq!(depth(&Expr::parse("sqrt(1 + a*b)").unwrap()), 3);
/// ```
pub fn depth(e: &Expr) -> usize {
    let mut deepest = 0;
    let mut stack = vec![(e, 0usize)];
    while let Some((e, d)) = stack.pop() {
        deepest = deepest.max(d);
        match &e.kind {
            ExprKind::Number(_) | ExprKind::Symbol(_) => {}
            ExprKind::Neg(a) | ExprKind::Named(_, a) => stack.push((a, d + 1)),
            ExprKind::Binary(_, a, b) | ExprKind::Compare(_, a, b) => {
                stack.push((a, d + 1));
                stack.push((b, d + 1));
            }
            ExprKind::Call(_, args) | ExprKind::List(args) => {
                stack.extend(args.iter().map(|a| (a, d + 1)));
            }
        }
    }
    deepest
}

/// The error for an expression deeper than [`MAX_DEPTH`], at `loc`.
pub fn too_deep(loc: Loc) -> Error {
    Error::at(loc, too_deep_message())
}

/// The sentence of [`too_deep`].
pub fn too_deep_message() -> String {
    format!(
        "this expression is nested too deeply: more than {MAX_DEPTH} operations inside one another \
         (each call, sign and power, each term of a sum and each factor of a product counts one); \
         descriptions are a few levels deep: split it into parts"
    )
}

/// A binary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^` (the macro also accepts `.powi(n)`)
    Pow,
}

/// A comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CmpOp {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl CmpOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
        }
    }

    /// Whether `lhs op rhs` holds.
    pub fn holds(self, lhs: f64, rhs: f64) -> bool {
        match self {
            CmpOp::Lt => lhs < rhs,
            CmpOp::Le => lhs <= rhs,
            CmpOp::Gt => lhs > rhs,
            CmpOp::Ge => lhs >= rhs,
        }
    }
}

/// An expression node with the location it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    /// What the node is.
    pub kind: ExprKind,
    /// Where it is in the description.
    pub loc: Loc,
}

/// The kinds of expression nodes.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// An exact number (decimal literals are read exactly: `0.3` is 3/10).
    Number(Coeff),
    /// A name: a parameter, a frame vector, `theta`, or a keyword.
    Symbol(String),
    /// `-e`
    Neg(Box<Expr>),
    /// `a op b`
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `f(args)`
    Call(String, Vec<Expr>),
    /// `key = value` inside a call's arguments, as in `coulomb(mu_c, smooth = eps)`.
    Named(String, Box<Expr>),
    /// `(a = ..., b = ...)`: a list of named entries, as in `quantities = (...)`.
    List(Vec<Expr>),
    /// `a < b`, `a <= b`, `a > b`, `a >= b`: a rule on the parameters, as in `requires = (...)`.
    Compare(CmpOp, Box<Expr>, Box<Expr>),
}

impl Expr {
    /// A node.
    pub fn new(kind: ExprKind, loc: Loc) -> Expr {
        Expr { kind, loc }
    }

    /// A symbol node.
    pub fn symbol(name: &str, loc: Loc) -> Expr {
        Expr::new(ExprKind::Symbol(name.to_string()), loc)
    }

    /// Parses an expression from text; locations are byte offsets.
    ///
    /// ```
    /// use tt_symbolic::Expr;
    /// let e = Expr::parse("R*(alpha*e3 - ez)").unwrap();
    /// assert_eq!(e.to_string(), "R*(alpha*e3 - ez)");
    /// ```
    pub fn parse(text: &str) -> Result<Expr, Error> {
        let mut p = Parser::new(text)?;
        let e = p.expr()?;
        p.expect_end()?;
        if depth(&e) > MAX_DEPTH {
            return Err(too_deep(e.loc));
        }
        Ok(e)
    }

    /// The symbol's name, if this is a symbol.
    pub fn as_symbol(&self) -> Option<&str> {
        match &self.kind {
            ExprKind::Symbol(s) => Some(s),
            _ => None,
        }
    }

    fn precedence(&self) -> u8 {
        match &self.kind {
            ExprKind::Binary(BinOp::Add | BinOp::Sub, ..) => 1,
            ExprKind::Binary(BinOp::Mul | BinOp::Div, ..) => 2,
            ExprKind::Neg(_) => 3,
            ExprKind::Binary(BinOp::Pow, ..) => 4,
            ExprKind::Number(n) if n.is_negative() || !n.is_integer() => 2,
            _ => 5,
        }
    }
}

fn write_operand(f: &mut fmt::Formatter<'_>, e: &Expr, min: u8) -> fmt::Result {
    if e.precedence() < min {
        write!(f, "({e})")
    } else {
        write!(f, "{e}")
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            ExprKind::Number(n) => {
                if n.is_integer() {
                    write!(f, "{}", n.numer())
                } else {
                    write!(f, "{}/{}", n.numer(), n.denom())
                }
            }
            ExprKind::Symbol(s) => f.write_str(s),
            ExprKind::Neg(e) => {
                f.write_str("-")?;
                write_operand(f, e, 3)
            }
            ExprKind::Binary(op, a, b) => {
                let (sym, p) = match op {
                    BinOp::Add => (" + ", 1),
                    BinOp::Sub => (" - ", 1),
                    BinOp::Mul => ("*", 2),
                    BinOp::Div => ("/", 2),
                    BinOp::Pow => ("^", 4),
                };
                write_operand(f, a, if *op == BinOp::Pow { 5 } else { p })?;
                f.write_str(sym)?;
                // right operands of -, / and ^ bind tighter
                let right_min = match op {
                    BinOp::Add | BinOp::Mul => p,
                    _ => p + 1,
                };
                write_operand(f, b, right_min)
            }
            ExprKind::Call(name, args) => {
                write!(f, "{name}(")?;
                for (i, a) in args.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{a}")?;
                }
                f.write_str(")")
            }
            ExprKind::Named(k, v) => write!(f, "{k} = {v}"),
            ExprKind::Compare(op, a, b) => write!(f, "{a} {} {b}", op.symbol()),
            ExprKind::List(items) => {
                f.write_str("(")?;
                for (i, a) in items.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{a}")?;
                }
                f.write_str(")")
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Num(Coeff),
    Op(char),
}

struct Parser {
    toks: Vec<(Tok, Loc)>,
    pos: usize,
    end: Loc,
    /// How many `unary` calls are running (parentheses, signs, powers).
    nesting: usize,
}

/// Reads a decimal literal such as `12`, `0.3` or `2.5e-3` exactly; `None`
/// if it is not one, or if its exponent is beyond e+-1000.
pub fn parse_decimal(text: &str) -> Option<Coeff> {
    // far beyond the range of f64: refuse `1e-2147483648` or `1e999999999`
    // rather than overflow or compute a power of ten with billions of digits
    const MAX_EXPONENT: u32 = 1000;
    let (mantissa, exp) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
        None => (text, 0),
    };
    let (int_part, frac_part) = match mantissa.find('.') {
        Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return None;
    }
    let digits = format!("{int_part}{frac_part}");
    if !digits.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    let n: BigInt = digits.parse().ok()?;
    if exp.unsigned_abs() > MAX_EXPONENT {
        return None;
    }
    let scale = i32::try_from(frac_part.len())
        .ok()
        .and_then(|f| exp.checked_sub(f))?;
    let ten = BigInt::from(10);
    let value = if scale >= 0 {
        BigRational::from_integer(n * num_traits::pow(ten, scale.unsigned_abs() as usize))
    } else {
        BigRational::new(n, num_traits::pow(ten, scale.unsigned_abs() as usize))
    };
    Some(value)
}

impl Parser {
    fn new(text: &str) -> Result<Parser, Error> {
        let bytes = text.as_bytes();
        let mut toks = Vec::new();
        let mut i = 0;
        while i < bytes.len() {
            let ch = bytes[i] as char;
            let loc = i as Loc;
            if ch.is_ascii_whitespace() {
                i += 1;
            } else if ch.is_ascii_alphabetic() || ch == '_' {
                let start = i;
                while i < bytes.len()
                    && ((bytes[i] as char).is_ascii_alphanumeric() || bytes[i] == b'_')
                {
                    i += 1;
                }
                toks.push((Tok::Ident(text[start..i].to_string()), loc));
            } else if ch.is_ascii_digit() || ch == '.' {
                let start = i;
                while i < bytes.len() && ((bytes[i] as char).is_ascii_digit() || bytes[i] == b'.') {
                    i += 1;
                }
                if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
                    let mut j = i + 1;
                    if j < bytes.len() && (bytes[j] == b'-' || bytes[j] == b'+') {
                        j += 1;
                    }
                    if j < bytes.len() && bytes[j].is_ascii_digit() {
                        i = j;
                        while i < bytes.len() && bytes[i].is_ascii_digit() {
                            i += 1;
                        }
                    }
                }
                let lit = &text[start..i];
                let n = parse_decimal(lit)
                    .ok_or_else(|| Error::at(loc, format!("`{lit}` is not a number")))?;
                toks.push((Tok::Num(n), loc));
            } else if (ch == '<' || ch == '>') && bytes.get(i + 1) == Some(&b'=') {
                // `<=` and `>=` as one token each
                toks.push((Tok::Op(if ch == '<' { '≤' } else { '≥' }), loc));
                i += 2;
            } else if "+-*/^(),=<>".contains(ch) {
                toks.push((Tok::Op(ch), loc));
                i += 1;
            } else {
                let c = text[i..].chars().next().unwrap_or('?');
                return Err(Error::at(loc, format!("unexpected character `{c}`")));
            }
        }
        Ok(Parser {
            toks,
            pos: 0,
            end: text.len() as Loc,
            nesting: 0,
        })
    }

    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|(t, _)| t)
    }

    fn loc(&self) -> Loc {
        self.toks.get(self.pos).map(|(_, l)| *l).unwrap_or(self.end)
    }

    fn eat(&mut self, op: char) -> bool {
        if self.peek() == Some(&Tok::Op(op)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expect_end(&self) -> Result<(), Error> {
        if self.pos < self.toks.len() {
            Err(Error::at(
                self.loc(),
                "unexpected text after the expression",
            ))
        } else {
            Ok(())
        }
    }

    fn expr(&mut self) -> Result<Expr, Error> {
        let mut lhs = self.term()?;
        let mut terms = 1;
        loop {
            let loc = self.loc();
            let op = if self.eat('+') {
                BinOp::Add
            } else if self.eat('-') {
                BinOp::Sub
            } else {
                return Ok(lhs);
            };
            terms += 1;
            if terms > MAX_DEPTH + 1 {
                // a long chain is as deep as it is long: refuse it before building it
                return Err(too_deep(loc));
            }
            let rhs = self.term()?;
            lhs = Expr::new(ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), loc);
        }
    }

    fn term(&mut self) -> Result<Expr, Error> {
        let mut lhs = self.unary()?;
        let mut factors = 1;
        loop {
            let loc = self.loc();
            let op = if self.eat('*') {
                BinOp::Mul
            } else if self.eat('/') {
                BinOp::Div
            } else {
                return Ok(lhs);
            };
            factors += 1;
            if factors > MAX_DEPTH + 1 {
                // a long chain is as deep as it is long: refuse it before building it
                return Err(too_deep(loc));
            }
            let rhs = self.unary()?;
            lhs = Expr::new(ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), loc);
        }
    }

    fn unary(&mut self) -> Result<Expr, Error> {
        // every nested level of the recursive descent passes here
        if self.nesting >= MAX_DEPTH {
            return Err(too_deep(self.loc()));
        }
        self.nesting += 1;
        let e = self.unary_inner();
        self.nesting -= 1;
        e
    }

    fn unary_inner(&mut self) -> Result<Expr, Error> {
        let loc = self.loc();
        if self.eat('-') {
            let e = self.unary()?;
            return Ok(Expr::new(ExprKind::Neg(Box::new(e)), loc));
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr, Error> {
        let base = self.atom()?;
        let loc = self.loc();
        if self.eat('^') {
            let exp = self.unary()?;
            return Ok(Expr::new(
                ExprKind::Binary(BinOp::Pow, Box::new(base), Box::new(exp)),
                loc,
            ));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Expr, Error> {
        let loc = self.loc();
        match self.toks.get(self.pos).cloned() {
            Some((Tok::Num(n), _)) => {
                self.pos += 1;
                Ok(Expr::new(ExprKind::Number(n), loc))
            }
            Some((Tok::Ident(name), _)) => {
                self.pos += 1;
                if self.eat('(') {
                    let mut args = Vec::new();
                    if !self.eat(')') {
                        loop {
                            args.push(self.argument()?);
                            if self.eat(')') {
                                break;
                            }
                            if !self.eat(',') {
                                return Err(Error::at(self.loc(), "expected `,` or `)`"));
                            }
                        }
                    }
                    Ok(Expr::new(ExprKind::Call(name, args), loc))
                } else {
                    Ok(Expr::new(ExprKind::Symbol(name), loc))
                }
            }
            Some((Tok::Op('('), _)) => {
                self.pos += 1;
                let first = self.argument()?;
                if matches!(first.kind, ExprKind::Named(..)) || self.peek() == Some(&Tok::Op(',')) {
                    // a list of entries
                    let mut items = vec![first];
                    while self.eat(',') {
                        if self.peek() == Some(&Tok::Op(')')) {
                            break;
                        }
                        items.push(self.argument()?);
                    }
                    if !self.eat(')') {
                        return Err(Error::at(self.loc(), "expected `)`"));
                    }
                    return Ok(Expr::new(ExprKind::List(items), loc));
                }
                if !self.eat(')') {
                    return Err(Error::at(self.loc(), "expected `)`"));
                }
                Ok(first)
            }
            _ => Err(Error::at(loc, "expected a number, a name or `(`")),
        }
    }

    fn argument(&mut self) -> Result<Expr, Error> {
        if let (Some((Tok::Ident(k), loc)), Some((Tok::Op('='), _))) = (
            self.toks.get(self.pos).cloned(),
            self.toks.get(self.pos + 1),
        ) {
            self.pos += 2;
            let v = self.expr()?;
            return Ok(Expr::new(ExprKind::Named(k, Box::new(v)), loc));
        }
        let lhs = self.expr()?;
        let loc = self.loc();
        let op = match self.peek() {
            Some(Tok::Op('<')) => CmpOp::Lt,
            Some(Tok::Op('≤')) => CmpOp::Le,
            Some(Tok::Op('>')) => CmpOp::Gt,
            Some(Tok::Op('≥')) => CmpOp::Ge,
            _ => return Ok(lhs),
        };
        self.pos += 1;
        let rhs = self.expr()?;
        Ok(Expr::new(
            ExprKind::Compare(op, Box::new(lhs), Box::new(rhs)),
            loc,
        ))
    }
}

/// The number `n` as an expression node.
pub fn number(n: i64, loc: Loc) -> Expr {
    Expr::new(ExprKind::Number(int(n)), loc)
}

/// Whether a number is zero.
pub fn is_zero(c: &Coeff) -> bool {
    c.is_zero()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_keeps_structure() {
        for text in [
            "R*(alpha*e3 - ez)",
            "-l*e3",
            "a - (b - c)",
            "a/(b*c)",
            "2/5*m*R^2",
            "viscous(mu) + coulomb(mu_c, smooth = eps)",
            "-(a + b)",
        ] {
            let e = Expr::parse(text).expect(text);
            let printed = e.to_string();
            assert_eq!(Expr::parse(&printed).expect(&printed).to_string(), printed);
            assert_eq!(printed, text);
        }
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(
            parse_decimal("0.3"),
            Some(BigRational::new(3.into(), 10.into()))
        );
        assert_eq!(
            parse_decimal("2.5e-3"),
            Some(BigRational::new(1.into(), 400.into()))
        );
        assert_eq!(parse_decimal("12"), Some(int(12)));
        assert_eq!(parse_decimal("1e2"), Some(int(100)));
    }

    #[test]
    fn deep_and_long_expressions_are_refused_without_recursing_per_level() {
        // at the limit: read; one more level: refused at a location, no overflow
        let chain = |n: usize, op: &str| format!("a{}", format!(" {op} a").repeat(n));
        for op in ["+", "-", "*", "/"] {
            assert_eq!(
                depth(&Expr::parse(&chain(MAX_DEPTH, op)).unwrap()),
                MAX_DEPTH
            );
            let e = Expr::parse(&chain(MAX_DEPTH + 1, op)).unwrap_err();
            assert!(e.message.contains("nested too deeply"), "{e}");
            // 10^5 terms: refused at the first term past the limit
            let e = Expr::parse(&chain(100_000, op)).unwrap_err();
            assert_eq!(e.loc, Some((2 + 4 * MAX_DEPTH) as Loc), "{op}");
        }
        let nested = |n: usize| format!("{}a{}", "(".repeat(n), ")".repeat(n));
        assert!(Expr::parse(&nested(MAX_DEPTH - 1)).is_ok());
        for n in [MAX_DEPTH + 1, 100_000] {
            let e = Expr::parse(&nested(n)).unwrap_err();
            assert!(e.message.contains("nested too deeply"), "{e}");
        }
        let e = Expr::parse(&format!("{}a", "-".repeat(100_000))).unwrap_err();
        assert!(e.message.contains("nested too deeply"), "{e}");
    }

    #[test]
    fn parse_errors_have_locations() {
        let e = Expr::parse("R*(alpha").unwrap_err();
        assert_eq!(e.loc, Some(8));
        let e = Expr::parse("R $ 2").unwrap_err();
        assert_eq!(e.loc, Some(2));
    }
}
