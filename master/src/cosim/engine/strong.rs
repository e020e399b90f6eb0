//! The strongly coupled part of a system: the continuous states of its
//! Model Exchange components integrated as one ODE by diffsol's BDF
//! (variable order and step, for stiff systems), with the FMUs' directional
//! derivatives as its Jacobian (docs/cosim.md).
//!
//! * Every right-hand side sets each component's time and states, then its
//!   connected inputs in signal order (so that outputs which feed through
//!   are consistent) and reads its derivatives.
//! * An input from a Co-Simulation component follows the source's value and
//!   output derivative at the communication step's start (held, when the
//!   source serves no derivatives). When that line does not continue the
//!   previous step's, the solver restarts.
//! * The Jacobian applies the chain rule through the connections: each
//!   component's directional derivative with respect to its states and its
//!   connected inputs, seeded with the changes of the outputs feeding them.
//!   A component without `providesDirectionalDerivative` makes the whole
//!   product a finite difference of the right-hand side.
//! * Time events (`nextEventTime`) end an integration: every component goes
//!   through event mode, and the solver restarts from the new states. After
//!   each accepted step, `fmi2CompletedIntegratorStep` goes to every
//!   component, unless each says it needs none
//!   (`completedIntegratorStepNotNeeded`).
//!   Components with event indicators are refused ([`crate::cosim::Plan`]).

use std::cell::{Cell, RefCell};

use diffsol::{
    BdfState, NalgebraContext, NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder, OdeEquations,
    OdeSolverMethod, OdeSolverProblem, OdeSolverState, OdeSolverStopReason, Vector,
};

use diffsol::ode_solver::state::StateCommon;

use super::{in_component, with_sources, CosimObserver, Node, Recorder, Run};
use crate::importer::Session;
use crate::{Fmu, MasterError};

/// Most event iterations at one instant.
const MAX_EVENT_ITERATIONS: usize = 100;

/// What a Model Exchange component adds to its node.
pub(super) struct MeParts {
    state_vrs: Vec<u32>,
    derivative_vrs: Vec<u32>,
    /// The directional derivative's knowns (states, connected inputs) and
    /// unknowns (derivatives, connected outputs).
    knowns: Vec<u32>,
    unknowns: Vec<u32>,
    seed: Vec<f64>,
    change: Vec<f64>,
    /// The connected outputs' changes along the latest Jacobian direction.
    output_changes: Vec<f64>,
    /// The connected outputs at the latest evaluation.
    live: Vec<f64>,
    exact_jacobian: bool,
    /// Whether it needs `fmi2CompletedIntegratorStep` (it may say it does not).
    completion_needed: bool,
    next_event: Option<f64>,
}

impl MeParts {
    /// The continuous states of `fmu` and what its Jacobian needs.
    pub(super) fn new(fmu: &Fmu) -> MeParts {
        let (state_vrs, derivative_vrs) = fmu
            .info
            .continuous_states()
            .iter()
            .map(|(state, derivative)| (state.value_reference, derivative.value_reference))
            .unzip();
        MeParts {
            state_vrs,
            derivative_vrs,
            knowns: Vec::new(),
            unknowns: Vec::new(),
            seed: Vec::new(),
            change: Vec::new(),
            output_changes: Vec::new(),
            live: Vec::new(),
            exact_jacobian: fmu.info.me_can("providesDirectionalDerivative"),
            completion_needed: !fmu.info.me_can("completedIntegratorStepNotNeeded"),
            next_event: None,
        }
    }

    /// The number of continuous states.
    fn states(&self) -> usize {
        self.state_vrs.len()
    }

    /// Takes the node's connected inputs and outputs.
    pub(super) fn connect(&mut self, inputs: &[u32], outputs: &[u32]) {
        self.knowns = [&self.state_vrs[..], inputs].concat();
        self.unknowns = [&self.derivative_vrs[..], outputs].concat();
        self.seed = vec![0.0; self.knowns.len()];
        self.change = vec![0.0; self.unknowns.len()];
        self.output_changes = vec![0.0; outputs.len()];
        self.live = vec![0.0; outputs.len()];
    }

