//! The recorder: the solver's output hook that samples the dense output at
//! `k * dt` for the [`Observer`], updates the monitors, and locates and acts
//! on the events.

use differential_equations::control::ControlFlag;
use differential_equations::interpolate::Interpolation;
use differential_equations::solout::Solout;
use differential_equations::solution::Solution;

use crate::EulerState;
use crate::simulate::dense::Dense;
use crate::simulate::domain::{condition_value, left_domain, outside};
use crate::simulate::dynamics::state_name;
use crate::simulate::monitors::{Monitored, Monitoring};
use crate::simulate::roots::locate;
use crate::simulate::scan::{INTERIOR_POINTS, first_bracket, not_above};
use crate::simulate::system::{Buffer, System};
use crate::simulate::{Dynamics, InputError, Observer, Options, Reads, Sample, StopReason};

/// How many points of a step before a located lift-off are checked for a
/// dip of the g_n denominator through 0 (see [`Recorder::denominator_dip`]).
const DIP_SCAN: usize = 32;

/// The points of a step at which the event functions are evaluated: its
/// ends and [`INTERIOR_POINTS`] between them.
const POINTS: usize = INTERIOR_POINTS + 2;

/// The event quantities at one state, cheap enough for every step.
#[derive(Debug, Clone, Copy)]
struct Events {
    g_n: f64,
    denominator: f64,
    /// [`Dynamics::past_horizontal`]: the sign of `theta - pi/2`.
    theta: f64,
    /// The first violated domain condition, if any.
    outside: Option<usize>,
}

/// What the recorder keeps between steps.
pub(crate) struct Recorder<'a, M: Dynamics + ?Sized> {
    model: &'a M,
    system: &'a System<'a, M>,
    options: Options,
    /// Gets every sample as it is made.
    observer: &'a mut dyn Observer,
    /// What the observer reads of the samples ([`Observer::reads`]).
    reads: Reads,
    /// The initial state.
    pub(crate) first: Sample,
    /// The index of the next sample time.
    next: usize,
    /// The number of sample times.
    count: usize,
    /// The time of the last sample given to the observer.
    emitted_t: f64,
    /// The last accepted state (or the event state, or the latest sample).
    last_t: f64,
    last_y: Vec<f64>,
    /// The rates at the last accepted state, and at the one being scanned.
    rates_prev: Vec<f64>,
    rates_curr: Vec<f64>,
    /// The domain conditions' values at the last accepted state.
    previous_domain: Vec<f64>,
    /// The domain conditions' values at a step's scan points, point by point.
    scan_domain: Vec<f64>,
    /// The domain conditions' values at the end of the step being scanned.
    next_domain: Vec<f64>,
    /// The event quantities at the last accepted step.
    previous: Events,
    /// The sample being made (see [`Recorder::record`]).
    scratch: Sample,
    /// The sign of the g_n denominator where the model is valid.
    denominator_positive: bool,
    pub(crate) stop: Option<StopReason>,
    pub(crate) theta_crossing: Option<f64>,
    pub(crate) accepted: usize,
    pub(crate) monitoring: Monitoring,
}

