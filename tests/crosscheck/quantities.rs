//! Declared quantities and their generated rates against the paper's
//! (EOM_TT_diff) (with ERRATA item 3's sign) and the gliding top's dL_z/dt.

#![allow(non_snake_case)]

use crate::support;

use support::*;

#[test]
fn routh_and_rolling_energy_change_as_eom_tt_diff_says() {
    let mut r = rng(0xD1FF);
    for case in 0..CASES {
        let b = random_tippe_top(&mut r);
        let s = random_state(&mut r);
        let rates = b.rates(&s);
        let (sin, cos) = s.theta.sin_cos();
        let (sigma, gamma) = (b.m * b.R * b.R / b.I3, b.I1 / b.I3);
        let d = gamma + sigma * (b.alpha - cos).powi(2) + sigma * gamma * sin * sin;
        // dD/dt = gamma m R sin(theta) / sqrt(d) (phi_dot nu_x + nu_y')
        let routh_rate = gamma * b.m * b.R * sin / d.sqrt() * (s.phi_dot * s.nu_x + rates.nu_y_dot);
        let scale =
            gamma * b.m * b.R / d.sqrt() * (s.phi_dot * s.nu_x).abs().max(rates.nu_y_dot.abs());
        let got = b.routh_rate(&s);
        assert!(
            relative_difference(got, routh_rate, scale) < 1e-9,
            "case {case}: dD/dt generated {got}, (EOM_TT_diff) {routh_rate}"
        );
        // dE~/dt = m R (sin (phi_dot (alpha - cos) + omega3)(phi_dot nu_x + nu_y')
        //              - theta_dot (1 - alpha cos)(nu_x' - phi_dot nu_y))   [ERRATA item 3]
        let a =
            sin * (s.phi_dot * (b.alpha - cos) + s.omega3) * (s.phi_dot * s.nu_x + rates.nu_y_dot);
        let c = s.theta_dot * (1.0 - b.alpha * cos) * (rates.nu_x_dot - s.phi_dot * s.nu_y);
        let energy_rate = b.m * b.R * (a - c);
        let got = b.rolling_energy_rate(&s);
        let scale = b.m * b.R * (a.abs() + c.abs());
        assert!(
            relative_difference(got, energy_rate, scale) < 1e-9,
            "case {case}: dE~/dt generated {got}, (EOM_TT_diff) corrected {energy_rate}"
        );
        // and the printed sign (+ theta_dot ...) is indeed wrong wherever that term matters
        if c.abs() > 1e-3 * a.abs() {
            let printed = b.m * b.R * (a + c);
            assert!(
                relative_difference(got, printed, scale) > 1e-6,
                "case {case}: the printed sign agrees?"
            );
        }
        // the generated energy rate is -mu g_n |v_A|^2
        let expected = -b.mu * rates.g_n * (s.nu_x * s.nu_x + s.nu_y * s.nu_y);
        let power = b.I3 * (s.omega3 * rates.omega3_dot).abs()
            + b.I1 * (s.theta_dot * rates.theta_ddot).abs();
        assert!(
            relative_difference(b.energy_rate(&s), expected, power) < 1e-9,
            "case {case}: dE/dt generated {}, -mu g_n |v_A|^2 = {expected}",
            b.energy_rate(&s)
        );
        // lambda is conserved: its generated rate vanishes up to rounding
        let jellett_scale =
            b.R * (b.I1 * (rates.phi_ddot * sin * sin).abs() + b.I3 * rates.omega3_dot.abs());
        assert!(b.jellett_rate(&s).abs() <= 1e-9 * jellett_scale.max(1e-300));
    }
}

#[test]
fn the_gliding_tops_lz_changes_as_the_paper_says_and_l3_is_kept() {
    let mut r = rng(0xD200);
    for case in 0..CASES {
        let b = random_gliding_hst(&mut r);
        let s = random_state(&mut r);
        let sin = s.theta.sin();
        let i1_star = b.I1 + b.m * b.l * b.l;
        let g_n = b.g_n(&s);
        // dL_z/dt = I3 sin / I1 m l^2 omega3 theta_dot + I1* sin / I1 l mu g_n nu_y
        let t1 = b.I3 * sin / b.I1 * b.m * b.l * b.l * s.omega3 * s.theta_dot;
        let t2 = i1_star * sin / b.I1 * b.l * b.mu * g_n * s.nu_y;
        let got = b.lz_rate(&s);
        assert!(
            relative_difference(got, t1 + t2, t1.abs() + t2.abs()) < 1e-9,
            "case {case}: dL_z/dt generated {got}, paper {}",
            t1 + t2
        );
        assert_eq!(b.l3_rate(&s), 0.0);
        assert!(
            relative_difference(
                b.lz(&s),
                tt_paper::gliding_hst::lz(&paper_hst(&b), &paper_state(&s)),
                0.0
            ) < 1e-12
        );
    }
}
