//! The co-simulation master: every component of an SSP system instantiated
//! through the importer, its parameter sets applied, stepped at a fixed
//! communication step by Jacobi or Gauss–Seidel, with optional first-order
//! input extrapolation (docs/cosim.md).
//!
//! At each communication point the inputs are set in signal order
//! ([`Plan`]), so outputs that depend directly on inputs are consistent.
//! Over a step a component that interpolates its inputs
//! (`canInterpolateInputs`) gets each input's slope with
//! `fmi2SetRealInputDerivatives`:
//!
//! * from a component that has already stepped (Gauss–Seidel): the exact
//!   secant to its output at the step's end (linear interpolation);
//! * otherwise, with extrapolation on: the source's output derivative when
//!   it serves one (`maxOutputDerivativeOrder >= 1`), else the secant of its
//!   last two communication points; with extrapolation off, none (the
//!   input holds over the step).
//!
//! A component that does not interpolate gets, under Gauss–Seidel, the
//! source's value at the step's end. Any failure stops the run and names the
//! component with the FMU's own message; every instance is freed when the
//! master is dropped.
//!
//! Components with `implementation="ModelExchange"` form the system's
//! strongly coupled part ([`strong`]): their states are integrated as one
//! ODE over each communication step, before the Co-Simulation components
//! step (which then see the Model Exchange outputs at the step's end).

mod strong;

use std::cell::RefCell;

use crate::cosim::package::SspPackage;
use crate::cosim::plan::Plan;
use crate::cosim::ssv::{ParameterSet, ParameterValue};
use crate::importer::session::{typed_number, typed_value};
use crate::{Assignment, MasterError, Session};

/// Most communication steps one run may take.
const MAX_STEPS: f64 = 1e10;

/// The default relative tolerance of the strongly coupled part.
pub const DEFAULT_TOLERANCE: f64 = 1e-10;

/// The order components step in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// Every component steps from the values at the step's start.
    Jacobi,
    /// Components step one after another ([`Plan::step_order`]); later ones
    /// see the earlier ones' values at the step's end.
    GaussSeidel,
}

impl std::str::FromStr for Algorithm {
    type Err = MasterError;

    fn from_str(text: &str) -> Result<Algorithm, MasterError> {
        match text {
            "jacobi" => Ok(Algorithm::Jacobi),
            "gauss-seidel" => Ok(Algorithm::GaussSeidel),
            other => Err(MasterError::Experiment(format!(
                "algorithm '{other}' is not one of jacobi, gauss-seidel"
            ))),
        }
    }
}

/// How to run a system.
#[derive(Clone, Debug, PartialEq)]
pub struct CosimOptions {
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s]; the run takes `round((stop - start) / step)` steps.
    pub step: f64,
    /// The stepping order.
    pub algorithm: Algorithm,
    /// First-order extrapolation of the inputs over each step.
    pub extrapolate: bool,
    /// What to record at every communication point, as `component.variable`.
    pub record: Vec<String>,
    /// Relative tolerance of the strongly coupled part's integration (its
    /// absolute tolerances are this times each state's nominal value).
    pub tolerance: f64,
}

/// Receives the recorded values and the progress of a run.
pub trait CosimObserver {
    /// Before the first point: the recorded names and the number of steps.
    fn begin(&mut self, _names: &[String], _steps: u64) -> Result<(), MasterError> {
        Ok(())
    }
    /// The recorded values at time `t`, in the order of [`CosimOptions::record`].
    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), MasterError>;
    /// After step `done` of `steps`.
    fn progress(&mut self, _done: u64, _steps: u64) {}
}

/// One input of a component: where its value comes from.
#[derive(Clone, Copy, Debug)]
struct Feed {
    /// Source component and the slot of its output in that component's `now`.
    source: usize,
    slot: usize,
    factor: f64,
    offset: f64,
}

/// The recorded variables of one component and their columns in a row.
struct Recorded {
    node: usize,
    vrs: Vec<u32>,
    columns: Vec<usize>,
    values: Vec<f64>,
}

