//! `PreparedBody::rhs_batch` (many states at once, a column per coordinate)
//! against `PreparedBody::rhs` a state at a time: the same rates bit for
//! bit, for both forms of the built-in bodies, at seeded random states and
//! batch lengths that are and are not multiples of a vector register.

use crate::support;

use rand::Rng;
use support::{random_cylinder, random_gliding_hst, random_tippe_top, rng};
use tt_model::batch::BatchError;
use tt_model::{ContactBody, PreparedBody, VectorForm};

/// Batch lengths: empty, one, odd, and longer than any vector register.
const LENGTHS: [usize; 6] = [0, 1, 2, 3, 7, 65];

/// `states` as columns: `columns[i * n + k]` is coordinate `i` of state `k`.
fn columns(states: &[Vec<f64>], dim: usize) -> Vec<f64> {
    (0..dim)
        .flat_map(|i| states.iter().map(move |s| s[i]))
        .collect()
}

/// The batch's rates equal the rates of each state, bit for bit.
fn assert_batch_is_one_by_one<P: PreparedBody>(prepared: &P, states: &[Vec<f64>], what: &str) {
    let dim = P::DIM;
    let n = states.len();
    let input = columns(states, dim);
    let mut rates = vec![f64::NAN; dim * n];
    assert_eq!(prepared.rhs_batch(&input, &mut rates), Ok(n), "{what}");
    for (k, state) in states.iter().enumerate() {
        let mut one = vec![0.0; dim];
        prepared.rhs(state, &mut one);
        for (i, value) in one.iter().enumerate() {
            assert_eq!(
                rates[i * n + k].to_bits(),
                value.to_bits(),
                "{what}: rate {i} of state {k} of {n}: {} against {value}",
                rates[i * n + k]
            );
        }
    }
}

/// `n` random states of `dim` coordinates, each in `-scale..scale`
/// (`theta`, the first Euler coordinate, in `0.05..3.1`).
fn random_states(r: &mut impl Rng, n: usize, dim: usize, scale: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            let mut s: Vec<f64> = (0..dim).map(|_| r.random_range(-scale..scale)).collect();
            s[0] = r.random_range(0.05..3.1);
            s
        })
        .collect()
}

/// Vector states of `body` from random Euler states (`e3` a unit vector, as
/// in a run).
fn random_vector_states<B: VectorForm>(body: &B, r: &mut impl Rng, n: usize) -> Vec<Vec<f64>> {
    random_states(r, n, 6, 20.0)
        .into_iter()
        .map(|euler| {
            body.euler_to_vector(&euler[..B::STATE.len().min(6)])
                .to_vec()
        })
        .collect()
}

#[test]
fn the_tippe_tops_batch_is_its_rates_state_by_state() {
    let mut r = rng(41);
    for _ in 0..5 {
        let top = random_tippe_top(&mut r);
        for n in LENGTHS {
            let states = random_states(&mut r, n, 6, 20.0);
            assert_batch_is_one_by_one(&top.prepare(), &states, "tippe top, Euler form");
            let states = random_vector_states(&top, &mut r, n);
            assert_batch_is_one_by_one(&top.prepare_vector(), &states, "tippe top, vector form");
        }
    }
}

#[test]
fn other_bodies_batches_are_their_rates_state_by_state() {
    let mut r = rng(42);
    for _ in 0..5 {
        let hst = random_gliding_hst(&mut r);
        let cylinder = random_cylinder(&mut r);
        for n in LENGTHS {
            let states = random_states(&mut r, n, 6, 20.0);
            assert_batch_is_one_by_one(&hst.prepare(), &states, "gliding top, Euler form");
            let states = random_vector_states(&hst, &mut r, n);
            assert_batch_is_one_by_one(&hst.prepare_vector(), &states, "gliding top, vector");
            let dim = <tt_model::EccentricCylinder as ContactBody>::STATE.len();
            let states = random_states(&mut r, n, dim, 20.0);
            assert_batch_is_one_by_one(&cylinder.prepare(), &states, "eccentric cylinder");
        }
    }
}

/// A prepared body without its own `rhs_batch`: the trait's, a state at a time.
struct Oscillator {
    omega: f64,
}

impl PreparedBody for Oscillator {
    const DIM: usize = 2;
    fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
        dydt[0] = y[1];
        dydt[1] = -self.omega * self.omega * y[0];
    }
}

#[test]
fn the_default_batch_is_the_rates_state_by_state() {
    let mut r = rng(43);
    let oscillator = Oscillator { omega: 3.0 };
    for n in LENGTHS {
        let states = random_states(&mut r, n, 2, 5.0);
        assert_batch_is_one_by_one(&oscillator, &states, "default rhs_batch");
    }
}

/// A prepared body's `DIM` is the length of the state its `rhs` takes: the
/// body's `STATE` for the Euler form (a rolling body's four coordinates, not
/// its six unknowns), 8 for the vector form.
#[test]
fn every_prepared_body_has_its_states_dimension() {
    fn euler<B: ContactBody>() {
        assert_eq!(
            <B::Prepared as PreparedBody>::DIM,
            B::STATE.len(),
            "{:?}",
            B::STATE
        );
    }
    fn vector<B: VectorForm>() {
        euler::<B>();
        assert_eq!(<B::VectorPrepared as PreparedBody>::DIM, 8);
    }
    vector::<tt_model::TippeTop>();
    vector::<tt_model::GlidingHst>();
    euler::<tt_model::EccentricCylinder>();
    vector::<tt_model::RollingTippeTop>();
    vector::<tt_model::SpinningEgg>();
    vector::<tt_model::EulerDisk>();
    vector::<tt_model::EulerDiskGliding>();
}

#[test]
fn rolling_bodies_batches_are_their_rates_state_by_state() {
    let mut r = rng(0xb47c_4011);
    let top = tt_model::RollingTippeTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3.008e-6,
        I3: 3.2e-6,
    };
    let disk = tt_model::EulerDisk {
        m: 0.1,
        g: 9.81,
        R: 0.04,
        I1: 4e-5,
        I3: 8e-5,
    };
    for n in LENGTHS {
        // theta in (0.2, 2.9), the rates of size 1 to 100
        let states: Vec<Vec<f64>> = (0..n)
            .map(|_| {
                vec![
                    r.random_range(0.2..2.9),
                    r.random_range(-1.0..1.0),
                    r.random_range(-100.0..100.0),
                    r.random_range(-100.0..100.0),
                ]
            })
            .collect();
        assert_batch_is_one_by_one(&top.prepare(), &states, "rolling tippe top");
        assert_batch_is_one_by_one(&disk.prepare(), &states, "Euler's disk");
    }
}

#[test]
fn batches_of_the_wrong_length_are_refused() {
    let top = random_tippe_top(&mut rng(44)).prepare_vector();
    let mut rates = vec![0.0; 24];
    assert_eq!(
        top.rhs_batch(&[0.0; 20], &mut rates[..20]),
        Err(BatchError::NotColumns { len: 20, dim: 8 })
    );
    assert_eq!(
        top.rhs_batch(&[0.0; 16], &mut rates),
        Err(BatchError::RatesLength {
            states: 16,
            rates: 24
        })
    );
    let error = Oscillator { omega: 1.0 }.rhs_batch(&[0.0; 3], &mut [0.0; 3]);
    assert_eq!(error, Err(BatchError::NotColumns { len: 3, dim: 2 }));
    assert_eq!(
        error.unwrap_err().to_string(),
        "3 values are not 2 columns of equal length (one per coordinate)"
    );
}
