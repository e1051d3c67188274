//! The caption of a figure: the body, its parameters and its initial state in
//! the paper's symbols, with units.

use crate::figures::plot::ticks::significant;

/// The symbol and unit of a parameter or a state coordinate, by its name.
///
/// ```
/// assert_eq!(tt_app::figures::plot::caption::symbol("alpha"), ("α", ""));
/// assert_eq!(tt_app::figures::plot::caption::symbol("I3"), ("I₃", "kg m²"));
/// ```
pub fn symbol(name: &str) -> (&str, &'static str) {
    match name {
        "m" => ("m", "kg"),
        "g" => ("g", "m/s²"),
        "R" | "l" | "a" | "b" | "h" => (name, "m"),
        "alpha" => ("α", ""),
        "I1" => ("I₁", "kg m²"),
        "I3" => ("I₃", "kg m²"),
        "I" => ("I", "kg m²"),
        "mu" => ("μ", "s/m"),
        "theta" => ("θ", "rad"),
        "theta_dot" => ("θ̇", "rad/s"),
        "phi_dot" => ("φ̇", "rad/s"),
        "omega3" => ("ω₃", "rad/s"),
        "nu_x" => ("νₓ", "m/s"),
        "nu_y" => ("ν_y", "m/s"),
        other => (other, ""),
    }
}

/// `name = value unit` for each of `values`, joined by commas: "m = 0.02 kg,
/// α = 0.3, I₁ = 3.008×10⁻⁶ kg m²".
///
/// ```
/// use tt_app::figures::plot::caption::assignments;
/// assert_eq!(assignments(&[("m", 0.02), ("alpha", 0.3)]), "m = 0.02 kg, α = 0.3");
/// ```
pub fn assignments(values: &[(&str, f64)]) -> String {
    values
        .iter()
        .map(|(name, value)| {
            let (symbol, unit) = symbol(name);
            let number = significant(*value, 6);
            if unit.is_empty() {
                format!("{symbol} = {number}")
            } else {
                format!("{symbol} = {number} {unit}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The name of a body as a caption shows it: "tippe-top" → "Tippe top".
pub fn body_title(name: &str) -> String {
    let words = name.replace('-', " ");
    let words = words.replace("hst", "heavy symmetric top");
    let mut chars = words.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// Splits `text` at ", " into lines of at most `width` characters.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for part in text.split(", ") {
        let extra = if line.is_empty() { 0 } else { 2 };
        if !line.is_empty() && line.chars().count() + extra + part.chars().count() > width {
            lines.push(std::mem::take(&mut line) + ",");
        }
        if !line.is_empty() {
            line.push_str(", ");
        }
        line.push_str(part);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn captions_use_the_papers_symbols() {
        let text = assignments(&[("I1", 3.008e-6), ("theta", 0.1), ("omega3", 155.0)]);
        assert_eq!(text, "I₁ = 3.008×10⁻⁶ kg m², θ = 0.1 rad, ω₃ = 155 rad/s");
        assert_eq!(body_title("gliding-hst"), "Gliding heavy symmetric top");
        assert_eq!(body_title("tippe-top"), "Tippe top");
    }

    #[test]
    fn wrapping_at_commas() {
        let lines = wrap("aaa = 1, bbb = 2, ccc = 3", 16);
        assert_eq!(lines, ["aaa = 1, bbb = 2,", "ccc = 3"]);
        assert_eq!(wrap("", 10), Vec::<String>::new());
    }
}
