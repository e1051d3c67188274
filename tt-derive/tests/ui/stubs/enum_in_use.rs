// a description on an enum: one error at `enum`, and code that uses the
// type as a body adds nothing
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub enum Top { Spinning }

fn needs_body<B: ContactBody>() -> usize { B::PARAMETERS.len() }

fn main() {
    println!("{}", needs_body::<Top>());
}
