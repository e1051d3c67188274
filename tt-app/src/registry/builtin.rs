//! The seven built-in bodies, each declared once: its entry (name, summary,
//! parameters with units and defaults, initial state, forms), and below,
//! in [`visit`], the one match from a [`BodyName`] to its type and entry.

use tt_model::analysis::{PAPER_I1_FRACTION, PAPER_I3_FRACTION, TippeTopAnalysis};
use tt_model::{
    EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop, SpinningEgg,
    TippeTop,
};

use super::{BodyEntry, BodyName, BodyVisitor, DefaultRule, Equations, Initial, Parameter};

// The SI units of the parameters, as `tt describe` shows them.
/// A mass.
const KG: &str = "kg";
/// An acceleration (gravity).
const M_PER_S2: &str = "m/s^2";
/// A length.
const METRE: &str = "m";
/// The eccentricity of the centre of mass, a fraction of R.
const ALPHA: &str = "1 (the centre of mass is alpha R from the centre)";
/// A moment of inertia.
const KG_M2: &str = "kg m^2";
/// The coefficient of viscous friction.
const MU_VISCOUS: &str = "s/m (viscous: the friction force is -mu g_n v_A)";

/// A parameter (for the tables below).
const fn p(name: &'static str, unit: &'static str, default: DefaultRule) -> Parameter {
    Parameter {
        name,
        unit,
        default,
    }
}

/// A default initial value (for the tables below).
const fn s(name: &'static str, default: DefaultRule) -> Initial {
    Initial { name, default }
}

/// The paper's tippe top (tt_model's one copy of its values).
fn paper() -> TippeTop {
    TippeTopAnalysis::paper_top()
}

/// The paper's tippe top at theta = 0.1 spinning at 155 rad/s.
const PAPER_START: &[Initial] = &[s("theta", |_| 0.1), s("omega3", |_| 155.0)];

/// The tippe top (the paper's, by default).
static TIPPE_TOP: BodyEntry = BodyEntry {
    name: "tippe-top",
    summary: "The tippe top: a sphere with an eccentric centre of mass \
              (tt_model::TippeTop; params m, g, R, alpha, I1, I3, mu)",
    parameters: &[
        p("m", KG, |_| paper().m),
        p("g", M_PER_S2, |_| paper().g),
        p("R", METRE, |_| paper().R),
        p("alpha", ALPHA, |_| paper().alpha),
        p("I1", KG_M2, |v| {
            PAPER_I1_FRACTION * v("m") * v("R") * v("R")
        }),
        p("I3", KG_M2, |v| {
            PAPER_I3_FRACTION * v("m") * v("R") * v("R")
        }),
        p("mu", MU_VISCOUS, |_| paper().mu),
    ],
    initial: PAPER_START,
    euler: Equations {
        text: TippeTop::EQUATIONS_TEXT,
        latex: TippeTop::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: TippeTop::VECTOR_EQUATIONS_TEXT,
        latex: TippeTop::VECTOR_EQUATIONS_LATEX,
    }),
};

/// The gliding heavy symmetric top: the paper's top's values, l = R.
static GLIDING_HST: BodyEntry = BodyEntry {
    name: "gliding-hst",
    summary: "The gliding heavy symmetric top, described while its centre of mass is \
              above its tip (tt_model::GlidingHst; params m, g, l, I1, I3, mu)",
    parameters: &[
        p("m", KG, |_| paper().m),
        p("g", M_PER_S2, |_| paper().g),
        p("l", METRE, |_| paper().R),
        p("I1", KG_M2, |v| {
            PAPER_I1_FRACTION * v("m") * v("l") * v("l")
        }),
        p("I3", KG_M2, |v| {
            PAPER_I3_FRACTION * v("m") * v("l") * v("l")
        }),
        p("mu", MU_VISCOUS, |_| paper().mu),
    ],
    initial: PAPER_START,
    euler: Equations {
        text: GlidingHst::EQUATIONS_TEXT,
        latex: GlidingHst::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: GlidingHst::VECTOR_EQUATIONS_TEXT,
        latex: GlidingHst::VECTOR_EQUATIONS_LATEX,
    }),
};

