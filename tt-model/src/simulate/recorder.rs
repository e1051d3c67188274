//! The recorder: the solver's output hook that samples the dense output at
//! `k * dt`, evaluates the monitors, and locates and acts on the events.

use std::f64::consts::FRAC_PI_2;

use differential_equations::control::ControlFlag;
use differential_equations::interpolate::Interpolation;
use differential_equations::solout::Solout;
use differential_equations::solution::Solution;

use crate::simulate::dense::Dense;
use crate::simulate::outcome::{Monitors, Sample, StopReason};
use crate::simulate::roots::locate;
use crate::simulate::system::{Buffer, System};
use crate::simulate::{Dynamics, Options};

/// How many points of a step before a located lift-off are checked for a
/// dip of the g_n denominator through 0 (see [`Recorder::denominator_dip`]).
const DIP_SCAN: usize = 32;

/// The most domain conditions evaluated on the stack.
const STACK_CONDITIONS: usize = 16;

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
    /// Called with every sample as it is made.
    on_sample: &'a mut dyn FnMut(&Sample),
    pub(crate) samples: Vec<Sample>,
    /// The index of the next sample time.
    next: usize,
    /// The number of sample times.
    count: usize,
    /// The last accepted state (or the event state), as a sample.
    pub(crate) last: Option<Sample>,
    /// The event quantities at the last accepted step.
    previous: Option<Events>,
    /// The sign of the g_n denominator at the start.
    denominator_positive: bool,
    pub(crate) stop: Option<StopReason>,
    pub(crate) theta_crossing: Option<f64>,
    pub(crate) accepted: usize,
    /// Whether the solver's dense output needs [`Dense`]'s DOP853 correction.
    correct_dense_output: bool,
    // Monitors.
    jellett0: Option<f64>,
    energy0: f64,
    energy_min: f64,
    pub(crate) monitors: Monitors,
}

impl<'a, M: Dynamics + ?Sized> Recorder<'a, M> {
    pub(crate) fn new(
        model: &'a M,
        system: &'a System<'a, M>,
        options: Options,
        on_sample: &'a mut dyn FnMut(&Sample),
    ) -> Self {
        Recorder {
            model,
            system,
            options,
            on_sample,
            samples: Vec::with_capacity(options.sample_count().min(1 << 20)),
            next: 0,
            count: options.sample_count(),
            last: None,
            previous: None,
            denominator_positive: true,
            stop: None,
            theta_crossing: None,
            accepted: 0,
            correct_dense_output: options.method == crate::simulate::Method::Dop853,
            jellett0: None,
            energy0: 0.0,
            energy_min: f64::INFINITY,
            monitors: Monitors::default(),
        }
    }

    /// The name of state coordinate `i`.
    fn state_name(&self, i: usize) -> String {
        crate::simulate::run::state_name(self.model, i)
    }

    fn events(&self, y: &[f64]) -> Events {
        Events {
            g_n: self.model.normal_force(y),
            denominator: self.model.normal_force_denominator(y),
            theta: self.model.euler_state(y)[0] - FRAC_PI_2,
            outside: outside(self.model, y),
        }
    }