impl<'a, M: Dynamics + ?Sized> Recorder<'a, M> {
    /// The recorder of a run from `y0` at `t = 0`: gives the observer the
    /// first sample, and sets [`Recorder::stop`] if the run ends right there
    /// (non-finite rates or monitors, `g_n <= 0`). An initial state outside
    /// the domain, or where the equations are not defined, is an error.
    pub(crate) fn new(
        model: &'a M,
        system: &'a System<'a, M>,
        options: Options,
        observer: &'a mut dyn Observer,
        y0: &[f64],
    ) -> Result<Self, InputError> {
        let first = sample(model, 0.0, y0);
        let events = events(model, y0);
        if let Some(index) = events.outside {
            let c = model.domain_conditions()[index];
            return Err(InputError::OutsideDomain {
                condition: c.text.to_string(),
                failure: c.failure.to_string(),
            });
        }
        let valid_sign = model
            .valid_denominator_sign(y0)
            .unwrap_or(events.denominator.signum());
        let denominator_positive = valid_sign > 0.0;
        let mut recorder = Recorder {
            model,
            system,
            options,
            reads: observer.reads(),
            observer,
            scratch: first.clone(),
            first: first.clone(),
            next: 1,
            count: options.sample_count(),
            emitted_t: 0.0,
            last_t: 0.0,
            last_y: y0.to_vec(),
            rates_prev: {
                let mut rates = vec![0.0; y0.len()];
                system.rates(y0, &mut rates);
                rates
            },
            rates_curr: vec![0.0; y0.len()],
            previous_domain: {
                let mut values = vec![0.0; model.domain_conditions().len()];
                model.domain(y0, &mut values);
                values
            },
            scan_domain: vec![0.0; POINTS * model.domain_conditions().len()],
            next_domain: vec![0.0; model.domain_conditions().len()],
            previous: events,
            denominator_positive,
            stop: None,
            theta_crossing: None,
            accepted: 0,
            monitoring: Monitoring::new(&first),
        };
        if events.denominator.is_finite()
            && (events.denominator == 0.0 || recorder.denominator_changed(events.denominator))
        {
            return Err(InputError::UndefinedAtStart {
                denominator: events.denominator,
            });
        }
        let quantity = recorder
            .non_finite(y0, &recorder.rates_prev, &events)
            .or_else(|| Monitoring::non_finite(&first).map(String::from));
        if let Some(quantity) = quantity {
            recorder.stop = Some(StopReason::NonFinite { quantity, t: 0.0 });
            return Ok(recorder);
        }
        recorder.observer.sample(&first);
        if events.g_n <= 0.0 {
            recorder.stop = Some(StopReason::LiftOff {
                t: 0.0,
                state: y0.to_vec(),
            });
        }
        Ok(recorder)
    }

