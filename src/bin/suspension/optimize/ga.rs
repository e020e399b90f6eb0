//! A mixed-integer genetic algorithm with MATLAB-like defaults: elitism,
//! tournament selection, intermediate crossover for reals and integers,
//! uniform crossover for categories, shrinking Gaussian mutation, Deb's
//! feasibility rules for constraints, stall-based stopping; and an NSGA-II
//! variant for a Pareto front of two objectives. Seeded and reproducible.

use std::cmp::Ordering;
use std::collections::HashMap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::optimize::problem::{Evaluation, Kind, Problem, Variable};

/// GA settings.
#[derive(Clone, Debug)]
pub struct Settings {
    /// Individuals per generation.
    pub population: usize,
    /// Generation limit.
    pub generations: usize,
    /// Stop when the best value's average relative change over `stall`
    /// generations is at most this.
    pub tolerance: f64,
    /// Stall generations.
    pub stall: usize,
    /// Individuals copied unchanged.
    pub elites: usize,
    /// Share of the non-elite children made by crossover (the rest mutate).
    pub crossover_fraction: f64,
    /// Random seed.
    pub seed: u64,
}

/// One evaluated design.
#[derive(Clone, Debug)]
pub struct Individual {
    /// Variable values in gene order.
    pub genes: Vec<f64>,
    /// Its evaluation.
    pub evaluation: Evaluation,
    /// Scalar fitness (lower is better).
    pub fitness: f64,
}

/// One generation's record.
#[derive(Clone, Debug)]
pub struct Generation {
    /// Generation number (0 = initial population).
    pub number: usize,
    /// Best fitness among feasible individuals (NaN if none).
    pub best: f64,
    /// Mean fitness of the feasible individuals.
    pub mean: f64,
    /// Feasible individuals.
    pub feasible: usize,
    /// Smallest violation in the population.
    pub least_violation: f64,
}

/// What a run found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The best feasible design, if any was found.
    pub best: Option<Individual>,
    /// The design that came closest to feasibility when none is feasible.
    pub closest: Individual,
    /// Per-generation history.
    pub history: Vec<Generation>,
    /// Why it stopped.
    pub stop: String,
    /// Designs evaluated (cache hits excluded).
    pub evaluations: usize,
    /// The final feasible non-dominated designs (Pareto mode only).
    pub front: Vec<Individual>,
}

/// Evaluates a batch of genomes.
pub type BatchEvaluator<'a> = dyn FnMut(&[Vec<f64>]) -> Vec<Evaluation> + 'a;

/// Deb's rules: feasible before infeasible, then by violation, then fitness.
fn better(a: &Individual, b: &Individual) -> Ordering {
    let (va, vb) = (a.evaluation.violation, b.evaluation.violation);
    if va > 0.0 || vb > 0.0 {
        return va.total_cmp(&vb);
    }
    a.fitness.total_cmp(&b.fitness)
}

fn random_gene(v: &Variable, rng: &mut ChaCha8Rng) -> f64 {
    if v.hi <= v.lo {
        return v.lo;
    }
    match v.kind {
        Kind::Continuous => rng.random_range(v.lo..=v.hi),
        Kind::Integer | Kind::Categorical => rng.random_range(v.lo as i64..=v.hi as i64) as f64,
    }
}

fn clamp(v: &Variable, x: f64) -> f64 {
    let x = x.clamp(v.lo, v.hi);
    match v.kind {
        Kind::Continuous => x,
        _ => x.round().clamp(v.lo, v.hi),
    }
}

fn crossover(vars: &[Variable], a: &[f64], b: &[f64], rng: &mut ChaCha8Rng) -> Vec<f64> {
    vars.iter()
        .zip(a.iter().zip(b))
        .map(|(v, (x, y))| match v.kind {
            Kind::Categorical => {
                if rng.random_bool(0.5) {
                    *x
                } else {
                    *y
                }
            }
            _ => {
                let r: f64 = rng.random_range(-0.25..=1.25);
                clamp(v, x + r * (y - x))
            }
        })
        .collect()
}