/// One component while it runs.
struct Node<'p> {
    name: String,
    session: Session<'p>,
    /// Its connected outputs and their values now, at the last point and
    /// after this step.
    output_vrs: Vec<u32>,
    now: Vec<f64>,
    last: Vec<f64>,
    next: Vec<f64>,
    /// Output derivatives now, when served and extrapolating.
    slopes: Vec<f64>,
    serves_derivatives: bool,
    /// Its connected inputs.
    input_vrs: Vec<u32>,
    feeds: Vec<Feed>,
    values: Vec<f64>,
    /// Each input's slope over the next step; `None` when nothing tells it
    /// (a held input gets no derivative, so the FMU holds it or follows
    /// what it knows itself, as the compressor's speed follows
    /// `crank.speedRate`).
    rates: Vec<Option<f64>>,
    /// The inputs with a slope and their slopes, for `fmi2SetRealInputDerivatives`.
    sloped_vrs: Vec<u32>,
    sloped_rates: Vec<f64>,
    interpolates: bool,
    /// Whether a connected output depends directly on a connected input.
    feeds_through: bool,
    stepped: bool,
    /// Its Model Exchange parts, when it runs in the strongly coupled part.
    me: Option<strong::MeParts>,
}

fn in_component(name: &str) -> impl Fn(MasterError) -> MasterError + '_ {
    move |source| MasterError::Component {
        component: name.to_string(),
        source: Box::new(source),
    }
}

impl Node<'_> {
    fn read_outputs(&mut self) -> Result<(), MasterError> {
        self.session
            .get_reals(&self.output_vrs, &mut self.now)
            .map_err(in_component(&self.name))
    }

    fn read_slopes(&mut self) -> Result<(), MasterError> {
        if self.serves_derivatives && !self.output_vrs.is_empty() {
            self.session
                .output_derivatives(&self.output_vrs, 1, &mut self.slopes)
                .map_err(in_component(&self.name))?;
        }
        Ok(())
    }
}

/// A component's connected outputs as an input's slope reads them.
#[derive(Clone, Copy)]
struct Outputs<'a> {
    now: &'a [f64],
    next: &'a [f64],
    last: &'a [f64],
    slopes: &'a [f64],
    stepped: bool,
    serves_derivatives: bool,
}

impl<'a> Outputs<'a> {
    fn of(node: &'a Node<'_>) -> Outputs<'a> {
        Outputs {
            now: &node.now,
            next: &node.next,
            last: &node.last,
            slopes: &node.slopes,
            stepped: node.stepped,
            serves_derivatives: node.serves_derivatives,
        }
    }
}

/// The components other than one, by their index in the system (a
/// component's own outputs are read from its node, never through this).
struct Sources<'a, 'p> {
    before: &'a [Node<'p>],
    after: &'a [Node<'p>],
    k: usize,
}

impl<'a, 'p> Sources<'a, 'p> {
    fn get(&self, i: usize) -> &'a Node<'p> {
        if i < self.k {
            &self.before[i]
        } else {
            &self.after[i - self.k - 1]
        }
    }
}

/// Component `k`, to change, and the others, to read.
fn with_sources<'a, 'p>(
    nodes: &'a mut [Node<'p>],
    k: usize,
) -> (&'a mut Node<'p>, Sources<'a, 'p>) {
    let (before, rest) = nodes.split_at_mut(k);
    let (node, after) = rest.split_first_mut().expect("k is a node");
    (node, Sources { before, after, k })
}

/// A system ready to run: every component instantiated.
pub struct CoSimulation<'p> {
    package: &'p SspPackage,
    plan: Plan,
    nodes: Vec<Node<'p>>,
}

