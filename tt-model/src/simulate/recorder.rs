//! The recorder: the solver's output hook that samples the dense output at
//! `k * dt` for the [`Observer`], updates the monitors, and locates and acts
//! on the events.

use std::f64::consts::FRAC_PI_2;

use differential_equations::control::ControlFlag;
use differential_equations::interpolate::Interpolation;
use differential_equations::solout::Solout;
use differential_equations::solution::Solution;

use crate::EulerState;
use crate::simulate::dense::Dense;
use crate::simulate::domain::{condition_value, left_domain, outside};
use crate::simulate::dynamics::state_name;
use crate::simulate::monitors::Monitoring;
use crate::simulate::roots::locate;
use crate::simulate::system::{Buffer, System};
use crate::simulate::{Dynamics, InputError, Method, Observer, Options, Sample, StopReason};

/// How many points of a step before a located lift-off are checked for a
/// dip of the g_n denominator through 0 (see [`Recorder::denominator_dip`]).
const DIP_SCAN: usize = 32;

/// The event quantities at one state, cheap enough for every step.
#[derive(Debug, Clone, Copy)]
struct Events {
    g_n: f64,
    denominator: f64,
    /// `theta - pi/2`.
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
    /// Scratch space for the rates at an accepted state.
    rates: Vec<f64>,
    /// The event quantities at the last accepted step.
    previous: Events,
    /// The sample being made (see [`Recorder::record`]).
    scratch: Sample,
    /// The sign of the g_n denominator where the model is valid.
    denominator_positive: bool,
    pub(crate) stop: Option<StopReason>,
    pub(crate) theta_crossing: Option<f64>,
    pub(crate) accepted: usize,
    /// Whether the solver's dense output needs [`Dense`]'s DOP853 correction.
    correct_dense_output: bool,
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
            observer,
            scratch: first.clone(),
            first: first.clone(),
            next: 1,
            count: options.sample_count(),
            emitted_t: 0.0,
            last_t: 0.0,
            last_y: y0.to_vec(),
            rates: vec![0.0; y0.len()],
            previous: events,
            denominator_positive,
            stop: None,
            theta_crossing: None,
            accepted: 0,
            correct_dense_output: options.method == Method::Dop853,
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
            .non_finite(y0, &events)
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