fn mutate(vars: &[Variable], a: &[f64], shrink: f64, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let rate = (1.0 / vars.len() as f64).max(0.3);
    let mut genes: Vec<f64> = a.to_vec();
    let mut changed = false;
    for _ in 0..2 {
        for (v, g) in vars.iter().zip(genes.iter_mut()) {
            if v.hi <= v.lo || !rng.random_bool(rate) {
                continue;
            }
            changed = true;
            let range = v.hi - v.lo;
            *g = match v.kind {
                Kind::Continuous => {
                    let normal: f64 = (0..12).map(|_| rng.random::<f64>()).sum::<f64>() - 6.0;
                    clamp(v, *g + 0.15 * range * shrink * normal)
                }
                Kind::Integer => {
                    let step = (0.15 * range * shrink).max(1.0).round() as i64;
                    let delta = rng.random_range(-step..=step);
                    clamp(v, *g + if delta == 0 { 1.0 } else { delta as f64 })
                }
                Kind::Categorical => random_gene(v, rng),
            };
        }
        if changed {
            break;
        }
    }
    genes
}

fn tournament<'a>(
    pop: &'a [Individual],
    rng: &mut ChaCha8Rng,
    order: &impl Fn(&Individual, &Individual) -> Ordering,
) -> &'a Individual {
    let a = &pop[rng.random_range(0..pop.len())];
    let b = &pop[rng.random_range(0..pop.len())];
    if order(a, b) == Ordering::Greater {
        b
    } else {
        a
    }
}

/// Evaluates with a cache keyed by the genes' bits.
struct Cached<'a, 'b> {
    problem: &'a Problem,
    evaluate: &'a mut BatchEvaluator<'b>,
    cache: HashMap<Vec<u64>, Evaluation>,
    evaluations: usize,
}

impl Cached<'_, '_> {
    fn individuals(&mut self, genomes: Vec<Vec<f64>>) -> Vec<Individual> {
        let key = |g: &Vec<f64>| g.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
        let mut missing: Vec<Vec<f64>> = Vec::new();
        for g in &genomes {
            if !self.cache.contains_key(&key(g)) && !missing.contains(g) {
                missing.push(g.clone());
            }
        }
        if !missing.is_empty() {
            let results = (self.evaluate)(&missing);
            self.evaluations += missing.len();
            for (g, e) in missing.iter().zip(results) {
                self.cache.insert(key(g), e);
            }
        }
        genomes
            .into_iter()
            .map(|g| {
                let evaluation = self.cache[&key(&g)];
                Individual {
                    fitness: self.problem.fitness(&evaluation),
                    genes: g,
                    evaluation,
                }
            })
            .collect()
    }
}

/// The seeded generator, the evaluation cache and the random initial population.
fn start<'a, 'b>(
    problem: &'a Problem,
    s: &Settings,
    evaluate: &'a mut BatchEvaluator<'b>,
) -> (ChaCha8Rng, Cached<'a, 'b>, Vec<Individual>) {
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let mut cached = Cached {
        problem,
        evaluate,
        cache: HashMap::new(),
        evaluations: 0,
    };
    let initial: Vec<Vec<f64>> = (0..s.population)
        .map(|_| {
            problem
                .variables
                .iter()
                .map(|v| random_gene(v, &mut rng))
                .collect()
        })
        .collect();
    let pop = cached.individuals(initial);
    (rng, cached, pop)
}

fn record(number: usize, pop: &[Individual]) -> Generation {
    let feasible: Vec<f64> = pop
        .iter()
        .filter(|i| i.evaluation.violation == 0.0)
        .map(|i| i.fitness)
        .collect();
    Generation {
        number,
        best: feasible.iter().copied().fold(f64::NAN, f64::min),
        mean: if feasible.is_empty() {
            f64::NAN
        } else {
            feasible.iter().sum::<f64>() / feasible.len() as f64
        },
        feasible: feasible.len(),
        least_violation: pop
            .iter()
            .map(|i| i.evaluation.violation)
            .fold(f64::INFINITY, f64::min),
    }
}