    /// From Event Mode (after initialisation or an event) to Continuous-Time
    /// Mode: the event iteration, then the next time event.
    pub(super) fn settle(&mut self, session: &mut Session<'_>, t: f64) -> Result<(), MasterError> {
        for _ in 0..MAX_EVENT_ITERATIONS {
            let info = session.new_discrete_states()?;
            if info.terminate_simulation {
                return Err(MasterError::Experiment(format!(
                    "the FMU asks to end the run at t = {t} s"
                )));
            }
            if !info.new_discrete_states_needed {
                if let Some(next) = info
                    .next_event_time
                    .filter(|next| next.is_nan() || *next <= t)
                {
                    // Time would not advance past it: refused, not looped on.
                    return Err(MasterError::Experiment(format!(
                        "after its event at t = {t} s the FMU gives its next time event at \
                         t = {next} s, not later"
                    )));
                }
                session.enter_continuous_time_mode()?;
                self.next_event = info.next_event_time;
                return Ok(());
            }
        }
        Err(MasterError::Experiment(format!(
            "the event iteration at t = {t} s does not end after {MAX_EVENT_ITERATIONS} rounds"
        )))
    }
}

/// The Model Exchange components and where their states sit in the ODE's.
struct Cluster {
    /// Model Exchange nodes in signal order.
    members: Vec<usize>,
    /// Each node's first state in the ODE's state vector (by node index).
    offsets: Vec<usize>,
    /// The ODE's size.
    n: usize,
    exact_jacobian: bool,
    /// Whether any member needs `fmi2CompletedIntegratorStep`.
    completion_needed: bool,
}

fn parts<'a>(node: &'a Node<'_>) -> &'a MeParts {
    node.me.as_ref().expect("a member runs as Model Exchange")
}

