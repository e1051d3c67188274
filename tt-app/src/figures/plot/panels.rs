//! The panels of `tt simulate --plot`: which quantities a body can show, the
//! default choice per body, and the reading of `--panels`.

use tt_model::simulate::Sample;

/// Where a line of a panel takes its values from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// An Euler coordinate (`theta, theta_dot, phi_dot, omega3, nu_x, nu_y`).
    Euler(usize),
    /// The energy.
    Energy,
    /// The Jellett integral.
    Jellett,
    /// The normal force.
    NormalForce,
    /// A declared quantity of the body, by its index.
    Quantity(usize),
}

impl Source {
    /// The value at `sample` (NaN where it is not defined: not drawn).
    pub fn value(self, sample: &Sample) -> f64 {
        match self {
            Source::Euler(i) => sample.euler_coordinate(i),
            Source::Energy => Some(sample.energy),
            Source::Jellett => sample.jellett,
            Source::NormalForce => Some(sample.g_n),
            Source::Quantity(i) => sample.quantities.get(i).copied(),
        }
        .unwrap_or(f64::NAN)
    }
}

/// A panel: its name (for `--panels`), its symbol and unit, and its lines
/// (a legend label and a source each).
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The name on the command line.
    pub name: String,
    /// The axis symbol (Unicode).
    pub symbol: String,
    /// The unit (Unicode superscripts); empty for a pure number.
    pub unit: String,
    /// The lines: a legend label (empty for a panel of one line) and a source.
    pub lines: Vec<(String, Source)>,
    /// Whether the values are an angle (ticks at multiples of π/4).
    pub angle: bool,
}

/// What a body offers to plot, known before the run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Offer {
    /// The body's name (for messages).
    pub body: String,
    /// A planar body: no phi_dot, omega3 or nu_y.
    pub planar: bool,
    /// Whether the model has a Jellett integral.
    pub jellett: bool,
    /// The body's declared quantities, by name.
    pub quantities: Vec<String>,
}

/// The symbol and unit of a declared quantity.
fn declared(name: &str) -> (String, String) {
    match name {
        "routh" => ("D".into(), "kg m²/s".into()),
        "rolling_energy" => ("Ẽ".into(), "J".into()),
        other => (other.to_string(), String::new()),
    }
}

fn one(name: &str, symbol: &str, unit: &str, source: Source) -> Panel {
    Panel {
        name: name.into(),
        symbol: symbol.into(),
        unit: unit.into(),
        lines: vec![(String::new(), source)],
        angle: false,
    }
}

impl Offer {
    /// Every panel the body can show, in the order of `--help`.
    pub fn panels(&self) -> Vec<Panel> {
        let mut panels = vec![
            Panel {
                angle: true,
                ..one("theta", "θ", "rad", Source::Euler(0))
            },
            one("theta_dot", "θ̇", "rad/s", Source::Euler(1)),
            one("energy", "E", "J", Source::Energy),
        ];
        if self.jellett {
            panels.push(one("jellett", "λ", "kg m³/s", Source::Jellett));
        }
        panels.push(one("g_n", "gₙ", "N", Source::NormalForce));
        if !self.planar {
            panels.push(one("omega3", "ω₃", "rad/s", Source::Euler(3)));
            panels.push(one("phi_dot", "φ̇", "rad/s", Source::Euler(2)));
        }
        let mut nu = one("nu", "ν", "m/s", Source::Euler(4));
        nu.lines = vec![("νₓ".into(), Source::Euler(4))];
        if !self.planar {
            nu.lines.push(("ν_y".into(), Source::Euler(5)));
        }
        panels.push(nu);
        for (i, name) in self.quantities.iter().enumerate() {
            let (symbol, unit) = declared(name);
            panels.push(one(name, &symbol, &unit, Source::Quantity(i)));
        }
        panels
    }