/// Minimises the problem's scalar fitness.
pub fn minimise(
    problem: &Problem,
    s: &Settings,
    evaluate: &mut BatchEvaluator,
    mut progress: impl FnMut(&Generation),
) -> Outcome {
    let vars = &problem.variables;
    let (mut rng, mut cached, mut pop) = start(problem, s, evaluate);
    pop.sort_by(better);
    let mut history = vec![record(0, &pop)];
    progress(&history[0]);
    let mut stop = format!("generation limit {} reached", s.generations);
    for generation in 1..=s.generations {
        let elites = s.elites.min(pop.len());
        let children = s.population - elites;
        let crossovers = (s.crossover_fraction * children as f64).round() as usize;
        let shrink = 1.0 - 0.9 * generation as f64 / s.generations as f64;
        let mut genomes: Vec<Vec<f64>> = Vec::with_capacity(children);
        for k in 0..children {
            let a = tournament(&pop, &mut rng, &better).genes.clone();
            if k < crossovers {
                let b = tournament(&pop, &mut rng, &better).genes.clone();
                genomes.push(crossover(vars, &a, &b, &mut rng));
            } else {
                genomes.push(mutate(vars, &a, shrink, &mut rng));
            }
        }
        let mut next: Vec<Individual> = pop[..elites].to_vec();
        next.extend(cached.individuals(genomes));
        next.sort_by(better);
        pop = next;
        let g = record(generation, &pop);
        progress(&g);
        history.push(g);
        if generation >= s.stall {
            let (old, new) = (history[generation - s.stall].best, history[generation].best);
            if old.is_finite() && new.is_finite() {
                let change = (old - new).abs() / new.abs().max(f64::MIN_POSITIVE) / s.stall as f64;
                if change <= s.tolerance {
                    stop = format!(
                        "average relative change over {} generations {change:.1e} <= tolerance {:.0e} at generation {generation}",
                        s.stall, s.tolerance
                    );
                    break;
                }
            }
        }
    }
    let best = pop.iter().find(|i| i.evaluation.violation == 0.0).cloned();
    Outcome {
        closest: pop[0].clone(),
        best,
        history,
        stop,
        evaluations: cached.evaluations,
        front: Vec::new(),
    }
}

/// Constraint-dominance of two individuals on (sensor RMS, force RMS).
fn dominates(a: &Individual, b: &Individual) -> bool {
    let (va, vb) = (a.evaluation.violation, b.evaluation.violation);
    if va > 0.0 || vb > 0.0 {
        return va < vb;
    }
    let (a1, a2) = (a.evaluation.sensor_rms, a.evaluation.force_rms);
    let (b1, b2) = (b.evaluation.sensor_rms, b.evaluation.force_rms);
    a1 <= b1 && a2 <= b2 && (a1 < b1 || a2 < b2)
}

