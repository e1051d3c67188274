// every shape, with every friction law
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(shape = torus(R, r), inertia = axisymmetric(I1, I3), friction = viscous(mu) + coulomb(mu, smooth = r))]
pub struct Ring {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub r: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[derive(ContactBody)]
#[body(shape = disk(R), inertia = axisymmetric(I1, I3), friction = none, domain = (cos(theta) > -0.5))]
pub struct Disk {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub I1: f64,
    pub I3: f64,
}

#[derive(ContactBody)]
#[body(shape = support(R + r * cos(theta).powi(2)), inertia = axisymmetric(I1, I3), friction = rolling, requires = (r < R))]
pub struct Bulb {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub r: f64,
    pub I1: f64,
    pub I3: f64,
}

#[test]
fn every_shape_derives_its_lists() {
    use tt_model::ContactBody as _;
    assert!(!Disk::DOMAIN.is_empty());
    assert_eq!(Ring::PARAMETERS.len(), 7);
    assert_eq!(Bulb::STATE.len(), 4);
}
