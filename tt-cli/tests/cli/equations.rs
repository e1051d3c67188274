//! End-to-end tests of `tt equations`.

use crate::support;

use support::{assert_usage_error, stderr, stdout, tt};

#[test]
fn the_tippe_top_in_text() {
    let output = tt(&["equations", "--body", "tippe-top"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    // the paper's (dot_om) and its Jellett integral, as the engine writes them
    assert!(
        text.contains("\nomega3_dot = -R*mu*g_n*nu_y*sin(theta)/I3\n"),
        "{text}"
    );
    assert!(
        text.contains("\njellett = R*(I1*phi_dot*sin(theta)^2 - I3*omega3*(alpha - cos(theta)))\n"),
        "{text}"
    );
    // g_n as one fraction, whose denominator is the paper's
    let g_n = text
        .lines()
        .find(|l| l.starts_with("g_n = "))
        .unwrap_or_else(|| panic!("no g_n in {text}"));
    assert!(
        g_n.ends_with(
            ")/(I1 + m*R^2*alpha^2*sin(theta)^2 - m*R^2*alpha*mu*nu_x*sin(theta)*(1 - alpha*cos(theta)))"
        ),
        "{g_n}"
    );
    for name in [
        "theta_ddot",
        "phi_ddot",
        "nu_x_dot",
        "nu_y_dot",
        "energy",
        "routh",
        "rolling_energy",
    ] {
        assert_eq!(
            text.matches(&format!("\n{name} = ")).count(),
            1,
            "{name} in {text}"
        );
    }
    // the default format is text
    let explicit = tt(&["equations", "--body", "tippe-top", "--format", "text"]);
    assert_eq!(stdout(&explicit), text);
}

#[test]
fn the_rolling_tippe_top_in_latex() {
    let output = tt(&[
        "equations",
        "--body",
        "rolling-tippe-top",
        "--format",
        "latex",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let latex = stdout(&output);
    assert!(latex.starts_with("\\begin{align*}\n"), "{latex}");
    assert!(latex.ends_with("\\end{align*}\n"), "{latex}");
    for lhs in [
        "g_{n} &= \\frac{",
        "\\ddot{\\theta} &= ",
        "\\ddot{\\varphi} &= ",
        "\\dot{\\omega}_{3} &= ",
        "F_{x} &= ",
        "F_{y} &= ",
        "\\lambda &= ",
        "E &= ",
    ] {
        assert_eq!(
            latex.matches(&format!("\n{lhs}")).count(),
            1,
            "{lhs} in {latex}"
        );
    }
    assert!(
        !latex.contains("theta_dot") && !latex.contains("alpha*"),
        "{latex}"
    );
}

#[test]
fn an_unknown_body_lists_the_known_ones() {
    assert_usage_error(&tt(&["equations", "--body", "top"]), "tippe-top");
    assert_usage_error(
        &tt(&["equations", "--body", "tippe-top", "--format", "pdf"]),
        "latex",
    );
}

#[test]
fn the_vector_form_and_a_body_without_one() {
    let output = tt(&["equations", "--body", "tippe-top", "--form", "vector"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    // the paper's (EOM_TT_constraint): dL/dt = a x F, de3/dt = omega x e3, m r'' = F_h
    for line in [
        "\nL_z_dot = a_x*F_y - a_y*F_x\n",
        "\ne3_z_dot = omega_x*e3_y - omega_y*e3_x\n",
        "\nr_ddot_x = F_x/m\n",
        "\na_z = -R*(1 - alpha*e3_z)\n",
    ] {
        assert!(text.contains(line), "{line} in {text}");
    }
    assert!(text.starts_with("g_n = m*(g*I1^2 "), "{text}");
    let latex = stdout(&tt(&[
        "equations",
        "--body",
        "tippe-top",
        "--form",
        "vector",
        "--format",
        "latex",
    ]));
    assert!(latex.contains("\n\\dot{L}_{x} &= "), "{latex}");
    let output = tt(&[
        "equations",
        "--body",
        "eccentric-cylinder",
        "--form",
        "vector",
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("no vector form"),
        "{}",
        stderr(&output)
    );
    assert!(stdout(&output).is_empty());
}