    /// The first non-finite quantity among the state `y`, its rates and
    /// its event quantities. One test of their sum first, which any
    /// non-finite value makes non-finite (a sum that overflows is looked at
    /// value by value and passes).
    fn non_finite(&self, y: &[f64], rates: &[f64], events: &Events) -> Option<String> {
        let sum =
            y.iter().sum::<f64>() + rates.iter().sum::<f64>() + events.g_n + events.denominator;
        if sum.is_finite() {
            return None;
        }
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Some(state_name(self.model, i));
        }
        if let Some(i) = rates.iter().position(|v| !v.is_finite()) {
            return Some(format!("d({})/dt", state_name(self.model, i)));
        }
        if !events.g_n.is_finite() {
            return Some("g_n".into());
        }
        if !events.denominator.is_finite() {
            return Some("the denominator of g_n".into());
        }
        None
    }

    /// The time of the last accepted state.
    pub(crate) fn last_time(&self) -> f64 {
        self.last_t
    }

    /// Makes `(t, y)` the last state of the run (if it is later).
    fn set_last(&mut self, t: f64, y: &[f64]) {
        if t >= self.last_t {
            self.last_t = t;
            self.last_y.copy_from_slice(y);
        }
    }

    /// Gives sample [`Recorder::next`], at `(t, y)`, to the observer; false
    /// if the run must stop (a monitored quantity of a complete sample is
    /// not finite). The sample is made in [`Recorder::scratch`], whose
    /// vectors every sample reuses; a complete sample updates the monitors.
    fn record(&mut self, t: f64, y: &[f64], previous_t: f64) -> bool {
        // the last sample time is the end of a run that goes the whole way:
        // its final state, complete
        let complete = self.reads == Reads::Everything || self.next + 1 == self.count;
        if complete {
            fill_sample(self.model, t, y, &mut self.scratch);
        } else {
            fill_state(self.model, t, y, &mut self.scratch);
        }
        let sample = &self.scratch;
        if self.reads == Reads::Everything {
            if let Some(quantity) = Monitoring::non_finite(sample) {
                self.stop = Some(StopReason::NonFinite {
                    quantity: quantity.into(),
                    t: previous_t,
                });
                return false;
            }
            self.monitoring.update(sample);
        }
        self.observer.sample(sample);
        self.emitted_t = sample.t;
        if sample.t >= self.last_t {
            self.last_t = sample.t;
            self.last_y.copy_from_slice(&sample.y);
        }
        true
    }

    /// The end of the run, stopped by `stop`: gives the observer the final
    /// state if it is not the last sample, and returns it. Where the
    /// denominator of g_n vanishes, g_n is not defined: NaN.
    pub(crate) fn finish(&mut self, stop: &StopReason) -> Sample {
        let mut last = sample(self.model, self.last_t, &self.last_y);
        if matches!(stop, StopReason::InvalidModel { .. }) {
            last.g_n = f64::NAN;
        }
        if self.last_t > self.emitted_t && Monitoring::non_finite(&last).is_none() {
            self.monitoring.update(&last);
            self.observer.sample(&last);
            self.emitted_t = last.t;
        }
        last
    }

    /// Whether the denominator has left its valid sign.
    fn denominator_changed(&self, denominator: f64) -> bool {
        if self.denominator_positive {
            denominator <= 0.0
        } else {
            denominator >= 0.0
        }
    }

    /// Where the denominator of g_n first leaves its valid sign (or comes
    /// within 1e-8 of `scale` of 0) in `[t_prev, t]`, by checking [`DIP_SCAN`]
    /// points of the dense output and locating the first bad one; `None` if
    /// it stays valid. The ends of a step do not show a dip through 0 and
    /// back inside it, which g_n's sign change through its pole does.
    fn denominator_dip<Y: Buffer, I: Interpolation<f64, Y> + ?Sized>(
        &self,
        dense: &mut Dense<'_, Y, I>,
        t_prev: f64,
        t: f64,
        denominator_prev: f64,
        scale: f64,
    ) -> Option<f64> {
        let sign = if self.denominator_positive { 1.0 } else { -1.0 };
        let model = self.model;
        let mut denominator = |t: f64| {
            dense.at(t).map_or(f64::NAN, |y| {
                sign * model.normal_force_denominator(y.as_ref())
            })
        };
        let mut left = (t_prev, sign * denominator_prev);
        for k in 1..=DIP_SCAN {
            let tk = t_prev + (t - t_prev) * k as f64 / DIP_SCAN as f64;
            let dk = denominator(tk);
            if dk.is_nan() || dk <= 1e-8 * scale {
                return Some(locate(&mut denominator, left.0, tk, left.1, dk));
            }
            left = (tk, dk);
        }
        None
    }

    /// One accepted step `[t_prev, t_curr]`: its events, located on the
    /// dense output ([`Recorder::scan`]), then its samples before the first
    /// event that stops the run.
    fn step<Y: Buffer, I: Interpolation<f64, Y> + ?Sized>(
        &mut self,
        (t_prev, y_prev): (f64, &Y),
        (t_curr, y_curr): (f64, &Y),
        interpolator: &mut I,
    ) -> ControlFlag<f64, Y> {
        if t_curr <= t_prev {
            // the solver's first call, at the initial state
            return ControlFlag::Continue;
        }
        self.accepted += 1;
        let y = y_curr.as_ref();
        let events = events(self.model, y);
        self.system.rates(y, &mut self.rates_curr);
        let rates_prev = std::mem::take(&mut self.rates_prev);
        let rates_curr = std::mem::take(&mut self.rates_curr);
        let mut dense = Dense::new(
            interpolator,
            (t_prev, y_prev, &rates_prev),
            (t_curr, y_curr, &rates_curr),
        );
        let flag = self.step_on(&mut dense, t_prev, (t_curr, y), events);
        // the end of this step is the start of the next
        self.rates_prev = rates_curr;
        self.rates_curr = rates_prev;
        flag
    }

    /// [`Recorder::step`] on the step's dense output, with the event
    /// quantities at its end.
    fn step_on<Y: Buffer, I: Interpolation<f64, Y> + ?Sized>(
        &mut self,
        dense: &mut Dense<'_, Y, I>,
        t_prev: f64,
        (t_curr, y): (f64, &[f64]),
        events: Events,
    ) -> ControlFlag<f64, Y> {
        // The end of the valid part of this step and why it ends there.
        let monitored = monitored(self.model, y);
        // a rejected trial step beyond the valid region does not stop the
        // run, only an accepted state does
        self.system.clear_non_finite();
        let non_finite = self
            .non_finite(y, dense.rates_at_end(), &events)
            .or_else(|| monitored.non_finite().map(String::from));
        let (end, stop) = match non_finite {
            // keep the samples strictly before the step's end
            Some(quantity) => (
                t_prev,
                Some(StopReason::NonFinite {
                    quantity,
                    t: t_prev,
                }),
            ),
            None => self.scan(dense, t_prev, (t_curr, y), &events),
        };

        // The samples in (t_prev, end] (before the event time if there is one).
        while self.next < self.count && self.reads != Reads::Nothing {
            let t = self.options.sample_time(self.next);
            if t > end || (t == end && stop.is_some()) {
                break;
            }
            let Some(state) = dense.at(t) else {
                break;
            };
            if !self.record(t, state.as_ref(), t_prev) {
                return ControlFlag::Terminate;
            }
            self.next += 1;
        }

        match stop {
            None => {
                self.monitoring.update_with(&monitored);
                self.set_last(t_curr, y);
                self.previous = events;
                self.previous_domain.copy_from_slice(&self.next_domain);
                if self.observer.interrupted() {
                    self.stop = Some(StopReason::Interrupted { t: t_curr });
                    return ControlFlag::Terminate;
                }
                ControlFlag::Continue
            }
            Some(mut reason) => {
                if let Some(state) = dense.at(end) {
                    let state = state.as_ref().to_vec();
                    self.set_last(end, &state);
                    match &mut reason {
                        StopReason::LiftOff { state: s, .. }
                        | StopReason::InvalidModel { state: s, .. }
                        | StopReason::LeftDomain { state: s, .. } => *s = state,
                        _ => {}
                    }
                }
                self.stop = Some(reason);
                ControlFlag::Terminate
            }
        }
    }

    /// The first event of the step `[t_prev, t_curr]` that stops the run,
    /// and its time (`t_curr` and `None` if there is none); records theta's
    /// first crossing of pi/2 before it.
    ///
    /// Every event function (the denominator of g_n on its valid side, g_n,
    /// each domain condition, theta - pi/2) is evaluated at the step's ends
    /// and its middle on the dense output, and, where one of them comes near
    /// its bad side ([`near_bad`]), at all [`INTERIOR_POINTS`] points between
    /// the ends (the quarters);
    /// [`first_bracket`] finds where each first turns bad, a sign change
    /// between those points or a minimum between them that crosses 0, and
    /// [`locate`] narrows it to the event time. The earliest wins; g_n is
    /// looked at only before the denominator's event (it changes sign
    /// through its pole too), and a domain condition wins a tie.
    fn scan<Y: Buffer, I: Interpolation<f64, Y> + ?Sized>(
        &mut self,
        dense: &mut Dense<'_, Y, I>,
        t_prev: f64,
        (t_curr, y): (f64, &[f64]),
        events: &Events,
    ) -> (f64, Option<StopReason>) {
        let model = self.model;
        let previous = self.previous;
        let sign = if self.denominator_positive { 1.0 } else { -1.0 };
        let m = model.domain_conditions().len();

        // The event functions at the scan points: the ends, the middle, and
        // the quarters where some function comes near its bad side.
        let h = t_curr - t_prev;
        let mut ts = [0.0; POINTS];
        let mut gs = [0.0; POINTS];
        let mut ds = [0.0; POINTS];
        let mut thetas = [0.0; POINTS];
        let domain = &mut self.scan_domain;
        macro_rules! fill {
            ($k:expr, $t:expr, $state:expr) => {{
                let (k, state): (usize, &[f64]) = ($k, $state);
                ts[k] = $t;
                let (g_n, denominator) = model.normal_force_and_denominator(state);
                gs[k] = g_n;
                ds[k] = sign * denominator;
                thetas[k] = model.past_horizontal(state);
                model.domain(state, &mut domain[k * m..(k + 1) * m]);
            }};
        }
        fill!(POINTS - 1, t_curr, y);
        let middle = POINTS / 2;
        let interior = |k: usize| t_prev + h * k as f64 / (POINTS - 1) as f64;
        // the middle first on the cubic Hermite interpolant, which is
        // enough to tell that every function stays far from its bad side
        let hermite = dense.hermite_middle();
        fill!(middle, interior(middle), hermite.as_ref());
        let mut n = 3;
        ts[0] = t_prev;
        gs[0] = previous.g_n;
        ds[0] = sign * previous.denominator;
        thetas[0] = previous.theta;
        domain[..m].copy_from_slice(&self.previous_domain);
        self.next_domain
            .copy_from_slice(&domain[(POINTS - 1) * m..POINTS * m]);
        let crossing_open = self.theta_crossing.is_none();
        let near = near_bad(gs[0], gs[middle], gs[POINTS - 1])
            || near_bad(ds[0], ds[middle], ds[POINTS - 1])
            || (crossing_open
                && near_bad(
                    thetas[0].abs(),
                    thetas[middle] * thetas[0].signum(),
                    thetas[POINTS - 1] * thetas[0].signum(),
                ))
            || (0..m).any(|i| {
                near_bad(
                    domain[i],
                    domain[middle * m + i],
                    domain[(POINTS - 1) * m + i],
                )
            });
        if !near {
            // Every function stays above its bad side by more than NEAR times
            // its variation, which is more than `first_bracket` asks before
            // it looks no further (`a_step_far_from_every_event_has_none`):
            // no event in this step.
            return (t_curr, None);
        }
        {
            // the middle again on the solver's dense output, and the quarters
            let mut complete = true;
            match dense.at(interior(middle)) {
                Some(state) => fill!(middle, interior(middle), state.as_ref()),
                None => {
                    complete = false;
                    n = 2;
                }
            }
            for k in (1..POINTS - 1).filter(|&k| k != middle) {
                if !complete {
                    break;
                }
                match dense.at(interior(k)) {
                    Some(state) => fill!(k, interior(k), state.as_ref()),
                    None => complete = false,
                }
            }
            if complete {
                n = POINTS;
            }
        }
        if n < POINTS {
            // keep the points computed, in time order
            let keep: &[usize] = if n == 3 {
                &[0, middle, POINTS - 1]
            } else {
                &[0, POINTS - 1]
            };
            for (to, &from) in keep.iter().enumerate() {
                ts[to] = ts[from];
                gs[to] = gs[from];
                ds[to] = ds[from];
                thetas[to] = thetas[from];
                domain.copy_within(from * m..(from + 1) * m, to * m);
            }
        }
        let (ts, gs, ds, thetas) = (&ts[..n], &gs[..n], &ds[..n], &thetas[..n]);
        let not_positive = |v: f64| not_above(v, 0.0);

        let mut end = t_curr;
        let mut stop: Option<StopReason> = None;

        // The denominator of g_n leaving its valid sign.
        let mut denominator = |t: f64| {
            dense.at(t).map_or(f64::NAN, |y| {
                sign * model.normal_force_denominator(y.as_ref())
            })
        };
        if let Some(b) = first_bracket(ts, ds, not_positive, &mut denominator) {
            let t = locate(&mut denominator, b.a, b.b, b.va, b.vb);
            end = t;
            stop = Some(StopReason::InvalidModel {
                t,
                state: Vec::new(),
            });
        }

        // g_n reaching 0 before the denominator does.
        let mut g_n = |t: f64| {
            dense
                .at(t)
                .map_or(f64::NAN, |y| model.normal_force(y.as_ref()))
        };
        if let Some(mut b) = first_bracket(ts, gs, not_positive, &mut g_n) {
            let t_right = if stop.is_some() {
                t_prev + (end - t_prev) * (1.0 - 1e-9)
            } else {
                t_curr
            };
            let before = if b.a >= t_right {
                false
            } else if b.b > t_right {
                b.b = t_right;
                b.vb = g_n(t_right);
                not_positive(b.vb)
            } else {
                true
            };
            if before {
                let t = locate(&mut g_n, b.a, b.b, b.va, b.vb);
                // g_n also changes sign through its pole: a sign change
                // after the denominator dipped through 0 is not a lift-off
                let scale = previous.denominator.abs().max(events.denominator.abs());
                let dip = self.denominator_dip(dense, t_prev, t, previous.denominator, scale);
                end = dip.unwrap_or(t);
                let state = Vec::new();
                stop = Some(match dip {
                    Some(t) => StopReason::InvalidModel { t, state },
                    None => StopReason::LiftOff { t, state },
                });
            }
        }

        // A domain condition failing before any other event: each located
        // on its own value (positive inside), the earliest kept.
        let mut first: Option<(f64, usize)> = None;
        for (index, condition) in model.domain_conditions().iter().enumerate() {
            let values: [f64; POINTS] = std::array::from_fn(|k| {
                if k < n {
                    self.scan_domain[k * m + index]
                } else {
                    0.0
                }
            });
            let mut value = |t: f64| {
                dense
                    .at(t)
                    .map_or(f64::NAN, |y| condition_value(model, y.as_ref(), index))
            };
            let Some(b) = first_bracket(ts, &values[..n], |v| condition.violated(v), &mut value)
            else {
                continue;
            };
            let t = if not_positive(b.vb) && b.va > 0.0 {
                locate(&mut value, b.a, b.b, b.va, b.vb)
            } else {
                b.b
            };
            if t <= end && first.is_none_or(|(t_first, _)| t < t_first) {
                first = Some((t, index));
            }
        }
        if let Some((t, index)) = first {
            end = t;
            stop = Some(left_domain(model, index, t, Vec::new()));
        }

        // theta crossing pi/2, first time only.
        if self.theta_crossing.is_none() && thetas[0] != 0.0 {
            let side = thetas[0].signum();
            let signed: [f64; POINTS] = std::array::from_fn(|k| side * thetas[k.min(n - 1)]);
            let mut theta = |t: f64| {
                dense
                    .at(t)
                    .map_or(f64::NAN, |y| side * model.past_horizontal(y.as_ref()))
            };
            let finite = |v: f64| v.is_finite() && v <= 0.0;
            if let Some(b) = first_bracket(ts, &signed[..n], finite, &mut theta) {
                let t = locate(&mut theta, b.a, b.b, b.va, b.vb);
                if t <= end {
                    self.theta_crossing = Some(t);
                }
            }
        }
        (end, stop)
    }
}

