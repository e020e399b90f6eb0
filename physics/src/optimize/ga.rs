//! A mixed-integer genetic algorithm with MATLAB-like defaults: elitism,
//! tournament selection, intermediate crossover for reals and integers,
//! uniform crossover for categories, shrinking Gaussian mutation, Deb's
//! feasibility rules for constraints, stall-based stopping; and NSGA-II for
//! the Pareto front of any number of objectives. Seeded and reproducible.
//!
//! The optimiser knows nothing of springs or FMUs: it sees variables with
//! bounds and a batch evaluator that returns objectives and a constraint
//! violation per genome.

use std::cmp::Ordering;
use std::collections::HashMap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How a variable is searched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Any real in [lo, hi].
    Continuous,
    /// Whole numbers in [lo, hi].
    Integer,
    /// One of the whole numbers lo..=hi, unordered (a material, an arrangement).
    Categorical,
}

/// One decision variable: its kind and bounds (`lo == hi` fixes it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Search kind.
    pub kind: Kind,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl Variable {
    /// Whether the variable is free to move.
    pub fn is_free(&self) -> bool {
        self.hi > self.lo
    }
}

/// What the evaluator says of one genome: objectives to minimise (the first
/// is the fitness of [`minimise`]) and the sum of constraint violations
/// (0 when feasible).
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Objective values, lower is better.
    pub objectives: Vec<f64>,
    /// Constraint violation, 0 for a feasible design.
    pub violation: f64,
}

impl Evaluation {
    /// A design that cannot be evaluated: infinitely bad and infeasible.
    pub fn failed(objectives: usize) -> Evaluation {
        Evaluation {
            objectives: vec![f64::INFINITY; objectives],
            violation: f64::INFINITY,
        }
    }

    /// Whether every constraint holds.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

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
}

impl Individual {
    /// Scalar fitness: the first objective (lower is better).
    pub fn fitness(&self) -> f64 {
        self.evaluation.objectives[0]
    }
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
pub fn better(a: &Individual, b: &Individual) -> Ordering {
    let (va, vb) = (a.evaluation.violation, b.evaluation.violation);
    if va > 0.0 || vb > 0.0 {
        return va.total_cmp(&vb);
    }
    a.fitness().total_cmp(&b.fitness())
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
            .map(|g| Individual {
                evaluation: self.cache[&key(&g)].clone(),
                genes: g,
            })
            .collect()
    }
}

/// The seeded generator, the evaluation cache and the random initial population.
fn start<'a, 'b>(
    vars: &[Variable],
    s: &Settings,
    evaluate: &'a mut BatchEvaluator<'b>,
) -> (ChaCha8Rng, Cached<'a, 'b>, Vec<Individual>) {
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let mut cached = Cached {
        evaluate,
        cache: HashMap::new(),
        evaluations: 0,
    };
    let initial: Vec<Vec<f64>> = (0..s.population)
        .map(|_| vars.iter().map(|v| random_gene(v, &mut rng)).collect())
        .collect();
    let pop = cached.individuals(initial);
    (rng, cached, pop)
}

