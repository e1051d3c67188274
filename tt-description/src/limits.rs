//! The sizes a description may have, checked on its tokens before anything
//! parses them, so that no description can overflow the stack or exhaust
//! the memory of the reader (docs/body-files.md, "Limits"):
//!
//! - [`MAX_FILE_BYTES`]: a body file is at most 1 MiB (descriptions are a
//!   few KB of text);
//! - [`MAX_TOKENS`]: at most 16384 tokens (the built-in bodies have fewer
//!   than 300);
//! - [`MAX_NESTING`]: parentheses (and brackets, braces) at most 64 deep;
//! - [`MAX_OPERATOR_RUN`]: at most 16 operator characters in a row (`- - - x`
//!   nests like parentheses);
//! - and, once parsed, an expression at most
//!   [`tt_symbolic::expr::MAX_DEPTH`] levels deep ([`crate::convert`]).
//!
//! Each is reported at the first token past it, as any mistake is. The
//! checks walk the tokens without recursion.
//!
//! ```
//! use std::str::FromStr;
//! let deep = format!("shape = sphere({}R{})", "(".repeat(100), ")".repeat(100));
//! let tokens = proc_macro2::TokenStream::from_str(&deep).unwrap();
//! let e = tt_description::limits::check_tokens(tokens).unwrap_err();
//! assert!(e.to_string().contains("more than 64 parentheses deep"), "{e}");
//! ```

use proc_macro2::{TokenStream, TokenTree};

/// The largest body file read, in bytes: 1 MiB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The most tokens a description may have.
pub const MAX_TOKENS: usize = 16_384;

/// The deepest nesting of parentheses, brackets and braces.
pub const MAX_NESTING: usize = 64;

/// The most operator characters in a row (`- - -`, `!!!`).
pub const MAX_OPERATOR_RUN: usize = 16;

/// Checks `tokens` against [`MAX_TOKENS`], [`MAX_NESTING`] and
/// [`MAX_OPERATOR_RUN`], without recursion; the error is at the first token
/// past the limit.
pub fn check_tokens(tokens: TokenStream) -> syn::Result<()> {
    let mut count = 0usize;
    let mut stack = vec![tokens.into_iter()];
    let mut run = 0usize;
    while let Some(top) = stack.last_mut() {
        let Some(token) = top.next() else {
            stack.pop();
            run = 0;
            continue;
        };
        count += 1;
        if count > MAX_TOKENS {
            return Err(syn::Error::new(
                token.span(),
                format!(
                    "the description is too long: more than {MAX_TOKENS} tokens (names, numbers, \
                     operators); a body's description is a few hundred: write long expressions \
                     in fewer terms"
                ),
            ));
        }
        match token {
            TokenTree::Group(g) => {
                run = 0;
                if stack.len() > MAX_NESTING {
                    return Err(syn::Error::new(
                        g.span_open(),
                        format!(
                            "the description is nested too deeply: more than {MAX_NESTING} \
                             parentheses deep; descriptions are a few levels deep: split the \
                             expression into parts"
                        ),
                    ));
                }
                stack.push(g.stream().into_iter());
            }
            TokenTree::Punct(p) => {
                run += 1;
                if run > MAX_OPERATOR_RUN {
                    return Err(syn::Error::new(
                        p.span(),
                        format!(
                            "more than {MAX_OPERATOR_RUN} operators in a row: each sign nests the \
                             expression one level deeper; write it with fewer"
                        ),
                    ));
                }
            }
            TokenTree::Ident(_) | TokenTree::Literal(_) => run = 0,
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::str::FromStr;

    fn check(text: &str) -> Result<(), String> {
        check_tokens(TokenStream::from_str(text).unwrap()).map_err(|e| e.to_string())
    }

    #[test]
    fn the_limits_are_where_they_say() {
        let nested = |n: usize| format!("a = {}x{}", "(".repeat(n), ")".repeat(n));
        assert!(check(&nested(MAX_NESTING)).is_ok());
        assert!(
            check(&nested(MAX_NESTING + 1))
                .unwrap_err()
                .contains("nested too deeply")
        );
        assert!(
            check(&nested(100_000))
                .unwrap_err()
                .contains("nested too deeply")
        );
        let signs = |n: usize| format!("a = {}x", "- ".repeat(n));
        // `a = - - x`: `=` starts the run
        assert!(check(&signs(MAX_OPERATOR_RUN - 1)).is_ok());
        assert!(
            check(&signs(MAX_OPERATOR_RUN))
                .unwrap_err()
                .contains("in a row")
        );
        let long = |n: usize| format!("a = x{}", " + x".repeat(n));
        // `a = x` is three tokens, each ` + x` two
        assert!(check(&long((MAX_TOKENS - 3) / 2)).is_ok());
        assert!(
            check(&long(MAX_TOKENS / 2))
                .unwrap_err()
                .contains("too long")
        );
        // the built-in operators of descriptions are short runs
        assert!(check("requires = (alpha >= -1, b <= -a)").is_ok());
    }
}