    /// The default panels: θ, E, λ (where the body has it), gₙ, ω₃ (where
    /// the body is not planar).
    pub fn default_names(&self) -> Vec<&'static str> {
        let mut names = vec!["theta", "energy"];
        if self.jellett {
            names.push("jellett");
        }
        names.push("g_n");
        if !self.planar {
            names.push("omega3");
        }
        names
    }

    /// The panels of `--panels NAMES` (the defaults if `None`), or a message
    /// naming the unknown (or repeated) name and listing the valid ones.
    pub fn choose(&self, names: Option<&[String]>) -> Result<Vec<Panel>, String> {
        let all = self.panels();
        let requested: Vec<String> = match names {
            Some(names) => names.iter().map(|n| n.trim().to_string()).collect(),
            None => self.default_names().iter().map(|n| n.to_string()).collect(),
        };
        if requested.is_empty() {
            return Err("--panels: no panel given".into());
        }
        let valid = || {
            all.iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut chosen: Vec<Panel> = Vec::new();
        for name in &requested {
            if chosen.iter().any(|p| &p.name == name) {
                return Err(format!("--panels: panel \"{name}\" is given twice"));
            }
            let panel = all.iter().find(|p| &p.name == name).ok_or_else(|| {
                format!(
                    "--panels: unknown panel \"{name}\" for {}; the valid panels are: {}",
                    self.body,
                    valid()
                )
            })?;
            chosen.push(panel.clone());
        }
        Ok(chosen)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn top() -> Offer {
        Offer {
            body: "tippe-top".into(),
            planar: false,
            jellett: true,
            quantities: vec!["rolling_energy".into(), "routh".into()],
        }
    }

    fn cylinder() -> Offer {
        Offer {
            body: "eccentric-cylinder".into(),
            planar: true,
            jellett: false,
            quantities: vec![],
        }
    }

    fn names(panels: &[Panel]) -> Vec<&str> {
        panels.iter().map(|p| p.name.as_str()).collect()
    }

    #[test]
    fn defaults_per_body() {
        let panels = top().choose(None).unwrap();
        assert_eq!(
            names(&panels),
            ["theta", "energy", "jellett", "g_n", "omega3"]
        );
        let panels = cylinder().choose(None).unwrap();
        assert_eq!(names(&panels), ["theta", "energy", "g_n"]);
    }

    #[test]
    fn chosen_panels_and_declared_quantities() {
        let asked: Vec<String> = ["routh", "theta", "nu"].map(String::from).to_vec();
        let panels = top().choose(Some(&asked)).unwrap();
        assert_eq!(names(&panels), ["routh", "theta", "nu"]);
        assert_eq!(panels[0].lines, [(String::new(), Source::Quantity(1))]);
        assert_eq!(
            (panels[0].symbol.as_str(), panels[0].unit.as_str()),
            ("D", "kg m²/s")
        );
        assert_eq!(panels[2].lines.len(), 2);
        assert!(panels[1].angle);
        let panels = cylinder().choose(Some(&["nu".to_string()])).unwrap();
        assert_eq!(panels[0].lines.len(), 1);
    }

    #[test]
    fn unknown_or_unavailable_names_are_refused() {
        let error = top().choose(Some(&["omega".to_string()])).unwrap_err();
        assert!(error.contains("\"omega\""), "{error}");
        assert!(
            error.contains(
                "theta, theta_dot, energy, jellett, g_n, omega3, phi_dot, nu, rolling_energy, routh"
            ),
            "{error}"
        );
        let error = cylinder()
            .choose(Some(&["omega3".to_string()]))
            .unwrap_err();
        assert!(
            error.contains("\"omega3\" for eccentric-cylinder"),
            "{error}"
        );
        assert!(!error.contains("omega3,"), "{error}");
        let error = top()
            .choose(Some(&["theta".to_string(), "theta".to_string()]))
            .unwrap_err();
        assert!(error.contains("twice"), "{error}");
        assert!(top().choose(Some(&[])).is_err());
    }
}