/// Non-dominated sorting and crowding: (rank, crowding distance) per individual.
fn rank_and_crowd(pop: &[Individual]) -> Vec<(usize, f64)> {
    let n = pop.len();
    let mut rank = vec![usize::MAX; n];
    let mut current: Vec<usize> = (0..n)
        .filter(|&i| !(0..n).any(|j| dominates(&pop[j], &pop[i])))
        .collect();
    let mut level = 0;
    let mut assigned = 0;
    while !current.is_empty() {
        for &i in &current {
            rank[i] = level;
        }
        assigned += current.len();
        level += 1;
        if assigned == n {
            break;
        }
        current = (0..n)
            .filter(|&i| {
                rank[i] == usize::MAX
                    && !(0..n).any(|j| rank[j] == usize::MAX && dominates(&pop[j], &pop[i]))
            })
            .collect();
    }
    let mut crowd = vec![0.0; n];
    for r in 0..level {
        let members: Vec<usize> = (0..n).filter(|&i| rank[i] == r).collect();
        for objective in 0..2 {
            let value = |i: usize| {
                if objective == 0 {
                    pop[i].evaluation.sensor_rms
                } else {
                    pop[i].evaluation.force_rms
                }
            };
            let mut sorted = members.clone();
            sorted.sort_by(|&a, &b| value(a).total_cmp(&value(b)));
            let span = value(sorted[sorted.len() - 1]) - value(sorted[0]);
            crowd[sorted[0]] = f64::INFINITY;
            crowd[sorted[sorted.len() - 1]] = f64::INFINITY;
            if span > 0.0 && span.is_finite() {
                for k in 1..sorted.len().saturating_sub(1) {
                    crowd[sorted[k]] += (value(sorted[k + 1]) - value(sorted[k - 1])) / span;
                }
            }
        }
    }
    rank.into_iter().zip(crowd).collect()
}

/// NSGA-II on (sensor RMS, force RMS); the outcome's `front` holds the
/// feasible non-dominated designs of the last generation.
pub fn pareto(
    problem: &Problem,
    s: &Settings,
    evaluate: &mut BatchEvaluator,
    mut progress: impl FnMut(&Generation),
) -> Outcome {
    let vars = &problem.variables;
    let (mut rng, mut cached, mut pop) = start(problem, s, evaluate);
    let mut history = Vec::new();
    for generation in 1..=s.generations {
        let keys = rank_and_crowd(&pop);
        let order = |a: &Individual, b: &Individual| {
            let ia = pop.iter().position(|x| std::ptr::eq(x, a)).unwrap_or(0);
            let ib = pop.iter().position(|x| std::ptr::eq(x, b)).unwrap_or(0);
            keys[ia]
                .0
                .cmp(&keys[ib].0)
                .then(keys[ib].1.total_cmp(&keys[ia].1))
        };
        let shrink = 1.0 - 0.9 * generation as f64 / s.generations as f64;
        let crossovers = (s.crossover_fraction * s.population as f64).round() as usize;
        let genomes: Vec<Vec<f64>> = (0..s.population)
            .map(|k| {
                let a = tournament(&pop, &mut rng, &order).genes.clone();
                if k < crossovers {
                    let b = tournament(&pop, &mut rng, &order).genes.clone();
                    crossover(vars, &a, &b, &mut rng)
                } else {
                    mutate(vars, &a, shrink, &mut rng)
                }
            })
            .collect();
        let mut union = pop.clone();
        union.extend(cached.individuals(genomes));
        let keys = rank_and_crowd(&union);
        let mut index: Vec<usize> = (0..union.len()).collect();
        index.sort_by(|&a, &b| {
            keys[a]
                .0
                .cmp(&keys[b].0)
                .then(keys[b].1.total_cmp(&keys[a].1))
        });
        pop = index
            .into_iter()
            .take(s.population)
            .map(|i| union[i].clone())
            .collect();
        let g = record(generation, &pop);
        progress(&g);
        history.push(g);
    }
    let keys = rank_and_crowd(&pop);
    let mut front: Vec<Individual> = pop
        .iter()
        .zip(&keys)
        .filter(|(i, k)| k.0 == 0 && i.evaluation.violation == 0.0)
        .map(|(i, _)| i.clone())
        .collect();
    front.sort_by(|a, b| a.evaluation.sensor_rms.total_cmp(&b.evaluation.sensor_rms));
    front.dedup_by(|a, b| a.genes == b.genes);
    let mut sorted = pop.clone();
    sorted.sort_by(better);
    Outcome {
        best: front.first().cloned(),
        closest: sorted[0].clone(),
        history,
        stop: format!("{} generations", s.generations),
        evaluations: cached.evaluations,
        front,
    }
}
