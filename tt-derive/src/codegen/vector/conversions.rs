//! The maps between the two forms: `to_vector_state` and `to_euler_state`.

use super::VectorContext;
use crate::codegen::emitter::Emitter;
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use tt_symbolic::dag::Program;
use tt_symbolic::{Poly, Vec3};

/// `to_vector_state(&self, euler)`: the vector state of an Euler state, with
/// the frame K at phi = 0 (X = x, Y = y, Z = ez).
fn to_vector_state(ctx: &VectorContext<'_>) -> TokenStream {
    let d = ctx.d;
    let (x, y, ez) = (Vec3::x(), Vec3::y(), Vec3::ez());
    let to_vector: Vec<(String, Poly)> = vec![
        ("L_x".into(), d.angular_momentum.dot(&x)),
        ("L_y".into(), d.angular_momentum.dot(&y)),
        ("L_z".into(), d.angular_momentum.dot(&ez)),
        ("e3_x".into(), Vec3::e3().dot(&x)),
        ("e3_y".into(), Vec3::e3().dot(&y)),
        ("e3_z".into(), Vec3::e3().dot(&ez)),
        ("r_dot_x".into(), d.cm_velocity.dot(&x)),
        ("r_dot_y".into(), d.cm_velocity.dot(&y)),
    ];
    let to_vector_refs: Vec<(&str, &Poly)> =
        to_vector.iter().map(|(n, p)| (n.as_str(), p)).collect();
    let map = Program::functions(d, &to_vector_refs);
    let map_names: Vec<&str> = to_vector.iter().map(|(n, _)| n.as_str()).collect();
    let (map_body, map_outs) = Emitter::new(&map).emit(&map_names);
    let map_idents: Vec<Ident> = map_names.iter().map(|n| format_ident!("{}", n)).collect();
    let (state_ty, _) = crate::codegen::context::state_types(d);
    quote! {
        /// The vector state of an Euler state, the frame K taken at phi = 0 (X = x, Y = y).
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn to_vector_state(&self, state: &#state_ty) -> ::tt_model::VectorState {
            #map_body
            ::tt_model::VectorState { #( #map_idents: #map_outs ),* }
        }
    }
}

/// `to_euler_state(&self, state)`: the Euler state of a vector state, from
/// omega x a and the moments of inertia.
fn to_euler_state(ctx: &VectorContext<'_>) -> TokenStream {
    let (back_body, back_out) = Emitter::new(&ctx.functions).emit(&["wxa_x", "wxa_y", "I1", "I3"]);
    let (wxa_x, wxa_y, inertia1, inertia3) =
        (&back_out[0], &back_out[1], &back_out[2], &back_out[3]);
    quote! {
        /// The Euler state of a vector state. The Euler angles are singular where
        /// sin(theta) = 0: there phi_dot is not finite. (A rolling body's nu_x,
        /// nu_y are what r' has drifted from rolling: 0 up to the solver's error.)
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn to_euler_state(&self, state: &::tt_model::VectorState) -> ::tt_model::EulerState {
            #back_body
            let sin_theta = (state.e3_x * state.e3_x + state.e3_y * state.e3_y).sqrt();
            let cos_theta = state.e3_z;
            // the horizontal unit vectors x (towards e3) and y of the frame K
            let (x0, x1) = if sin_theta > 0.0 {
                (state.e3_x / sin_theta, state.e3_y / sin_theta)
            } else {
                (1.0, 0.0)
            };
            let l_e1 = cos_theta * (state.L_x * x0 + state.L_y * x1) - sin_theta * state.L_z;
            let l_e2 = -state.L_x * x1 + state.L_y * x0;
            let l_e3 = state.L_x * state.e3_x + state.L_y * state.e3_y + state.L_z * state.e3_z;
            let v_x = state.r_dot_x + #wxa_x;
            let v_y = state.r_dot_y + #wxa_y;
            ::tt_model::EulerState {
                theta: sin_theta.atan2(cos_theta),
                theta_dot: l_e2 / #inertia1,
                phi_dot: -l_e1 / (#inertia1 * sin_theta),
                omega3: l_e3 / #inertia3,
                nu_x: v_x * x0 + v_y * x1,
                nu_y: -v_x * x1 + v_y * x0,
            }
        }
    }
}

/// `to_vector_state` and `to_euler_state`.
pub(crate) fn conversion_methods(ctx: &VectorContext<'_>) -> TokenStream {
    let to_vector = to_vector_state(ctx);
    let to_euler = to_euler_state(ctx);
    quote! {
        #to_vector

        #to_euler
    }
}