/// How many times its variation over a step (the change between the ends
/// and the middle's deviation from their mean) an event function must stay
/// above its bad side at the ends and the middle of a step for the quarters
/// not to be looked at.
const NEAR: f64 = 4.0;

/// Whether an event function with values `a`, `m`, `b` at the start, middle
/// and end of a step comes near its bad side (or is there, or is not finite).
fn near_bad(a: f64, m: f64, b: f64) -> bool {
    let low = a.min(m).min(b);
    let high = a.max(m).max(b);
    let bend = (m - 0.5 * (a + b)).abs();
    not_above(low, NEAR * (high - low + bend))
}

/// The monitored quantities of `model` at `y`.
fn monitored<M: Dynamics + ?Sized>(model: &M, y: &[f64]) -> Monitored {
    Monitored {
        energy: model.energy(y),
        jellett: model.jellett(y),
        axis_norm: model.axis_norm(y),
    }
}

/// The event quantities of `model` at `y`.
fn events<M: Dynamics + ?Sized>(model: &M, y: &[f64]) -> Events {
    let (g_n, denominator) = model.normal_force_and_denominator(y);
    Events {
        g_n,
        denominator,
        theta: model.past_horizontal(y),
        outside: outside(model, y),
    }
}

/// The full sample of `model` at `(t, y)`.
fn sample<M: Dynamics + ?Sized>(model: &M, t: f64, y: &[f64]) -> Sample {
    let mut sample = Sample {
        t,
        y: Vec::with_capacity(y.len()),
        euler_state: EulerState::default(),
        g_n: 0.0,
        g_n_denominator: 0.0,
        energy: 0.0,
        jellett: None,
        axis_norm: None,
        quantities: Vec::with_capacity(model.quantity_names().len()),
    };
    fill_sample(model, t, y, &mut sample);
    sample
}