/// The eccentric cylinder: the paper's top's values, I = I3; planar.
static ECCENTRIC_CYLINDER: BodyEntry = BodyEntry {
    name: "eccentric-cylinder",
    summary: "The eccentric cylinder, a planar body \
              (tt_model::EccentricCylinder; params m, g, R, alpha, I, mu)",
    parameters: &[
        p("m", KG, |_| paper().m),
        p("g", M_PER_S2, |_| paper().g),
        p("R", METRE, |_| paper().R),
        p("alpha", ALPHA, |_| paper().alpha),
        p("I", KG_M2, |v| PAPER_I3_FRACTION * v("m") * v("R") * v("R")),
        p("mu", MU_VISCOUS, |_| paper().mu),
    ],
    initial: &[s("theta", |_| 0.1)],
    euler: Equations {
        text: EccentricCylinder::EQUATIONS_TEXT,
        latex: EccentricCylinder::EQUATIONS_LATEX,
    },
    vector: None,
};

/// The tippe top rolling without gliding (the paper's top, without mu).
static ROLLING_TIPPE_TOP: BodyEntry = BodyEntry {
    name: "rolling-tippe-top",
    summary: "The tippe top rolling without gliding \
              (tt_model::RollingTippeTop; params m, g, R, alpha, I1, I3)",
    parameters: &[
        p("m", KG, |_| paper().m),
        p("g", M_PER_S2, |_| paper().g),
        p("R", METRE, |_| paper().R),
        p("alpha", ALPHA, |_| paper().alpha),
        p("I1", KG_M2, |v| {
            PAPER_I1_FRACTION * v("m") * v("R") * v("R")
        }),
        p("I3", KG_M2, |v| {
            PAPER_I3_FRACTION * v("m") * v("R") * v("R")
        }),
    ],
    initial: PAPER_START,
    euler: Equations {
        text: RollingTippeTop::EQUATIONS_TEXT,
        latex: RollingTippeTop::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: RollingTippeTop::VECTOR_EQUATIONS_TEXT,
        latex: RollingTippeTop::VECTOR_EQUATIONS_LATEX,
    }),
};

/// The spinning egg: a uniform prolate spheroid, 2 by 3 cm, of 50 g, lying
/// near its side (theta = 1.4) spun about the vertical at 80 rad/s, fast
/// enough to rise.
static SPINNING_EGG: BodyEntry = BodyEntry {
    name: "spinning-egg",
    summary: "The spinning egg, a prolate spheroid gliding with viscous friction \
              (tt_model::SpinningEgg; params m, g, a, b, h, I1, I3, mu)",
    parameters: &[
        p("m", KG, |_| 0.05),
        p("g", M_PER_S2, |_| paper().g),
        p("a", METRE, |_| 0.02),
        p("b", METRE, |_| 0.03),
        p("h", METRE, |_| 0.0),
        p("I1", KG_M2, |v| {
            v("m") * (v("a").powi(2) + v("b").powi(2)) / 5.0
        }),
        p("I3", KG_M2, |v| 0.4 * v("m") * v("a").powi(2)),
        p("mu", MU_VISCOUS, |_| paper().mu),
    ],
    initial: &[
        s("theta", |_| 1.4),
        s("phi_dot", |_| 80.0),
        s("omega3", |v| v("phi_dot") * v("theta").cos()),
    ],
    euler: Equations {
        text: SpinningEgg::EQUATIONS_TEXT,
        latex: SpinningEgg::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: SpinningEgg::VECTOR_EQUATIONS_TEXT,
        latex: SpinningEgg::VECTOR_EQUATIONS_LATEX,
    }),
};