impl<'p> CoSimulation<'p> {
    /// Checks the wiring of `package` and instantiates every component.
    pub fn new(package: &'p SspPackage) -> Result<CoSimulation<'p>, MasterError> {
        let plan = Plan::new(&package.system, &package.fmus)?;
        let mut nodes: Vec<Node<'p>> = Vec::with_capacity(plan.names.len());
        for (k, (name, fmu)) in plan.names.iter().zip(&package.fmus).enumerate() {
            let session = if plan.model_exchange[k] {
                Session::model_exchange(fmu, name)
            } else {
                Session::new(fmu, name)
            }
            .map_err(in_component(name))?;
            let me = plan.model_exchange[k].then(|| strong::MeParts::new(fmu));
            let mut outputs: Vec<&str> = Vec::new();
            for l in plan.links.iter().filter(|l| l.source == k) {
                if !outputs.contains(&l.output.as_str()) {
                    outputs.push(&l.output);
                }
            }
            let output_vrs = outputs
                .iter()
                .map(|o| fmu.value_reference(o))
                .collect::<Result<Vec<u32>, _>>()
                .map_err(in_component(name))?;
            let n = output_vrs.len();
            nodes.push(Node {
                name: name.clone(),
                session,
                now: vec![0.0; n],
                last: vec![0.0; n],
                next: vec![0.0; n],
                slopes: vec![0.0; n],
                serves_derivatives: fmu
                    .info
                    .capability("maxOutputDerivativeOrder")
                    .and_then(|v| v.parse::<u32>().ok())
                    .is_some_and(|order| order >= 1),
                output_vrs,
                input_vrs: Vec::new(),
                feeds: Vec::new(),
                values: Vec::new(),
                rates: Vec::new(),
                sloped_vrs: Vec::new(),
                sloped_rates: Vec::new(),
                interpolates: fmu.info.can("canInterpolateInputs"),
                feeds_through: plan.feeds_through[k],
                stepped: false,
                me,
            });
        }
        for l in &plan.links {
            let slot = nodes[l.source]
                .output_vrs
                .iter()
                .position(|vr| Some(*vr) == package.fmus[l.source].value_reference(&l.output).ok())
                .unwrap_or(0);
            let vr = package.fmus[l.target]
                .value_reference(&l.input)
                .map_err(in_component(&plan.names[l.target]))?;
            let node = &mut nodes[l.target];
            node.input_vrs.push(vr);
            node.feeds.push(Feed {
                source: l.source,
                slot,
                factor: l.factor,
                offset: l.offset,
            });
            node.values.push(0.0);
            node.rates.push(None);
        }
        for node in &mut nodes {
            let (inputs, outputs) = (node.input_vrs.clone(), node.output_vrs.clone());
            if let Some(me) = node.me.as_mut() {
                me.connect(&inputs, &outputs);
            }
        }
        Ok(CoSimulation {
            package,
            plan,
            nodes,
        })
    }

    /// The checked wiring and orders.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The start values of component `k` from the package's parameter
    /// bindings: the system's (names `component.variable`), then its own.
    fn assignments(
        &self,
        k: usize,
        sets: &[(String, ParameterSet)],
    ) -> Result<Vec<Assignment>, MasterError> {
        let system = &self.package.system;
        let component = &system.components[k];
        let fmu = &self.package.fmus[k];
        let mut out = Vec::new();
        let own = format!("{}.", component.name);
        let bindings = system
            .parameter_bindings
            .iter()
            .map(|b| (b, own.as_str()))
            .chain(component.parameter_bindings.iter().map(|b| (b, "")));
        for (binding, scope) in bindings {
            let Some((_, set)) = sets.iter().find(|(source, _)| *source == binding.source) else {
                unreachable!("parameter_sets reads every binding's set");
            };
            for (name, value) in &set.parameters {
                // SSP 1.0: the binding's prefix is prepended to every name of the set.
                let full = format!("{}{name}", binding.prefix);
                if scope.is_empty() {
                    // A component's own binding: names are its variables.
                } else if !self
                    .plan
                    .names
                    .iter()
                    .any(|c| full.starts_with(&format!("{c}.")))
                {
                    return Err(MasterError::Experiment(format!(
                        "parameter set {}: '{full}' names no component of the system \
                         (system-level names are component.variable)",
                        binding.source
                    )));
                }
                let Some(name) = full.strip_prefix(scope) else {
                    continue;
                };
                let variable = fmu.variable(name).map_err(|e| {
                    MasterError::Experiment(format!(
                        "parameter set {}: {}: {e}",
                        binding.source, component.name
                    ))
                })?;
                let typed = match value {
                    ParameterValue::Real(x, unit) => {
                        if let (Some(given), Some(own)) = (unit, &variable.unit) {
                            if given != own {
                                return Err(MasterError::Experiment(format!(
                                    "parameter set {}: {}.{name} is given in {given}, the FMU \
                                     takes {own}",
                                    binding.source, component.name
                                )));
                            }
                        }
                        typed_number(fmu, variable, *x)
                    }
                    ParameterValue::Integer(x) => typed_number(fmu, variable, f64::from(*x)),
                    ParameterValue::Boolean(x) => typed_value(fmu, variable, &x.to_string()),
                    ParameterValue::Enumeration(text) | ParameterValue::String(text) => {
                        typed_value(fmu, variable, text)
                    }
                }
                .map_err(in_component(&component.name))?;
                out.push(Assignment {
                    name: name.to_string(),
                    value_reference: variable.value_reference,
                    value: typed,
                });
            }
        }
        Ok(out)
    }

    /// Every parameter set a binding of the system names, each read once.
    fn parameter_sets(&self) -> Result<Vec<(String, ParameterSet)>, MasterError> {
        let system = &self.package.system;
        let bindings = system
            .parameter_bindings
            .iter()
            .chain(system.components.iter().flat_map(|c| &c.parameter_bindings));
        let mut sets: Vec<(String, ParameterSet)> = Vec::new();
        for binding in bindings {
            if !sets.iter().any(|(source, _)| *source == binding.source) {
                let set = self.package.parameter_set(&binding.source)?;
                sets.push((binding.source.clone(), set));
            }
        }
        Ok(sets)
    }

    /// Runs the system as `options` says, reporting to `observer`.
    pub fn run(
        &mut self,
        options: &CosimOptions,
        observer: &mut dyn CosimObserver,
    ) -> Result<(), MasterError> {
        let span = options.stop - options.start;
        if !(options.step > 0.0 && options.step.is_finite() && span > 0.0 && span.is_finite()) {
            return Err(MasterError::Experiment(format!(
                "the run from {} s to {} s by {} s is not a positive span and step",
                options.start, options.stop, options.step
            )));
        }
        if !(options.tolerance > 0.0 && options.tolerance < 1.0) {
            return Err(MasterError::Experiment(format!(
                "the tolerance {} is not in (0, 1)",
                options.tolerance
            )));
        }
        let steps = (span / options.step).round().max(1.0);
        if steps > MAX_STEPS {
            return Err(MasterError::Experiment(format!(
                "the run from {} s to {} s by {} s takes {steps:e} steps; the limit is \
                 {MAX_STEPS:e}: use a longer step",
                options.start, options.stop, options.step
            )));
        }
        let steps = steps as u64;
        let recorded = self.recorded(&options.record)?;
        let sets = self.parameter_sets()?;
        let assignments = (0..self.nodes.len())
            .map(|k| self.assignments(k, &sets))
            .collect::<Result<Vec<_>, _>>()?;
        let mut run = Run {
            plan: &self.plan,
            nodes: RefCell::new(std::mem::take(&mut self.nodes)),
            options,
            steps,
            h: span / steps as f64,
        };
        let mut recorder = Recorder {
            recorded,
            row: vec![0.0; options.record.len()],
        };
        let result = run.execute(&assignments, &mut recorder, observer);
        self.nodes = run.nodes.into_inner();
        result
    }

    /// Per component, the value references to record and their columns.
    fn recorded(&self, names: &[String]) -> Result<Vec<Recorded>, MasterError> {
        let each = names
            .iter()
            .map(|full| {
                let (component, variable) = full.split_once('.').ok_or_else(|| {
                    MasterError::Variable(format!(
                        "'{full}' is not component.variable (components: {})",
                        self.plan.names.join(", ")
                    ))
                })?;
                let k = self
                    .plan
                    .names
                    .iter()
                    .position(|n| n == component)
                    .ok_or_else(|| {
                        MasterError::Variable(format!(
                            "'{full}': the system has no component '{component}' (it has {})",
                            self.plan.names.join(", ")
                        ))
                    })?;
                let info = self.package.fmus[k]
                    .variable(variable)
                    .map_err(in_component(component))?;
                if info.kind != crate::importer::description::ValueKind::Real {
                    return Err(MasterError::Variable(format!(
                        "'{full}' is {}: only Real values are recorded",
                        info.kind.as_str()
                    )));
                }
                Ok((k, info.value_reference))
            })
            .collect::<Result<Vec<(usize, u32)>, MasterError>>()?;
        let mut groups: Vec<Recorded> = Vec::new();
        for (column, (k, vr)) in each.into_iter().enumerate() {
            match groups.iter_mut().find(|g| g.node == k) {
                Some(g) => {
                    g.vrs.push(vr);
                    g.columns.push(column);
                }
                None => groups.push(Recorded {
                    node: k,
                    vrs: vec![vr],
                    columns: vec![column],
                    values: Vec::new(),
                }),
            }
        }
        for g in &mut groups {
            g.values = vec![0.0; g.vrs.len()];
        }
        Ok(groups)
    }
}

/// One run of a system: the nodes (shared with the strongly coupled part's
/// solver callbacks, hence the cell), the steps and what is recorded.
struct Run<'r, 'p> {
    plan: &'r Plan,
    nodes: RefCell<Vec<Node<'p>>>,
    options: &'r CosimOptions,
    steps: u64,
    h: f64,
}

/// The recorded variables and the row they fill.
struct Recorder {
    recorded: Vec<Recorded>,
    row: Vec<f64>,
}

impl Run<'_, '_> {
    /// Initialises every component, runs every step and terminates.
    fn execute(
        &mut self,
        assignments: &[Vec<Assignment>],
        recorder: &mut Recorder,
        observer: &mut dyn CosimObserver,
    ) -> Result<(), MasterError> {
        let options = self.options;
        {
            let nodes = self.nodes.get_mut();
            for (node, values) in nodes.iter_mut().zip(assignments) {
                node.session
                    .enter_initialization(options.start, Some(options.stop), values)
                    .map_err(in_component(&node.name))?;
            }
            make_consistent(nodes, self.plan)?;
            for node in nodes.iter_mut() {
                node.session
                    .exit_initialization()
                    .map_err(in_component(&node.name))?;
                if let Some(me) = node.me.as_mut() {
                    me.settle(&mut node.session, options.start)
                        .map_err(in_component(&node.name))?;
                }
            }
            make_consistent(nodes, self.plan)?;
        }
        observer.begin(&options.record, self.steps)?;
        self.record(options.start, recorder, observer)?;
        if self.plan.model_exchange.iter().any(|me| *me) {
            strong::run(self, recorder, observer)?;
        } else {
            for n in 0..self.steps {
                self.communication_step(n, &mut |_, _| Ok(()), recorder, observer)?;
            }
        }
        for node in self.nodes.get_mut() {
            node.session.terminate().map_err(in_component(&node.name))?;
        }
        Ok(())
    }