/// Makes `sample` the full sample of `model` at `(t, y)`, in the vectors it
/// has (no allocation once they have their lengths).
fn fill_sample<M: Dynamics + ?Sized>(model: &M, t: f64, y: &[f64], sample: &mut Sample) {
    sample.t = t;
    sample.y.clear();
    sample.y.extend_from_slice(y);
    sample.euler_state = model.euler_state(y);
    (sample.g_n, sample.g_n_denominator) = model.normal_force_and_denominator(y);
    sample.energy = model.energy(y);
    sample.jellett = model.jellett(y);
    sample.axis_norm = model.axis_norm(y);
    sample.quantities.clear();
    sample.quantities.resize(model.quantity_names().len(), 0.0);
    model.quantities_at(y, &sample.euler_state, &mut sample.quantities);
}

/// Makes `sample` (a sample of `model`) its state at `(t, y)`, every other
/// field NaN (for an observer that reads only the states).
fn fill_state<M: Dynamics + ?Sized>(model: &M, t: f64, y: &[f64], sample: &mut Sample) {
    sample.t = t;
    sample.y.clear();
    sample.y.extend_from_slice(y);
    sample.euler_state = EulerState::from_array([f64::NAN; 6]);
    sample.g_n = f64::NAN;
    sample.g_n_denominator = f64::NAN;
    sample.energy = f64::NAN;
    // the scratch sample has the model's Some and None already
    sample.jellett = sample.jellett.map(|_| f64::NAN);
    sample.axis_norm = sample.axis_norm.map(|_| f64::NAN);
    sample.quantities.clear();
    sample
        .quantities
        .resize(model.quantity_names().len(), f64::NAN);
}