    /// The first non-finite quantity among the state, its rates and its
    /// event quantities. The rates are evaluated again only if the solver
    /// met a non-finite rate since the last accepted step: a rejected trial
    /// step beyond the valid region does not stop the run, only an accepted
    /// state does.
    fn non_finite(&mut self, y: &[f64], events: &Events) -> Option<String> {
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Some(state_name(self.model, i));
        }
        if self.system.non_finite().is_some() || self.accepted == 0 {
            self.model.rhs(y, &mut self.rates);
            self.system.clear_non_finite();
            if let Some(i) = self.rates.iter().position(|v| !v.is_finite()) {
                return Some(format!("d({})/dt", state_name(self.model, i)));
            }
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

    /// Gives the sample at `(t, y)` to the observer; false if the run must
    /// stop (a monitored quantity is not finite). The sample is made in
    /// [`Recorder::scratch`], whose vectors every sample reuses.
    fn record(&mut self, t: f64, y: &[f64], previous_t: f64) -> bool {
        fill_sample(self.model, t, y, &mut self.scratch);
        let sample = &self.scratch;
        if let Some(quantity) = Monitoring::non_finite(sample) {
            self.stop = Some(StopReason::NonFinite {
                quantity: quantity.into(),
                t: previous_t,
            });
            return false;
        }
        self.monitoring.update(sample);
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
        dense: &mut Dense<'_, M, Y, I>,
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

    /// One accepted step `[t_prev, t_curr]`.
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
        let previous = self.previous;
        self.accepted += 1;
        let y = y_curr.as_ref();
        let events = events(self.model, y);
        let model = self.model;
        let mut dense = Dense::new(
            interpolator,
            self.system,
            (t_prev, y_prev),
            (t_curr, y_curr),
            self.correct_dense_output,
        );

        // The end of the valid part of this step and why it ends there.
        let mut end = t_curr;
        let mut stop: Option<StopReason> = None;
        if let Some(quantity) = self.non_finite(y, &events) {
            // Keep the samples strictly before the step's end.
            end = t_prev;
            stop = Some(StopReason::NonFinite {
                quantity,
                t: t_prev,
            });
        } else {
            if self.denominator_changed(events.denominator) {
                let sign = if self.denominator_positive { 1.0 } else { -1.0 };
                let t = locate(
                    |t| {
                        dense.at(t).map_or(f64::NAN, |y| {
                            sign * model.normal_force_denominator(y.as_ref())
                        })
                    },
                    t_prev,
                    t_curr,
                    sign * previous.denominator,
                    sign * events.denominator,
                );
                end = t;
                stop = Some(StopReason::InvalidModel {
                    t,
                    state: Vec::new(),
                });
            }
            // g_n reaching 0 before the denominator does (g_n also changes
            // sign where the denominator does, through its pole: look only
            // before that).
            let t_right = if stop.is_some() {
                t_prev + (end - t_prev) * (1.0 - 1e-9)
            } else {
                t_curr
            };
            let g_right = if stop.is_some() {
                dense
                    .at(t_right)
                    .map_or(f64::NAN, |y| model.normal_force(y.as_ref()))
            } else {
                events.g_n
            };
            if g_right <= 0.0 && previous.g_n > 0.0 {
                let t = locate(
                    |t| {
                        dense
                            .at(t)
                            .map_or(f64::NAN, |y| model.normal_force(y.as_ref()))
                    },
                    t_prev,
                    t_right,
                    previous.g_n,
                    g_right,
                );
                // g_n also changes sign through its pole: a sign change
                // after the denominator dipped through 0 is not a lift-off
                let scale = previous.denominator.abs().max(events.denominator.abs());
                let dip = self.denominator_dip(&mut dense, t_prev, t, previous.denominator, scale);
                end = dip.unwrap_or(t);
                let state = Vec::new();
                stop = Some(match dip {
                    Some(t) => StopReason::InvalidModel { t, state },
                    None => StopReason::LiftOff { t, state },
                });
            }
        }

        // A domain condition failing before any other event: each failing
        // one located on its own value (positive inside), the earliest kept.
        if events.outside.is_some() && previous.outside.is_none() {
            let t_right = if stop.is_some() { end } else { t_curr };
            let mut first: Option<(f64, usize)> = None;
            for index in 0..model.domain_conditions().len() {
                let value_right = if stop.is_some() {
                    dense
                        .at(t_right)
                        .map_or(f64::NAN, |y| condition_value(model, y.as_ref(), index))
                } else {
                    condition_value(model, y, index)
                };
                let value_left = condition_value(model, y_prev.as_ref(), index);
                let crossed = value_right <= 0.0 || value_right.is_nan();
                let t = if crossed && value_left > 0.0 {
                    locate(
                        |t| {
                            dense
                                .at(t)
                                .map_or(f64::NAN, |y| condition_value(model, y.as_ref(), index))
                        },
                        t_prev,
                        t_right,
                        value_left,
                        value_right,
                    )
                } else if stop.is_none() && model.domain_conditions()[index].violated(value_right) {
                    // violated at the step's end without a sign change (a
                    // strict condition at exactly 0)
                    t_curr
                } else {
                    continue;
                };
                if first.is_none_or(|(t_first, _)| t < t_first) {
                    first = Some((t, index));
                }
            }
            if let Some((t, index)) = first {
                end = t;
                stop = Some(left_domain(model, index, t, Vec::new()));
            }
        }

        // theta crossing pi/2, first time only.
        if self.theta_crossing.is_none()
            && events.theta.is_finite()
            && (previous.theta > 0.0) != (events.theta > 0.0)
        {
            let sign = if previous.theta > 0.0 { 1.0 } else { -1.0 };
            let t = locate(
                |t| {
                    dense
                        .at(t)
                        .map_or(f64::NAN, |y| sign * (model.theta(y.as_ref()) - FRAC_PI_2))
                },
                t_prev,
                t_curr,
                sign * previous.theta,
                sign * events.theta,
            );
            if t <= end {
                self.theta_crossing = Some(t);
            }
        }

        // The samples in (t_prev, end] (before the event time if there is one).
        while self.next < self.count {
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
                self.set_last(t_curr, y);
                self.previous = events;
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
}

/// The event quantities of `model` at `y`.
fn events<M: Dynamics + ?Sized>(model: &M, y: &[f64]) -> Events {
    Events {
        g_n: model.normal_force(y),
        denominator: model.normal_force_denominator(y),
        theta: model.theta(y) - FRAC_PI_2,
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
    sample.g_n = model.normal_force(y);
    sample.g_n_denominator = model.normal_force_denominator(y);
    sample.energy = model.energy(y);
    sample.jellett = model.jellett(y);
    sample.axis_norm = model.axis_norm(y);
    sample.quantities.clear();
    sample.quantities.resize(model.quantity_names().len(), 0.0);
    model.quantities_at(y, &sample.euler_state, &mut sample.quantities);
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