fn record(number: usize, pop: &[Individual]) -> Generation {
    let feasible: Vec<f64> = pop
        .iter()
        .filter(|i| i.evaluation.is_feasible())
        .map(Individual::fitness)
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

/// Minimises the first objective over `vars` under Deb's feasibility rules.
pub fn minimise(
    vars: &[Variable],
    s: &Settings,
    evaluate: &mut BatchEvaluator,
    mut progress: impl FnMut(&Generation),
) -> Outcome {
    let (mut rng, mut cached, mut pop) = start(vars, s, evaluate);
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
    let best = pop.iter().find(|i| i.evaluation.is_feasible()).cloned();
    Outcome {
        closest: pop[0].clone(),
        best,
        history,
        stop,
        evaluations: cached.evaluations,
        front: Vec::new(),
    }
}

/// Constraint-dominance (Deb): a feasible design dominates an infeasible one,
/// of two infeasible ones the smaller violation dominates, and of two
/// feasible ones `a` dominates `b` when it is no worse in every objective and
/// better in one.
pub fn dominates(a: &Evaluation, b: &Evaluation) -> bool {
    let (va, vb) = (a.violation, b.violation);
    if va > 0.0 || vb > 0.0 {
        return va < vb;
    }
    let pairs = || a.objectives.iter().zip(&b.objectives);
    pairs().all(|(x, y)| x <= y) && pairs().any(|(x, y)| x < y)
}

/// Non-dominated sorting and crowding: (rank, crowding distance) per
/// individual; rank 0 is the non-dominated front.
pub fn rank_and_crowd(pop: &[Evaluation]) -> Vec<(usize, f64)> {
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
    let objectives = pop.first().map_or(0, |e| e.objectives.len());
    for r in 0..level {
        let members: Vec<usize> = (0..n).filter(|&i| rank[i] == r).collect();
        for objective in 0..objectives {
            let value = |i: usize| pop[i].objectives[objective];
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

fn evaluations(pop: &[Individual]) -> Vec<Evaluation> {
    pop.iter().map(|i| i.evaluation.clone()).collect()
}

/// NSGA-II over every objective; the outcome's `front` holds the feasible
/// non-dominated designs of the last generation, sorted by the first
/// objective.
pub fn pareto(
    vars: &[Variable],
    s: &Settings,
    evaluate: &mut BatchEvaluator,
    mut progress: impl FnMut(&Generation),
) -> Outcome {
    let (mut rng, mut cached, mut pop) = start(vars, s, evaluate);
    let mut history = Vec::new();
    for generation in 1..=s.generations {
        let keys = rank_and_crowd(&evaluations(&pop));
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
        let keys = rank_and_crowd(&evaluations(&union));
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
    let keys = rank_and_crowd(&evaluations(&pop));
    let mut front: Vec<Individual> = pop
        .iter()
        .zip(&keys)
        .filter(|(i, k)| k.0 == 0 && i.evaluation.is_feasible())
        .map(|(i, _)| i.clone())
        .collect();
    front.sort_by(|a, b| a.fitness().total_cmp(&b.fitness()));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(objectives: &[f64], violation: f64) -> Evaluation {
        Evaluation {
            objectives: objectives.to_vec(),
            violation,
        }
    }

    fn individual(objectives: &[f64], violation: f64) -> Individual {
        Individual {
            genes: Vec::new(),
            evaluation: eval(objectives, violation),
        }
    }

    #[test]
    fn deb_rules_put_feasible_first_then_smaller_violation_then_fitness() {
        let feasible_bad = individual(&[9.0], 0.0);
        let feasible_good = individual(&[1.0], 0.0);
        let slightly_infeasible = individual(&[0.1], 0.5);
        let very_infeasible = individual(&[0.0], 2.0);
        assert_eq!(better(&feasible_good, &feasible_bad), Ordering::Less);
        // Any feasible design beats an infeasible one, whatever its fitness.
        assert_eq!(better(&feasible_bad, &slightly_infeasible), Ordering::Less);
        // Of two infeasible designs the smaller violation wins, fitness aside.
        assert_eq!(
            better(&slightly_infeasible, &very_infeasible),
            Ordering::Less
        );
        let mut pop = [
            very_infeasible,
            feasible_bad,
            slightly_infeasible,
            feasible_good,
        ];
        pop.sort_by(better);
        let order: Vec<f64> = pop.iter().map(Individual::fitness).collect();
        assert_eq!(order, [1.0, 9.0, 0.1, 0.0]);
    }

    #[test]
    fn constraint_dominance_follows_deb() {
        assert!(dominates(&eval(&[1.0, 1.0], 0.0), &eval(&[1.0, 2.0], 0.0)));
        assert!(!dominates(&eval(&[1.0, 2.0], 0.0), &eval(&[2.0, 1.0], 0.0)));
        // Equal points do not dominate each other.
        assert!(!dominates(&eval(&[1.0, 1.0], 0.0), &eval(&[1.0, 1.0], 0.0)));
        // Feasible dominates infeasible; the smaller violation dominates.
        assert!(dominates(&eval(&[5.0, 5.0], 0.0), &eval(&[0.0, 0.0], 0.1)));
        assert!(dominates(&eval(&[5.0, 5.0], 0.1), &eval(&[0.0, 0.0], 0.2)));
        // Three objectives.
        assert!(dominates(
            &eval(&[1.0, 2.0, 3.0], 0.0),
            &eval(&[1.0, 2.0, 4.0], 0.0)
        ));
    }

    #[test]
    fn non_dominated_sorting_and_crowding_match_a_hand_worked_front() {
        // Front 0: (1,4) (2,2) (4,1); front 1: (3,4) (4,3); front 2: (5,5).
        let pop: Vec<Evaluation> = [
            [1.0, 4.0],
            [2.0, 2.0],
            [4.0, 1.0],
            [3.0, 4.0],
            [4.0, 3.0],
            [5.0, 5.0],
        ]
        .iter()
        .map(|o| eval(o, 0.0))
        .collect();
        let keys = rank_and_crowd(&pop);
        let ranks: Vec<usize> = keys.iter().map(|k| k.0).collect();
        assert_eq!(ranks, [0, 0, 0, 1, 1, 2]);
        // Ends are infinitely crowded; the middle point (2,2) gets
        // (4-1)/(4-1) + (4-1)/(4-1) = 2.
        assert_eq!(keys[0].1, f64::INFINITY);
        assert_eq!(keys[2].1, f64::INFINITY);
        assert_eq!(keys[1].1, 2.0);
        // An infeasible design ranks behind every feasible one.
        let mut with_infeasible = pop.clone();
        with_infeasible.push(eval(&[0.0, 0.0], 1.0));
        assert_eq!(rank_and_crowd(&with_infeasible)[6].0, 3);
    }

    #[test]
    fn operators_respect_bounds_kinds_and_fixed_variables() {
        let vars = [
            Variable {
                kind: Kind::Continuous,
                lo: 0.0,
                hi: 1.0,
            },
            Variable {
                kind: Kind::Integer,
                lo: 3.0,
                hi: 15.0,
            },
            Variable {
                kind: Kind::Categorical,
                lo: 1.0,
                hi: 4.0,
            },
            Variable {
                kind: Kind::Continuous,
                lo: 0.5,
                hi: 0.5,
            },
        ];
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (a, b) = (vec![0.0, 3.0, 1.0, 0.5], vec![1.0, 15.0, 4.0, 0.5]);
        for _ in 0..2000 {
            for child in [
                crossover(&vars, &a, &b, &mut rng),
                mutate(&vars, &a, 1.0, &mut rng),
            ] {
                assert!((0.0..=1.0).contains(&child[0]));
                assert!((3.0..=15.0).contains(&child[1]) && child[1].fract() == 0.0);
                // A category is one of the parents' (crossover) or any item (mutation).
                assert!([1.0, 2.0, 3.0, 4.0].contains(&child[2]));
                assert_eq!(child[3], 0.5);
            }
            // Uniform crossover of a category takes a parent's value.
            assert!([1.0, 4.0].contains(&crossover(&vars, &a, &b, &mut rng)[2]));
        }
        // Intermediate crossover of reals spans [-0.25, 1.25] of the segment,
        // clamped: both bounds are reached from parents at the bounds.
        let xs: Vec<f64> = (0..2000)
            .map(|_| {
                crossover(
                    &vars,
                    &[0.2, 3.0, 1.0, 0.5],
                    &[0.8, 3.0, 1.0, 0.5],
                    &mut rng,
                )[0]
            })
            .collect();
        let (lo, hi) = xs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(*x), h.max(*x))
            });
        assert!((0.05 - 1e-12..0.1).contains(&lo), "lowest child {lo}");
        assert!(hi > 0.9 && hi <= 0.95 + 1e-12, "highest child {hi}");
        // Mutation of an interior genome mostly moves it: it stays put when no
        // free gene is drawn in two passes (0.7^6 = 0.12) or a category
        // redraws itself, about 16 % in all.
        let interior = vec![0.5, 9.0, 2.0, 0.5];
        let moved = (0..1000)
            .filter(|_| mutate(&vars, &interior, 1.0, &mut rng) != interior)
            .count();
        assert!(moved > 750, "{moved} of 1000 mutations moved the genome");
    }

    #[test]
    fn minimise_finds_the_feasible_minimum_of_a_constrained_quadratic() {
        // min (x - 3)^2 + (n - 2)^2 subject to x + n >= 6, n integer in 0..10:
        // by hand the optimum is n = 2, x = 4 or n = 3, x = 3 (both value 1).
        let vars = [
            Variable {
                kind: Kind::Continuous,
                lo: -10.0,
                hi: 10.0,
            },
            Variable {
                kind: Kind::Integer,
                lo: 0.0,
                hi: 10.0,
            },
        ];
        let settings = Settings {
            population: 40,
            generations: 300,
            tolerance: 1e-9,
            stall: 50,
            elites: 2,
            crossover_fraction: 0.8,
            seed: 5,
        };
        let mut evaluate = |genomes: &[Vec<f64>]| -> Vec<Evaluation> {
            genomes
                .iter()
                .map(|g| {
                    eval(
                        &[(g[0] - 3.0).powi(2) + (g[1] - 2.0).powi(2)],
                        (6.0 - g[0] - g[1]).max(0.0),
                    )
                })
                .collect()
        };
        let outcome = minimise(&vars, &settings, &mut evaluate, |_| {});
        let best = outcome.best.expect("a feasible design");
        assert!((best.fitness() - 1.0).abs() < 1e-3, "{:?}", best);
        assert!(best.genes[0] + best.genes[1] >= 6.0);
    }
}