    /// The first non-finite quantity among the state and its event quantities.
    fn non_finite(&self, y: &[f64], events: &Events) -> Option<String> {
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Some(self.state_name(i));
        }
        if let Some(i) = self.system.non_finite() {
            return Some(format!("d({})/dt", self.state_name(i)));
        }
        if !events.g_n.is_finite() {
            return Some("g_n".into());
        }
        if !events.denominator.is_finite() {
            return Some("the denominator of g_n".into());
        }
        None
    }

    /// The full sample at `(t, y)`.
    fn sample(&self, t: f64, y: &[f64]) -> Sample {
        Sample {
            t,
            y: y.to_vec(),
            euler: self.model.euler_state(y),
            g_n: self.model.normal_force(y),
            g_n_denominator: self.model.normal_force_denominator(y),
            energy: self.model.energy(y),
            jellett: self.model.jellett(y),
            axis_norm: self.model.axis_norm(y),
        }
    }

    /// Updates the monitors with `sample`; the name of a non-finite monitored
    /// quantity, if there is one.
    fn monitor(&mut self, sample: &Sample) -> Option<&'static str> {
        if !sample.energy.is_finite() {
            return Some("energy");
        }
        if sample.jellett.is_some_and(|j| !j.is_finite()) {
            return Some("jellett");
        }
        if sample.axis_norm.is_some_and(|a| !a.is_finite()) {
            return Some("|e3|");
        }
        let m = &mut self.monitors;
        if self.energy_min.is_finite() {
            let increase = (sample.energy - self.energy_min).max(0.0);
            if increase > m.energy_increase {
                m.energy_increase = increase;
                m.energy_increase_relative = increase / self.energy0.abs().max(f64::MIN_POSITIVE);
            }
        }
        self.energy_min = self.energy_min.min(sample.energy);
        if let (Some(j0), Some(j)) = (self.jellett0, sample.jellett) {
            let drift = if j0 == 0.0 {
                j.abs()
            } else {
                ((j - j0) / j0).abs()
            };
            let largest = m.jellett_drift.get_or_insert(0.0);
            *largest = largest.max(drift);
        }
        if let Some(a) = sample.axis_norm {
            let largest = m.axis_norm_deviation.get_or_insert(0.0);
            *largest = largest.max((a - 1.0).abs());
        }
        None
    }

    /// Records `sample` as a sample time; false if the run must stop (a
    /// monitored quantity is not finite).
    fn record(&mut self, sample: Sample, previous_t: f64) -> bool {
        if let Some(quantity) = self.monitor(&sample) {
            self.stop = Some(StopReason::NonFinite {
                quantity: quantity.into(),
                t: previous_t,
            });
            return false;
        }
        (self.on_sample)(&sample);
        self.samples.push(sample);
        true
    }

    /// The first state: sample 0, the reference values, and the events that
    /// hold already at the start.
    fn start<Y: Buffer>(&mut self, t: f64, y: &Y) -> ControlFlag<f64, Y> {
        let y = y.as_ref();
        let events = self.events(y);
        let first = self.sample(t, y);
        self.last = Some(first.clone());
        if let Some(quantity) = self.non_finite(y, &events) {
            self.stop = Some(StopReason::NonFinite { quantity, t });
            return ControlFlag::Terminate;
        }
        self.jellett0 = first.jellett;
        self.energy0 = first.energy;
        let valid_sign = self
            .model
            .valid_denominator_sign(y)
            .unwrap_or(events.denominator.signum());
        self.denominator_positive = valid_sign > 0.0;
        self.previous = Some(events);
        if self.monitors.jellett_drift.is_none() && first.jellett.is_some() {
            self.monitors.jellett_drift = Some(0.0);
        }
        if !self.record(first, t) {
            return ControlFlag::Terminate;
        }
        self.next = 1;
        if events.denominator == 0.0 || self.denominator_changed(events.denominator) {
            self.stop = Some(StopReason::InvalidModel {
                t,
                state: y.to_vec(),
            });
            return ControlFlag::Terminate;
        }
        if let Some(index) = events.outside {
            self.stop = Some(left_domain(self.model, index, t, y.to_vec()));
            return ControlFlag::Terminate;
        }
        if events.g_n <= 0.0 {
            self.stop = Some(StopReason::LiftOff {
                t,
                state: y.to_vec(),
            });
            return ControlFlag::Terminate;
        }
        ControlFlag::Continue
    }

    /// Whether the denominator has left its initial sign.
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
        let Some(previous) = self.previous else {
            return self.start(t_curr, y_curr);
        };
        self.accepted += 1;
        let y = y_curr.as_ref();
        let events = self.events(y);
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
                    dense.at(t).map_or(f64::NAN, |y| {
                        sign * (model.euler_state(y.as_ref())[0] - FRAC_PI_2)
                    })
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
            let sample = self.sample(t, state.as_ref());
            if !self.record(sample, t_prev) {
                return ControlFlag::Terminate;
            }
            self.next += 1;
        }

        match stop {
            None => {
                self.last = Some(self.sample(t_curr, y));
                self.previous = Some(events);
                self.system.clear_non_finite();
                ControlFlag::Continue
            }
            Some(mut reason) => {
                if let Some(state) = dense.at(end) {
                    let state = state.as_ref().to_vec();
                    self.last = Some(self.sample(end, &state));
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

/// The value of domain condition `index` of `model` at `y`.
fn condition_value<M: Dynamics + ?Sized>(model: &M, y: &[f64], index: usize) -> f64 {
    let n = model.domain_conditions().len();
    if n <= STACK_CONDITIONS {
        let mut out = [0.0; STACK_CONDITIONS];
        model.domain(y, &mut out[..n]);
        out[index]
    } else {
        let mut out = vec![0.0; n];
        model.domain(y, &mut out);
        out[index]
    }
}

/// The first domain condition of `model` violated at `y`.
fn outside<M: Dynamics + ?Sized>(model: &M, y: &[f64]) -> Option<usize> {
    let conditions = model.domain_conditions();
    let n = conditions.len();
    if n == 0 {
        return None;
    }
    let check = |out: &[f64]| conditions.iter().zip(out).position(|(c, v)| c.violated(*v));
    if n <= STACK_CONDITIONS {
        let mut out = [0.0; STACK_CONDITIONS];
        model.domain(y, &mut out[..n]);
        check(&out[..n])
    } else {
        let mut out = vec![0.0; n];
        model.domain(y, &mut out);
        check(&out)
    }
}

/// The stop for leaving the domain through condition `index` at `t`.
fn left_domain<M: Dynamics + ?Sized>(
    model: &M,
    index: usize,
    t: f64,
    state: Vec<f64>,
) -> StopReason {
    let c = model.domain_conditions()[index];
    StopReason::LeftDomain {
        t,
        state,
        condition: c.text.to_string(),
        failure: c.failure.to_string(),
    }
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