impl<M: Dynamics + ?Sized, Y: Buffer> Solout<f64, Y> for Recorder<'_, M> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &Y,
        y_prev: &Y,
        interpolator: &mut I,
        _solution: &mut Solution<f64, Y>,
    ) -> ControlFlag<f64, Y>
    where
        I: Interpolation<f64, Y> + ?Sized,
    {
        if self.stop.is_some() {
            return ControlFlag::Terminate;
        }
        self.step((t_prev, y_prev), (t_curr, y_curr), interpolator)
    }
}

#[cfg(test)]
mod tests {
    use super::near_bad;
    use crate::TippeTop;
    use crate::simulate::scan::first_bracket;
    use crate::simulate::{
        EulerEquations, Observer, Options, Reads, Sample, simulate, simulate_streaming,
    };
    use rand::{Rng, SeedableRng, rngs::StdRng};

    /// Keeps what it is given of the samples, reading `reads` of them.
    struct Reader {
        reads: Reads,
        samples: Vec<Sample>,
    }

    impl Observer for Reader {
        fn sample(&mut self, sample: &Sample) {
            self.samples.push(sample.clone());
        }

        fn reads(&self) -> Reads {
            self.reads
        }
    }

    /// What an observer reads does not change the run: the same steps, the
    /// same samples' times and states where it reads them, the same complete
    /// first and final states, bit for bit; the fields it does not read are
    /// NaN. An observer that reads nothing gets the first and the final
    /// state only. The monitors cover the accepted steps, and the samples
    /// only for an observer that reads them whole: the same for one that
    /// counts the samples as for one that reads none.
    #[test]
    fn what_an_observer_reads_does_not_change_the_run() {
        let top = TippeTop {
            m: 0.02,
            g: 9.81,
            R: 0.02,
            alpha: 0.3,
            I1: 3.008e-6,
            I3: 3.2e-6,
            mu: 0.3,
        };
        let model = EulerEquations::new(top);
        let y0 = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];
        let options = Options {
            t_end: 2.0,
            ..Options::default()
        };
        let full = simulate(&model, &y0, &options).unwrap();
        assert_eq!(full.samples.len(), 201);
        let mut monitors = Vec::new();
        for reads in [Reads::States, Reads::Nothing] {
            let mut reader = Reader {
                reads,
                samples: Vec::new(),
            };
            let run = simulate_streaming(&model, &y0, &options, &mut reader).unwrap();
            assert_eq!(run.stats.accepted_steps, full.stats.accepted_steps);
            // the monitors over the accepted steps only, a subset of the
            // points: the same for both
            let (m, f) = (&run.monitors, &full.monitors);
            assert!(m.jellett_drift.unwrap() <= f.jellett_drift.unwrap());
            assert!(m.energy_increase <= f.energy_increase);
            monitors.push(run.monitors);
            // the dense output's three extra evaluations are made only for
            // the steps something is interpolated in
            if reads == Reads::States {
                assert_eq!(run.stats.rhs_evaluations, full.stats.rhs_evaluations);
            } else {
                assert!(run.stats.rhs_evaluations < full.stats.rhs_evaluations);
            }
            assert_eq!(run.first, full.first);
            assert_eq!(run.last, full.last);
            assert!(run.last.g_n.is_finite());
            let (first, last) = (&reader.samples[0], reader.samples.last().unwrap());
            assert_eq!(first, &full.first);
            assert_eq!(last, &full.last);
            let between = &reader.samples[1..reader.samples.len() - 1];
            match reads {
                Reads::States => {
                    assert_eq!(reader.samples.len(), full.samples.len());
                    for (seen, kept) in between.iter().zip(&full.samples[1..]) {
                        assert_eq!((seen.t, &seen.y), (kept.t, &kept.y));
                        assert!(seen.g_n.is_nan() && seen.energy.is_nan());
                        assert!(seen.jellett.is_some_and(f64::is_nan));
                        assert!(seen.euler_state.to_array().iter().all(|v| v.is_nan()));
                    }
                }
                _ => assert!(between.is_empty(), "{} samples between", between.len()),
            }
        }
        assert_eq!(
            monitors[0], monitors[1],
            "counting the samples changed the monitors"
        );
    }

    /// What lets [`super::Recorder::scan`] skip the search for brackets in
    /// a step that is not near any event: for values at the ends and the
    /// middle of a step that [`near_bad`] calls far from the bad side,
    /// [`first_bracket`] finds nothing without evaluating the function
    /// anywhere else. Checked on seeded random values of every scale, and on
    /// values just beyond the boundary of "near".
    #[test]
    fn a_step_far_from_every_event_has_none() {
        let mut rng = StdRng::seed_from_u64(25);
        let ts = [0.0, 0.5, 1.0];
        let mut checked = 0;
        for _ in 0..200_000 {
            let scale = 10f64.powf(rng.random_range(-12.0..12.0));
            let low: f64 = scale * rng.random_range(0.0..1.0);
            let (a, m, b) = (
                low + scale * rng.random_range(0.0..0.3),
                low + scale * rng.random_range(0.0..0.3),
                low + scale * rng.random_range(0.0..0.3),
            );
            if near_bad(a, m, b) {
                continue;
            }
            checked += 1;
            let found = first_bracket(
                &ts,
                &[a, m, b],
                |v| v <= 0.0,
                |t: f64| panic!("evaluated at {t} for samples {a}, {m}, {b}"),
            );
            assert_eq!(found, None, "samples {a}, {m}, {b}");
        }
        assert!(checked > 10_000, "only {checked} far samples");
        // at the boundary: the smallest value just above NEAR times the
        // variation (range plus bend)
        for offsets in [
            [0.0, 0.5, 1.0],
            [0.0, 1.0, 0.0],
            [1.0, 0.0, 1.0],
            [0.0, 3e-9, 1e-9],
        ] {
            let [a, m, b]: [f64; 3] = offsets;
            let (low, high) = (a.min(m).min(b), a.max(m).max(b));
            let bend = (m - 0.5 * (a + b)).abs();
            let base = super::NEAR * (high - low + bend) * (1.0 + 1e-9) - low;
            let (a, m, b) = (a + base, m + base, b + base);
            assert!(!near_bad(a, m, b), "{a}, {m}, {b}");
            let found = first_bracket(
                &ts,
                &[a, m, b],
                |v| v <= 0.0,
                |t: f64| panic!("evaluated at {t}"),
            );
            assert_eq!(found, None);
        }
    }
}
