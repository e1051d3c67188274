//! Rust expression syntax to the engine's expressions, with a table from the
//! engine's locations back to the user's tokens.

use proc_macro2::TokenStream;
use quote::ToTokens;
use tt_symbolic::Loc;
use tt_symbolic::expr::{BinOp, CmpOp, Expr, ExprKind, MAX_DEPTH, parse_decimal, too_deep_message};

/// The tokens each engine location stands for: the syntax they come from,
/// written out as tokens only for a message (a location per node, so that
/// recording them is linear in the size of the description).
#[derive(Default)]
pub struct Locations<'a> {
    tokens: Vec<&'a dyn ToTokens>,
}

impl<'a> Locations<'a> {
    /// A new location for `t`.
    pub fn add(&mut self, t: &'a dyn ToTokens) -> Loc {
        self.tokens.push(t);
        (self.tokens.len() - 1) as Loc
    }

    /// The tokens at `loc`.
    pub fn tokens(&self, loc: Loc) -> Option<TokenStream> {
        self.tokens.get(loc as usize).map(|t| t.to_token_stream())
    }
}

fn bad_number(e: &dyn ToTokens) -> syn::Error {
    syn::Error::new_spanned(
        e,
        "this number cannot be read exactly: write it in decimal, with an exponent between e-1000 and e1000",
    )
}

fn unsupported(e: &dyn ToTokens, what: &str) -> syn::Error {
    syn::Error::new_spanned(
        e,
        format!(
            "{what} is not part of the description language: use numbers, fields, e1, e2, e3, ez, x, y, theta, \
             + - * /, .powi(n), sqrt(x) or x.sqrt(), sin(theta), cos(theta), dot(u, v), cross(u, v)"
        ),
    )
}

/// Converts a Rust expression; one deeper than
/// [`tt_symbolic::expr::MAX_DEPTH`] is refused at the level past the limit.
pub fn expr<'a>(e: &'a syn::Expr, locs: &mut Locations<'a>) -> syn::Result<Expr> {
    convert(e, locs, 0)
}

fn convert<'a>(e: &'a syn::Expr, locs: &mut Locations<'a>, depth: usize) -> syn::Result<Expr> {
    // parentheses and invisible groups add no level (the engine drops them)
    let level = depth + usize::from(!matches!(e, syn::Expr::Paren(_) | syn::Expr::Group(_)));
    if level > MAX_DEPTH + 1 {
        // the node itself, not all it contains: its tokens may be a long chain
        let at = match e {
            syn::Expr::Binary(b) => b.op.to_token_stream(),
            syn::Expr::MethodCall(m) => m.method.to_token_stream(),
            _ => e.to_token_stream().into_iter().take(1).collect(),
        };
        return Err(syn::Error::new_spanned(at, too_deep_message()));
    }
    let expr = |e: &'a syn::Expr, locs: &mut Locations<'a>| convert(e, locs, level);
    let loc = locs.add(e);
    let kind = match e {
        syn::Expr::Lit(l) => match &l.lit {
            syn::Lit::Int(i) => {
                ExprKind::Number(parse_decimal(i.base10_digits()).ok_or_else(|| bad_number(e))?)
            }
            syn::Lit::Float(f) => {
                ExprKind::Number(parse_decimal(f.base10_digits()).ok_or_else(|| bad_number(e))?)
            }
            _ => return Err(unsupported(e, "a non-numeric literal")),
        },
        syn::Expr::Path(p) => match p.path.get_ident() {
            Some(id) if p.qself.is_none() => ExprKind::Symbol(id.to_string()),
            _ => return Err(unsupported(e, "a path")),
        },
        syn::Expr::Paren(p) if matches!(*p.expr, syn::Expr::Assign(_)) => {
            ExprKind::List(vec![expr(&p.expr, locs)?])
        }
        syn::Expr::Paren(p) => return expr(&p.expr, locs),
        syn::Expr::Tuple(t) => ExprKind::List(
            t.elems
                .iter()
                .map(|a| expr(a, locs))
                .collect::<syn::Result<Vec<_>>>()?,
        ),
        syn::Expr::Group(g) => return expr(&g.expr, locs),
        syn::Expr::Unary(u) => match u.op {
            syn::UnOp::Neg(_) => ExprKind::Neg(Box::new(expr(&u.expr, locs)?)),
            _ => return Err(unsupported(e, "this operator")),
        },
        syn::Expr::Binary(b) => {
            let op = match b.op {
                syn::BinOp::Add(_) => BinOp::Add,
                syn::BinOp::Sub(_) => BinOp::Sub,
                syn::BinOp::Mul(_) => BinOp::Mul,
                syn::BinOp::Div(_) => BinOp::Div,
                syn::BinOp::Lt(_) | syn::BinOp::Le(_) | syn::BinOp::Gt(_) | syn::BinOp::Ge(_) => {
                    let op = match b.op {
                        syn::BinOp::Lt(_) => CmpOp::Lt,
                        syn::BinOp::Le(_) => CmpOp::Le,
                        syn::BinOp::Gt(_) => CmpOp::Gt,
                        _ => CmpOp::Ge,
                    };
                    return Ok(Expr::new(
                        ExprKind::Compare(
                            op,
                            Box::new(expr(&b.left, locs)?),
                            Box::new(expr(&b.right, locs)?),
                        ),
                        loc,
                    ));
                }
                syn::BinOp::BitXor(_) => {
                    return Err(syn::Error::new_spanned(
                        b.op,
                        "`^` is exclusive or in Rust and binds more loosely than `*`: write a power as R.powi(2)",
                    ));
                }
                _ => return Err(unsupported(&b.op, "this operator")),
            };
            ExprKind::Binary(
                op,
                Box::new(expr(&b.left, locs)?),
                Box::new(expr(&b.right, locs)?),
            )
        }
        syn::Expr::Call(c) => {
            let name = match &*c.func {
                syn::Expr::Path(p) if p.qself.is_none() => {
                    p.path.get_ident().map(|i| i.to_string())
                }
                _ => None,
            }
            .ok_or_else(|| unsupported(&c.func, "this function"))?;
            let args = c
                .args
                .iter()
                .map(|a| expr(a, locs))
                .collect::<syn::Result<Vec<_>>>()?;
            ExprKind::Call(name, args)
        }
        syn::Expr::MethodCall(m) => {
            let receiver = expr(&m.receiver, locs)?;
            let method = m.method.to_string();
            let mut args = m
                .args
                .iter()
                .map(|a| expr(a, locs))
                .collect::<syn::Result<Vec<_>>>()?;
            match method.as_str() {
                "powi" if args.len() == 1 => {
                    ExprKind::Binary(BinOp::Pow, Box::new(receiver), Box::new(args.remove(0)))
                }
                "sin" | "cos" | "sqrt" if args.is_empty() => ExprKind::Call(method, vec![receiver]),
                "dot" | "cross" if args.len() == 1 => {
                    ExprKind::Call(method, vec![receiver, args.remove(0)])
                }
                _ => {
                    return Err(unsupported(
                        &m.method,
                        &format!("the method `{method}` with these arguments"),
                    ));
                }
            }
        }
        syn::Expr::Assign(a) => {
            let key = match &*a.left {
                syn::Expr::Path(p) => p.path.get_ident().map(|i| i.to_string()),
                _ => None,
            }
            .ok_or_else(|| unsupported(&a.left, "this option name"))?;
            ExprKind::Named(key, Box::new(expr(&a.right, locs)?))
        }
        other => return Err(unsupported(other, "this expression")),
    };
    Ok(Expr::new(kind, loc))
}