impl Cluster {
    fn new(nodes: &[Node<'_>], signal_order: &[usize]) -> Cluster {
        let members: Vec<usize> = signal_order
            .iter()
            .copied()
            .filter(|&k| nodes[k].me.is_some())
            .collect();
        let mut offsets = vec![0; nodes.len()];
        let mut n = 0;
        for (k, node) in nodes.iter().enumerate() {
            offsets[k] = n;
            n += node.me.as_ref().map_or(0, MeParts::states);
        }
        let exact_jacobian = members.iter().all(|&k| parts(&nodes[k]).exact_jacobian);
        let completion_needed = members.iter().any(|&k| parts(&nodes[k]).completion_needed);
        Cluster {
            members,
            offsets,
            n,
            exact_jacobian,
            completion_needed,
        }
    }

    fn names(&self, nodes: &[Node<'_>]) -> String {
        self.members
            .iter()
            .map(|&k| nodes[k].name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The states of node `k` in the ODE's vector `x`.
    fn range(&self, nodes: &[Node<'_>], k: usize) -> std::ops::Range<usize> {
        self.offsets[k]..self.offsets[k] + parts(&nodes[k]).states()
    }

    /// `read` of every member with states into its part of `values`.
    fn per_member(
        &self,
        nodes: &mut [Node<'_>],
        values: &mut [f64],
        read: impl Fn(&mut Session<'_>, &mut [f64]) -> Result<(), MasterError>,
    ) -> Result<(), MasterError> {
        for &k in &self.members {
            let range = self.range(nodes, k);
            let node = &mut nodes[k];
            if !range.is_empty() {
                read(&mut node.session, &mut values[range]).map_err(in_component(&node.name))?;
            }
        }
        Ok(())
    }

    /// Reads every member's continuous states into `x`.
    fn read_states(&self, nodes: &mut [Node<'_>], x: &mut [f64]) -> Result<(), MasterError> {
        self.per_member(nodes, x, |session, x| session.states(x))
    }

    /// Every state's nominal value.
    fn nominals(&self, nodes: &mut [Node<'_>]) -> Result<Vec<f64>, MasterError> {
        let mut nominals = vec![1.0; self.n];
        self.per_member(nodes, &mut nominals, |session, x| session.nominals(x))?;
        Ok(nominals
            .into_iter()
            .map(|x| if x.is_finite() && x > 0.0 { x } else { 1.0 })
            .collect())
    }

    /// Sets time `t` and states `x` on every member, then its inputs in
    /// signal order; a Co-Simulation source follows its line from `origin`.
    fn evaluate(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        origin: f64,
        x: &[f64],
    ) -> Result<(), MasterError> {
        for &k in &self.members {
            let range = self.range(nodes, k);
            let node = &mut nodes[k];
            node.session.set_time(t).map_err(in_component(&node.name))?;
            if !range.is_empty() {
                node.session
                    .set_states(&x[range])
                    .map_err(in_component(&node.name))?;
            }
            read_live(node)?;
        }
        for &k in &self.members {
            let (node, sources) = with_sources(nodes, k);
            if node.input_vrs.is_empty() {
                continue;
            }
            let own = &node.me.as_ref().expect("a member").live;
            for (value, feed) in node.values.iter_mut().zip(&node.feeds) {
                if feed.source == k {
                    // Fed back from its own state output.
                    *value = feed.factor * own[feed.slot] + feed.offset;
                    continue;
                }
                let source = sources.get(feed.source);
                let at = match source.me.as_ref() {
                    Some(me) => me.live[feed.slot],
                    None if source.serves_derivatives => {
                        source.now[feed.slot] + source.slopes[feed.slot] * (t - origin)
                    }
                    None => source.now[feed.slot],
                };
                *value = feed.factor * at + feed.offset;
            }
            node.session
                .set_reals(&node.input_vrs, &node.values)
                .map_err(in_component(&node.name))?;
            if node.feeds_through {
                read_live(node)?;
            }
        }
        Ok(())
    }

    /// The ODE's right-hand side at `t`, `x`.
    fn derivatives(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        origin: f64,
        x: &[f64],
        dx: &mut [f64],
    ) -> Result<(), MasterError> {
        self.evaluate(nodes, t, origin, x)?;
        self.per_member(nodes, dx, |session, dx| session.derivatives(dx))
    }

    /// The Jacobian at `t`, `x` times `v`, into `out`.
    fn jacobian_times(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        origin: f64,
        x: &[f64],
        v: &[f64],
        out: &mut [f64],
    ) -> Result<(), MasterError> {
        if !self.exact_jacobian {
            return self.difference_quotient(nodes, t, origin, x, v, out);
        }
        self.evaluate(nodes, t, origin, x)?;
        // Outputs that do not feed through change with the states alone
        // (and a component fed back from its own state outputs needs those
        // before its own product).
        for &k in &self.members {
            let self_fed = nodes[k].feeds.iter().any(|f| f.source == k);
            if !nodes[k].feeds_through || self_fed {
                let range = self.range(nodes, k);
                let node = &mut nodes[k];
                let me = node.me.as_mut().expect("a member");
                let nx = range.len();
                me.output_changes.fill(0.0);
                if v[range.clone()].iter().any(|d| *d != 0.0) && !me.output_changes.is_empty() {
                    node.session
                        .directional_derivative(
                            &me.unknowns[nx..],
                            &me.state_vrs,
                            &v[range],
                            &mut me.output_changes,
                        )
                        .map_err(in_component(&node.name))?;
                }
            }
        }
        for &k in &self.members {
            let range = self.range(nodes, k);
            let nx = range.len();
            let (node, sources) = with_sources(nodes, k);
            let me = node.me.as_mut().expect("a member");
            me.seed[..nx].copy_from_slice(&v[range.clone()]);
            for (seed, feed) in me.seed[nx..].iter_mut().zip(&node.feeds) {
                *seed = if feed.source == k {
                    feed.factor * me.output_changes[feed.slot]
                } else {
                    sources
                        .get(feed.source)
                        .me
                        .as_ref()
                        .map_or(0.0, |source| feed.factor * source.output_changes[feed.slot])
                };
            }
            let through = if node.feeds_through {
                me.unknowns.len()
            } else {
                nx
            };
            me.change.fill(0.0);
            if me.seed.iter().any(|d| *d != 0.0) && through > 0 {
                node.session
                    .directional_derivative(
                        &me.unknowns[..through],
                        &me.knowns,
                        &me.seed,
                        &mut me.change[..through],
                    )
                    .map_err(in_component(&node.name))?;
            }
            out[range].copy_from_slice(&me.change[..nx]);
            if node.feeds_through {
                me.output_changes.copy_from_slice(&me.change[nx..]);
            }
        }
        Ok(())
    }

    /// `(f(x + e v) - f(x)) / e`, for FMUs without directional derivatives.
    fn difference_quotient(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        origin: f64,
        x: &[f64],
        v: &[f64],
        out: &mut [f64],
    ) -> Result<(), MasterError> {
        let size = |u: &[f64]| u.iter().map(|a| a * a).sum::<f64>().sqrt();
        let norm = size(v);
        if norm == 0.0 {
            out.fill(0.0);
            return Ok(());
        }
        let e = f64::EPSILON.sqrt() * (1.0 + size(x)) / norm;
        let moved: Vec<f64> = x.iter().zip(v).map(|(a, d)| a + e * d).collect();
        let mut base = vec![0.0; x.len()];
        self.derivatives(nodes, t, origin, x, &mut base)?;
        self.derivatives(nodes, t, origin, &moved, out)?;
        for (o, b) in out.iter_mut().zip(&base) {
            *o = (*o - b) / e;
        }
        Ok(())
    }

    /// After an accepted solver step at `t`, `x`: `fmi2CompletedIntegratorStep`
    /// on every member; whether one asks for event mode.
    fn completed(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        origin: f64,
        x: &[f64],
    ) -> Result<bool, MasterError> {
        self.evaluate(nodes, t, origin, x)?;
        let mut event = false;
        for &k in &self.members {
            let node = &mut nodes[k];
            let (enter, terminate) = node
                .session
                .completed_integrator_step()
                .map_err(in_component(&node.name))?;
            if terminate {
                return Err(in_component(&node.name)(MasterError::Experiment(format!(
                    "the FMU asks to end the run at t = {t} s"
                ))));
            }
            event |= enter;
        }
        Ok(event)
    }

    /// Event mode at `t` for every member; the states after it into `x`.
    fn handle_events(
        &self,
        nodes: &mut [Node<'_>],
        t: f64,
        x: &mut [f64],
    ) -> Result<(), MasterError> {
        for &k in &self.members {
            let node = &mut nodes[k];
            node.session
                .enter_event_mode()
                .map_err(in_component(&node.name))?;
        }
        for &k in &self.members {
            let node = &mut nodes[k];
            let me = node.me.as_mut().expect("a member");
            me.settle(&mut node.session, t)
                .map_err(in_component(&node.name))?;
        }
        self.read_states(nodes, x)
    }

    /// The earliest time event of any member.
    fn next_event(&self, nodes: &[Node<'_>]) -> Option<f64> {
        self.members
            .iter()
            .filter_map(|&k| parts(&nodes[k]).next_event)
            .min_by(f64::total_cmp)
    }
}

/// Reads a member's connected outputs into its live values.
fn read_live(node: &mut Node<'_>) -> Result<(), MasterError> {
    let me = node.me.as_mut().expect("a member");
    node.session
        .get_reals(&node.output_vrs, &mut me.live)
        .map_err(in_component(&node.name))
}

/// A solver state at `t` with states `x` and their derivatives `dx`, with
/// no history (a restart).
fn fresh_state<Eqn>(
    problem: &OdeSolverProblem<Eqn>,
    t: f64,
    x: &[f64],
    dx: &[f64],
) -> BdfState<NalgebraVec<f64>>
where
    Eqn: OdeEquations<T = f64, V = NalgebraVec<f64>, C = NalgebraContext>,
{
    let ctx = *problem.atol.context();
    let empty = || NalgebraVec::zeros(0, ctx);
    let mut state = BdfState::new_from_common(StateCommon {
        y: NalgebraVec::from_slice(x, ctx),
        dy: NalgebraVec::from_slice(dx, ctx),
        g: empty(),
        dg: empty(),
        s: empty(),
        ds: empty(),
        sg: empty(),
        dsg: empty(),
        t,
        h: problem.h0,
    });
    state.set_initial_step_size(problem, 1);
    // A solver takes a new state as it is: its history starts here.
    state.initialise_diff_to_first_order();
    state
}

/// Runs every communication step of `run` with its Model Exchange
/// components integrated together between them.
pub(super) fn run(
    run: &Run<'_, '_>,
    recorder: &mut Recorder,
    observer: &mut dyn CosimObserver,
) -> Result<(), MasterError> {
    let (cluster, x0, nominals) = {
        let nodes = &mut *run.nodes.borrow_mut();
        let cluster = Cluster::new(nodes, &run.plan.signal_order);
        let mut x0 = vec![0.0; cluster.n];
        cluster.read_states(nodes, &mut x0)?;
        let nominals = cluster.nominals(nodes)?;
        (cluster, x0, nominals)
    };
    let names = cluster.names(&run.nodes.borrow());
    if cluster.n == 0 {
        return Err(MasterError::Experiment(format!(
            "the Model Exchange components ({names}) have no continuous states: run them as \
             CoSimulation"
        )));
    }
    let tolerance = run.options.tolerance;
    // The time the Co-Simulation sources' lines start from.
    let origin = Cell::new(run.options.start);
    let failure: RefCell<Option<MasterError>> = RefCell::new(None);
    let start = RefCell::new(x0);
    let guarded = |out: &mut [f64], f: &dyn Fn(&mut [f64]) -> Result<(), MasterError>| {
        if failure.borrow().is_some() {
            out.fill(f64::NAN);
        } else if let Err(e) = f(out) {
            *failure.borrow_mut() = Some(e);
            out.fill(f64::NAN);
        }
    };
    let rhs = |x: &[f64], _: &[f64], t: f64, dx: &mut [f64]| {
        guarded(dx, &|dx| {
            cluster.derivatives(&mut run.nodes.borrow_mut(), t, origin.get(), x, dx)
        })
    };
    let jacobian = |x: &[f64], _: &[f64], t: f64, v: &[f64], out: &mut [f64]| {
        guarded(out, &|out| {
            cluster.jacobian_times(&mut run.nodes.borrow_mut(), t, origin.get(), x, v, out)
        })
    };
    let init = |_: &[f64], _: f64, x: &mut [f64]| x.copy_from_slice(&start.borrow());
    let solver_failed = |e: diffsol::DiffsolError, t: f64| -> MasterError {
        failure.borrow_mut().take().unwrap_or_else(|| {
            MasterError::Experiment(format!(
                "the strongly coupled part ({names}) fails at t = {t} s: {e}"
            ))
        })
    };
    let problem = OdeBuilder::<NalgebraMat<f64>>::new()
        .t0(run.options.start)
        .h0(run.h * 1e-3)
        .rtol(tolerance)
        .atol(nominals.iter().map(|x| tolerance * x))
        .rhs_implicit(rhs, jacobian)
        .init(init, cluster.n)
        .build()
        .map_err(|e| solver_failed(e, run.options.start))?;
    let mut solver = problem
        .bdf::<NalgebraLU<f64>>()
        .map_err(|e| solver_failed(e, run.options.start))?;
    solver.config_mut().maximum_number_timesteps = usize::MAX;
    let mut x = vec![0.0; cluster.n];
    let mut dx = vec![0.0; cluster.n];
    // The Co-Simulation sources' lines of the last step, to see whether the
    // next one continues them (else the solver restarts).
    let mut lines: Vec<(f64, f64)> = Vec::new();
    let mut advance = |t: f64, t_end: f64| -> Result<(), MasterError> {
        let h = t_end - t;
        let slack = 1e-12 * h.max(t_end.abs());
        let restart = {
            let nodes = &*run.nodes.borrow();
            let mut restart = false;
            let mut i = 0;
            for &k in &cluster.members {
                for feed in &nodes[k].feeds {
                    let source = &nodes[feed.source];
                    if source.me.is_some() {
                        continue;
                    }
                    let slope = if source.serves_derivatives {
                        source.slopes[feed.slot]
                    } else {
                        0.0
                    };
                    let value = source.now[feed.slot];
                    if let Some(&(last_value, last_slope)) = lines.get(i) {
                        let scale = value.abs().max(slope.abs() * h).max(f64::MIN_POSITIVE);
                        let predicted = last_value + last_slope * h;
                        restart |= (predicted - value).abs() > tolerance * scale
                            || (slope - last_slope).abs() * h > tolerance * scale;
                        lines[i] = (value, slope);
                    } else {
                        lines.push((value, slope));
                    }
                    i += 1;
                }
            }
            restart
        };
        origin.set(t);
        // Restarts the solver at `at` from the states in x.
        macro_rules! restart_at {
            ($at:expr) => {{
                cluster.derivatives(&mut run.nodes.borrow_mut(), $at, t, &x, &mut dx)?;
                solver.set_state(fresh_state(&problem, $at, &x, &dx));
            }};
        }
        if restart {
            x.copy_from_slice(&solver.state().y.clone_as_vec());
            restart_at!(t);
        }
        loop {
            let next_event = cluster.next_event(&run.nodes.borrow());
            // A time event at the step's end (within rounding) is handled
            // there, so that the point records what follows it.
            let (stop, timed) = match next_event {
                Some(event) if event <= t_end + slack => {
                    (event.min(t_end).max(solver.state().t), true)
                }
                _ => (t_end, false),
            };
            let at_end = stop >= t_end - slack;
            let mut stepped_event = false;
            if stop > solver.state().t {
                solver
                    .set_stop_time(stop)
                    .map_err(|e| solver_failed(e, stop))?;
                loop {
                    let reason = solver
                        .step()
                        .map_err(|e| solver_failed(e, solver.state().t))?;
                    let at = solver.state().t;
                    if cluster.completion_needed {
                        x.copy_from_slice(&solver.state().y.clone_as_vec());
                        if cluster.completed(&mut run.nodes.borrow_mut(), at, t, &x)? {
                            // A step event: handled where the step ended.
                            cluster.handle_events(&mut run.nodes.borrow_mut(), at, &mut x)?;
                            restart_at!(at);
                            if at < stop {
                                solver
                                    .set_stop_time(stop)
                                    .map_err(|e| solver_failed(e, stop))?;
                                continue;
                            }
                            stepped_event = true;
                        }
                    }
                    if matches!(reason, OdeSolverStopReason::TstopReached) || at >= stop {
                        break;
                    }
                }
            }
            if !stepped_event {
                x.copy_from_slice(&solver.state().y.clone_as_vec());
                cluster.evaluate(&mut run.nodes.borrow_mut(), stop, t, &x)?;
                if timed {
                    cluster.handle_events(&mut run.nodes.borrow_mut(), stop, &mut x)?;
                    // Also evaluates the outputs after the event.
                    restart_at!(stop);
                }
            }
            if at_end {
                break;
            }
        }
        let nodes = &mut *run.nodes.borrow_mut();
        for &k in &cluster.members {
            let node = &mut nodes[k];
            let me = node.me.as_ref().expect("a member");
            node.next.copy_from_slice(&me.live);
            node.stepped = true;
        }
        Ok(())
    };
    for n in 0..run.steps {
        run.communication_step(n, &mut advance, recorder, observer)?;
    }
    Ok(())
}