    /// Communication step `n`: the strongly coupled part advances first
    /// (`advance(t, t + h)`), then the Co-Simulation components step, then
    /// every input is set in signal order and the point is recorded.
    fn communication_step(
        &self,
        n: u64,
        advance: &mut dyn FnMut(f64, f64) -> Result<(), MasterError>,
        recorder: &mut Recorder,
        observer: &mut dyn CosimObserver,
    ) -> Result<(), MasterError> {
        let (options, h) = (self.options, self.h);
        let t = options.start + n as f64 * h;
        let last_h = if n == 0 { 0.0 } else { h };
        let strongly_coupled = self.plan.model_exchange.iter().any(|me| *me);
        for node in self.nodes.borrow_mut().iter_mut() {
            // Only Co-Simulation components serve output derivatives; the
            // strongly coupled part extrapolates its Co-Simulation sources.
            if node.me.is_none() && (options.extrapolate || strongly_coupled) {
                node.read_slopes()?;
            }
        }
        advance(t, options.start + (n + 1) as f64 * h)?;
        let mut guard = self.nodes.borrow_mut();
        let nodes = &mut *guard;
        let weak = |k: &usize| nodes[*k].me.is_none();
        match options.algorithm {
            Algorithm::Jacobi => {
                let order: Vec<usize> = (0..nodes.len()).filter(weak).collect();
                for k in order {
                    step_node(nodes, k, t, h, last_h, options.extrapolate)?;
                    // Jacobi: nobody sees a value from after the step.
                    nodes[k].stepped = false;
                }
            }
            Algorithm::GaussSeidel => {
                let order: Vec<usize> = self.plan.step_order.iter().copied().filter(weak).collect();
                for k in order {
                    step_node(nodes, k, t, h, last_h, options.extrapolate)?;
                }
            }
        }
        for node in nodes.iter_mut() {
            std::mem::swap(&mut node.last, &mut node.now);
            node.now.copy_from_slice(&node.next);
            node.stepped = false;
        }
        for &k in &self.plan.signal_order {
            set_inputs(nodes, k)?;
            if nodes[k].feeds_through {
                nodes[k].read_outputs()?;
            }
        }
        drop(guard);
        self.record(options.start + (n + 1) as f64 * h, recorder, observer)?;
        observer.progress(n + 1, self.steps);
        Ok(())
    }