/// A uniform thin disk of 4 cm radius and 100 g, tilted by 1 rad, rolling
/// at 20 rad/s about its axis.
const DISK_START: &[Initial] = &[s("theta", |_| 1.0), s("omega3", |_| 20.0)];

/// Euler's disk (rolling).
static EULER_DISK: BodyEntry = BodyEntry {
    name: "euler-disk",
    summary: "Euler's disk, a thin disk rolling on its rim \
              (tt_model::EulerDisk; params m, g, R, I1, I3)",
    parameters: &[
        p("m", KG, |_| 0.1),
        p("g", M_PER_S2, |_| paper().g),
        p("R", METRE, |_| 0.04),
        p("I1", KG_M2, |v| 0.25 * v("m") * v("R").powi(2)),
        p("I3", KG_M2, |v| 0.5 * v("m") * v("R").powi(2)),
    ],
    initial: DISK_START,
    euler: Equations {
        text: EulerDisk::EQUATIONS_TEXT,
        latex: EulerDisk::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: EulerDisk::VECTOR_EQUATIONS_TEXT,
        latex: EulerDisk::VECTOR_EQUATIONS_LATEX,
    }),
};

/// Euler's disk gliding with viscous friction (the same disk).
static EULER_DISK_GLIDING: BodyEntry = BodyEntry {
    name: "euler-disk-gliding",
    summary: "A thin disk gliding on its rim with viscous friction \
              (tt_model::EulerDiskGliding; params m, g, R, I1, I3, mu)",
    parameters: &[
        p("m", KG, |_| 0.1),
        p("g", M_PER_S2, |_| paper().g),
        p("R", METRE, |_| 0.04),
        p("I1", KG_M2, |v| 0.25 * v("m") * v("R").powi(2)),
        p("I3", KG_M2, |v| 0.5 * v("m") * v("R").powi(2)),
        p("mu", MU_VISCOUS, |_| paper().mu),
    ],
    initial: DISK_START,
    euler: Equations {
        text: EulerDiskGliding::EQUATIONS_TEXT,
        latex: EulerDiskGliding::EQUATIONS_LATEX,
    },
    vector: Some(Equations {
        text: EulerDiskGliding::VECTOR_EQUATIONS_TEXT,
        latex: EulerDiskGliding::VECTOR_EQUATIONS_LATEX,
    }),
};

/// Every built-in body, in the order help and error messages list them.
pub const ALL: [BodyName; 7] = [
    BodyName::TippeTop,
    BodyName::GlidingHst,
    BodyName::EccentricCylinder,
    BodyName::RollingTippeTop,
    BodyName::SpinningEgg,
    BodyName::EulerDisk,
    BodyName::EulerDiskGliding,
];

/// Does `visitor`'s work for `body`'s concrete type (with its entry): the
/// one match over the built-in bodies. A body with a vector form goes to
/// [`BodyVisitor::visit_vector`], the others to [`BodyVisitor::visit`].
pub fn visit<V: BodyVisitor>(body: BodyName, visitor: V) -> V::Output {
    match body {
        BodyName::TippeTop => visitor.visit_vector::<TippeTop>(&TIPPE_TOP),
        BodyName::GlidingHst => visitor.visit_vector::<GlidingHst>(&GLIDING_HST),
        BodyName::EccentricCylinder => visitor.visit::<EccentricCylinder>(&ECCENTRIC_CYLINDER),
        BodyName::RollingTippeTop => visitor.visit_vector::<RollingTippeTop>(&ROLLING_TIPPE_TOP),
        BodyName::SpinningEgg => visitor.visit_vector::<SpinningEgg>(&SPINNING_EGG),
        BodyName::EulerDisk => visitor.visit_vector::<EulerDisk>(&EULER_DISK),
        BodyName::EulerDiskGliding => visitor.visit_vector::<EulerDiskGliding>(&EULER_DISK_GLIDING),
    }
}