    fn record(
        &self,
        t: f64,
        recorder: &mut Recorder,
        observer: &mut dyn CosimObserver,
    ) -> Result<(), MasterError> {
        let nodes = &mut *self.nodes.borrow_mut();
        for g in recorder.recorded.iter_mut() {
            let node = &mut nodes[g.node];
            node.session
                .get_reals(&g.vrs, &mut g.values)
                .map_err(in_component(&node.name))?;
            for (column, value) in g.columns.iter().zip(&g.values) {
                recorder.row[*column] = *value;
            }
        }
        observer.record(t, &recorder.row)
    }
}

/// Sets component `k`'s inputs from its sources' values `now`.
fn set_inputs(nodes: &mut [Node<'_>], k: usize) -> Result<(), MasterError> {
    let (node, sources) = with_sources(nodes, k);
    if node.input_vrs.is_empty() {
        return Ok(());
    }
    for (value, feed) in node.values.iter_mut().zip(&node.feeds) {
        // A component may feed itself through a state output.
        let now = if feed.source == k {
            &node.now
        } else {
            &sources.get(feed.source).now
        };
        *value = feed.factor * now[feed.slot] + feed.offset;
    }
    node.session
        .set_reals(&node.input_vrs, &node.values)
        .map_err(in_component(&node.name))
}

/// Sets every input in signal order, reading the outputs that depend on them.
fn make_consistent(nodes: &mut [Node<'_>], plan: &Plan) -> Result<(), MasterError> {
    for node in nodes.iter_mut() {
        node.read_outputs()?;
    }
    for &k in &plan.signal_order {
        set_inputs(nodes, k)?;
        if nodes[k].feeds_through {
            nodes[k].read_outputs()?;
        }
    }
    Ok(())
}

/// The slopes of component `k`'s inputs over the step of length `h` from
/// `t`; `last_h` is the previous step (0 at the first).
fn input_rates(nodes: &mut [Node<'_>], k: usize, h: f64, last_h: f64, extrapolate: bool) {
    let (node, sources) = with_sources(nodes, k);
    for i in 0..node.feeds.len() {
        let feed = node.feeds[i];
        // A component may feed itself through a state output.
        let source = if feed.source == k {
            Outputs::of(node)
        } else {
            Outputs::of(sources.get(feed.source))
        };
        let slope = if source.stepped {
            Some((source.next[feed.slot] - source.now[feed.slot]) / h)
        } else if !extrapolate {
            None
        } else if source.serves_derivatives {
            Some(source.slopes[feed.slot])
        } else if last_h > 0.0 {
            Some((source.now[feed.slot] - source.last[feed.slot]) / last_h)
        } else {
            None
        };
        node.rates[i] = slope.map(|slope| feed.factor * slope);
    }
}

/// Steps component `k` from `t` by `h` with its input slopes.
fn step_node(
    nodes: &mut [Node<'_>],
    k: usize,
    t: f64,
    h: f64,
    last_h: f64,
    extrapolate: bool,
) -> Result<(), MasterError> {
    input_rates(nodes, k, h, last_h, extrapolate);
    let node = &mut nodes[k];
    if !node.input_vrs.is_empty() {
        if node.interpolates {
            node.sloped_vrs.clear();
            node.sloped_rates.clear();
            for (vr, rate) in node.input_vrs.iter().zip(&node.rates) {
                if let Some(rate) = rate {
                    node.sloped_vrs.push(*vr);
                    node.sloped_rates.push(*rate);
                }
            }
            if !node.sloped_vrs.is_empty() {
                node.session
                    .set_input_derivatives(&node.sloped_vrs, &node.sloped_rates)
                    .map_err(in_component(&node.name))?;
            }
        } else {
            // Without interpolation the input takes the value the slope leads to.
            for (value, rate) in node.values.iter_mut().zip(&node.rates) {
                *value += rate.unwrap_or(0.0) * h;
            }
            node.session
                .set_reals(&node.input_vrs, &node.values)
                .map_err(in_component(&node.name))?;
        }
    }
    node.session.step(t, h).map_err(in_component(&node.name))?;
    node.session
        .get_reals(&node.output_vrs, &mut node.next)
        .map_err(in_component(&node.name))?;
    node.stepped = true;
    Ok(())
}
